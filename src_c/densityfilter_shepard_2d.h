/* densityfilter_shepard_2d.h -- Shepard density filter of the fluid
 * particles (twin of legacy_f/densityFilter_Shepard_2D.f; spec
 * algorithm.md 8, 17.14). */
#ifndef MSPH_DENSITYFILTER_SHEPARD_2D_H
#define MSPH_DENSITYFILTER_SHEPARD_2D_H

#include "sph_state.h"

void densityfilter_shepard_2d(struct sph_state *s);

#endif /* MSPH_DENSITYFILTER_SHEPARD_2D_H */
