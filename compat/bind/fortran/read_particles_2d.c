/* read_particles_2d.c -- Fortran interop of read_particles_2D
 * (legacy_f/read_particles_2D.f, src_c/read_particles_2d.c). Two weak
 * definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol read_particles_2d_ calling the C twin (used when the module is ported:
 * the Fortran object is not linked), and the C function read_particles_2d
 * calling the Fortran routine (used when the module stays in Fortran: the
 * C object is not linked).  See docs/porting.md. */
#include "read_particles_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(read_particles_2d)(int *ifile);

__attribute__((weak)) void FORTRAN_NAME(read_particles_2d)(int *ifile)
{
    msph_common_check(read_particles_2d(msph_common_state(), *ifile));
}

__attribute__((weak)) int read_particles_2d(struct sph_state *s, int ifile)
{
    (void)s;
    FORTRAN_NAME(read_particles_2d)(&ifile);
    return MSPH_OK;
}
