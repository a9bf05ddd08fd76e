/* coh_cal_selfij.c -- same-cell visit of cell j1 of the adhesion and cohesion
 * pass: pair_coh over its pairs (spec microsph.md 2, 3; twin of
 * legacy_f/coh_cal_selfij.f). */
#include "coh_cal_selfij.h"

#include "cell_visit.h"
#include "pair_coh_2d.h"

void coh_cal_selfij(struct sph_state *s, int j1, int kind_p1)
{
    struct sph_visit_acc acc = {0}; /* (no monitor in this pass) */
    /* (the adhesion kernel is no run choice: no copy per combination) */
    visit_same_cell(s, &acc, j1, kind_p1, pair_coh_2d, sph_combo_of_run(s));
}
