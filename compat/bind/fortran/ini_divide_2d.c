/* ini_divide_2d.c -- Fortran interop of ini_divide_2D
 * (legacy_f/ini_divide_2D.f, src_c/ini_divide_2d.c). Two weak definitions, of
 * which a hybrid build keeps the one it needs: the Fortran symbol
 * ini_divide_2d_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function ini_divide_2d calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "ini_divide_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(ini_divide_2d)(int *ikind);

__attribute__((weak)) void FORTRAN_NAME(ini_divide_2d)(int *ikind)
{
    ini_divide_2d(msph_common_state(), *ikind);
}

__attribute__((weak)) void ini_divide_2d(struct sph_state *s, int ikind)
{
    (void)s;
    FORTRAN_NAME(ini_divide_2d)(&ikind);
}
