/* forces_2d.h -- the "force evaluation" of the step routines (twin of
 * legacy_f/forces_2D.f; spec algorithm.md 9, 17.12 step 1). */
#ifndef MSPH_FORCES_2D_H
#define MSPH_FORCES_2D_H

#include "sph_state.h"

/* check_limits_2d, rebuild_cells_2d, ac_2d, correct_2d */
int forces_2d(struct sph_state *s);

#endif /* MSPH_FORCES_2D_H */
