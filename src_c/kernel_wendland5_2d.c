/* kernel_wendland5_2d.c -- Wendland quintic kernel with the rounded
 * legacy constants Awen = 0.557/h^2, Bwen = -2.7852/h^3 (spec
 * algorithm.md 3, 17.2; twin of legacy_f/kernel_wendland5_2D.f). */
#include "kernel_wendland5_2d.h"

#include <math.h>

void kernel_wendland5_2d(const struct sph_state *s, xz_t drx, xz_t drz,
                         float rr2, float *frx, float *frz, float *wab)
{
    const struct sph_const_r *cr = s->cr;
    float rad = sqrtf(rr2);
    float qq = rad / s->ir->h;
    float wqq1 = 2.0f * qq + 1.0f;
    float wqq = 1.0f - 0.5f * qq;
    float wqq2 = wqq * wqq;
    float wqq3 = wqq2 * wqq;
    float wqq4 = wqq3 * wqq;
    *wab = cr->Awen * wqq1 * wqq4;
    float fac = cr->Bwen * qq * wqq3 / rad;
    *frx = (float)(fac * drx);
    *frz = (float)(fac * drz);
}
