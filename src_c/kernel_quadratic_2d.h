/* kernel_quadratic_2d.h -- quadratic kernel W and grad_i W of one pair,
 * truncated at q = 2 (twin of legacy_f/kernel_quadratic_2D.f; spec algorithm.md
 * 3, 17.2). */
#ifndef MSPH_KERNEL_QUADRATIC_2D_H
#define MSPH_KERNEL_QUADRATIC_2D_H

#include <math.h>

#include "sph_state.h"

/* the kernel of one pair, inlined into the pair loops (kernel_2d.h);
 * kernel_quadratic_2d is its callable twin */
static inline __attribute__((always_inline)) void
kernel_quadratic_2d_inline(const struct sph_state *s, xz_t drx, xz_t drz,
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

/* in: separation (drx, drz) = x_i - x_j and its square rr2; out: frx, frz,
 * wab (the constants are those set by getdata_2d) */
void kernel_quadratic_2d(const struct sph_state *s, xz_t drx, xz_t drz,
                         float rr2, float *frx, float *frz, float *wab);

#endif /* MSPH_KERNEL_QUADRATIC_2D_H */
