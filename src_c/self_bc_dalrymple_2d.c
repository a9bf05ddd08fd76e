/* self_bc_dalrymple_2d.c -- same-cell visit of the force evaluation with
 * dynamic (Dalrymple) boundaries: pair_dalrymple_2d over the pairs of one cell
 * (spec algorithm.md 5.2, 17.5; twin of legacy_f/self_BC_Dalrymple_2D.f). */
#include "self_bc_dalrymple_2d.h"

#include "cell_visit.h"
#include "pair_dalrymple_2d.h"

static inline __attribute__((always_inline)) void
visit(struct sph_state *s, struct sph_visit_acc *acc, const struct sph_cells *v,
      struct sph_combo c)
{
    visit_same_cell_runs(s, acc, v->j1, v->kind_p1, pair_dalrymple_2d,
                         pair_dalrymple_2d_batch, pair_run_begin, pair_run_end,
                         c);
}

void self_bc_dalrymple_2d(struct sph_state *s, int j1, int kind_p1,
                          int ini_kind_p2)
{
    (void)ini_kind_p2; /* the partner of a same-cell visit is fluid */
    struct sph_visit_acc acc = pair_visit_start();
    struct sph_cells v = {.j1 = j1, .kind_p1 = kind_p1};
    /* the loop compiled for the run's combination (sph_combo.h) */
    sph_combo_forces(s, &acc, &v, visit, SPH_COMBO_KERCOR_ALL);
    pair_visit_end(s, &acc);
}
