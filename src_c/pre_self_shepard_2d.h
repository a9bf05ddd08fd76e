/* pre_self_shepard_2d.h -- same-cell visit of cell j1 of the Shepard filter:
 * fluid pairs, j after i in the list (twin of legacy_f/pre_self_Shepard_2D.f;
 * spec algorithm.md 8, 17.14). */
#ifndef MSPH_PRE_SELF_SHEPARD_2D_H
#define MSPH_PRE_SELF_SHEPARD_2D_H

#include "sph_state.h"

void pre_self_shepard_2d(struct sph_state *s, int j1);

#endif /* MSPH_PRE_SELF_SHEPARD_2D_H */
