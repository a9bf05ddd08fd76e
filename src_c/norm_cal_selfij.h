/* norm_cal_selfij.h -- same-cell visit of cell j1 of the normal pass: fluid
 * pairs, j after i in the list (twin of legacy_f/norm_cal_selfij.f; thesis
 * Appendix A; spec microsph.md). */
#ifndef MSPH_NORM_CAL_SELFIJ_H
#define MSPH_NORM_CAL_SELFIJ_H

#include "sph_state.h"

void norm_cal_selfij(struct sph_state *s, int j1);

#endif /* MSPH_NORM_CAL_SELFIJ_H */
