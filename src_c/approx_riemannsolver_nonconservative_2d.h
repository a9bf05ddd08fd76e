/* approx_riemannsolver_nonconservative_2d.h -- the interface state of a
 * fluid-fluid pair of the non-conservative (Parshikov) formulation: the
 * left/right states u, w, rho, e of particles i and j, first order or
 * MUSCL-reconstructed at the mid-point with the previous evaluation's
 * gradient sums (spec riemann-and-corrections.md 5.1, 6.2), then the
 * shared solver (4, riemann_star_2d.h).  Twin of
 * legacy_f/approx_RiemannSolver_NonConservative_2D.f. */
#ifndef MSPH_APPROX_RIEMANNSOLVER_NONCONSERVATIVE_2D_H
#define MSPH_APPROX_RIEMANNSOLVER_NONCONSERVATIVE_2D_H

#include "muscl_2d.h"
#include "riemann_star_2d.h"
#include "sph_state.h"

static inline struct riemann_eos riemann_eos_of(const struct sph_state *s)
{
    struct riemann_eos k = {s->ir->rho0, s->cr->cs0, s->ir->B,
                            s->ci->i_gamma};
    return k;
}

/* returns the riemann_star_2d status (1: no HLLC branch applies) */
static inline int
approx_riemannsolver_nonconservative_2d(const struct sph_state *s, int i,
                                        int j, xz_t drx, xz_t drz, float rr2,
                                        struct riemann_state *o)
{
    struct riemann_side l = {s->up[i], s->wp[i], s->rhop[i]};
    struct riemann_side r = {s->up[j], s->wp[j], s->rhop[j]};
    float el = s->TEp[i], er = s->TEp[j];
    if (s->ii->iTVD == 1) {
        xz_t dix, diz, djx, djz;
        float li, lj;
        muscl_offsets(s, i, j, &dix, &diz, &djx, &djz);
        muscl_limit(s, s->dudx_o, s->dudz_o, s->up, i, j, dix, diz, djx, djz,
                    &li, &lj);
        l.u = s->up[i] + li;
        r.u = s->up[j] - lj;
        muscl_limit(s, s->dwdx_o, s->dwdz_o, s->wp, i, j, dix, diz, djx, djz,
                    &li, &lj);
        l.w = s->wp[i] + li;
        r.w = s->wp[j] - lj;
        muscl_limit(s, s->dTEdx_o, s->dTEdz_o, s->TEp, i, j, dix, diz, djx,
                    djz, &li, &lj);
        el = s->TEp[i] + li;
        er = s->TEp[j] - lj;
        muscl_limit(s, s->drhodx_o, s->drhodz_o, s->rhop, i, j, dix, diz, djx,
                    djz, &li, &lj);
        l.rho = s->rhop[i] + li;
        r.rho = s->rhop[j] - lj;
    }
    float cth, sth;
    riemann_frame(drx, drz, rr2, &cth, &sth);
    struct riemann_eos k = riemann_eos_of(s);
    return riemann_star_2d(&k, cth, sth, l, r, el, er, 1, o);
}

#endif /* MSPH_APPROX_RIEMANNSOLVER_NONCONSERVATIVE_2D_H */
