/* self_bc_monaghan_floatingbodies_riemannconservative_2d.c -- same-cell visit of the force
 * evaluation with Monaghan boundaries in a run with floating bodies and the conservative Riemann formulation:
 * pair_monaghan_floatingbodies_riemannconservative_2d over the pairs of one cell, in pass A
 * first the boundary pairs, then the boundary-fluid pairs (spec
 * floating-bodies.md 3.1, algorithm.md 5.2; twin of
 * legacy_f/self_BC_Monaghan_FloatingBodies_RiemannConservative_2D.f). */
#include "self_bc_monaghan_floatingbodies_riemannconservative_2d.h"

#include "cell_visit.h"
#include "pair_monaghan_floatingbodies_riemannconservative_2d.h"

void self_bc_monaghan_floatingbodies_riemannconservative_2d(struct sph_state *s, int j1,
                                   int kind_p1, int ini_kind_p2)
{
    (void)ini_kind_p2; /* the partners of a same-cell visit are fixed */
    struct sph_visit_acc acc = pair_visit_start();
    if (kind_p1 == 1)
        visit_same_cell_boundary(s, &acc, j1, pair_monaghan_floatingbodies_riemannconservative_2d);
    visit_same_cell(s, &acc, j1, kind_p1, pair_monaghan_floatingbodies_riemannconservative_2d);
    pair_visit_end(s, &acc);
}
