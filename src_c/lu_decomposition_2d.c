/* lu_decomposition_2d.c -- single-precision Crout factorisation A = L U
 * (L with the diagonal, U unit upper, no pivoting) and forward/backward
 * solve with b = e1; the matrix is singular when its largest |entry| is
 * below 1e-8, its smallest row sum of |entries| below 1e-16, or
 * |min L_kk| < 1e-14 |max L_kk| (spec algorithm.md 8, 17.14 step 3; twin
 * of legacy_f/LU_decomposition_2D.f). */
#include "lu_decomposition_2d.h"

#include <math.h>

int lu_decomposition_2d(struct sph_state *s, float amat[3][3], float a11, int i,
                        float *beta0, float *beta1x, float *beta1z)
{
    float el[3][3] = {{0}}, eu[3][3] = {{0}};
    int singular = 0;
    float amax = 0.0f, smin = 1.e9f;
    for (int k = 0; k < 3; k++) {
        float srow = 0.0f;
        for (int l = 0; l < 3; l++) {
            if (fabsf(amat[k][l]) > amax)
                amax = fabsf(amat[k][l]);
            srow = srow + fabsf(amat[k][l]);
        }
        if (srow < smin)
            smin = srow;
    }
    if (amax < 1.e-8f || smin < 1.e-16f)
        singular = 1;

    if (!singular) {
        for (int k = 0; k < 3; k++)
            el[k][0] = amat[k][0];
        for (int l = 0; l < 3; l++)
            eu[0][l] = amat[0][l] / el[0][0];
        for (int l = 1; l < 3; l++) {
            for (int k = l; k < 3; k++) {
                float sig = 0.0f;
                for (int n = 0; n < l; n++)
                    sig = sig + el[k][n] * eu[n][l];
                el[k][l] = amat[k][l] - sig;
            }
            eu[l][l] = 1.0f;
            for (int m = l + 1; m < 3; m++) {
                float sig = 0.0f;
                for (int n = 0; n < l; n++)
                    sig = sig + el[l][n] * eu[n][m];
                eu[l][m] = (amat[l][m] - sig) / el[l][l];
            }
        }
        float dmin = 1.e8f, dmax = -1.e8f;
        for (int k = 0; k < 3; k++) {
            if (el[k][k] < dmin)
                dmin = el[k][k];
            if (el[k][k] > dmax)
                dmax = el[k][k];
        }
        if (fabsf(dmin) < 1.e-14f * fabsf(dmax))
            singular = 1;
    }

    if (singular) {
        if (a11 == 0.0f)
            return msph_error_set(&s->err, MSPH_ERUN, NULL, 0, "MLS filter",
                                  "singular moment matrix with a11 = 0 for "
                                  "particle %d",
                                  i);
        *beta0 = 1.0f / a11;
        *beta1x = 0.0f;
        *beta1z = 0.0f;
        return MSPH_OK;
    }

    const float b[3] = {1.0f, 0.0f, 0.0f};
    float y[3], x[3];
    y[0] = b[0] / el[0][0];
    for (int k = 1; k < 3; k++) {
        float sig = 0.0f;
        for (int n = 0; n < k; n++)
            sig = sig + el[k][n] * y[n];
        y[k] = (b[k] - sig) / el[k][k];
    }
    x[2] = y[2];
    for (int k = 1; k >= 0; k--) {
        float sig = 0.0f;
        for (int n = k + 1; n < 3; n++)
            sig = sig + eu[k][n] * x[n];
        x[k] = y[k] - sig;
    }
    *beta0 = x[0];
    *beta1x = x[1];
    *beta1z = x[2];
    return MSPH_OK;
}
