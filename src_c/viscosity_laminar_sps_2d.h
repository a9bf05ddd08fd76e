/* viscosity_laminar_sps_2d.h -- sub-particle-scale stress term, then the
 * laminar term, of one pair (twin of legacy_f/viscosity_laminar+SPS_2D.f;
 * spec algorithm.md 5.5, 17.7). */
#ifndef MSPH_VISCOSITY_LAMINAR_SPS_2D_H
#define MSPH_VISCOSITY_LAMINAR_SPS_2D_H

#include "sph_pair.h"
#include "sph_state.h"

void viscosity_laminar_sps_2d(struct sph_state *s, const struct sph_pair *q,
                              float *termi, float *termj);

#endif /* MSPH_VISCOSITY_LAMINAR_SPS_2D_H */
