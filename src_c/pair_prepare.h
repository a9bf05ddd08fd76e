/* pair_prepare.h -- the part of a pair visit common to both boundary
 * treatments (spec algorithm.md 17.5 steps 3-8): velocity difference,
 * kernel, mean density, sound speed, v.r, the pair's term of the viscous
 * time-step monitor and the pressure term P with the tensile correction;
 * the kernel correction kcor (riemann-and-corrections.md 2, 3.2: the KC
 * sums, the KGC gradients G_i, G_j), a constant of each inlined copy;
 * the pair's viscosity; the monitor's running maximum over a visit; the
 * same for the pairs of a batch in SIMD lanes (pair_lanes_of) and the
 * force sums of the pair (steps 9-14) on struct sph_sums, with wrappers
 * that update the state's arrays (docs/performance.md "Exact pair loop:
 * lanes and hoisting").  Used by the inline pair functions
 * pair_dalrymple_2d and pair_monaghan_2d and their visits (celij_bc_*,
 * self_bc_*). */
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
#include "viscosity_artificial_2d.h"

/* the values of one particle that a force pair reads (up, wp, rhop, cs,
 * pr, p), from the state */
static inline void pair_vals_read(const struct sph_state *s, int i,
                                  struct sph_pair_vals *v)
{
    v->up = s->up[i];
    v->wp = s->wp[i];
    v->rhop = s->rhop[i];
    v->cs = s->cs[i];
    v->pr = s->pr[i];
    v->p = s->p[i];
}

/* the pair's viscosity coefficient: the run's (visc_pair, set at
 * start-up: viscos_val, or the phases' common value), or the pair's when
 * the Micro-SPH phases' differ (spec microsph.md 1) */
static inline float pair_visc(const struct sph_state *s, int i, int j)
{
    return s->mi->i_visc_phases == 1 ? pair_viscosity_2d(s, i, j)
                                     : s->mr->visc_pair;
}

/* the pair's values that follow from i's and j's values (vi, vj), the
 * separation and W alone (17.5 steps 4-8): velocity difference, mean
 * density, its inverse, mean sound speed, v.r, the monitor's term, P
 * (pair_terms_of: without the tensile correction, pair_tensile: with) */
struct pair_terms {
    float dux, dwz, rhobar, robar, cbar, dot, visc_dt, pmp;
};

static inline __attribute__((always_inline)) void
pair_terms_of(const struct sph_state *s, const struct sph_pair_vals *vi,
              const struct sph_pair_vals *vj, xz_t drx, xz_t drz, float rr2,
              struct pair_terms *o)
{
    o->dux = vi->up - vj->up;
    o->dwz = vi->wp - vj->wp;
    o->rhobar = 0.5f * (vi->rhop + vj->rhop);
    o->robar = 2.0f / (vi->rhop + vj->rhop);
    o->cbar = 0.5f * (vi->cs + vj->cs);
    o->dot = (float)(drx * o->dux + drz * o->dwz);
    o->visc_dt = o->dot / (rr2 + s->cr->eta2);
    o->pmp = vi->pr + vj->pr;
}

/* P = pmp with the tensile correction (i_tensile = 1) of the pair with
 * kernel value wab */
static inline __attribute__((always_inline)) float
pair_tensile(const struct sph_state *s, const struct sph_pair_vals *vi,
             const struct sph_pair_vals *vj, float wab, float pmp)
{
    float fw = wab * s->cr->od_Wdeltap;
    fw = fw * fw;
    fw = fw * fw;
    float ri = vi->p > 0.0f ? 0.01f * vi->pr : 0.2f * fabsf(vi->pr);
    float rj = vj->p > 0.0f ? 0.01f * vj->pr : 0.2f * fabsf(vj->pr);
    return pmp + (ri + rj) * fw;
}

/* fills q for the pair (i, j) at separation (drx, drz), rr2 from the
 * kernel's values frx, frz, wab (kernel c.kernel) and the terms t, with
 * the kernel correction c.kercor (sph_combo.h); returns P */
