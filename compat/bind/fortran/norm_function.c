/* norm_function.c -- Fortran interop of norm_function
 * (legacy_f/norm_function.f, src_c/norm_function.c). Two weak definitions, of
 * which a hybrid build keeps the one it needs: the Fortran symbol
 * norm_function_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function norm_function calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "norm_function.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(norm_function)(void);

__attribute__((weak)) void FORTRAN_NAME(norm_function)(void)
{
    norm_function(msph_common_state());
}

__attribute__((weak)) void norm_function(struct sph_state *s)
{
    (void)s;
    FORTRAN_NAME(norm_function)();
}
