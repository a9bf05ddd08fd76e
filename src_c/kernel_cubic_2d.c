/* kernel_cubic_2d.c -- cubic spline kernel, inner (r <= h) and outer
 * branch (spec algorithm.md 3, 17.2; twin of legacy_f/kernel_cubic_2D.f). */
#include "kernel_cubic_2d.h"

void kernel_cubic_2d(const struct sph_state *s, xz_t drx, xz_t drz, float rr2,
                     float *frx, float *frz, float *wab)
{
    kernel_cubic_2d_inline(s, drx, drz, rr2, frx, frz, wab);
}
