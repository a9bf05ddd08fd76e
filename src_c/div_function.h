/* div_function.h -- curvature of the interface particles (twin of
 * legacy_f/div_function.f; thesis Eq. 19; spec microsph.md 2 item 3). */
#ifndef MSPH_DIV_FUNCTION_H
#define MSPH_DIV_FUNCTION_H

#include "sph_state.h"

void div_function(struct sph_state *s);

#endif /* MSPH_DIV_FUNCTION_H */
