/* div_function.c -- Fortran interop of div_function (legacy_f/div_function.f,
 * src_c/div_function.c). Two weak definitions, of which a hybrid build keeps
 * the one it needs: the Fortran symbol div_function_ calling the C twin (used
 * when the module is ported: the Fortran object is not linked), and the C
 * function div_function calling the Fortran routine (used when the module stays
 * in Fortran: the C object is not linked).  See docs/porting.md. */
#include "div_function.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(div_function)(void);

__attribute__((weak)) void FORTRAN_NAME(div_function)(void)
{
    div_function(msph_common_state());
}

__attribute__((weak)) void div_function(struct sph_state *s)
{
    (void)s;
    FORTRAN_NAME(div_function)();
}
