/* viscosity_artificial_2d.h -- Monaghan artificial viscosity of one pair
 * (twin of legacy_f/viscosity_artificial_2D.f; spec algorithm.md 5.5,
 * 17.7). */
#ifndef MSPH_VISCOSITY_ARTIFICIAL_2D_H
#define MSPH_VISCOSITY_ARTIFICIAL_2D_H

#include "sph_pair.h"
#include "sph_pass.h"
#include "sph_state.h"

/* Pi of a pair with v.r = dot, squared distance rr2, coefficient visc,
 * mean sound speed cbar and mean density rhobar: -(alpha cbar mu / rhobar)
 * when dot <= 0, else 0.  The division is computed for either sign and
 * the value selected (the same bits as computing it only when dot <= 0,
 * and no branch on the sign of dot: the batches of the force visits
 * compute it in SIMD lanes, pair_prepare.h) */
static inline __attribute__((always_inline)) float
viscosity_artificial_pi(const struct sph_state *s, float dot, float rr2,
                        float visc, float cbar, float rhobar)
{
    float amubar = s->ir->h * dot / (rr2 + s->cr->eta2);
    float pi_visc = -(visc * cbar * amubar / rhobar);
    return dot <= 0.0f ? pi_visc : 0.0f;
}

/* the pair's terms of Pi = pi_visc with the kernel correction kcor (enum
 * sph_kercor: under KGC j's terms with j's gradient), into the sums si of
 * i and sj of j (sph_pair.h) */
static inline __attribute__((always_inline)) void
viscosity_artificial_2d_apply(const struct sph_pair *q, float pi_visc,
                              struct sph_sums *si, struct sph_sums *sj,
                              float *termi, float *termj, int kcor)
{
    int two = kcor == SPH_KERCOR_KGC;
    float gjx = two ? q->frxj : q->frx, gjz = two ? q->frzj : q->frz;
    si->ax = si->ax - sj->pm * pi_visc * q->frx;
    si->az = si->az - sj->pm * pi_visc * q->frz;
    sj->ax = sj->ax + si->pm * pi_visc * gjx;
    sj->az = sj->az + si->pm * pi_visc * gjz;
    *termi = 0.5f * pi_visc * (q->frx * q->dux + q->frz * q->dwz);
    *termj = 0.5f * pi_visc * (gjx * q->dux + gjz * q->dwz);
}

/* the pair's terms with the kernel correction kcor, into the sums si of i
 * and sj of j, inlined into the pair loops */
static inline __attribute__((always_inline)) void
viscosity_artificial_2d_sums(const struct sph_state *s,
                             const struct sph_pair *q, struct sph_sums *si,
                             struct sph_sums *sj, float *termi, float *termj,
                             int kcor)
{
    float pi_visc = viscosity_artificial_pi(s, q->dot, q->rr2, q->visc,
                                            q->cbar, q->rhobar);
    viscosity_artificial_2d_apply(q, pi_visc, si, sj, termi, termj, kcor);
}

/* the same into the state's sums */
static inline __attribute__((always_inline)) void
viscosity_artificial_2d_inline(struct sph_state *s, const struct sph_pair *q,
                               float *termi, float *termj, int kcor)
{
    int i = q->i, j = q->j;
    struct sph_sums si = {.pm = s->pm[i], .ax = s->ax[i], .az = s->az[i]};
    struct sph_sums sj = {.pm = s->pm[j], .ax = s->ax[j], .az = s->az[j]};
    viscosity_artificial_2d_sums(s, q, &si, &sj, termi, termj, kcor);
    s->ax[i] = si.ax;
    s->az[i] = si.az;
    s->ax[j] = sj.ax;
    s->az[j] = sj.az;
}

/* adds the viscous accelerations of pair q to ax, az of i and j; returns
 * the energy terms of i and j */
void viscosity_artificial_2d(struct sph_state *s, const struct sph_pair *q,
                             float *termi, float *termj);

#endif /* MSPH_VISCOSITY_ARTIFICIAL_2D_H */
