/* self_bc_monaghan_riemannnonconservative_2d.c -- same-cell visit of the
 * non-conservative Riemann force evaluation with Monaghan boundaries:
 * pair_monaghan_riemannnonconservative_2d over the pairs of one cell (spec
 * riemann-and-corrections.md 6.1, algorithm.md 5.2; twin of
 * legacy_f/self_BC_Monaghan_RiemannNonConservative_2D.f; the legacy's
 * fort.146 diagnostic, 6.1 last paragraph, is not imitated, 11 item 9). */
#include "self_bc_monaghan_riemannnonconservative_2d.h"

#include "cell_visit.h"
#include "pair_monaghan_riemannnonconservative_2d.h"

static inline __attribute__((always_inline)) void
visit(struct sph_state *s, struct sph_visit_acc *acc, const struct sph_cells *v,
      struct sph_combo c)
{
    visit_same_cell(s, acc, v->j1, v->kind_p1,
                    pair_monaghan_riemannnonconservative_2d, c);
}

void self_bc_monaghan_riemannnonconservative_2d(struct sph_state *s, int j1,
                                                int kind_p1, int ini_kind_p2)
{
    (void)ini_kind_p2; /* the partner of a same-cell visit is fluid */
    struct sph_visit_acc acc = pair_visit_start();
    struct sph_cells v = {.j1 = j1, .kind_p1 = kind_p1};
    /* the loop compiled for the run's combination (sph_combo.h) */
    sph_combo_forces(s, &acc, &v, visit, SPH_COMBO_KERCOR_NONE);
    pair_visit_end(s, &acc);
}
