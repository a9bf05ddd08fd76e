/* celij_bc_monaghan_riemannnonconservative_2d.h -- neighbour-cell visit
 * (j1, j2) of the force evaluation of the non-conservative Riemann
 * formulation with Monaghan boundaries (twin of
 * legacy_f/celij_BC_Monaghan_RiemannNonConservative_2D.f; spec
 * riemann-and-corrections.md 6.1). */
#ifndef MSPH_CELIJ_BC_MONAGHAN_RIEMANNNONCONSERVATIVE_2D_H
#define MSPH_CELIJ_BC_MONAGHAN_RIEMANNNONCONSERVATIVE_2D_H

#include "sph_state.h"

void celij_bc_monaghan_riemannnonconservative_2d(struct sph_state *s, int j1,
                                                 int j2, int kind_p1,
                                                 int ini_kind_p2, int lx2);

#endif
