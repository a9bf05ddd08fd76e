/* pair_viscosity_2d.h -- the viscosity of a pair when the Micro-SPH
 * phases differ (twin of legacy_f/pair_viscosity_2D.f; spec microsph.md
 * 1). */
#ifndef MSPH_PAIR_VISCOSITY_2D_H
#define MSPH_PAIR_VISCOSITY_2D_H

#include "sph_state.h"

/* the viscosity of the pair (i, j): the mean of the two phases' values
 * for a fluid pair, the fluid particle's value for a fluid-boundary pair.
 * legacy_f's twin stores it in COMMON visc_pair; the C twin returns it
 * (the binding stores it for Fortran callers). */
float pair_viscosity_2d(const struct sph_state *s, int i, int j);

#endif /* MSPH_PAIR_VISCOSITY_2D_H */
