/* riemann_star_2d.h -- the approximate Riemann solver shared by both
 * formulations: pair frame, rotation, Tait star state, wave speeds, HLLC
 * sampling at x/t = u_0R and the rotation back (spec
 * riemann-and-corrections.md 4.1-4.7).  Pure functions of the left/right
 * states; the callers (approx_riemannsolver_*_2d.h) build the states.
 * Twin of legacy_f/riemann_star_2D.f (which starts after the rotation:
 * here riemann_star_2d rotates too). */
#ifndef MSPH_RIEMANN_STAR_2D_H
#define MSPH_RIEMANN_STAR_2D_H

#include <math.h>

#include "fortran_math.h"
#include "xz_kind.h"

/* the EoS constants the solver needs (Tait, algorithm.md 17.3) */
struct riemann_eos {
    float rho0, c0, B;
    int gamma;
};

/* one side before the rotation: velocity, density and the energy state
 * (total energy density E, formed by the caller, 6.2 / 7.3) */
struct riemann_side {
    float u, w, rho;
};

/* the interface state in the global frame and the frame velocity */
struct riemann_state {
    float u, w, rho, p, E;
    float u0, w0;
};

static inline void riemann_eos_tait(const struct riemann_eos *k, float rho,
                                    float *p, float *c)
{
    float x = rho / k->rho0;
    *p = k->B * (fort_powi(x, k->gamma) - 1.0f);
    *c = k->c0 * ((x * x) * x);
}

/* pair frame (4.1): cos, sin of the unit vector from i to j */
static inline void riemann_frame(xz_t drx, xz_t drz, float rr2, float *cth,
                                 float *sth)
{
    float rinv = 1.0f / sqrtf(rr2);
    *sth = (float)(-(drz * rinv));
    *cth = (float)(-(drx * rinv));
}

/* the wave-speed factor q of one side (4.5) */
static inline float riemann_shock_factor(float pstar, float rhostar, float p,
                                         float rho, float c)
{
    if (pstar > p) {
        float d = rho - rhostar;
        if (d > 0.0f)
            return sqrtf(((rhostar / rho) * (pstar - p)) / d) / c;
    }
    return 1.0f;
}

/* the HLLC star state of one side (4.6 items 2, 3): Q, u~, w~, E */
static inline void riemann_star_side(float S, float Sstar, float u, float w,
                                     float rho, float p, float E, float *rq,
                                     float *uq, float *wq, float *Eq)
{
    float q = rho * ((S - u) / (S - Sstar));
    float mu = Sstar * q;
    float mw = w * q;
    *Eq = q * ((E / rho) + ((Sstar - u) * (Sstar + (p / (rho * (S - u))))));
    *rq = q;
    *uq = mu / q;
    *wq = mw / q;
}

/* the solver (4.3-4.7).  l, r: the ij and ji states (global frame);
 * eint_l, eint_r: the thermal energies when internal != 0 (E_L, E_R formed
 * after the rotation, 6.2), else the total energy densities E_L, E_R
 * themselves (7.3).  Returns 0, or 1 when no branch of 4.6 applies (only
 * with NaN: the legacy stops, 4.6 item 5; the state is then NaN). */
static inline int riemann_star_2d(const struct riemann_eos *k, float cth,
                                  float sth, struct riemann_side l,
                                  struct riemann_side r, float en_l,
                                  float en_r, int internal,
                                  struct riemann_state *o)
{
    float uL = (l.u * cth) + (l.w * sth);
    float wL = (-(l.u * sth)) + (l.w * cth);
    float uR = (r.u * cth) + (r.w * sth);
    float wR = (-(r.u * sth)) + (r.w * cth);
    float rL = l.rho, rR = r.rho;
    float EL, ER;
    if (internal) {
        EL = rL * (en_l + 0.5f * ((uL * uL) + (wL * wL)));
        ER = rR * (en_r + 0.5f * ((uR * uR) + (wR * wR)));
    } else {
        EL = en_l;
        ER = en_r;
    }
    o->u0 = 0.5f * (l.u + r.u);
    o->w0 = 0.5f * (l.w + r.w);
    float u0R = (o->u0 * cth) + (o->w0 * sth);

    float pL, cL, pR, cR;
    riemann_eos_tait(k, rL, &pL, &cL);
    riemann_eos_tait(k, rR, &pR, &cR);
    float gm1 = (float)(k->gamma - 1);
    float ustar = (0.5f * (uL + uR)) + ((cL - cR) / gm1);
    float cstar = (0.5f * (cL + cR)) + ((0.25f * gm1) * (uL - uR));
    float sr = powf(cstar / k->c0, 1.0f / 3.0f);
    float rstar = sr * k->rho0;
    float pstar = k->B * (fort_powi(sr, k->gamma) - 1.0f);

    float SL = uL - (cL * riemann_shock_factor(pstar, rstar, pL, rL, cL));
    float SR = uR + (cR * riemann_shock_factor(pstar, rstar, pR, rR, cR));
    float Ss = ustar;

    float rho, ut, wt, E;
    int status = 0;
    if (SL > u0R) {
        rho = rL, ut = uL, wt = wL, E = EL;
    } else if (Ss >= u0R) {
        riemann_star_side(SL, Ss, uL, wL, rL, pL, EL, &rho, &ut, &wt, &E);
    } else if (SR >= u0R) {
        riemann_star_side(SR, Ss, uR, wR, rR, pR, ER, &rho, &ut, &wt, &E);
    } else if (SR < u0R) {
        rho = rR, ut = uR, wt = wR, E = ER;
    } else {
        rho = ut = wt = E = NAN;
        status = 1;
    }
    o->rho = rho;
    o->u = (ut * cth) - (wt * sth);
    o->w = (ut * sth) + (wt * cth);
    o->E = E;
    float c_unused;
    riemann_eos_tait(k, rho, &o->p, &c_unused);
    return status;
}

#endif /* MSPH_RIEMANN_STAR_2D_H */
