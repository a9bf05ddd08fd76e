/* norm_cal_celij.c -- neighbour-cell visit (j1, j2) of the normal pass:
 * pair_norm over its pairs (spec microsph.md 2, 3; twin of
 * legacy_f/norm_cal_celij.f). */
#include "norm_cal_celij.h"

#include "cell_visit.h"
#include "pair_norm_2d.h"

void norm_cal_celij(struct sph_state *s, int j1, int j2, int lx2)
{
    struct sph_visit_acc acc = {0}; /* (no monitor in this pass) */
    visit_neighbour_cells(s, &acc, j1, j2, 2, 2, lx2, pair_norm_2d);
}
