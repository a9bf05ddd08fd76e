/* check_state_2d.h -- the numerical watchdog after each step (issue 17) */
#ifndef MSPH_CHECK_STATE_2D_H
#define MSPH_CHECK_STATE_2D_H

#include "sph_state.h"

/* the smallest time step allowed, as a fraction of the run's first one */
#define SPH_DT_FLOOR_FRACTION 1.0e-6f

int check_state_2d(struct sph_state *s, float time_before);

#endif
