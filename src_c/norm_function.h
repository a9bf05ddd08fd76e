/* norm_function.h -- colour gradient, interface flag and unit normal of
 * every fluid particle (twin of legacy_f/norm_function.f; thesis Eq. 18;
 * spec microsph.md 2 item 2). */
#ifndef MSPH_NORM_FUNCTION_H
#define MSPH_NORM_FUNCTION_H

#include "sph_state.h"

void norm_function(struct sph_state *s);

#endif /* MSPH_NORM_FUNCTION_H */
