/* self_bc_monaghan_floatingbodies_riemannconservative_2d.h -- same-cell visit of the force
 * evaluation with Monaghan boundaries and floating bodies (twin of
 * legacy_f/self_BC_Monaghan_FloatingBodies_RiemannConservative_2D.f; spec floating-bodies.md
 * 3.1). */
#ifndef MSPH_SELF_BC_MONAGHAN_FLOATINGBODIES_RIEMANNCONSERVATIVE_2D_H
#define MSPH_SELF_BC_MONAGHAN_FLOATINGBODIES_RIEMANNCONSERVATIVE_2D_H

#include "sph_state.h"

/* the pairs of cell j1: kind_p1 = 1 the boundary pairs (j after i in the
 * list), then every boundary-fluid pair; kind_p1 = 2 every fluid pair */
void self_bc_monaghan_floatingbodies_riemannconservative_2d(struct sph_state *s, int j1,
                                   int kind_p1, int ini_kind_p2);

#endif
