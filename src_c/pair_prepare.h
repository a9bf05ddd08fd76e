/* pair_prepare.h -- the part of a pair visit common to both boundary
 * treatments (spec algorithm.md 17.5 steps 3-8): velocity difference,
 * kernel, mean density, sound speed, v.r, the pair's term of the viscous
 * time-step monitor and the pressure term P with the tensile correction;
 * the kernel correction kcor (riemann-and-corrections.md 2, 3.2: the KC
 * sums, the KGC gradients G_i, G_j), a constant of each inlined copy;
 * the pair's viscosity; the monitor's running maximum over a visit.  Used
 * by the inline pair functions pair_dalrymple_2d and pair_monaghan_2d and
 * their visits (celij_bc_*, self_bc_*). */
#ifndef MSPH_PAIR_PREPARE_H
#define MSPH_PAIR_PREPARE_H

#include <math.h>

#include "cell_visit.h"
#include "kernel_2d.h"
#include "kernel_correction_kc_2d.h"
#include "kernel_correction_kgc_2d.h"
#include "pair_viscosity_2d.h"
#include "sph_combo.h"
#include "sph_pair.h"
#include "sph_pass.h"
#include "sph_state.h"

/* fills q for the pair (i, j) at separation (drx, drz), rr2 with the
 * kernel c.kernel and the kernel correction c.kercor (sph_combo.h);
 * returns P */
static inline __attribute__((always_inline)) float
pair_prepare(struct sph_state *s, struct sph_pair *q, int i, int j, xz_t drx,
             xz_t drz, float rr2, struct sph_combo c)
{
    int kcor = c.kercor;
    q->i = i;
    q->j = j;
    q->drx = drx;
    q->drz = drz;
    q->rr2 = rr2;
    q->dux = s->up[i] - s->up[j];
    q->dwz = s->wp[i] - s->wp[j];
    kernel_2d_of(c.kernel, s, drx, drz, rr2, &q->frx, &q->frz, &q->wab);
    /* (frxj, frzj) is set, and read (pair_gjx, the viscosity routines),
     * only under KGC */
    if (kcor == SPH_KERCOR_KC)
        kernel_correction_kc_2d(s, i, j, q->wab);
    else if (kcor == SPH_KERCOR_KGC)
        kernel_correction_kgc_2d(s, i, j, &q->frx, &q->frz, &q->frxj, &q->frzj);
    q->rhobar = 0.5f * (s->rhop[i] + s->rhop[j]);
    q->robar = 2.0f / (s->rhop[i] + s->rhop[j]);
    q->cbar = 0.5f * (s->cs[i] + s->cs[j]);
    q->dot = (float)(drx * q->dux + drz * q->dwz);
    q->visc_dt = q->dot / (rr2 + s->cr->eta2);

    float pmp = s->pr[i] + s->pr[j];
    if (s->ci->i_tensile == 1) {
        float fw = q->wab * s->cr->od_Wdeltap;
        fw = fw * fw;
        fw = fw * fw;
        float ri = s->p[i] > 0.0f ? 0.01f * s->pr[i] : 0.2f * fabsf(s->pr[i]);
        float rj = s->p[j] > 0.0f ? 0.01f * s->pr[j] : 0.2f * fabsf(s->pr[j]);
        pmp = pmp + (ri + rj) * fw;
    }
    return pmp;
}

/* the pair's viscosity coefficient: the run's (visc_pair, set at
 * start-up: viscos_val, or the phases' common value), or the pair's when
 * the Micro-SPH phases' differ (spec microsph.md 1) */
static inline float pair_visc(const struct sph_state *s, int i, int j)
{
    return s->mi->i_visc_phases == 1 ? pair_viscosity_2d(s, i, j)
                                     : s->mr->visc_pair;
}

/* the running maximum of the viscous monitor over the pairs of a visit,
 * as legacy_f's visc_dt = max(dot/(rr2 + eta2), visc_dt) takes it */
static inline void pair_monitor(struct sph_visit_acc *acc,
                                const struct sph_pair *q)
{
    acc->visc_dt = q->visc_dt > acc->visc_dt ? q->visc_dt : acc->visc_dt;
}

/* a force visit: its pairs (visit: visit_neighbour_cells or
 * visit_same_cell, run by the caller) accumulate in acc, which starts
 * below every value and is combined with the run's monitor once, at the
 * end; a maximum does not depend on the order, so the bits are those of
 * the pair-by-pair update */
static inline struct sph_visit_acc pair_visit_start(void)
{
    struct sph_visit_acc acc = {.visc_dt = -INFINITY};
    return acc;
}

static inline void pair_visit_end(struct sph_state *s,
                                  const struct sph_visit_acc *acc)
{
    s->sr->visc_dt =
        acc->visc_dt > s->sr->visc_dt ? acc->visc_dt : s->sr->visc_dt;
    if (acc->riemann_fail && s->err.status != MSPH_ERUN)
        msph_error_set(&s->err, MSPH_ERUN, "Riemann solver", 0,
                       "Riemann solver",
                       "non-finite pair state (spec "
                       "riemann-and-corrections.md 4.6, 11 #3)");
}

