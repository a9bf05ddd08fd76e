/* ac_periodic_2d.c -- Fortran interop of ac_periodic_2D
 * (legacy_f/ac_periodic_2D.f, src_c/ac_periodic_2d.c). Two weak definitions, of
 * which a hybrid build keeps the one it needs: the Fortran symbol
 * ac_periodic_2d_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function ac_periodic_2d calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "ac_periodic_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(ac_periodic_2d)(int *iwhat, int *kind_p1, int *ini_kind_p2);

__attribute__((weak)) void
FORTRAN_NAME(ac_periodic_2d)(int *iwhat, int *kind_p1, int *ini_kind_p2)
{
    ac_periodic_2d(msph_common_state(), *iwhat, *kind_p1, *ini_kind_p2);
}

__attribute__((weak)) void ac_periodic_2d(struct sph_state *s, int iwhat,
                                          int kind_p1, int ini_kind_p2)
{
    (void)s;
    FORTRAN_NAME(ac_periodic_2d)(&iwhat, &kind_p1, &ini_kind_p2);
}
