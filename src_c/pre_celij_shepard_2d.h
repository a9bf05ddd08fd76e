/* pre_celij_shepard_2d.h -- neighbour-cell visit (j1, j2) of the Shepard
 * filter: fluid particles of j1 against fluid particles of j2 (twin of
 * legacy_f/pre_celij_Shepard_2D.f; spec algorithm.md 8, 17.14). */
#ifndef MSPH_PRE_CELIJ_SHEPARD_2D_H
#define MSPH_PRE_CELIJ_SHEPARD_2D_H

#include "sph_state.h"

void pre_celij_shepard_2d(struct sph_state *s, int j1, int j2, int lx2);

#endif /* MSPH_PRE_CELIJ_SHEPARD_2D_H */
