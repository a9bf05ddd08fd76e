/* kernel_2d.h -- the run's kernel (i_kernel: 1 Gaussian, 2 quadratic,
 * 3 cubic, 5 Wendland), selected here and nowhere else (twin of
 * legacy_f/kernel_2D.f; spec algorithm.md 3, deck-format.md 7). */
#ifndef MSPH_KERNEL_2D_H
#define MSPH_KERNEL_2D_H

#include "sph_state.h"

void kernel_2d(const struct sph_state *s, xz_t drx, xz_t drz, float rr2,
               float *frx, float *frz, float *wab);

#endif /* MSPH_KERNEL_2D_H */
