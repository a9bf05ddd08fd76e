/* lu_decomposition_2d.h -- first column of the inverse of a 3x3 MLS
 * moment matrix (twin of legacy_f/LU_decomposition_2D.f; spec algorithm.md
 * 8, 17.14 step 3). */
#ifndef MSPH_LU_DECOMPOSITION_2D_H
#define MSPH_LU_DECOMPOSITION_2D_H

#include "sph_state.h"

/* amat[k][l] (row k, column l, 0-based) of particle i, a11 its (1,1)
 * entry: singularity tests, Crout factorisation, solve with e1; a singular
 * matrix gives (1/a11, 0, 0), MSPH_ERUN when a11 = 0 (legacy stop) */
int lu_decomposition_2d(struct sph_state *s, float amat[3][3], float a11, int i,
                        float *beta0, float *beta1x, float *beta1z);

#endif /* MSPH_LU_DECOMPOSITION_2D_H */
