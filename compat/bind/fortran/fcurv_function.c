/* fcurv_function.c -- Fortran interop of fcurv_function
 * (legacy_f/fcurv_function.f, src_c/fcurv_function.c). Two weak definitions, of
 * which a hybrid build keeps the one it needs: the Fortran symbol
 * fcurv_function_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function fcurv_function calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "fcurv_function.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(fcurv_function)(void);

__attribute__((weak)) void FORTRAN_NAME(fcurv_function)(void)
{
    fcurv_function(msph_common_state());
}

__attribute__((weak)) void fcurv_function(struct sph_state *s)
{
    (void)s;
    FORTRAN_NAME(fcurv_function)();
}
