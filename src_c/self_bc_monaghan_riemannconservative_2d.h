/* self_bc_monaghan_riemannconservative_2d.h -- same-cell visit of cell
 * j1 of the force evaluation of the conservative Riemann formulation
 * with Monaghan boundaries (twin of
 * legacy_f/self_BC_Monaghan_RiemannConservative_2D.f; spec
 * riemann-and-corrections.md 7.3, 7.4). */
#ifndef MSPH_SELF_BC_MONAGHAN_RIEMANNCONSERVATIVE_2D_H
#define MSPH_SELF_BC_MONAGHAN_RIEMANNCONSERVATIVE_2D_H

#include "sph_state.h"

void self_bc_monaghan_riemannconservative_2d(struct sph_state *s, int j1,
                                                int kind_p1, int ini_kind_p2);

#endif
