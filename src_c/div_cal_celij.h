/* div_cal_celij.h -- neighbour-cell visit (j1, j2) of the curvature pass: fluid
 * particles of j1 against fluid particles of j2 (twin of
 * legacy_f/div_cal_celij.f; thesis Appendix A; spec microsph.md). */
#ifndef MSPH_DIV_CAL_CELIJ_H
#define MSPH_DIV_CAL_CELIJ_H

#include "sph_state.h"

void div_cal_celij(struct sph_state *s, int j1, int j2, int lx2);

#endif /* MSPH_DIV_CAL_CELIJ_H */
