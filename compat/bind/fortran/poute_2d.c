/* poute_2d.c -- Fortran interop of poute_2D (legacy_f/poute_2D.f,
 * src_c/poute_2d.c). Two weak definitions, of which a hybrid build keeps the
 * one it needs: the Fortran symbol poute_2d_ calling the C twin (used when the
 * module is ported: the Fortran object is not linked), and the C function
 * poute_2d calling the Fortran routine (used when the module stays in Fortran:
 * the C object is not linked).  See docs/porting.md. */
#include "poute_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(poute_2d)(int *ikind);

__attribute__((weak)) void FORTRAN_NAME(poute_2d)(int *ikind)
{
    msph_common_check(poute_2d(msph_common_state(), *ikind));
}

__attribute__((weak)) int poute_2d(struct sph_state *s, int ikind)
{
    (void)s;
    FORTRAN_NAME(poute_2d)(&ikind);
    return MSPH_OK;
}
