/* energy_2d.c -- Fortran interop of energy_2D (legacy_f/energy_2D.f,
 * src_c/energy_2d.c). Two weak definitions, of which a hybrid build keeps the
 * one it needs: the Fortran symbol energy_2d_ calling the C twin (used when the
 * module is ported: the Fortran object is not linked), and the C function
 * energy_2d calling the Fortran routine (used when the module stays in Fortran:
 * the C object is not linked).  See docs/porting.md. */
#include "energy_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(energy_2d)(void);

__attribute__((weak)) void FORTRAN_NAME(energy_2d)(void)
{
    msph_common_check(energy_2d(msph_common_state()));
}

__attribute__((weak)) int energy_2d(struct sph_state *s)
{
    (void)s;
    FORTRAN_NAME(energy_2d)();
    return MSPH_OK;
}
