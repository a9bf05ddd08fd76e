/* kernel_wendland5_2d.h -- Wendland quintic kernel W and grad_i W of one pair,
 * truncated at q = 2 (twin of legacy_f/kernel_wendland5_2D.f; spec algorithm.md
 * 3, 17.2). */
#ifndef MSPH_KERNEL_WENDLAND5_2D_H
#define MSPH_KERNEL_WENDLAND5_2D_H

#include <math.h>

#include "sph_state.h"

/* the kernel of one pair, inlined into the pair loops (kernel_2d.h);
 * kernel_wendland5_2d is its callable twin */
static inline __attribute__((always_inline)) void
kernel_wendland5_2d_inline(const struct sph_state *s, xz_t drx, xz_t drz,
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

/* in: separation (drx, drz) = x_i - x_j and its square rr2; out: frx, frz,
 * wab (the constants are those set by getdata_2d) */
void kernel_wendland5_2d(const struct sph_state *s, xz_t drx, xz_t drz,
                         float rr2, float *frx, float *frz, float *wab);

#endif /* MSPH_KERNEL_WENDLAND5_2D_H */
