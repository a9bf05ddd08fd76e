/* correct_conservative_2d.h -- the body-force routine of the conservative
 * Riemann formulation (twin of legacy_f/correct_Conservative_2D.f; spec
 * riemann-and-corrections.md 7.5). */
#ifndef MSPH_CORRECT_CONSERVATIVE_2D_H
#define MSPH_CORRECT_CONSERVATIVE_2D_H

#include "sph_state.h"

void correct_conservative_2d(struct sph_state *s);

#endif /* MSPH_CORRECT_CONSERVATIVE_2D_H */
