/* pair_monaghan_floatingbodies_riemannconservative_2d.h -- the interaction
 * of one visited pair of the conservative Riemann formulation with
 * Monaghan boundaries in a run with floating bodies (spec
 * floating-bodies.md 3.4): fluid pairs as pair_monaghan_riemannconservative_2d;
 * a fluid-boundary pair gives the fluid the body-aware wall force B
 * (floating-bodies.md 4) times its density and a body particle the
 * reaction times the fluid particle's integrated mass M; boundary pairs
 * with a body particle the contact force of pair_fb_contact.  Used by
 * celij_/self_bc_monaghan_floatingbodies_riemannconservative_2d; twin of
 * legacy_f/pair_Monaghan_FloatingBodies_RiemannConservative_2D.f. */
#ifndef MSPH_PAIR_MONAGHAN_FLOATINGBODIES_RIEMANNCONSERVATIVE_2D_H
#define MSPH_PAIR_MONAGHAN_FLOATINGBODIES_RIEMANNCONSERVATIVE_2D_H

#include "pair_monaghan_floatingbodies_2d.h"
#include "pair_monaghan_riemannconservative_2d.h"

/* fluid f, boundary b; sgn = 1 when f is i of the pair, -1 when it is j */
static inline void pair_fb_riemann_c_wall(struct sph_state *s,
                                          const struct sph_pair *q, int f,
                                          int b, float sgn)
{
    float fx, fz;
    if (sgn > 0.0f)
        monaghanbc_floatingbodies_2d(s, f, b, q->drx, q->drz, q->dux, q->dwz,
                                     &fx, &fz);
    else
        monaghanbc_floatingbodies_2d(s, f, b, -q->drx, -q->drz, -q->dux,
                                     -q->dwz, &fx, &fz);
    s->ax[f] = s->ax[f] + fx * s->rhop[f];
    s->az[f] = s->az[f] + fz * s->rhop[f];
    if (b > s->ii->nbfm) {
        s->ax[b] = s->ax[b] - fx * s->rhoVol[f];
        s->az[b] = s->az[b] - fz * s->rhoVol[f];
    }
}

static inline __attribute__((always_inline)) void
pair_monaghan_floatingbodies_riemannconservative_2d(struct sph_state *s,
                                                    struct sph_visit_acc *acc,
                                                    struct sph_combo c, int i,
                                                    int j, xz_t drx, xz_t drz,
                                                    float rr2)
{
    int nb = s->ii->nb;
    struct sph_pair q;
    (void)pair_prepare(s, &q, i, j, drx, drz, rr2, c);
    pair_monitor(acc, &q);
    if (i > nb && j > nb)
        riemann_c_fluid(s, acc, &q, c);
    else if (i > nb)
        pair_fb_riemann_c_wall(s, &q, i, j, 1.0f);
    else if (j > nb)
        pair_fb_riemann_c_wall(s, &q, j, i, -1.0f);
    else
        pair_fb_contact(s, &q);
}

#endif /* MSPH_PAIR_MONAGHAN_FLOATINGBODIES_RIEMANNCONSERVATIVE_2D_H */
