/* celij_2d.h -- one neighbour-cell visit, dispatched on what the pair
 * loop computes (iwhat, an enum sph_pass of sph_pass.h: forces, Shepard, the MLS passes, the Micro-SPH passes) and,
 * for the forces, on the boundary treatment IBC (twin of
 * legacy_f/celij_2D.f; spec deck-format.md 7). */
#ifndef MSPH_CELIJ_2D_H
#define MSPH_CELIJ_2D_H

#include "sph_state.h"

void celij_2d(struct sph_state *s, int iwhat, int j1, int j2, int kind_p1,
              int ini_kind_p2, int lx2);

#endif /* MSPH_CELIJ_2D_H */
