/* color_function.h -- the colour of every fluid particle (twin of
 * legacy_f/color_function.f; thesis Eq. 16; spec microsph.md 2 item 1). */
#ifndef MSPH_COLOR_FUNCTION_H
#define MSPH_COLOR_FUNCTION_H

#include "sph_state.h"

void color_function(struct sph_state *s);

#endif /* MSPH_COLOR_FUNCTION_H */
