/* lu_decomposition_2d.c -- Fortran interop of LU_decomposition_2D
 * (legacy_f/LU_decomposition_2D.f, src_c/lu_decomposition_2d.c). Two weak
 * definitions, of which a hybrid build keeps the one it needs: the Fortran
 * symbol lu_decomposition_2d_ calling the C twin (used when the module is
 * ported: the Fortran object is not linked), and the C function
 * lu_decomposition_2d calling the Fortran routine (used when the module stays
 * in Fortran: the C object is not linked).  See docs/porting.md. */
#include "lu_decomposition_2d.h"
#include "common_state.h"
#include "fortran_names.h"

void FORTRAN_NAME(lu_decomposition_2d)(float *amat, float *a11, int *i,
                                       float *beta0, float *beta1x,
                                       float *beta1z);

/* amat is Fortran's amat(3,3), column-major: amat(k,l) = amat[(l-1)*3+k-1] */
__attribute__((weak)) void
FORTRAN_NAME(lu_decomposition_2d)(float *amat, float *a11, int *i, float *beta0,
                                  float *beta1x, float *beta1z)
{
    float m[3][3];
    for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++)
            m[k][l] = amat[l * 3 + k];
    msph_common_check(lu_decomposition_2d(msph_common_state(), m, *a11, *i,
                                          beta0, beta1x, beta1z));
}

__attribute__((weak)) int lu_decomposition_2d(struct sph_state *s,
                                              float amat[3][3], float a11,
                                              int i, float *beta0,
                                              float *beta1x, float *beta1z)
{
    (void)s;
    float m[9];
    for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++)
            m[l * 3 + k] = amat[k][l];
    FORTRAN_NAME(lu_decomposition_2d)(m, &a11, &i, beta0, beta1x, beta1z);
    return MSPH_OK;
}
