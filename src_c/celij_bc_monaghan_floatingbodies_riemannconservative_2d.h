/* celij_bc_monaghan_floatingbodies_riemannconservative_2d.h -- neighbour-cell visit of the force
 * evaluation with Monaghan boundaries and floating bodies (twin of
 * legacy_f/celij_BC_Monaghan_FloatingBodies_RiemannConservative_2D.f; spec floating-bodies.md
 * 3.1). */
#ifndef MSPH_CELIJ_BC_MONAGHAN_FLOATINGBODIES_RIEMANNCONSERVATIVE_2D_H
#define MSPH_CELIJ_BC_MONAGHAN_FLOATINGBODIES_RIEMANNCONSERVATIVE_2D_H

#include "sph_state.h"

/* the pairs of kind kind_p1 in cell j1 with partners in cell j2: from a
 * boundary cell (kind_p1 = 1) boundary then fluid partners, whatever
 * ini_kind_p2; from a fluid cell kinds ini_kind_p2..2 */
void celij_bc_monaghan_floatingbodies_riemannconservative_2d(struct sph_state *s, int j1, int j2,
                                    int kind_p1, int ini_kind_p2, int lx2);

#endif
