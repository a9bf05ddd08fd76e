/* check_limits_2d.h -- before each cell rebuild: periodic wrap, lost
 * particles, growth of the cell rows (twin of legacy_f/check_limits_2D.f;
 * spec algorithm.md 11, 12, 17.15). */
#ifndef MSPH_CHECK_LIMITS_2D_H
#define MSPH_CHECK_LIMITS_2D_H

#include "sph_state.h"

/* MSPH_ERUN when 100 or more particles leave in one call (legacy stop) or
 * the grid cannot grow */
int check_limits_2d(struct sph_state *s);

#endif /* MSPH_CHECK_LIMITS_2D_H */
