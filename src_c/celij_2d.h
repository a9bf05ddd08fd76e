/* celij_2d.h -- one neighbour-cell visit, dispatched on what the pair
 * loop computes (iwhat: 1 forces, 2 Shepard, 3 and 4 the MLS passes) and,
 * for the forces, on the boundary treatment IBC (twin of
 * legacy_f/celij_2D.f; spec deck-format.md 7). */
#ifndef CELIJ_2D_H
#define CELIJ_2D_H

#include "sph_state.h"

void celij_2d(struct sph_state *s, int iwhat, int j1, int j2, int kind_p1,
              int ini_kind_p2, int lx2);

#endif
