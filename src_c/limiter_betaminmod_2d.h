/* limiter_betaminmod_2d.h -- the beta-minmod limiter of the MUSCL
 * reconstruction and the slope of one particle towards the pair's
 * mid-point (spec riemann-and-corrections.md 5.1, 5.2); twin of
 * legacy_f/limiter_betaMinMod_2D.f.  Pure functions, shared by both
 * Riemann formulations. */
#ifndef MSPH_LIMITER_BETAMINMOD_2D_H
#define MSPH_LIMITER_BETAMINMOD_2D_H

#include <math.h>

#include "xz_kind.h"

/* delta = (gx dx) + (gz dz) in the XZ kind, stored single (5.1) */
static inline float muscl_slope(float gx, float gz, xz_t dx, xz_t dz)
{
    return (float)((gx * dx) + (gz * dz));
}

static inline float limiter_max3(float a, float b, float c)
{
    float m = a > b ? a : b;
    return m > c ? m : c;
}

static inline float limiter_min3(float a, float b, float c)
{
    float m = a < b ? a : b;
    return m < c ? m : c;
}

/* the limited increments (li, lj) from the slopes di, dj and the pair
 * difference dd = phi_j - phi_i (5.2); beta = beta_lim */
static inline void limiter_betaminmod_2d(float beta, float di, float dj,
                                         float dd, float *li, float *lj)
{
    float lam;
    if (dj > 0.0f) {
        float a = beta * di < dj ? beta * di : dj;
        float b = di < beta * dj ? di : beta * dj;
        lam = limiter_max3(0.0f, a, b);
        if (lam > dd && fabsf(lam) > 0.0f) {
            *li = di > dj ? dd * 0.5f : dd * 0.0f;
            *lj = di > dj ? dd * 0.0f : dd * 0.5f;
            return;
        }
    } else {
        float a = beta * di > dj ? beta * di : dj;
        float b = di > beta * dj ? di : beta * dj;
        lam = limiter_min3(0.0f, a, b);
        if (lam < dd && fabsf(lam) > 0.0f) {
            *li = di < dj ? dd * 0.5f : dd * 0.0f;
            *lj = di < dj ? dd * 0.0f : dd * 0.5f;
            return;
        }
    }
    *li = lam;
    *lj = lam;
}

#endif /* MSPH_LIMITER_BETAMINMOD_2D_H */
