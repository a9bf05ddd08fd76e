/* updatenormals_2d.c -- Fortran interop of updateNormals_2D
 * (legacy_f/updateNormals_2D.f, src_c/updatenormals_2d.c). Two weak
 * definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol updatenormals_2d_ calling the C twin (used when the module is ported:
 * the Fortran object is not linked), and the C function updatenormals_2d
 * calling the Fortran routine (used when the module stays in Fortran: the
 * C object is not linked).  See docs/porting.md. */
#include "updatenormals_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(updatenormals_2d)(int *n1, int *n2);

__attribute__((weak)) void FORTRAN_NAME(updatenormals_2d)(int *n1, int *n2)
{
    updatenormals_2d(msph_common_state(), *n1, *n2);
}

__attribute__((weak)) void updatenormals_2d(struct sph_state *s, int n1, int n2)
{
    (void)s;
    FORTRAN_NAME(updatenormals_2d)(&n1, &n2);
}
