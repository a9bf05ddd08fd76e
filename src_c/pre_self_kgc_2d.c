/* pre_self_kgc_2d.c -- KGC matrix sums over the pairs of one cell (spec
 * riemann-and-corrections.md 3.1; twin of legacy_f/pre_self_KGC_2D.f). */
#include "pre_self_kgc_2d.h"

#include "cell_visit.h"
#include "pair_kgc_2d.h"

static inline __attribute__((always_inline)) void
visit(struct sph_state *s, struct sph_visit_acc *acc, const struct sph_cells *v,
      struct sph_combo c)
{
    visit_same_cell(s, acc, v->j1, v->kind_p1, pair_kgc_2d, c);
}

void pre_self_kgc_2d(struct sph_state *s, int j1, int kind_p1, int ini_kind_p2)
{
    (void)ini_kind_p2; /* the partner of a same-cell visit is fluid */
    struct sph_visit_acc acc = {0}; /* (no monitor in this pass) */
    struct sph_cells v = {.j1 = j1, .kind_p1 = kind_p1};
    /* the loop compiled for the run's kernel (sph_combo.h) */
    sph_combo_kernel(s, &acc, &v, visit);
}
