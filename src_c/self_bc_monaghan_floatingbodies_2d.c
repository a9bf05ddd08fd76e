/* self_bc_monaghan_floatingbodies_2d.c -- same-cell visit of the force
 * evaluation with Monaghan boundaries in a run with floating bodies:
 * pair_monaghan_floatingbodies_2d over the pairs of one cell, in pass A
 * first the boundary pairs, then the boundary-fluid pairs (spec
 * floating-bodies.md 3.1, algorithm.md 5.2; twin of
 * legacy_f/self_BC_Monaghan_FloatingBodies_2D.f). */
#include "self_bc_monaghan_floatingbodies_2d.h"

#include "cell_visit.h"
#include "pair_monaghan_floatingbodies_2d.h"

static inline __attribute__((always_inline)) void
visit(struct sph_state *s, struct sph_visit_acc *acc, const struct sph_cells *v,
      struct sph_combo c)
{
    if (v->kind_p1 == 1)
        visit_same_cell_boundary(s, acc, v->j1,
                                 pair_monaghan_floatingbodies_self_2d, c);
    visit_same_cell(s, acc, v->j1, v->kind_p1,
                    pair_monaghan_floatingbodies_self_2d, c);
}

void self_bc_monaghan_floatingbodies_2d(struct sph_state *s, int j1,
                                        int kind_p1, int ini_kind_p2)
{
    (void)ini_kind_p2; /* the partners of a same-cell visit are fixed */
    struct sph_visit_acc acc = pair_visit_start();
    struct sph_cells v = {.j1 = j1, .kind_p1 = kind_p1};
    /* the loop compiled for the run's combination (sph_combo.h) */
    sph_combo_forces(s, &acc, &v, visit, SPH_COMBO_KERCOR_NOKGC);
    pair_visit_end(s, &acc);
}
