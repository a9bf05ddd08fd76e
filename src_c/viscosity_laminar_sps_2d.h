/* viscosity_laminar_sps_2d.h -- sub-particle-scale stress term, then the
 * laminar term, of one pair (twin of legacy_f/viscosity_laminar+SPS_2D.f;
 * spec algorithm.md 5.5, 17.7). */
#ifndef MSPH_VISCOSITY_LAMINAR_SPS_2D_H
#define MSPH_VISCOSITY_LAMINAR_SPS_2D_H

#include "sph_pair.h"
#include "sph_pass.h"
#include "sph_state.h"
#include "viscosity_laminar_2d.h"

/* the pair's SPS and laminar terms with the kernel correction kcor (enum
 * sph_kercor: under KGC j's with j's gradient), into the sums si of i and
 * sj of j (sph_pair.h), inlined into the pair loops */
static inline __attribute__((always_inline)) void
viscosity_laminar_sps_2d_sums(const struct sph_state *s,
                              const struct sph_pair *q, struct sph_sums *si,
                              struct sph_sums *sj, float *termi, float *termj,
                              int kcor)
{
    int i = q->i, j = q->j;
    int two = kcor == SPH_KERCOR_KGC;
    float gjx = two ? q->frxj : q->frx, gjz = two ? q->frzj : q->frz;
    float taup_xx = s->tau_xx[i] + s->tau_xx[j];
    float taup_xz = s->tau_xz[i] + s->tau_xz[j];
    float taup_zz = s->tau_zz[i] + s->tau_zz[j];
    float sps_x = taup_xx * q->frx + taup_xz * q->frz;
    float sps_z = taup_xz * q->frx + taup_zz * q->frz;
    float spsj_x = taup_xx * gjx + taup_xz * gjz;
    float spsj_z = taup_xz * gjx + taup_zz * gjz;
    si->ax = si->ax + sj->pm * sps_x;
    si->az = si->az + sj->pm * sps_z;
    sj->ax = sj->ax - si->pm * spsj_x;
    sj->az = sj->az - si->pm * spsj_z;

    float ki = viscosity_laminar_factor(s, q, q->frx, q->frz);
    float kj = two ? viscosity_laminar_factor(s, q, gjx, gjz) : ki;
    viscosity_laminar_apply(q, ki, kj, si, sj);
    *termi = viscosity_laminar_term(q, ki) -
             0.5f * (q->dux * sps_x + q->dwz * sps_z);
    *termj = viscosity_laminar_term(q, kj) -
             0.5f * (q->dux * spsj_x + q->dwz * spsj_z);
}

/* the same into the state's sums */
static inline __attribute__((always_inline)) void
viscosity_laminar_sps_2d_inline(struct sph_state *s, const struct sph_pair *q,
                                float *termi, float *termj, int kcor)
{
    int i = q->i, j = q->j;
    struct sph_sums si = {.pm = s->pm[i], .ax = s->ax[i], .az = s->az[i]};
    struct sph_sums sj = {.pm = s->pm[j], .ax = s->ax[j], .az = s->az[j]};
    viscosity_laminar_sps_2d_sums(s, q, &si, &sj, termi, termj, kcor);
    s->ax[i] = si.ax;
    s->az[i] = si.az;
    s->ax[j] = sj.ax;
    s->az[j] = sj.az;
}

void viscosity_laminar_sps_2d(struct sph_state *s, const struct sph_pair *q,
                              float *termi, float *termj);

#endif /* MSPH_VISCOSITY_LAMINAR_SPS_2D_H */
