/* celij_bc_monaghan_2d.c -- Fortran interop of celij_BC_Monaghan_2D
 * (legacy_f/celij_BC_Monaghan_2D.f, src_c/celij_bc_monaghan_2d.c). Two weak
 * definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol celij_bc_monaghan_2d_ calling the C twin (used when the module is
 * ported: the Fortran object is not linked), and the C function
 * celij_bc_monaghan_2d calling the Fortran routine (used when the module stays
 * in Fortran: the C object is not linked).  See docs/porting.md. */
#include "celij_bc_monaghan_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(celij_bc_monaghan_2d)(int *j1, int *j2, int *kind_p1,
                                        int *ini_kind_p2, int *lx2);

__attribute__((weak)) void FORTRAN_NAME(celij_bc_monaghan_2d)(int *j1, int *j2,
                                                              int *kind_p1,
                                                              int *ini_kind_p2,
                                                              int *lx2)
{
    celij_bc_monaghan_2d(msph_common_state(), *j1, *j2, *kind_p1, *ini_kind_p2,
                         *lx2);
}

__attribute__((weak)) void celij_bc_monaghan_2d(struct sph_state *s, int j1,
                                                int j2, int kind_p1,
                                                int ini_kind_p2, int lx2)
{
    (void)s;
    FORTRAN_NAME(celij_bc_monaghan_2d)(&j1, &j2, &kind_p1, &ini_kind_p2, &lx2);
}
