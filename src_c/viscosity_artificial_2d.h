/* viscosity_artificial_2d.h -- Monaghan artificial viscosity of one pair
 * (twin of legacy_f/viscosity_artificial_2D.f; spec algorithm.md 5.5,
 * 17.7). */
#ifndef MSPH_VISCOSITY_ARTIFICIAL_2D_H
#define MSPH_VISCOSITY_ARTIFICIAL_2D_H

#include "sph_pair.h"
#include "sph_state.h"

/* adds the viscous accelerations of pair q to ax, az of i and j; returns
 * the energy terms of i and j */
void viscosity_artificial_2d(struct sph_state *s, const struct sph_pair *q,
                             float *termi, float *termj);

#endif /* MSPH_VISCOSITY_ARTIFICIAL_2D_H */
