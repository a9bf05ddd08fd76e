/* kernel_2d.h -- the run's kernel (i_kernel: 1 Gaussian, 2 quadratic,
 * 3 cubic, 5 Wendland), selected here and nowhere else (twin of
 * legacy_f/kernel_2D.f; spec algorithm.md 3, deck-format.md 7). */
#ifndef MSPH_KERNEL_2D_H
#define MSPH_KERNEL_2D_H

#include "kernel_cubic_2d.h"
#include "kernel_gaussian_2d.h"
#include "kernel_quadratic_2d.h"
#include "kernel_wendland5_2d.h"
#include "sph_state.h"

/* the kernel of the id kernel (i_kernel's values, any other one the
 * Gaussian), inlined: in the pair loops kernel is a constant of each copy
 * (sph_combo.h), so that the switch disappears and the kernel's body is
 * part of the loop */
static inline __attribute__((always_inline)) void
kernel_2d_of(int kernel, const struct sph_state *s, xz_t drx, xz_t drz,
             float rr2, float *frx, float *frz, float *wab)
{
    switch (kernel) {
    case 5:
        kernel_wendland5_2d_inline(s, drx, drz, rr2, frx, frz, wab);
        break;
    case 3:
        kernel_cubic_2d_inline(s, drx, drz, rr2, frx, frz, wab);
        break;
    case 2:
        kernel_quadratic_2d_inline(s, drx, drz, rr2, frx, frz, wab);
        break;
    default:
        kernel_gaussian_2d_inline(s, drx, drz, rr2, frx, frz, wab);
        break;
    }
}

/* the callable twin of kernel_2D: the dispatch to the kernel modules
 * (extern functions, so that a hybrid build can take any of them from
 * legacy_f) */
void kernel_2d(const struct sph_state *s, xz_t drx, xz_t drz, float rr2,
               float *frx, float *frz, float *wab);

#endif /* MSPH_KERNEL_2D_H */
