/* ac_conservative_2d.h -- one force evaluation of the conservative Riemann
 * formulation on cell lists already built (twin of
 * legacy_f/ac_Conservative_2D.f; spec riemann-and-corrections.md 7.2). */
#ifndef MSPH_AC_CONSERVATIVE_2D_H
#define MSPH_AC_CONSERVATIVE_2D_H

#include "sph_state.h"

void ac_conservative_2d(struct sph_state *s);

#endif /* MSPH_AC_CONSERVATIVE_2D_H */
