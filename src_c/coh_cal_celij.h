/* coh_cal_celij.h -- neighbour-cell visit (j1, j2) of the adhesion and cohesion
 * pass: as in the force evaluation (both passes) (twin of
 * legacy_f/coh_cal_celij.f; thesis Appendix A; spec microsph.md). */
#ifndef MSPH_COH_CAL_CELIJ_H
#define MSPH_COH_CAL_CELIJ_H

#include "sph_state.h"

void coh_cal_celij(struct sph_state *s, int j1, int j2, int kind_p1,
                   int ini_kind_p2, int lx2);

#endif /* MSPH_COH_CAL_CELIJ_H */
