/* kernel_gaussian_2d.c -- Gaussian kernel, cut at q = 2 like the others
 * (spec algorithm.md 3, 17.2: expf, the single-precision exponential;
 * twin of legacy_f/kernel_gaussian_2D.f). */
#include "kernel_gaussian_2d.h"

void kernel_gaussian_2d(const struct sph_state *s, xz_t drx, xz_t drz,
                        float rr2, float *frx, float *frz, float *wab)
{
    kernel_gaussian_2d_inline(s, drx, drz, rr2, frx, frz, wab);
}
