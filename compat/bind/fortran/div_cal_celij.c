/* div_cal_celij.c -- Fortran interop of div_cal_celij
 * (legacy_f/div_cal_celij.f, src_c/div_cal_celij.c). Two weak definitions, of
 * which a hybrid build keeps the one it needs: the Fortran symbol
 * div_cal_celij_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function div_cal_celij calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "div_cal_celij.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(div_cal_celij)(int *j1, int *j2, int *lx2);

__attribute__((weak)) void FORTRAN_NAME(div_cal_celij)(int *j1, int *j2,
                                                       int *lx2)
{
    div_cal_celij(msph_common_state(), *j1, *j2, *lx2);
}

__attribute__((weak)) void div_cal_celij(struct sph_state *s, int j1, int j2,
                                         int lx2)
{
    (void)s;
    FORTRAN_NAME(div_cal_celij)(&j1, &j2, &lx2);
}
