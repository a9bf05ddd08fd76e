/* check_dt_microsph_2d.h -- the initial (or fixed) dt against the
 * Micro-SPH time-step limits (twin of legacy_f/check_dt_microsph_2D.f;
 * spec microsph.md 4). */
#ifndef MSPH_CHECK_DT_MICROSPH_2D_H
#define MSPH_CHECK_DT_MICROSPH_2D_H

#include "sph_state.h"

int check_dt_microsph_2d(struct sph_state *s);

#endif /* MSPH_CHECK_DT_MICROSPH_2D_H */
