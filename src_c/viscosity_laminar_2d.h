/* viscosity_laminar_2d.h -- laminar viscosity (Lo and Shao) of one pair
 * (twin of legacy_f/viscosity_laminar_2D.f; spec algorithm.md 5.5, 17.7). */
#ifndef MSPH_VISCOSITY_LAMINAR_2D_H
#define MSPH_VISCOSITY_LAMINAR_2D_H

#include "sph_pair.h"
#include "sph_pass.h"
#include "sph_state.h"

void viscosity_laminar_2d(struct sph_state *s, const struct sph_pair *q,
                          float *termi, float *termj);

/* the laminar factor K of the pair with the gradient (gx, gz) (formed in
 * the XZ kind, stored once in single), shared with viscosity_laminar_sps_2d;
 * K_i with (frx, frz), K_j with (frxj, frzj) (riemann-and-corrections.md
 * 3.2) */
static inline __attribute__((always_inline)) float
viscosity_laminar_factor(const struct sph_state *s, const struct sph_pair *q,
                         float gx, float gz)
{
    return (float)(2.0f * q->visc * q->robar *
                   ((q->drx * gx + q->drz * gz) / (q->rr2 + s->cr->eta2)));
}

/* adds the laminar accelerations of factors ki, kj to the sums si of i
 * and sj of j (sph_pair.h) */
static inline __attribute__((always_inline)) void
viscosity_laminar_apply(const struct sph_pair *q, float ki, float kj,
                        struct sph_sums *si, struct sph_sums *sj)
{
    si->ax = si->ax + sj->pm * ki * q->dux;
    si->az = si->az + sj->pm * ki * q->dwz;
    sj->ax = sj->ax - si->pm * kj * q->dux;
    sj->az = sj->az - si->pm * kj * q->dwz;
}

/* the energy term -K/2 |dv|^2 of factor k */
static inline float viscosity_laminar_term(const struct sph_pair *q, float k)
{
    return -(0.5f * k * (q->dux * q->dux + q->dwz * q->dwz));
}

/* the pair's laminar terms with the kernel correction kcor (enum
 * sph_kercor: under KGC K_j with j's gradient, else K_j = K_i), into the
 * sums si of i and sj of j, inlined into the pair loops */
static inline __attribute__((always_inline)) void
viscosity_laminar_2d_sums(const struct sph_state *s, const struct sph_pair *q,
                          struct sph_sums *si, struct sph_sums *sj,
                          float *termi, float *termj, int kcor)
{
    int two = kcor == SPH_KERCOR_KGC;
    float ki = viscosity_laminar_factor(s, q, q->frx, q->frz);
    float kj = two ? viscosity_laminar_factor(s, q, q->frxj, q->frzj) : ki;
    viscosity_laminar_apply(q, ki, kj, si, sj);
    *termi = viscosity_laminar_term(q, ki);
    *termj = viscosity_laminar_term(q, kj);
}

/* the same into the state's sums */
static inline __attribute__((always_inline)) void
viscosity_laminar_2d_inline(struct sph_state *s, const struct sph_pair *q,
                            float *termi, float *termj, int kcor)
{
    int i = q->i, j = q->j;
    struct sph_sums si = {.pm = s->pm[i], .ax = s->ax[i], .az = s->az[i]};
    struct sph_sums sj = {.pm = s->pm[j], .ax = s->ax[j], .az = s->az[j]};
    viscosity_laminar_2d_sums(s, q, &si, &sj, termi, termj, kcor);
    s->ax[i] = si.ax;
    s->az[i] = si.az;
    s->ax[j] = sj.ax;
    s->az[j] = sj.az;
}

#endif /* MSPH_VISCOSITY_LAMINAR_2D_H */
