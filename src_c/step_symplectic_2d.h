/* step_symplectic_2d.h -- one symplectic step (twin of
 * legacy_f/step_symplectic_2D.f; spec algorithm.md 9.3, 17.13). */
#ifndef MSPH_STEP_SYMPLECTIC_2D_H
#define MSPH_STEP_SYMPLECTIC_2D_H

#include "sph_state.h"

int step_symplectic_2d(struct sph_state *s);

#endif /* MSPH_STEP_SYMPLECTIC_2D_H */
