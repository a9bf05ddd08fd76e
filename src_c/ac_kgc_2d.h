/* ac_kgc_2d.h -- the KGC matrix pass at the start of a force evaluation:
 * M summed over the visited pairs and inverted into L (twin of
 * legacy_f/ac_KGC_2D.f; spec riemann-and-corrections.md 3.1, 8). */
#ifndef MSPH_AC_KGC_2D_H
#define MSPH_AC_KGC_2D_H

#include "sph_state.h"

void ac_kgc_2d(struct sph_state *s);

#endif /* MSPH_AC_KGC_2D_H */
