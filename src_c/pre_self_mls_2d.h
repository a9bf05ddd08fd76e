/* pre_self_mls_2d.h -- same-cell visit of cell j1 of pass ipass (1 moment
 * matrix, 2 corrected density) of the MLS filter: fluid pairs, j after i in the
 * list (twin of legacy_f/pre_self_MLS_2D.f; spec algorithm.md 8, 17.14). */
#ifndef MSPH_PRE_SELF_MLS_2D_H
#define MSPH_PRE_SELF_MLS_2D_H

#include "sph_state.h"

void pre_self_mls_2d(struct sph_state *s, int ipass, int j1);

#endif /* MSPH_PRE_SELF_MLS_2D_H */
