/* coh_cal_selfij.c -- same-cell visit of cell j1 of the adhesion and cohesion
 * pass: pair_coh over its pairs (spec microsph.md 2, 3; twin of
 * legacy_f/coh_cal_selfij.f). */
#include "coh_cal_selfij.h"

#include "cell_visit.h"
#include "pair_msph.h"

void coh_cal_selfij(struct sph_state *s, int j1, int kind_p1)
{
    visit_same_cell(s, j1, kind_p1, pair_coh);
}
