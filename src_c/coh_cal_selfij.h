/* coh_cal_selfij.h -- same-cell visit of cell j1 of the adhesion and cohesion
 * pass: boundary-fluid pairs (kind_p1 = 1) or fluid pairs (kind_p1 = 2) (twin
 * of legacy_f/coh_cal_selfij.f; thesis Appendix A; spec microsph.md). */
#ifndef MSPH_COH_CAL_SELFIJ_H
#define MSPH_COH_CAL_SELFIJ_H

#include "sph_state.h"

void coh_cal_selfij(struct sph_state *s, int j1, int kind_p1);

#endif /* MSPH_COH_CAL_SELFIJ_H */
