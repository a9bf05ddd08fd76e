/* step_symplectic_conservative_2d.h -- one time step of the conservative
 * Riemann formulation (twin of legacy_f/step_symplectic_Conservative_2D.f;
 * spec riemann-and-corrections.md 7.8). */
#ifndef MSPH_STEP_SYMPLECTIC_CONSERVATIVE_2D_H
#define MSPH_STEP_SYMPLECTIC_CONSERVATIVE_2D_H

#include "sph_state.h"

int step_symplectic_conservative_2d(struct sph_state *s);

#endif
