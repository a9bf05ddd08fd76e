/* viscosity_2d.h -- the run's viscosity (i_viscos: 1 artificial,
 * 2 laminar, 3 laminar + SPS), selected here and nowhere else (twin of
 * legacy_f/viscosity_2D.f; spec algorithm.md 5.5, deck-format.md 7). */
#ifndef MSPH_VISCOSITY_2D_H
#define MSPH_VISCOSITY_2D_H

#include "sph_pair.h"
#include "sph_state.h"

void viscosity_2d(struct sph_state *s, const struct sph_pair *q, float *termi,
                  float *termj);

#endif /* MSPH_VISCOSITY_2D_H */
