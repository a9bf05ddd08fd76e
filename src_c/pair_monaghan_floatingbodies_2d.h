/* pair_monaghan_floatingbodies_2d.h -- the interaction of one visited pair
 * with repulsive (Monaghan) boundaries in a run with floating bodies (spec
 * floating-bodies.md 3.3): fluid pairs as pair_monaghan_2d with the legacy
 * slips (XSPH of j with m_j in a neighbour visit, energy of i with T_j in a
 * same-cell visit); fluid-boundary pairs with the body-aware wall force B
 * (floating-bodies.md 4) and wall friction, a body particle receiving the
 * reactions times the fluid particle's mass; boundary pairs with a body
 * particle the contact force B times the partner's mass.  iself = 1 in a
 * same-cell visit, 0 in a neighbour-cell visit.  Called by
 * celij_bc_monaghan_floatingbodies_2d and
 * self_bc_monaghan_floatingbodies_2d; legacy_f's twin is
 * pair_Monaghan_FloatingBodies_2D.f. */
#ifndef MSPH_PAIR_MONAGHAN_FLOATINGBODIES_2D_H
#define MSPH_PAIR_MONAGHAN_FLOATINGBODIES_2D_H

#include "monaghanbc_floatingbodies_2d.h"
#include "pair_monaghan_2d.h"
#include "pair_prepare.h"
#include "viscosity_2d.h"

/* a fluid pair (3.3, both fluid); one gradient for i and j (no KGC with
 * bodies, SPH_KERCOR_NONE for the helpers); the viscosity of c */
static inline __attribute__((always_inline)) void
pair_fb_fluid(struct sph_state *s, struct sph_pair *q, float pmp, int iself,
              struct sph_combo c)
{
    int i = q->i, j = q->j;
    pair_pressure(s, q, pmp, SPH_KERCOR_NONE);
    if (c.viscos == 3)
        pair_gradients(s, q, SPH_KERCOR_NONE);
    float termi, termj;
    q->visc = pair_visc(s, i, j);
    viscosity_2d_of(c.viscos, c.kercor, s, q, &termi, &termj);
    pair_continuity(s, q, SPH_KERCOR_NONE);
    if (iself) {
        float en = 0.5f * pmp * (q->frx * q->dux + q->frz * q->dwz);
        s->aTE[i] = s->aTE[i] + s->pm[j] * (en + termj);
        s->aTE[j] = s->aTE[j] + s->pm[i] * (en + termj);
        pair_xsph(s, q);
    } else {
        pair_energy(s, q, pmp, termi, termj, SPH_KERCOR_NONE);
        float fxi = s->pm[j] * q->wab * q->robar;
        s->xcor[i] = s->xcor[i] - q->dux * fxi;
        s->zcor[i] = s->zcor[i] - q->dwz * fxi;
        float fxj = s->pm[j] * q->wab * q->robar;
        s->xcor[j] = s->xcor[j] + q->dux * fxj;
        s->zcor[j] = s->zcor[j] + q->dwz * fxj;
    }
    if (s->si->iSnapshot == 1 && s->ii->i_vort == 1)
        pair_vorticity(s, q, SPH_KERCOR_NONE);
}

/* fluid f with boundary particle b; sgn = 1 when f is i of the pair, -1
 * when it is j (the separation and velocity difference are i - j); vb is
 * the volume of the body particle's wall-friction reaction */
static inline __attribute__((always_inline)) void
pair_fb_wall(struct sph_state *s, const struct sph_pair *q, int f, int b,
             float sgn, float vb)
{
    float fxbp, fzbp;
    if (sgn > 0.0f)
        monaghanbc_floatingbodies_2d(s, f, b, q->drx, q->drz, q->dux, q->dwz,
                                     &fxbp, &fzbp);
    else
        monaghanbc_floatingbodies_2d(s, f, b, -q->drx, -q->drz, -q->dux,
                                     -q->dwz, &fxbp, &fzbp);
    s->ax[f] = s->ax[f] + fxbp;
    s->az[f] = s->az[f] + fzbp;
    float tau_w = pair_wall_friction(s, q, f, q->frx, q->frz);
    if (sgn > 0.0f) {
        s->ax[f] = s->ax[f] + tau_w * q->dux;
        s->az[f] = s->az[f] + tau_w * q->dwz;
    } else {
        s->ax[f] = s->ax[f] - tau_w * q->dux;
        s->az[f] = s->az[f] - tau_w * q->dwz;
    }
    if (b <= s->ii->nbfm)
        return;
    float mf = s->pm[f];
    s->ax[b] = s->ax[b] - fxbp * mf;
    s->az[b] = s->az[b] - fzbp * mf;
    float tau_b =
        (float)(vb * s->ir->visc_wall *
                ((q->drx * q->frx + q->drz * q->frz) / (q->rr2 + s->cr->eta2)));
    if (sgn > 0.0f) {
        s->ax[b] = s->ax[b] - tau_b * q->dux * mf;
        s->az[b] = s->az[b] - tau_b * q->dwz * mf;
    } else {
        s->ax[b] = s->ax[b] + tau_b * q->dux * mf;
        s->az[b] = s->az[b] + tau_b * q->dwz * mf;
    }
}

