/* cohesion_function.h -- wall adhesion and fluid cohesion (twin of
 * legacy_f/cohesion_function.f; spec microsph.md 3). */
#ifndef MSPH_COHESION_FUNCTION_H
#define MSPH_COHESION_FUNCTION_H

#include "sph_state.h"

void cohesion_function(struct sph_state *s);

#endif /* MSPH_COHESION_FUNCTION_H */
