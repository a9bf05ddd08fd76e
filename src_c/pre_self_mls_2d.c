/* pre_self_mls_2d.c -- MLS sums over the fluid pairs of one cell (spec
 * algorithm.md 8, 17.14; twin of legacy_f/pre_self_MLS_2D.f). */
#include "pre_self_mls_2d.h"

#include "cell_visit.h"
#include "pair_mls_2d.h"

static inline __attribute__((always_inline)) void
visit(struct sph_state *s, struct sph_visit_acc *acc, const struct sph_cells *v,
      struct sph_combo c)
{
    if (v->ipass == 1)
        visit_same_cell(s, acc, v->j1, 2, pair_mls_moments_2d, c);
    else
        visit_same_cell(s, acc, v->j1, 2, pair_mls_density_2d, c);
}

void pre_self_mls_2d(struct sph_state *s, int ipass, int j1)
{
    struct sph_visit_acc acc = {0}; /* (no monitor in this pass) */
    struct sph_cells v = {.j1 = j1, .ipass = ipass};
    /* the loop compiled for the run's kernel (sph_combo.h) */
    sph_combo_kernel(s, &acc, &v, visit);
}
