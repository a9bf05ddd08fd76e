/* check_limits_wrap_2d.h -- brings particle i that crossed an x-periodic
 * container limit back in from the other side (twin of
 * legacy_f/check_limits_wrap_2D.f; spec algorithm.md 12, 17.15). */
#ifndef MSPH_CHECK_LIMITS_WRAP_2D_H
#define MSPH_CHECK_LIMITS_WRAP_2D_H

#include "sph_state.h"

void check_limits_wrap_2d(struct sph_state *s, int i);

#endif /* MSPH_CHECK_LIMITS_WRAP_2D_H */
