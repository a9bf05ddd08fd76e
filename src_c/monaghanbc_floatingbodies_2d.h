/* monaghanbc_floatingbodies_2d.h -- the body-aware repulsive wall force
 * of floating-body runs, with friction in contacts (twin of
 * legacy_f/monaghanBC_FloatingBodies_2D.f; spec floating-bodies.md 4). */
#ifndef MSPH_MONAGHANBC_FLOATINGBODIES_2D_H
#define MSPH_MONAGHANBC_FLOATINGBODIES_2D_H

#include "sph_state.h"

/* force on particle ia (fluid, or a body particle in a contact) from
 * boundary particle ib; (drx, drz) = x_a - x_b, (dux, dwz) = v_a - v_b.
 * In a contact the friction sums of the bodies of ia (and of ib when it is
 * a body particle) are updated */
void monaghanbc_floatingbodies_2d(struct sph_state *s, int ia, int ib,
                                  xz_t drx, xz_t drz, float dux, float dwz,
                                  float *fxbp, float *fzbp);

#endif /* MSPH_MONAGHANBC_FLOATINGBODIES_2D_H */
