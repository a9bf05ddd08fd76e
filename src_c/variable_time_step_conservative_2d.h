/* variable_time_step_conservative_2d.h -- dt1, dt2 and the new dt of the
 * conservative Riemann formulation (twin of
 * legacy_f/variable_time_step_Conservative_2D.f; spec
 * riemann-and-corrections.md 7.6). */
#ifndef MSPH_VARIABLE_TIME_STEP_CONSERVATIVE_2D_H
#define MSPH_VARIABLE_TIME_STEP_CONSERVATIVE_2D_H

#include "sph_state.h"

void variable_time_step_conservative_2d(struct sph_state *s);

#endif
