/* pair_dalrymple_floatingbodies_2d.h -- the interaction of one visited
 * pair with dynamic (Dalrymple) boundaries in a run with floating bodies:
 * pair_dalrymple_2d except the pressure force (17.5 step 9), which a body
 * particle receives times its own mass and a wall or prescribed boundary
 * particle (index <= nbfm) not at all (spec floating-bodies.md 3.2).
 * Called by celij_bc_dalrymple_floatingbodies_2d and
 * self_bc_dalrymple_floatingbodies_2d; legacy_f's twin is
 * pair_Dalrymple_FloatingBodies_2D.f. */
#ifndef MSPH_PAIR_DALRYMPLE_FLOATINGBODIES_2D_H
#define MSPH_PAIR_DALRYMPLE_FLOATINGBODIES_2D_H

#include "pair_prepare.h"
#include "viscosity_2d.h"

/* the pressure force of the pair: fluid per unit mass, body particles
 * times their mass, nothing for index <= nbfm (3.2 step 9); one gradient
 * (no KGC with bodies) */
static inline void pair_pressure_bodies(struct sph_state *s,
                                        const struct sph_pair *q, float pmp)
{
    int i = q->i, j = q->j, nb = s->ii->nb, nbfm = s->ii->nbfm;
    if (i > nb) {
        s->ax[i] = s->ax[i] - s->pm[j] * pmp * q->frx;
        s->az[i] = s->az[i] - s->pm[j] * pmp * q->frz;
    } else if (i > nbfm) {
        s->ax[i] = s->ax[i] - s->pm[j] * pmp * q->frx * s->pm[i];
        s->az[i] = s->az[i] - s->pm[j] * pmp * q->frz * s->pm[i];
    }
    if (j > nb) {
        s->ax[j] = s->ax[j] + s->pm[i] * pmp * q->frx;
        s->az[j] = s->az[j] + s->pm[i] * pmp * q->frz;
    } else if (j > nbfm) {
        s->ax[j] = s->ax[j] + s->pm[i] * pmp * q->frx * s->pm[j];
        s->az[j] = s->az[j] + s->pm[i] * pmp * q->frz * s->pm[j];
    }
}

/* the pair function (sph_pair_fn) in the combination c (sph_combo.h);
 * the kernel correction none or KC (read_bodies_2d refuses KGC with
 * floating bodies: the visits have no KGC copy) */
static inline __attribute__((always_inline)) void
pair_dalrymple_floatingbodies_2d(struct sph_state *s, struct sph_visit_acc *acc,
                                 struct sph_combo c, int i, int j, xz_t drx,
                                 xz_t drz, float rr2)
{
    int kcor = c.kercor;
    struct sph_pair q;
    float pmp = pair_prepare(s, &q, i, j, drx, drz, rr2, c);
    pair_monitor(acc, &q);
    pair_pressure_bodies(s, &q, pmp);
    if (c.viscos == 3)
        pair_gradients(s, &q, kcor);
    float termi, termj;
    q.visc = pair_visc(s, i, j);
    viscosity_2d_of(c.viscos, kcor, s, &q, &termi, &termj);
    pair_energy(s, &q, pmp, termi, termj, kcor);
    pair_continuity(s, &q, kcor);
    pair_xsph(s, &q);
    if (s->si->iSnapshot == 1 && s->ii->i_vort == 1 && i > s->ii->nb &&
        j > s->ii->nb)
        pair_vorticity(s, &q, kcor);
}

#endif /* MSPH_PAIR_DALRYMPLE_FLOATINGBODIES_2D_H */
