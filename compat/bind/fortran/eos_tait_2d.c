/* eos_tait_2d.c -- Fortran interop of EoS_Tait_2D (legacy_f/EoS_Tait_2D.f,
 * src_c/eos_tait_2d.c). Two weak definitions, of which a hybrid build keeps the
 * one it needs: the Fortran symbol eos_tait_2d_ calling the C twin (used when
 * the module is ported: the Fortran object is not linked), and the C function
 * eos_tait_2d calling the Fortran routine (used when the module stays in
 * Fortran: the C object is not linked).  See docs/porting.md. */
#include "eos_tait_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(eos_tait_2d)(float *rho, float *pres, float *cson);

__attribute__((weak)) void FORTRAN_NAME(eos_tait_2d)(float *rho, float *pres,
                                                     float *cson)
{
    eos_tait_2d(msph_common_state(), *rho, pres, cson);
}

__attribute__((weak)) void eos_tait_2d(const struct sph_state *s, float rho,
                                       float *pres, float *cson)
{
    (void)s;
    FORTRAN_NAME(eos_tait_2d)(&rho, pres, cson);
}
