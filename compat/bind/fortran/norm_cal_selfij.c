/* norm_cal_selfij.c -- Fortran interop of norm_cal_selfij
 * (legacy_f/norm_cal_selfij.f, src_c/norm_cal_selfij.c). Two weak definitions,
 * of which a hybrid build keeps the one it needs: the Fortran symbol
 * norm_cal_selfij_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function norm_cal_selfij calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "norm_cal_selfij.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(norm_cal_selfij)(int *j1);

__attribute__((weak)) void FORTRAN_NAME(norm_cal_selfij)(int *j1)
{
    norm_cal_selfij(msph_common_state(), *j1);
}

__attribute__((weak)) void norm_cal_selfij(struct sph_state *s, int j1)
{
    (void)s;
    FORTRAN_NAME(norm_cal_selfij)(&j1);
}
