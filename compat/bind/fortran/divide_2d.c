/* divide_2d.c -- Fortran interop of divide_2D (legacy_f/divide_2D.f,
 * src_c/divide_2d.c). Two weak definitions, of which a hybrid build keeps the
 * one it needs: the Fortran symbol divide_2d_ calling the C twin (used when the
 * module is ported: the Fortran object is not linked), and the C function
 * divide_2d calling the Fortran routine (used when the module stays in Fortran:
 * the C object is not linked).  See docs/porting.md. */
#include "divide_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(divide_2d)(int *n_start, int *n_end, int *ikind);

__attribute__((weak)) void FORTRAN_NAME(divide_2d)(int *n_start, int *n_end,
                                                   int *ikind)
{
    msph_common_check(divide_2d(msph_common_state(), *n_start, *n_end, *ikind));
}

__attribute__((weak)) int divide_2d(struct sph_state *s, int n_start, int n_end,
                                    int ikind)
{
    (void)s;
    FORTRAN_NAME(divide_2d)(&n_start, &n_end, &ikind);
    return MSPH_OK;
}
