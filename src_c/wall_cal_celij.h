/* wall_cal_celij.h -- neighbour-cell visit (j1, j2) of the Adami wall
 * pass (both passes of the force evaluation; twin of
 * legacy_f/wall_cal_celij.f; docs/microsph.md "Wall treatment"). */
#ifndef MSPH_WALL_CAL_CELIJ_H
#define MSPH_WALL_CAL_CELIJ_H

#include "sph_state.h"

void wall_cal_celij(struct sph_state *s, int j1, int j2, int kind_p1,
                    int ini_kind_p2, int lx2);

#endif /* MSPH_WALL_CAL_CELIJ_H */
