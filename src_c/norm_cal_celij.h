/* norm_cal_celij.h -- neighbour-cell visit (j1, j2) of the normal pass: fluid
 * particles of j1 against fluid particles of j2 (twin of
 * legacy_f/norm_cal_celij.f; thesis Appendix A; spec microsph.md). */
#ifndef MSPH_NORM_CAL_CELIJ_H
#define MSPH_NORM_CAL_CELIJ_H

#include "sph_state.h"

void norm_cal_celij(struct sph_state *s, int j1, int j2, int lx2);

#endif /* MSPH_NORM_CAL_CELIJ_H */
