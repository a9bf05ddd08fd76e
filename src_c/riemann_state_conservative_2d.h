/* riemann_state_conservative_2d.h -- E, e, p and c of particle i recomputed from V E, V, rho and the velocity (twin of legacy_f/riemann_state_Conservative_2D.f; spec riemann-and-corrections.md 7.7 step 5). */
#ifndef MSPH_RIEMANN_STATE_CONSERVATIVE_2D_H
#define MSPH_RIEMANN_STATE_CONSERVATIVE_2D_H

#include "sph_state.h"

void riemann_state_conservative_2d(struct sph_state *s, int i);

#endif /* MSPH_RIEMANN_STATE_CONSERVATIVE_2D_H */
