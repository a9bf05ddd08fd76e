/* kernel_cubic_2d.h -- cubic spline kernel W and grad_i W of one pair,
 * truncated at q = 2 (twin of legacy_f/kernel_cubic_2D.f; spec algorithm.md
 * 3, 17.2). */
#ifndef MSPH_KERNEL_CUBIC_2D_H
#define MSPH_KERNEL_CUBIC_2D_H

#include <math.h>

#include "sph_state.h"

/* the kernel of one pair, inlined into the pair loops (kernel_2d.h);
 * kernel_cubic_2d is its callable twin */
static inline __attribute__((always_inline)) void
kernel_cubic_2d_inline(const struct sph_state *s, xz_t drx, xz_t drz, float rr2,
                       float *frx, float *frz, float *wab)
{
    const struct sph_const_r *cr = s->cr;
    float rad = sqrtf(rr2);
    float qq = rad / s->ir->h;
    float fac;
    if (rr2 > cr->hh) {
        float tmq = 2.0f - qq;
        float tm2 = tmq * tmq;
        float tm3 = tm2 * tmq;
        *wab = cr->a24 * tm3;
        fac = cr->c2 * tm2 / rad;
    } else {
        float q2 = qq * qq;
        float q3 = q2 * qq;
        *wab = cr->a2 * (1.0f - 1.5f * q2 + 0.75f * q3);
        fac = (cr->c1 * qq + cr->d1 * q2) / rad;
    }
    *frx = (float)(fac * drx);
    *frz = (float)(fac * drz);
}

/* in: separation (drx, drz) = x_i - x_j and its square rr2; out: frx, frz,
 * wab (the constants are those set by getdata_2d) */
void kernel_cubic_2d(const struct sph_state *s, xz_t drx, xz_t drz, float rr2,
                     float *frx, float *frz, float *wab);

#endif /* MSPH_KERNEL_CUBIC_2D_H */
