/* ac_periodic_2d.h -- the x-periodic wrap-around visits of one pass
 * (twin of legacy_f/ac_periodic_2D.f; spec algorithm.md 12). */
#ifndef MSPH_AC_PERIODIC_2D_H
#define MSPH_AC_PERIODIC_2D_H

#include "sph_state.h"

void ac_periodic_2d(struct sph_state *s, int iwhat, int kind_p1,
                    int ini_kind_p2);

#endif /* MSPH_AC_PERIODIC_2D_H */
