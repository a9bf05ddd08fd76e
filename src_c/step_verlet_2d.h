/* step_verlet_2d.h -- one Verlet step (twin of legacy_f/step_verlet_2D.f;
 * spec algorithm.md 9.2, 17.13). */
#ifndef MSPH_STEP_VERLET_2D_H
#define MSPH_STEP_VERLET_2D_H

#include "sph_state.h"

int step_verlet_2d(struct sph_state *s);

#endif /* MSPH_STEP_VERLET_2D_H */
