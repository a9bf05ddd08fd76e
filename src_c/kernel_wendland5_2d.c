/* kernel_wendland5_2d.c -- Wendland quintic kernel with the rounded
 * legacy constants Awen = 0.557/h^2, Bwen = -2.7852/h^3 (spec
 * algorithm.md 3, 17.2; twin of legacy_f/kernel_wendland5_2D.f). */
#include "kernel_wendland5_2d.h"

void kernel_wendland5_2d(const struct sph_state *s, xz_t drx, xz_t drz,
                         float rr2, float *frx, float *frz, float *wab)
{
    kernel_wendland5_2d_inline(s, drx, drz, rr2, frx, frz, wab);
}
