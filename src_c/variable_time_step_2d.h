/* variable_time_step_2d.h -- CFL time step from the last force evaluation
 * (twin of legacy_f/variable_time_step_2D.f; spec algorithm.md 10, 17.11). */
#ifndef MSPH_VARIABLE_TIME_STEP_2D_H
#define MSPH_VARIABLE_TIME_STEP_2D_H

#include "sph_state.h"

/* sets dt1, dt2 and dtnew = CFL min(dt1, dt2) */
void variable_time_step_2d(struct sph_state *s);

#endif /* MSPH_VARIABLE_TIME_STEP_2D_H */
