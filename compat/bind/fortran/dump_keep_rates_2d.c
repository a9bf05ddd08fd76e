/* dump_keep_rates_2d.c -- Fortran interop of dump_keep_rates_2D
 * (legacy_f/dump_keep_rates_2D.f, src_c/dump_keep_rates_2d.c). Two weak
 * definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol dump_keep_rates_2d_ calling the C twin (used when the module is
 * ported: the Fortran object is not linked), and the C function
 * dump_keep_rates_2d calling the Fortran routine (used when the module stays in
 * Fortran: the C object is not linked).  See docs/porting.md. */
#include "dump_keep_rates_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(dump_keep_rates_2d)(void);

__attribute__((weak)) void FORTRAN_NAME(dump_keep_rates_2d)(void)
{
    dump_keep_rates_2d(msph_common_state());
}

__attribute__((weak)) void dump_keep_rates_2d(struct sph_state *s)
{
    (void)s;
    FORTRAN_NAME(dump_keep_rates_2d)();
}
