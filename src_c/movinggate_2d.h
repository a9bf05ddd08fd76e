/* movinggate_2d.h -- the gate's motion (twin of legacy_f/movingGate_2D.f;
 * spec moving-boundaries.md 6.1). */
#ifndef MSPH_MOVINGGATE_2D_H
#define MSPH_MOVINGGATE_2D_H

#include "sph_state.h"

void movinggate_2d(struct sph_state *s);

#endif /* MSPH_MOVINGGATE_2D_H */
