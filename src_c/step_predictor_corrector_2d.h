/* step_predictor_corrector_2d.h -- one predictor-corrector step (twin of
 * legacy_f/step_predictor_corrector_2D.f; spec algorithm.md 7.1, 9.1,
 * 17.12). */
#ifndef MSPH_STEP_PREDICTOR_CORRECTOR_2D_H
#define MSPH_STEP_PREDICTOR_CORRECTOR_2D_H

#include "sph_state.h"

int step_predictor_corrector_2d(struct sph_state *s);

#endif /* MSPH_STEP_PREDICTOR_CORRECTOR_2D_H */
