/* color_index.c -- Fortran interop of color_index (legacy_f/color_index.f,
 * src_c/color_index.c). Two weak definitions, of which a hybrid build keeps the
 * one it needs: the Fortran symbol color_index_ calling the C twin (used when
 * the module is ported: the Fortran object is not linked), and the C function
 * color_index calling the Fortran routine (used when the module stays in
 * Fortran: the C object is not linked).  See docs/porting.md. */
#include "color_index.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(color_index)(void);

__attribute__((weak)) void FORTRAN_NAME(color_index)(void)
{
    msph_common_check(color_index(msph_common_state()));
}

__attribute__((weak)) int color_index(struct sph_state *s)
{
    (void)s;
    FORTRAN_NAME(color_index)();
    return MSPH_OK;
}
