/* wall_cal_celij.c -- neighbour-cell visit (j1, j2) of the Adami wall
 * pass: pair_wall_2d over its pairs (docs/microsph.md "Wall treatment";
 * twin of legacy_f/wall_cal_celij.f). */
#include "wall_cal_celij.h"

#include "cell_visit.h"
#include "pair_wall_2d.h"

void wall_cal_celij(struct sph_state *s, int j1, int j2, int kind_p1,
                    int ini_kind_p2, int lx2)
{
    struct sph_visit_acc acc = {0}; /* (no monitor in this pass) */
    visit_neighbour_cells(s, &acc, j1, j2, kind_p1, ini_kind_p2, lx2,
                          pair_wall_2d, sph_combo_of_run(s));
}
