/* correct_2d.h -- after a force evaluation: gravity, XSPH advection
 * velocity, SPS stress (twin of legacy_f/correct_2D.f; spec algorithm.md
 * 6, 17.10). */
#ifndef MSPH_CORRECT_2D_H
#define MSPH_CORRECT_2D_H

#include "sph_state.h"

void correct_2d(struct sph_state *s);

#endif /* MSPH_CORRECT_2D_H */
