/* wall_cal_selfij.c -- same-cell visit of cell j1 of the Adami wall pass:
 * pair_wall_2d over its pairs (docs/microsph.md "Wall treatment"; twin of
 * legacy_f/wall_cal_selfij.f). */
#include "wall_cal_selfij.h"

#include "cell_visit.h"
#include "pair_wall_2d.h"

void wall_cal_selfij(struct sph_state *s, int j1, int kind_p1)
{
    struct sph_visit_acc acc = {0}; /* (no monitor in this pass) */
    visit_same_cell(s, &acc, j1, kind_p1, pair_wall_2d, sph_combo_of_run(s));
}