static inline __attribute__((always_inline)) float
pair_prepare_k(struct sph_state *s, struct sph_pair *q, int i, int j,
               xz_t drx, xz_t drz, float rr2, float frx, float frz, float wab,
               const struct pair_terms *t, struct sph_combo c)
{
    int kcor = c.kercor;
    q->i = i;
    q->j = j;
    q->drx = drx;
    q->drz = drz;
    q->rr2 = rr2;
    q->dux = t->dux;
    q->dwz = t->dwz;
    q->frx = frx;
    q->frz = frz;
    q->wab = wab;
    /* (frxj, frzj) is set, and read (pair_gjx, the viscosity routines),
     * only under KGC */
    if (kcor == SPH_KERCOR_KC)
        kernel_correction_kc_2d(s, i, j, q->wab);
    else if (kcor == SPH_KERCOR_KGC)
        kernel_correction_kgc_2d(s, i, j, &q->frx, &q->frz, &q->frxj, &q->frzj);
    q->rhobar = t->rhobar;
    q->robar = t->robar;
    q->cbar = t->cbar;
    q->dot = t->dot;
    q->visc_dt = t->visc_dt;
    return t->pmp;
}

/* fills q for the pair (i, j) at separation (drx, drz), rr2 with the
 * kernel c.kernel and the kernel correction c.kercor (sph_combo.h);
 * returns P */
static inline __attribute__((always_inline)) float
pair_prepare(struct sph_state *s, struct sph_pair *q, int i, int j, xz_t drx,
             xz_t drz, float rr2, struct sph_combo c)
{
    float frx, frz, wab;
    kernel_2d_of(c.kernel, s, drx, drz, rr2, &frx, &frz, &wab);
    struct sph_pair_vals vi, vj;
    pair_vals_read(s, i, &vi);
    pair_vals_read(s, j, &vj);
    struct pair_terms t;
    pair_terms_of(s, &vi, &vj, drx, drz, rr2, &t);
    if (s->ci->i_tensile == 1)
        t.pmp = pair_tensile(s, &vi, &vj, wab, t.pmp);
    return pair_prepare_k(s, q, i, j, drx, drz, rr2, frx, frz, wab, &t, c);
}

/* what pair_prepare computes before the kernel correction, for the pairs
 * of a batch (cell_visit.h), lane by lane: the arithmetic of the kernel,
 * pair_terms_of and pair_tensile in each lane, and no dependence between
 * lanes, so that the compiler can run the loops in SIMD lanes (IEEE
 * square root and division give the same bits there; no FMA, no
 * reassociation: config.mk); with the pair's viscosity coefficient and,
 * when the viscosity is artificial, its Pi (viscosity_artificial_pi).  A
 * lane array per value. */
struct pair_lanes {
    float frx[VISIT_CHUNK], frz[VISIT_CHUNK], wab[VISIT_CHUNK];
    float visc[VISIT_CHUNK], pi_visc[VISIT_CHUNK];
    float dux[VISIT_CHUNK], dwz[VISIT_CHUNK], rhobar[VISIT_CHUNK],
        robar[VISIT_CHUNK], cbar[VISIT_CHUNK], dot[VISIT_CHUNK],
        visc_dt[VISIT_CHUNK], pmp[VISIT_CHUNK];
};

/* the values of the partners of a batch, per lane */
struct pair_vals_lanes {
    float up[VISIT_CHUNK], wp[VISIT_CHUNK], rhop[VISIT_CHUNK],
        cs[VISIT_CHUNK], pr[VISIT_CHUNK], p[VISIT_CHUNK];
};

static inline __attribute__((always_inline)) void
pair_vals_lanes_read(const struct sph_state *s, int k, int i,
                     struct pair_vals_lanes *V)
{
    V->up[k] = s->up[i];
    V->wp[k] = s->wp[i];
    V->rhop[k] = s->rhop[i];
    V->cs[k] = s->cs[i];
    V->pr[k] = s->pr[i];
    V->p[k] = s->p[i];
}

static inline __attribute__((always_inline)) void
pair_vals_lane(const struct pair_vals_lanes *V, int k, struct sph_pair_vals *v)
{
    v->up = V->up[k];
    v->wp = V->wp[k];
    v->rhop = V->rhop[k];
    v->cs = V->cs[k];
    v->pr = V->pr[k];
    v->p = V->p[k];
}

