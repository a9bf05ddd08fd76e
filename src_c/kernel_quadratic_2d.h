/* kernel_quadratic_2d.h -- quadratic kernel W and grad_i W of one pair,
 * truncated at q = 2 (twin of legacy_f/kernel_quadratic_2D.f; spec algorithm.md
 * 3, 17.2). */
#ifndef MSPH_KERNEL_QUADRATIC_2D_H
#define MSPH_KERNEL_QUADRATIC_2D_H

#include "sph_state.h"

/* in: separation (drx, drz) = x_i - x_j and its square rr2; out: frx, frz,
 * wab (the constants are those set by getdata_2d) */
void kernel_quadratic_2d(const struct sph_state *s, xz_t drx, xz_t drz,
                         float rr2, float *frx, float *frz, float *wab);

#endif /* MSPH_KERNEL_QUADRATIC_2D_H */
