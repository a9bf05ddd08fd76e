/* celij_bc_dalrymple_2d.h -- neighbour-cell visit (j1, j2) of the force
 * evaluation with dynamic (Dalrymple) boundaries (twin of
 * legacy_f/celij_BC_Dalrymple_2D.f; spec algorithm.md 5.2 items 5-6, 12). */
#ifndef MSPH_CELIJ_BC_DALRYMPLE_2D_H
#define MSPH_CELIJ_BC_DALRYMPLE_2D_H

#include "sph_state.h"

/* every particle of kind kind_p1 in cell j1 against every particle of
 * kinds ini_kind_p2..2 in cell j2; lx2 = column of j1 plus one */
void celij_bc_dalrymple_2d(struct sph_state *s, int j1, int j2, int kind_p1,
                           int ini_kind_p2, int lx2);

#endif /* MSPH_CELIJ_BC_DALRYMPLE_2D_H */