/* lane k's terms */
static inline __attribute__((always_inline)) void
pair_terms_lane(const struct pair_lanes *L, int k, struct pair_terms *t)
{
    t->dux = L->dux[k];
    t->dwz = L->dwz[k];
    t->rhobar = L->rhobar[k];
    t->robar = L->robar[k];
    t->cbar = L->cbar[k];
    t->dot = L->dot[k];
    t->visc_dt = L->visc_dt[k];
    t->pmp = L->pmp[k];
}

static inline __attribute__((always_inline)) void
pair_lanes_of(const struct sph_state *s, int i, const struct sph_pair_vals *vi,
              const struct visit_batch *b, struct sph_combo c,
              struct pair_lanes *o)
{
    int n = b->n;
    struct pair_vals_lanes J;
    for (int k = 0; k < n; k++) {
        pair_vals_lanes_read(s, k, b->j[k], &J);
        o->visc[k] = pair_visc(s, i, b->j[k]);
    }
    for (int k = 0; k < n; k++)
        kernel_2d_of(c.kernel, s, b->drx[k], b->drz[k], b->rr2[k], &o->frx[k],
                     &o->frz[k], &o->wab[k]);
    for (int k = 0; k < n; k++) {
        struct sph_pair_vals vj;
        struct pair_terms t;
        pair_vals_lane(&J, k, &vj);
        pair_terms_of(s, vi, &vj, b->drx[k], b->drz[k], b->rr2[k], &t);
        o->dux[k] = t.dux;
        o->dwz[k] = t.dwz;
        o->rhobar[k] = t.rhobar;
        o->robar[k] = t.robar;
        o->cbar[k] = t.cbar;
        o->dot[k] = t.dot;
        o->visc_dt[k] = t.visc_dt;
        o->pmp[k] = t.pmp;
    }
    if (s->ci->i_tensile == 1)
        for (int k = 0; k < n; k++) {
            struct sph_pair_vals vj;
            pair_vals_lane(&J, k, &vj);
            o->pmp[k] = pair_tensile(s, vi, &vj, o->wab[k], o->pmp[k]);
        }
    if (c.viscos == 1)
        for (int k = 0; k < n; k++)
            o->pi_visc[k] = viscosity_artificial_pi(
                s, o->dot[k], b->rr2[k], o->visc[k], o->cbar[k], o->rhobar[k]);
}

/* a particle's mass and force sums from the state, and back */
static inline void sph_sums_read(const struct sph_state *s, int i,
                                 struct sph_sums *o)
{
    o->pm = s->pm[i];
    o->ax = s->ax[i];
    o->az = s->az[i];
    o->aTE = s->aTE[i];
    o->ar = s->ar[i];
    o->xcor = s->xcor[i];
    o->zcor = s->zcor[i];
}

static inline void sph_sums_write(struct sph_state *s, int i,
                                  const struct sph_sums *o)
{
    s->ax[i] = o->ax;
    s->az[i] = o->az;
    s->aTE[i] = o->aTE;
    s->ar[i] = o->ar;
    s->xcor[i] = o->xcor;
    s->zcor[i] = o->zcor;
}

/* a force visit's hooks around the run of pairs of i (cell_visit.h,
 * sph_run_fn): i's values and sums into acc->pi, and the sums back */
static inline __attribute__((always_inline)) void
pair_run_begin(struct sph_state *s, struct sph_visit_acc *acc, int i)
{
    pair_vals_read(s, i, &acc->pi.v);
    sph_sums_read(s, i, &acc->pi.sum);
}

