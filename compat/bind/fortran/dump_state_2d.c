/* dump_state_2d.c -- Fortran interop of dump_state_2D
 * (legacy_f/dump_state_2D.f, src_c/dump_state_2d.c). Two weak definitions, of
 * which a hybrid build keeps the one it needs: the Fortran symbol
 * dump_state_2d_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function dump_state_2d calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "dump_state_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(dump_state_2d)(int *iwhich);

__attribute__((weak)) void FORTRAN_NAME(dump_state_2d)(int *iwhich)
{
    msph_common_check(dump_state_2d(msph_common_state(), *iwhich));
}

__attribute__((weak)) int dump_state_2d(struct sph_state *s, int iwhich)
{
    (void)s;
    FORTRAN_NAME(dump_state_2d)(&iwhich);
    return MSPH_OK;
}
