/* cohesion_function.c -- Fortran interop of cohesion_function
 * (legacy_f/cohesion_function.f, src_c/cohesion_function.c). Two weak
 * definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol cohesion_function_ calling the C twin (used when the module is ported:
 * the Fortran object is not linked), and the C function cohesion_function
 * calling the Fortran routine (used when the module stays in Fortran: the C
 * object is not linked).  See docs/porting.md. */
#include "cohesion_function.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(cohesion_function)(void);

__attribute__((weak)) void FORTRAN_NAME(cohesion_function)(void)
{
    cohesion_function(msph_common_state());
}

__attribute__((weak)) void cohesion_function(struct sph_state *s)
{
    (void)s;
    FORTRAN_NAME(cohesion_function)();
}
