/* kernel_2d.c -- dispatch to the run's kernel (twin of
 * legacy_f/kernel_2D.f). */
#include "kernel_2d.h"

#include "kernel_cubic_2d.h"
#include "kernel_gaussian_2d.h"
#include "kernel_quadratic_2d.h"
#include "kernel_wendland5_2d.h"

void kernel_2d(const struct sph_state *s, xz_t drx, xz_t drz, float rr2,
               float *frx, float *frz, float *wab)
{
    switch (s->ii->i_kernel) {
    case 5:
        kernel_wendland5_2d(s, drx, drz, rr2, frx, frz, wab);
        break;
    case 3:
        kernel_cubic_2d(s, drx, drz, rr2, frx, frz, wab);
        break;
    case 2:
        kernel_quadratic_2d(s, drx, drz, rr2, frx, frz, wab);
        break;
    default:
        kernel_gaussian_2d(s, drx, drz, rr2, frx, frz, wab);
        break;
    }
}
