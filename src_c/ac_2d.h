/* ac_2d.h -- one force evaluation on cell lists already built (twin of
 * legacy_f/ac_2D.f; spec algorithm.md 5.3, 5.6, 17.4, 17.10). */
#ifndef MSPH_AC_2D_H
#define MSPH_AC_2D_H

#include "sph_state.h"

void ac_2d(struct sph_state *s);

#endif /* MSPH_AC_2D_H */
