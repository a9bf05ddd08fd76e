/* norm_cal_celij.c -- Fortran interop of norm_cal_celij
 * (legacy_f/norm_cal_celij.f, src_c/norm_cal_celij.c). Two weak definitions, of
 * which a hybrid build keeps the one it needs: the Fortran symbol
 * norm_cal_celij_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function norm_cal_celij calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "norm_cal_celij.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(norm_cal_celij)(int *j1, int *j2, int *lx2);

__attribute__((weak)) void FORTRAN_NAME(norm_cal_celij)(int *j1, int *j2,
                                                        int *lx2)
{
    norm_cal_celij(msph_common_state(), *j1, *j2, *lx2);
}

__attribute__((weak)) void norm_cal_celij(struct sph_state *s, int j1, int j2,
                                          int lx2)
{
    (void)s;
    FORTRAN_NAME(norm_cal_celij)(&j1, &j2, &lx2);
}
