/* monaghanbc_2d.h -- repulsive force of Monaghan and Kos exerted by
 * boundary particle ib on fluid particle ia, per unit mass (twin of
 * legacy_f/monaghanBC_2D.f; spec algorithm.md 7.2, 17.8). */
#ifndef MSPH_MONAGHANBC_2D_H
#define MSPH_MONAGHANBC_2D_H

#include "sph_state.h"

/* (drx, drz) = x_a - x_b, (dux, dwz) = v_a - v_b; out: the force */
void monaghanbc_2d(const struct sph_state *s, int ia, int ib, xz_t drx,
                   xz_t drz, float dux, float dwz, float *fxbp, float *fzbp);

#endif /* MSPH_MONAGHANBC_2D_H */
