/* div_function.h -- curvature of the interface particles (twin of
 * legacy_f/div_function.f; thesis Eq. 19; spec microsph.md 2 item 3). */
#ifndef DIV_FUNCTION_H
#define DIV_FUNCTION_H

#include "sph_state.h"

void div_function(struct sph_state *s);

#endif
