/* celij_bc_monaghan_floatingbodies_riemannconservative_2d.c -- neighbour-cell visit of the force
 * evaluation with Monaghan boundaries in a run with floating bodies and the conservative Riemann formulation:
 * pair_monaghan_floatingbodies_riemannconservative_2d over the pairs of the two cells; in pass A
 * the partners are boundary, then fluid particles (spec floating-bodies.md 3.4,
 * 3.1, algorithm.md 5.2; twin of
 * legacy_f/celij_BC_Monaghan_FloatingBodies_RiemannConservative_2D.f). */
#include "celij_bc_monaghan_floatingbodies_riemannconservative_2d.h"

#include "cell_visit.h"
#include "pair_monaghan_floatingbodies_riemannconservative_2d.h"

void celij_bc_monaghan_floatingbodies_riemannconservative_2d(struct sph_state *s, int j1, int j2,
                                    int kind_p1, int ini_kind_p2, int lx2)
{
    struct sph_visit_acc acc = pair_visit_start();
    visit_neighbour_cells(s, &acc, j1, j2, kind_p1,
                          kind_p1 == 1 ? 1 : ini_kind_p2, lx2,
                          pair_monaghan_floatingbodies_riemannconservative_2d);
    pair_visit_end(s, &acc);
}
