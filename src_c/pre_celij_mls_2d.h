/* pre_celij_mls_2d.h -- neighbour-cell visit (j1, j2) of pass ipass (1 moment
 * matrix, 2 corrected density) of the MLS filter: fluid particles of j1 against
 * fluid particles of j2 (twin of legacy_f/pre_celij_MLS_2D.f; spec algorithm.md
 * 8, 17.14). */
#ifndef MSPH_PRE_CELIJ_MLS_2D_H
#define MSPH_PRE_CELIJ_MLS_2D_H

#include "sph_state.h"

void pre_celij_mls_2d(struct sph_state *s, int ipass, int j1, int j2, int lx2);

#endif /* MSPH_PRE_CELIJ_MLS_2D_H */
