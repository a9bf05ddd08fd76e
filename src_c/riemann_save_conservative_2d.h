/* riemann_save_conservative_2d.h -- the start-of-step copies of particle i in the conservative steps (twin of legacy_f/riemann_save_Conservative_2D.f; spec riemann-and-corrections.md 7.7 step 2). */
#ifndef MSPH_RIEMANN_SAVE_CONSERVATIVE_2D_H
#define MSPH_RIEMANN_SAVE_CONSERVATIVE_2D_H

#include "sph_state.h"

void riemann_save_conservative_2d(struct sph_state *s, int i);

#endif /* MSPH_RIEMANN_SAVE_CONSERVATIVE_2D_H */
