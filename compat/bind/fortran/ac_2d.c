/* ac_2d.c -- Fortran interop of ac_2D (legacy_f/ac_2D.f, src_c/ac_2d.c).
 * Two weak definitions, of which a hybrid build keeps the one it needs:
 * the Fortran symbol ac_2d_ calling the C twin (used when the module is
 * ported: the Fortran object is not linked), and the C function ac_2d
 * calling the Fortran routine (used when the module stays in Fortran: the
 * C object is not linked).  See docs/porting.md. */
#include "ac_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(ac_2d)(void);

__attribute__((weak)) void FORTRAN_NAME(ac_2d)(void)
{
    ac_2d(msph_common_state());
}

__attribute__((weak)) void ac_2d(struct sph_state *s)
{
    (void)s;
    FORTRAN_NAME(ac_2d)();
}
