/* color_function.c -- Fortran interop of color_function
 * (legacy_f/color_function.f, src_c/color_function.c). Two weak definitions, of
 * which a hybrid build keeps the one it needs: the Fortran symbol
 * color_function_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function color_function calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "color_function.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(color_function)(void);

__attribute__((weak)) void FORTRAN_NAME(color_function)(void)
{
    color_function(msph_common_state());
}

__attribute__((weak)) void color_function(struct sph_state *s)
{
    (void)s;
    FORTRAN_NAME(color_function)();
}
