/* rigid_body_motion_2d.h -- the half-step update of every floating body
 * (twin of legacy_f/rigid_body_motion_2D.f; spec floating-bodies.md 5). */
#ifndef MSPH_RIGID_BODY_MOTION_2D_H
#define MSPH_RIGID_BODY_MOTION_2D_H

#include "sph_state.h"

/* bodies 1..num_FB from the force sums of the last force evaluation, with
 * the half step ht_FB; then (repulsive boundaries) the normals of the body
 * particles */
void rigid_body_motion_2d(struct sph_state *s);

#endif /* MSPH_RIGID_BODY_MOTION_2D_H */
