/* ac_prepare_2d.h -- per-particle preparation of a force evaluation:
 * p/rho^2 and zeroed accumulators (twin of legacy_f/ac_prepare_2D.f; spec
 * algorithm.md 5.3, 17.4). */
#ifndef MSPH_AC_PREPARE_2D_H
#define MSPH_AC_PREPARE_2D_H

#include "sph_state.h"

void ac_prepare_2d(struct sph_state *s, int i);

#endif /* MSPH_AC_PREPARE_2D_H */