/* two boundary particles (3.3, contact) */
static inline void pair_fb_contact(struct sph_state *s,
                                   const struct sph_pair *q)
{
    int i = q->i, j = q->j, nbfm = s->ii->nbfm;
    float fxbp, fzbp;
    if (i > nbfm && j > nbfm) {
        if (s->fi->num_FB > 1 && s->ibody[i] != s->ibody[j]) {
            monaghanbc_floatingbodies_2d(s, i, j, q->drx, q->drz, q->dux,
                                         q->dwz, &fxbp, &fzbp);
            s->ax[i] = s->ax[i] + fxbp * s->pm[j];
            s->az[i] = s->az[i] + fzbp * s->pm[j];
            s->ax[j] = s->ax[j] - fxbp * s->pm[j];
            s->az[j] = s->az[j] - fzbp * s->pm[j];
        }
    } else if (i > nbfm) {
        monaghanbc_floatingbodies_2d(s, i, j, q->drx, q->drz, q->dux, q->dwz,
                                     &fxbp, &fzbp);
        s->ax[i] = s->ax[i] + fxbp * s->pm[j];
        s->az[i] = s->az[i] + fzbp * s->pm[j];
    } else if (j > nbfm) {
        monaghanbc_floatingbodies_2d(s, j, i, -q->drx, -q->drz, -q->dux,
                                     -q->dwz, &fxbp, &fzbp);
        s->ax[j] = s->ax[j] + fxbp * s->pm[i];
        s->az[j] = s->az[j] + fzbp * s->pm[i];
    }
}

/* the pair in the combination c (sph_combo.h); the kernel correction none
 * or KC (read_bodies_2d refuses KGC with floating bodies, so G_j = G_i = F
 * here: the visits have no KGC copy) */
static inline __attribute__((always_inline)) void
pair_monaghan_floatingbodies_2d(struct sph_state *s, struct sph_visit_acc *acc,
                                int i, int j, xz_t drx, xz_t drz, float rr2,
                                int iself, struct sph_combo c)
{
    struct sph_pair q;
    int nb = s->ii->nb;
    float pmp = pair_prepare(s, &q, i, j, drx, drz, rr2, c);
    pair_monitor(acc, &q);
    if (i > nb && j > nb)
        pair_fb_fluid(s, &q, pmp, iself, c);
    else if (i > nb)
        pair_fb_wall(s, &q, i, j, 1.0f, iself ? s->pVol[j] : s->pVol[i]);
    else if (j > nb)
        pair_fb_wall(s, &q, j, i, -1.0f, s->pVol[i]);
    else
        pair_fb_contact(s, &q);
}

/* the two visits' pair functions (sph_pair_fn) */
static inline __attribute__((always_inline)) void
pair_monaghan_floatingbodies_celij_2d(struct sph_state *s,
                                      struct sph_visit_acc *acc,
                                      struct sph_combo c, int i, int j,
                                      xz_t drx, xz_t drz, float rr2)
{
    pair_monaghan_floatingbodies_2d(s, acc, i, j, drx, drz, rr2, 0, c);
}

static inline __attribute__((always_inline)) void
pair_monaghan_floatingbodies_self_2d(struct sph_state *s,
                                     struct sph_visit_acc *acc,
                                     struct sph_combo c, int i, int j, xz_t drx,
                                     xz_t drz, float rr2)
{
    pair_monaghan_floatingbodies_2d(s, acc, i, j, drx, drz, rr2, 1, c);
}

#endif /* MSPH_PAIR_MONAGHAN_FLOATINGBODIES_2D_H */
