/* wall_function.h -- wall_treatment adami: the wall particles' velocity,
 * pressure and density from the fluid before the force pass (twin of
 * legacy_f/wall_function.f; docs/microsph.md "Wall treatment"). */
#ifndef MSPH_WALL_FUNCTION_H
#define MSPH_WALL_FUNCTION_H

#include "sph_state.h"

void wall_function(struct sph_state *s);

#endif /* MSPH_WALL_FUNCTION_H */
