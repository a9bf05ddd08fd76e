/* self_bc_monaghan_2d.c -- Fortran interop of self_BC_Monaghan_2D
 * (legacy_f/self_BC_Monaghan_2D.f, src_c/self_bc_monaghan_2d.c). Two weak
 * definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol self_bc_monaghan_2d_ calling the C twin (used when the module is
 * ported: the Fortran object is not linked), and the C function
 * self_bc_monaghan_2d calling the Fortran routine (used when the module stays
 * in Fortran: the C object is not linked).  See docs/porting.md. */
#include "self_bc_monaghan_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(self_bc_monaghan_2d)(int *j1, int *kind_p1, int *ini_kind_p2);

__attribute__((weak)) void
FORTRAN_NAME(self_bc_monaghan_2d)(int *j1, int *kind_p1, int *ini_kind_p2)
{
    self_bc_monaghan_2d(msph_common_state(), *j1, *kind_p1, *ini_kind_p2);
}

__attribute__((weak)) void self_bc_monaghan_2d(struct sph_state *s, int j1,
                                               int kind_p1, int ini_kind_p2)
{
    (void)s;
    FORTRAN_NAME(self_bc_monaghan_2d)(&j1, &kind_p1, &ini_kind_p2);
}
