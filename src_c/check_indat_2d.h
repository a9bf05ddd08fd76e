/* check_indat_2d.h -- validates the INDAT values (twin of
 * legacy_f/check_indat_2D.f). */
#ifndef MSPH_CHECK_INDAT_2D_H
#define MSPH_CHECK_INDAT_2D_H

#include "sph_state.h"

/* MSPH_EINPUT / MSPH_ESCOPE / MSPH_ELIMIT naming the INDAT line and item;
 * the legacy limits np < 100000, nb < 12000 apply only to legacy
 * capacities (hybrid builds), not to msph */
int check_indat_2d(struct sph_state *s);

#endif /* MSPH_CHECK_INDAT_2D_H */
