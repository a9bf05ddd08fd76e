/* div_cal_celij.c -- neighbour-cell visit (j1, j2) of the curvature pass:
 * pair_div over its pairs (spec microsph.md 2, 3; twin of
 * legacy_f/div_cal_celij.f). */
#include "div_cal_celij.h"

#include "cell_visit.h"
#include "pair_div_2d.h"

static inline __attribute__((always_inline)) void
visit(struct sph_state *s, struct sph_visit_acc *acc, const struct sph_cells *v,
      struct sph_combo c)
{
    visit_neighbour_cells(s, acc, v->j1, v->j2, 2, 2, v->lx2, pair_div_2d, c);
}

void div_cal_celij(struct sph_state *s, int j1, int j2, int lx2)
{
    struct sph_visit_acc acc = {0}; /* (no monitor in this pass) */
    struct sph_cells v = {.j1 = j1, .j2 = j2, .lx2 = lx2};
    /* the loop compiled for the run's kernel (sph_combo.h) */
    sph_combo_kernel(s, &acc, &v, visit);
}
