/* movingwedge_2d.h -- the prescribed motion of the sliding wedge (twin of
 * legacy_f/movingWedge_2D.f; spec floating-bodies.md 9). */
#ifndef MSPH_MOVINGWEDGE_2D_H
#define MSPH_MOVINGWEDGE_2D_H

#include "sph_state.h"

/* moves particles nbf+1..nb along the slope by the table's displacement at
 * the step's start time; velocities from the move and the current dt */
void movingwedge_2d(struct sph_state *s);

#endif /* MSPH_MOVINGWEDGE_2D_H */
