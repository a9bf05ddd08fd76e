/* step_predictor_corrector_conservative_2d.h -- one time step of the conservative
 * Riemann formulation (twin of legacy_f/step_predictor_corrector_Conservative_2D.f;
 * spec riemann-and-corrections.md 7.7). */
#ifndef MSPH_STEP_PREDICTOR_CORRECTOR_CONSERVATIVE_2D_H
#define MSPH_STEP_PREDICTOR_CORRECTOR_CONSERVATIVE_2D_H

#include "sph_state.h"

int step_predictor_corrector_conservative_2d(struct sph_state *s);

#endif
