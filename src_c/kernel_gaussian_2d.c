/* kernel_gaussian_2d.c -- Gaussian kernel, cut at q = 2 like the others
 * (spec algorithm.md 3, 17.2: expf, the single-precision exponential;
 * twin of legacy_f/kernel_gaussian_2D.f). */
#include "kernel_gaussian_2d.h"

#include <math.h>

void kernel_gaussian_2d(const struct sph_state *s, xz_t drx, xz_t drz,
                        float rr2, float *frx, float *frz, float *wab)
{
    const struct sph_const_r *cr = s->cr;
    float rad = sqrtf(rr2);
    float qq = rad / s->ir->h;
    float ex = expf(-(qq * qq));
    *wab = cr->a2 * ex;
    float fac = cr->f1 * qq * ex / rad;
    *frx = (float)(fac * drx);
    *frz = (float)(fac * drz);
}
