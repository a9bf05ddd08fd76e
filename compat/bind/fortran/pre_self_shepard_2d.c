/* pre_self_shepard_2d.c -- Fortran interop of pre_self_Shepard_2D
 * (legacy_f/pre_self_Shepard_2D.f, src_c/pre_self_shepard_2d.c). Two weak
 * definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol pre_self_shepard_2d_ calling the C twin (used when the module is
 * ported: the Fortran object is not linked), and the C function
 * pre_self_shepard_2d calling the Fortran routine (used when the module stays
 * in Fortran: the C object is not linked).  See docs/porting.md. */
#include "pre_self_shepard_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(pre_self_shepard_2d)(int *j1);

__attribute__((weak)) void FORTRAN_NAME(pre_self_shepard_2d)(int *j1)
{
    pre_self_shepard_2d(msph_common_state(), *j1);
}

__attribute__((weak)) void pre_self_shepard_2d(struct sph_state *s, int j1)
{
    (void)s;
    FORTRAN_NAME(pre_self_shepard_2d)(&j1);
}
