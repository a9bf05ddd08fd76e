/* read_normals_2d.c -- Fortran interop of read_normals_2D
 * (legacy_f/read_normals_2D.f, src_c/read_normals_2d.c). Two weak definitions,
 * of which a hybrid build keeps the one it needs: the Fortran symbol
 * read_normals_2d_ calling the C twin (used when the module is ported: the
 * Fortran object is not linked), and the C function read_normals_2d calling the
 * Fortran routine (used when the module stays in Fortran: the C object is not
 * linked).  See docs/porting.md. */
#include "read_normals_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(read_normals_2d)(void);

__attribute__((weak)) void FORTRAN_NAME(read_normals_2d)(void)
{
    msph_common_check(read_normals_2d(msph_common_state()));
}

__attribute__((weak)) int read_normals_2d(struct sph_state *s)
{
    (void)s;
    FORTRAN_NAME(read_normals_2d)();
    return MSPH_OK;
}
