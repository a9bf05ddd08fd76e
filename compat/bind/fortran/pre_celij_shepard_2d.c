/* pre_celij_shepard_2d.c -- Fortran interop of pre_celij_Shepard_2D
 * (legacy_f/pre_celij_Shepard_2D.f, src_c/pre_celij_shepard_2d.c). Two weak
 * definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol pre_celij_shepard_2d_ calling the C twin (used when the module is
 * ported: the Fortran object is not linked), and the C function
 * pre_celij_shepard_2d calling the Fortran routine (used when the module stays
 * in Fortran: the C object is not linked).  See docs/porting.md. */
#include "pre_celij_shepard_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(pre_celij_shepard_2d)(int *j1, int *j2, int *lx2);

__attribute__((weak)) void FORTRAN_NAME(pre_celij_shepard_2d)(int *j1, int *j2,
                                                              int *lx2)
{
    pre_celij_shepard_2d(msph_common_state(), *j1, *j2, *lx2);
}

__attribute__((weak)) void pre_celij_shepard_2d(struct sph_state *s, int j1,
                                                int j2, int lx2)
{
    (void)s;
    FORTRAN_NAME(pre_celij_shepard_2d)(&j1, &j2, &lx2);
}
