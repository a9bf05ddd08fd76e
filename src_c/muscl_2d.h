/* muscl_2d.h -- the MUSCL increments of one variable of a pair: the slopes
 * of i and j towards the mid-point from the previous evaluation's gradient
 * sums, limited (spec riemann-and-corrections.md 5.1, 5.2); twin of
 * legacy_f/muscl_2D.f (here with the pair difference formed by the
 * caller, and the mid-point offsets and the per-array form beside it). */
#ifndef MSPH_MUSCL_2D_H
#define MSPH_MUSCL_2D_H

#include "limiter_betaminmod_2d.h"
#include "sph_state.h"

/* the increments (li, lj) from the difference dd = phi_j - phi_i, the old
 * sums (gxi, gzi), (gxj, gzj) and the offsets d_i, d_j */
static inline void muscl_2d(float beta, float dd, float gxi, float gzi,
                            float gxj, float gzj, xz_t dix, xz_t diz,
                            xz_t djx, xz_t djz, float *li, float *lj)
{
    float di = muscl_slope(gxi, gzi, dix, diz);
    float dj = muscl_slope(gxj, gzj, djx, djz);
    limiter_betaminmod_2d(beta, di, dj, dd, li, lj);
}

/* the limited increments of one variable phi with old gradient sums
 * (gx, gz) towards the mid-point offsets d_i, d_j (5.1, 5.2) */
static inline void muscl_limit(const struct sph_state *s, const float *gx,
                               const float *gz, const float *phi, int i, int j,
                               xz_t dix, xz_t diz, xz_t djx, xz_t djz,
                               float *li, float *lj)
{
    muscl_2d(s->ir->beta_lim, phi[j] - phi[i], gx[i], gz[i], gx[j], gz[j],
             dix, diz, djx, djz, li, lj);
}

/* the mid-point offsets of i and j (5.1) */
static inline void muscl_offsets(const struct sph_state *s, int i, int j,
                                 xz_t *dix, xz_t *diz, xz_t *djx, xz_t *djz)
{
    xz_t xm = 0.5 * (s->xp[i] + s->xp[j]);
    xz_t zm = 0.5 * (s->zp[i] + s->zp[j]);
    *dix = xm - s->xp[i];
    *diz = zm - s->zp[i];
    *djx = -(xm - s->xp[j]);
    *djz = -(zm - s->zp[j]);
}

#endif /* MSPH_MUSCL_2D_H */
