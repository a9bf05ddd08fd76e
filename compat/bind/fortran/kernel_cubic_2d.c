/* kernel_cubic_2d.c -- Fortran interop of kernel_cubic_2D
 * (legacy_f/kernel_cubic_2D.f, src_c/kernel_cubic_2d.c). Two weak definitions,
 * of which a hybrid build keeps the one it needs: the Fortran symbol
 * kernel_cubic_2d_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function kernel_cubic_2d calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "kernel_cubic_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(kernel_cubic_2d)(xz_t *drx, xz_t *drz, float *rr2, float *frx,
                                   float *frz, float *wab);

__attribute__((weak)) void FORTRAN_NAME(kernel_cubic_2d)(xz_t *drx, xz_t *drz,
                                                         float *rr2, float *frx,
                                                         float *frz, float *wab)
{
    kernel_cubic_2d(msph_common_state(), *drx, *drz, *rr2, frx, frz, wab);
}

__attribute__((weak)) void kernel_cubic_2d(const struct sph_state *s, xz_t drx,
                                           xz_t drz, float rr2, float *frx,
                                           float *frz, float *wab)
{
    (void)s;
    FORTRAN_NAME(kernel_cubic_2d)(&drx, &drz, &rr2, frx, frz, wab);
}