static inline __attribute__((always_inline)) void
pair_run_end(struct sph_state *s, struct sph_visit_acc *acc, int i)
{
    sph_sums_write(s, i, &acc->pi.sum);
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

/* pressure force of the pair on both particles (17.5 step 9), into the
 * sums si of i and sj of j */
static inline void pair_pressure_sums(const struct sph_pair *q, float pmp,
                                      int kcor, struct sph_sums *si,
                                      struct sph_sums *sj)
{
    si->ax = si->ax - sj->pm * pmp * q->frx;
    si->az = si->az - sj->pm * pmp * q->frz;
    sj->ax = sj->ax + si->pm * pmp * pair_gjx(q, kcor);
    sj->az = sj->az + si->pm * pmp * pair_gjz(q, kcor);
}

/* the same into the state's sums */
static inline void pair_pressure(struct sph_state *s, const struct sph_pair *q,
                                 float pmp, int kcor)
{
    int i = q->i, j = q->j;
    struct sph_sums si = {.pm = s->pm[i], .ax = s->ax[i], .az = s->az[i]};
    struct sph_sums sj = {.pm = s->pm[j], .ax = s->ax[j], .az = s->az[j]};
    pair_pressure_sums(q, pmp, kcor, &si, &sj);
    s->ax[i] = si.ax;
    s->az[i] = si.az;
    s->ax[j] = sj.ax;
    s->az[j] = sj.az;
}

/* thermal energy rates (17.5 step 12), into the sums */
static inline void pair_energy_sums(const struct sph_pair *q, float pmp,
                                    float termi, float termj, int kcor,
                                    struct sph_sums *si, struct sph_sums *sj)
{
    float eni = 0.5f * pmp * (q->frx * q->dux + q->frz * q->dwz);
    float enj =
        0.5f * pmp * (pair_gjx(q, kcor) * q->dux + pair_gjz(q, kcor) * q->dwz);
    si->aTE = si->aTE + sj->pm * (eni + termi);
    sj->aTE = sj->aTE + si->pm * (enj + termj);
}

/* the same into the state's sums */
static inline void pair_energy(struct sph_state *s, const struct sph_pair *q,
                               float pmp, float termi, float termj, int kcor)
{
    int i = q->i, j = q->j;
    struct sph_sums si = {.pm = s->pm[i], .aTE = s->aTE[i]};
    struct sph_sums sj = {.pm = s->pm[j], .aTE = s->aTE[j]};
    pair_energy_sums(q, pmp, termi, termj, kcor, &si, &sj);
    s->aTE[i] = si.aTE;
    s->aTE[j] = sj.aTE;
}

/* density rates (17.5 step 13), into the sums */
static inline void pair_continuity_sums(const struct sph_pair *q, int kcor,
                                        struct sph_sums *si,
                                        struct sph_sums *sj)
{
    float dvgw = q->dux * q->frx + q->dwz * q->frz;
    float dvgwj = q->dux * pair_gjx(q, kcor) + q->dwz * pair_gjz(q, kcor);
    si->ar = si->ar + sj->pm * dvgw;
    sj->ar = sj->ar + si->pm * dvgwj;
}

/* the same into the state's sums */
static inline void pair_continuity(struct sph_state *s,
                                   const struct sph_pair *q, int kcor)
{
    int i = q->i, j = q->j;
    struct sph_sums si = {.pm = s->pm[i], .ar = s->ar[i]};
    struct sph_sums sj = {.pm = s->pm[j], .ar = s->ar[j]};
    pair_continuity_sums(q, kcor, &si, &sj);
    s->ar[i] = si.ar;
    s->ar[j] = sj.ar;
}

/* XSPH sums (17.5 step 14), into the sums */
static inline void pair_xsph_sums(const struct sph_pair *q, struct sph_sums *si,
                                  struct sph_sums *sj)
{
    float fxi = sj->pm * q->wab * q->robar;
    si->xcor = si->xcor - q->dux * fxi;
    si->zcor = si->zcor - q->dwz * fxi;
    float fxj = si->pm * q->wab * q->robar;
    sj->xcor = sj->xcor + q->dux * fxj;
    sj->zcor = sj->zcor + q->dwz * fxj;
}

/* the same into the state's sums */
static inline void pair_xsph(struct sph_state *s, const struct sph_pair *q)
{
    int i = q->i, j = q->j;
    struct sph_sums si = {
        .pm = s->pm[i], .xcor = s->xcor[i], .zcor = s->zcor[i]};
    struct sph_sums sj = {
        .pm = s->pm[j], .xcor = s->xcor[j], .zcor = s->zcor[j]};
    pair_xsph_sums(q, &si, &sj);
    s->xcor[i] = si.xcor;
    s->zcor[i] = si.zcor;
    s->xcor[j] = sj.xcor;
    s->zcor[j] = sj.zcor;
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
