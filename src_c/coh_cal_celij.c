/* coh_cal_celij.c -- neighbour-cell visit (j1, j2) of the adhesion and cohesion
 * pass: pair_coh over its pairs (spec microsph.md 2, 3; twin of
 * legacy_f/coh_cal_celij.f). */
#include "coh_cal_celij.h"

#include "cell_visit.h"
#include "pair_coh_2d.h"

void coh_cal_celij(struct sph_state *s, int j1, int j2, int kind_p1,
                   int ini_kind_p2, int lx2)
{
    struct sph_visit_acc acc = {0}; /* (no monitor in this pass) */
    /* (the adhesion kernel is no run choice: no copy per combination) */
    visit_neighbour_cells(s, &acc, j1, j2, kind_p1, ini_kind_p2, lx2,
                          pair_coh_2d, sph_combo_of_run(s));
}
