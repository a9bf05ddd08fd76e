/* riemann_keep_sums_2d.h -- the gradient sums of particle i kept as the previous evaluation's (the MUSCL slopes) and the Riemann sums zeroed (twin of legacy_f/riemann_keep_sums_2D.f; spec riemann-and-corrections.md 5.1, 7.2). */
#ifndef MSPH_RIEMANN_KEEP_SUMS_2D_H
#define MSPH_RIEMANN_KEEP_SUMS_2D_H

#include "sph_state.h"

void riemann_keep_sums_2d(struct sph_state *s, int i);

#endif /* MSPH_RIEMANN_KEEP_SUMS_2D_H */
