/* self_bc_dalrymple_2d.h -- same-cell visit of cell j1 with dynamic (Dalrymple)
 * boundaries (twin of legacy_f/self_BC_Dalrymple_2D.f; spec algorithm.md 5.2
 * item 6). */
#ifndef MSPH_SELF_BC_DALRYMPLE_2D_H
#define MSPH_SELF_BC_DALRYMPLE_2D_H

#include "sph_state.h"

/* boundary-fluid pairs when kind_p1 = 1 (pass A), fluid pairs with j after
 * i in the list when kind_p1 = 2 (pass B) */
void self_bc_dalrymple_2d(struct sph_state *s, int j1, int kind_p1,
                          int ini_kind_p2);

#endif /* MSPH_SELF_BC_DALRYMPLE_2D_H */
