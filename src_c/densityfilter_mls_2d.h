/* densityfilter_mls_2d.h -- MLS density filter of the fluid particles
 * (twin of legacy_f/densityFilter_MLS_2D.f; spec algorithm.md 8, 17.14). */
#ifndef MSPH_DENSITYFILTER_MLS_2D_H
#define MSPH_DENSITYFILTER_MLS_2D_H

#include "sph_state.h"

int densityfilter_mls_2d(struct sph_state *s);

#endif /* MSPH_DENSITYFILTER_MLS_2D_H */
