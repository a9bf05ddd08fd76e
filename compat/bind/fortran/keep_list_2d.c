/* keep_list_2d.c -- Fortran interop of keep_list_2D (legacy_f/keep_list_2D.f,
 * src_c/keep_list_2d.c). Two weak definitions, of which a hybrid build keeps
 * the one it needs: the Fortran symbol keep_list_2d_ calling the C twin (used
 * when the module is ported: the Fortran object is not linked), and the C
 * function keep_list_2d calling the Fortran routine (used when the module stays
 * in Fortran: the C object is not linked).  See docs/porting.md. */
#include "keep_list_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(keep_list_2d)(int *iop);

__attribute__((weak)) void FORTRAN_NAME(keep_list_2d)(int *iop)
{
    keep_list_2d(msph_common_state(), *iop);
}

__attribute__((weak)) void keep_list_2d(struct sph_state *s, int iop)
{
    (void)s;
    FORTRAN_NAME(keep_list_2d)(&iop);
}
