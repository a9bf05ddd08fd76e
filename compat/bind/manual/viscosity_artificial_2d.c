/* viscosity_artificial_2d.c -- Fortran interop of viscosity_artificial_2D
 * (legacy_f/viscosity_artificial_2D.f, src_c/viscosity_artificial_2d.c).  Two
 * weak definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol viscosity_artificial_2d_ calling the C twin (used when the module is
 * ported: the Fortran object is not linked), and the C function
 * viscosity_artificial_2d calling the Fortran routine (used when the module
 * stays in Fortran).  See docs/porting.md. */
#include "viscosity_artificial_2d.h"
#include "common_state.h"
#include "fortran_names.h"
#include "viscosity_args.h"

void FORTRAN_NAME(viscosity_artificial_2d)(
    int *i, int *j, xz_t *drx, xz_t *drz, float *rr2, float *dux, float *dwz,
    float *frx, float *frz, float *frxj, float *frzj, float *dot, float *rhobar,
    float *robar, float *cbar, float *termi, float *termj);

__attribute__((weak)) void FORTRAN_NAME(viscosity_artificial_2d)(
    int *i, int *j, xz_t *drx, xz_t *drz, float *rr2, float *dux, float *dwz,
    float *frx, float *frz, float *frxj, float *frzj, float *dot, float *rhobar,
    float *robar, float *cbar, float *termi, float *termj)
{
    struct sph_pair q = viscosity_pair(i, j, drx, drz, rr2, dux, dwz, frx, frz,
                                       frxj, frzj, dot, rhobar, robar, cbar);
    viscosity_artificial_2d(msph_common_state(), &q, termi, termj);
}

__attribute__((weak)) void viscosity_artificial_2d(struct sph_state *s,
                                                   const struct sph_pair *q,
                                                   float *termi, float *termj)
{
    (void)s;
    viscosity_call_fortran(FORTRAN_NAME(viscosity_artificial_2d), q, termi,
                           termj);
}