/* j's kernel gradient: G_j under KGC, else the pair's one gradient, so
 * that a copy without KGC (kcor a constant of each inlined copy) computes
 * j's terms from (frx, frz) as before */
static inline float pair_gjx(const struct sph_pair *q, int kcor)
{
    return kcor == SPH_KERCOR_KGC ? q->frxj : q->frx;
}

static inline float pair_gjz(const struct sph_pair *q, int kcor)
{
    return kcor == SPH_KERCOR_KGC ? q->frzj : q->frz;
}

/* the velocity-gradient sums of the pair (algorithm.md 5.8, 17.6); only
 * the SPS model reads them */
static inline __attribute__((always_inline)) void
pair_gradients(struct sph_state *s, const struct sph_pair *q, int kcor)
{
    int i = q->i, j = q->j;
    float gx = s->pVol[j] * q->frx;
    float gz = s->pVol[j] * q->frz;
    s->dudx[i] = s->dudx[i] - q->dux * gx;
    s->dudz[i] = s->dudz[i] - q->dux * gz;
    s->dwdx[i] = s->dwdx[i] - q->dwz * gx;
    s->dwdz[i] = s->dwdz[i] - q->dwz * gz;
    gx = s->pVol[i] * pair_gjx(q, kcor);
    gz = s->pVol[i] * pair_gjz(q, kcor);
    s->dudx[j] = s->dudx[j] - q->dux * gx;
    s->dudz[j] = s->dudz[j] - q->dux * gz;
    s->dwdx[j] = s->dwdx[j] - q->dwz * gx;
    s->dwdz[j] = s->dwdz[j] - q->dwz * gz;
}

/* pressure force of the pair on both particles (17.5 step 9) */
static inline void pair_pressure(struct sph_state *s, const struct sph_pair *q,
                                 float pmp, int kcor)
{
    int i = q->i, j = q->j;
    s->ax[i] = s->ax[i] - s->pm[j] * pmp * q->frx;
    s->az[i] = s->az[i] - s->pm[j] * pmp * q->frz;
    s->ax[j] = s->ax[j] + s->pm[i] * pmp * pair_gjx(q, kcor);
    s->az[j] = s->az[j] + s->pm[i] * pmp * pair_gjz(q, kcor);
}

/* thermal energy rates (17.5 step 12) */
static inline void pair_energy(struct sph_state *s, const struct sph_pair *q,
                               float pmp, float termi, float termj, int kcor)
{
    int i = q->i, j = q->j;
    float eni = 0.5f * pmp * (q->frx * q->dux + q->frz * q->dwz);
    float enj =
        0.5f * pmp * (pair_gjx(q, kcor) * q->dux + pair_gjz(q, kcor) * q->dwz);
    s->aTE[i] = s->aTE[i] + s->pm[j] * (eni + termi);
    s->aTE[j] = s->aTE[j] + s->pm[i] * (enj + termj);
}

/* density rates (17.5 step 13) */
static inline void pair_continuity(struct sph_state *s,
                                   const struct sph_pair *q, int kcor)
{
    int i = q->i, j = q->j;
    float dvgw = q->dux * q->frx + q->dwz * q->frz;
    float dvgwj = q->dux * pair_gjx(q, kcor) + q->dwz * pair_gjz(q, kcor);
    s->ar[i] = s->ar[i] + s->pm[j] * dvgw;
    s->ar[j] = s->ar[j] + s->pm[i] * dvgwj;
}

/* XSPH sums (17.5 step 14) */
static inline void pair_xsph(struct sph_state *s, const struct sph_pair *q)
{
    int i = q->i, j = q->j;
    float fxi = s->pm[j] * q->wab * q->robar;
    s->xcor[i] = s->xcor[i] - q->dux * fxi;
    s->zcor[i] = s->zcor[i] - q->dwz * fxi;
    float fxj = s->pm[i] * q->wab * q->robar;
    s->xcor[j] = s->xcor[j] + q->dux * fxj;
    s->zcor[j] = s->zcor[j] + q->dwz * fxj;
}

/* vorticity sums of a fluid pair on snapshot steps (17.5 step 15) */
static inline void pair_vorticity(struct sph_state *s, const struct sph_pair *q,
                                  int kcor)
{
    int i = q->i, j = q->j;
    float vki = s->pm[j] / s->rhop[i];
    s->vort_a[i] = s->vort_a[i] + q->dwz * q->frx * vki;
    s->vort_b[i] = s->vort_b[i] + q->dux * q->frz * vki;
    float vkj = s->pm[i] / s->rhop[j];
    s->vort_a[j] = s->vort_a[j] + q->dwz * pair_gjx(q, kcor) * vkj;
    s->vort_b[j] = s->vort_b[j] + q->dux * pair_gjz(q, kcor) * vkj;
}

#endif /* MSPH_PAIR_PREPARE_H */
