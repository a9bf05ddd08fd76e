/* ac_prepare_2d.c -- Fortran interop of ac_prepare_2D
 * (legacy_f/ac_prepare_2D.f, src_c/ac_prepare_2d.c). Two weak definitions, of
 * which a hybrid build keeps the one it needs: the Fortran symbol
 * ac_prepare_2d_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function ac_prepare_2d calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "ac_prepare_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(ac_prepare_2d)(int *i);

__attribute__((weak)) void FORTRAN_NAME(ac_prepare_2d)(int *i)
{
    ac_prepare_2d(msph_common_state(), *i);
}

__attribute__((weak)) void ac_prepare_2d(struct sph_state *s, int i)
{
    (void)s;
    FORTRAN_NAME(ac_prepare_2d)(&i);
}
