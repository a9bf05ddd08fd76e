/* kernel_quadratic_2d.c -- quadratic kernel (spec algorithm.md 3, 17.2;
 * twin of legacy_f/kernel_quadratic_2D.f). */
#include "kernel_quadratic_2d.h"

#include <math.h>

void kernel_quadratic_2d(const struct sph_state *s, xz_t drx, xz_t drz,
                         float rr2, float *frx, float *frz, float *wab)
{
    const struct sph_const_r *cr = s->cr;
    float rad = sqrtf(rr2);
    float qq = rad / s->ir->h;
    *wab = cr->b1 * (0.25f * qq * qq - qq + 1.0f);
    float fac = cr->e1 * (0.5f * qq - 1.0f) / rad;
    *frx = (float)(fac * drx);
    *frz = (float)(fac * drz);
}
