/* movingpaddle_2d.h -- the paddle's motion (twin of
 * legacy_f/movingPaddle_2D.f; spec moving-boundaries.md 6.2-6.5). */
#ifndef MSPH_MOVINGPADDLE_2D_H
#define MSPH_MOVINGPADDLE_2D_H

#include "sph_state.h"

void movingpaddle_2d(struct sph_state *s);

#endif /* MSPH_MOVINGPADDLE_2D_H */
