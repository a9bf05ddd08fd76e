/* adhesion_kernel.c -- Fortran interop of adhesion_kernel
 * (legacy_f/adhesion_kernel.f, src_c/adhesion_kernel.c). Two weak definitions,
 * of which a hybrid build keeps the one it needs: the Fortran symbol
 * adhesion_kernel_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function adhesion_kernel calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "adhesion_kernel.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(adhesion_kernel)(float *rad, float *akern);

__attribute__((weak)) void FORTRAN_NAME(adhesion_kernel)(float *rad,
                                                         float *akern)
{
    adhesion_kernel(msph_common_state(), *rad, akern);
}

__attribute__((weak)) void adhesion_kernel(const struct sph_state *s, float rad,
                                           float *akern)
{
    (void)s;
    FORTRAN_NAME(adhesion_kernel)(&rad, akern);
}
