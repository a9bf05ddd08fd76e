/* wall_cal_selfij.h -- same-cell visit of cell j1 of the Adami wall pass
 * (twin of legacy_f/wall_cal_selfij.f; docs/microsph.md "Wall
 * treatment"). */
#ifndef MSPH_WALL_CAL_SELFIJ_H
#define MSPH_WALL_CAL_SELFIJ_H

#include "sph_state.h"

void wall_cal_selfij(struct sph_state *s, int j1, int kind_p1);

#endif /* MSPH_WALL_CAL_SELFIJ_H */
