/* pair_viscosity_2d.c -- Fortran interop of pair_viscosity_2D
 * (legacy_f/pair_viscosity_2D.f, src_c/pair_viscosity_2d.c). Two weak
 * definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol pair_viscosity_2d_ calling the C twin (used when the module is ported:
 * the Fortran object is not linked), and the C function pair_viscosity_2d
 * calling the Fortran routine (used when the module stays in Fortran: the C
 * object is not linked).  See docs/porting.md. */
#include "pair_viscosity_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(pair_viscosity_2d)(int *i, int *j);

/* the Fortran routine leaves the value in COMMON visc_pair, where its
 * Fortran callers read it; the C twin returns it */
__attribute__((weak)) void FORTRAN_NAME(pair_viscosity_2d)(int *i, int *j)
{
    struct sph_state *s = msph_common_state();
    s->mr->visc_pair = pair_viscosity_2d(s, *i, *j);
}

__attribute__((weak)) float pair_viscosity_2d(const struct sph_state *s,
                                              int i, int j)
{
    (void)s;
    FORTRAN_NAME(pair_viscosity_2d)(&i, &j);
    return msph_common_state()->mr->visc_pair;
}
