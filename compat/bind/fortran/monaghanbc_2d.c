/* monaghanbc_2d.c -- Fortran interop of monaghanBC_2D
 * (legacy_f/monaghanBC_2D.f, src_c/monaghanbc_2d.c). Two weak definitions, of
 * which a hybrid build keeps the one it needs: the Fortran symbol
 * monaghanbc_2d_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function monaghanbc_2d calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "monaghanbc_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(monaghanbc_2d)(int *ia, int *ib, xz_t *drx, xz_t *drz,
                                 float *dux, float *dwz, float *fxbp,
                                 float *fzbp);

__attribute__((weak)) void FORTRAN_NAME(monaghanbc_2d)(int *ia, int *ib,
                                                       xz_t *drx, xz_t *drz,
                                                       float *dux, float *dwz,
                                                       float *fxbp, float *fzbp)
{
    monaghanbc_2d(msph_common_state(), *ia, *ib, *drx, *drz, *dux, *dwz, fxbp,
                  fzbp);
}

__attribute__((weak)) void monaghanbc_2d(const struct sph_state *s, int ia,
                                         int ib, xz_t drx, xz_t drz, float dux,
                                         float dwz, float *fxbp, float *fzbp)
{
    (void)s;
    FORTRAN_NAME(monaghanbc_2d)(&ia, &ib, &drx, &drz, &dux, &dwz, fxbp, fzbp);
}
