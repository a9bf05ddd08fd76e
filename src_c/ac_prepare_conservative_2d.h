/* ac_prepare_conservative_2d.h -- per-particle preparation of a conservative force evaluation: the zeroed rates (twin of legacy_f/ac_prepare_Conservative_2D.f; spec riemann-and-corrections.md 7.2). */
#ifndef MSPH_AC_PREPARE_CONSERVATIVE_2D_H
#define MSPH_AC_PREPARE_CONSERVATIVE_2D_H

#include "sph_state.h"

void ac_prepare_conservative_2d(struct sph_state *s, int i);

#endif /* MSPH_AC_PREPARE_CONSERVATIVE_2D_H */
