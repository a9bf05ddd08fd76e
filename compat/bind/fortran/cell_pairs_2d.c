/* cell_pairs_2d.c -- Fortran interop of cell_pairs_2D
 * (legacy_f/cell_pairs_2D.f, src_c/cell_pairs_2d.c). Two weak definitions, of
 * which a hybrid build keeps the one it needs: the Fortran symbol
 * cell_pairs_2d_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function cell_pairs_2d calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "cell_pairs_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(cell_pairs_2d)(int *iwhat);

__attribute__((weak)) void FORTRAN_NAME(cell_pairs_2d)(int *iwhat)
{
    cell_pairs_2d(msph_common_state(), *iwhat);
}

__attribute__((weak)) void cell_pairs_2d(struct sph_state *s, int iwhat)
{
    (void)s;
    FORTRAN_NAME(cell_pairs_2d)(&iwhat);
}
