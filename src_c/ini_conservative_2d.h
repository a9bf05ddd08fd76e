/* ini_conservative_2d.h -- the start-up state of the conservative formulation: V, M, P_u, P_w, E, V E of every particle (twin of legacy_f/ini_Conservative_2D.f; spec riemann-and-corrections.md 7.1). */
#ifndef MSPH_INI_CONSERVATIVE_2D_H
#define MSPH_INI_CONSERVATIVE_2D_H

#include "sph_state.h"

void ini_conservative_2d(struct sph_state *s);

#endif /* MSPH_INI_CONSERVATIVE_2D_H */
