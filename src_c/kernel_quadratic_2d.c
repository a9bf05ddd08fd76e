/* kernel_quadratic_2d.c -- quadratic kernel (spec algorithm.md 3, 17.2;
 * twin of legacy_f/kernel_quadratic_2D.f). */
#include "kernel_quadratic_2d.h"

void kernel_quadratic_2d(const struct sph_state *s, xz_t drx, xz_t drz,
                         float rr2, float *frx, float *frz, float *wab)
{
    kernel_quadratic_2d_inline(s, drx, drz, rr2, frx, frz, wab);
}
