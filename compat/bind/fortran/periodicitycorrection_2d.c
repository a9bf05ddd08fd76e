/* periodicitycorrection_2d.c -- Fortran interop of periodicityCorrection_2D
 * (legacy_f/periodicityCorrection_2D.f, src_c/periodicitycorrection_2d.c). Two
 * weak definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol periodicitycorrection_2d_ calling the C twin (used when the module is
 * ported: the Fortran object is not linked), and the C function
 * periodicitycorrection_2d calling the Fortran routine (used when the module
 * stays in Fortran: the C object is not linked).  See docs/porting.md. */
#include "periodicitycorrection_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(periodicitycorrection_2d)(int *i, int *j, xz_t *drx,
                                            int *lx2);

__attribute__((weak)) void
FORTRAN_NAME(periodicitycorrection_2d)(int *i, int *j, xz_t *drx, int *lx2)
{
    periodicitycorrection_2d(msph_common_state(), *i, *j, drx, *lx2);
}

__attribute__((weak)) void periodicitycorrection_2d(const struct sph_state *s,
                                                    int i, int j, xz_t *drx,
                                                    int lx2)
{
    (void)s;
    FORTRAN_NAME(periodicitycorrection_2d)(&i, &j, drx, &lx2);
}
