/* check_limits_wrap_2d.c -- Fortran interop of check_limits_wrap_2D
 * (legacy_f/check_limits_wrap_2D.f, src_c/check_limits_wrap_2d.c). Two weak
 * definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol check_limits_wrap_2d_ calling the C twin (used when the module is
 * ported: the Fortran object is not linked), and the C function
 * check_limits_wrap_2d calling the Fortran routine (used when the module stays
 * in Fortran: the C object is not linked).  See docs/porting.md. */
#include "check_limits_wrap_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(check_limits_wrap_2d)(int *i);

__attribute__((weak)) void FORTRAN_NAME(check_limits_wrap_2d)(int *i)
{
    check_limits_wrap_2d(msph_common_state(), *i);
}

__attribute__((weak)) void check_limits_wrap_2d(struct sph_state *s, int i)
{
    (void)s;
    FORTRAN_NAME(check_limits_wrap_2d)(&i);
}
