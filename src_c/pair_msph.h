/* pair_msph.h -- the pair interactions of the Micro-SPH passes (spec
 * microsph.md 2, 3; thesis Eqs. 16-23), as small inline functions used by
 * the neighbour-cell and same-cell modules color_cal_*, norm_cal_*,
 * div_cal_*, coh_cal_* (with cell_visit.h).  legacy_f's twins are
 * pair_colour_2D.f, pair_norm_2D.f, pair_div_2D.f and pair_coh_2D.f. */
#ifndef PAIR_MSPH_H
#define PAIR_MSPH_H

#include <math.h>

#include "adhesion_kernel.h"
#include "kernel_2d.h"

/* colour: c_i += V_j W when j is in the coloured phase, and vice versa */
static inline void pair_colour(struct sph_state *s, int i, int j, xz_t drx,
                               xz_t drz, float rr2)
{
    float frx, frz, wab;
    kernel_2d(s, drx, drz, rr2, &frx, &frz, &wab);
    int P = s->mi->icolour_phase;
    if (s->iphase[j] == P)
        s->colour[i] = s->colour[i] + s->pVol[j] * wab;
    if (s->iphase[i] == P)
        s->colour[j] = s->colour[j] + s->pVol[i] * wab;
}

/* colour gradient: dc = c_j - c_i, n_i += V_j dc grad_i W, n_j += V_i dc
 * grad_i W */
static inline void pair_norm(struct sph_state *s, int i, int j, xz_t drx,
                             xz_t drz, float rr2)
{
    float frx, frz, wab;
    kernel_2d(s, drx, drz, rr2, &frx, &frz, &wab);
    float dc = s->colour[j] - s->colour[i];
    s->anx[i] = s->anx[i] + s->pVol[j] * dc * frx;
    s->anz[i] = s->anz[i] + s->pVol[j] * dc * frz;
    s->anx[j] = s->anx[j] + s->pVol[i] * dc * frx;
    s->anz[j] = s->anz[j] + s->pVol[i] * dc * frz;
}

/* curvature sums of a pair of interface particles: dn = n^_j - n^_i,
 * num += V (dn.grad_i W), den += V W on both sides */
static inline void pair_div(struct sph_state *s, int i, int j, xz_t drx,
                            xz_t drz, float rr2)
{
    if (s->i_interface[i] != 1 || s->i_interface[j] != 1)
        return;
    float frx, frz, wab;
    kernel_2d(s, drx, drz, rr2, &frx, &frz, &wab);
    float dnx = s->unx[j] - s->unx[i];
    float dnz = s->unz[j] - s->unz[i];
    float dot = dnx * frx + dnz * frz;
    s->curv_num[i] = s->curv_num[i] + s->pVol[j] * dot;
    s->curv_num[j] = s->curv_num[j] + s->pVol[i] * dot;
    s->curv_den[i] = s->curv_den[i] + s->pVol[j] * wab;
    s->curv_den[j] = s->curv_den[j] + s->pVol[i] * wab;
}

/* wall adhesion (fluid-boundary: the fluid particle pulled towards the
 * boundary particle with beta of its phase) and cohesion (fluid pair of
 * one phase, gamma); the factor (beta m A)/r in single, then times the
 * separation */
static inline void pair_coh(struct sph_state *s, int i, int j, xz_t drx,
                            xz_t drz, float rr2)
{
    int nb = s->ii->nb;
    float rad = sqrtf(rr2), akern, fac, c;
    if (i <= nb) {
        c = s->mr->beta_phase[s->iphase[j] - 1];
        if (c == 0.0f)
            return;
        adhesion_kernel(s, rad, &akern);
        fac = c * s->pm[i] * akern / rad;
        s->ax[j] = (float)(s->ax[j] + fac * drx);
        s->az[j] = (float)(s->az[j] + fac * drz);
    } else if (j <= nb) {
        c = s->mr->beta_phase[s->iphase[i] - 1];
        if (c == 0.0f)
            return;
        adhesion_kernel(s, rad, &akern);
        fac = c * s->pm[j] * akern / rad;
        s->ax[i] = (float)(s->ax[i] - fac * drx);
        s->az[i] = (float)(s->az[i] - fac * drz);
    } else if (s->mr->gamma_coh != 0.0f && s->iphase[i] == s->iphase[j]) {
        float g = s->mr->gamma_coh;
        adhesion_kernel(s, rad, &akern);
        fac = g * s->pm[j] * akern / rad;
        s->ax[i] = (float)(s->ax[i] - fac * drx);
        s->az[i] = (float)(s->az[i] - fac * drz);
        fac = g * s->pm[i] * akern / rad;
        s->ax[j] = (float)(s->ax[j] + fac * drx);
        s->az[j] = (float)(s->az[j] + fac * drz);
    }
}

#endif
