/* step_symplectic_2d.c -- half step as in the predictor-corrector, rates
 * at the half state, density rho_o (2 - eps dt)/(2 + eps dt), velocity,
 * position without the XSPH term, and last (variable dt) the second time
 * step with the sound speeds of the final state (spec algorithm.md 9.3,
 * 17.13; twin of legacy_f/step_symplectic_2D.f). */
#include "step_symplectic_2d.h"

#include "step_common.h"

/* the symplectic density update of particle i */
static inline void symplectic_density(struct sph_state *s, int i, float dt)
{
    float eps_s = -s->rdot[i] / s->rhop[i];
    s->rhop[i] = s->rhoo[i] * (2.0f - eps_s * dt) / (2.0f + eps_s * dt);
}

int step_symplectic_2d(struct sph_state *s)
{
    const struct sph_indat_i *ii = s->ii;
    int nb = ii->nb, np = ii->np;
    int ntf = sph_loop_threads(s, np - nb), ntb = sph_loop_threads(s, nb);
    float dt = s->ir->dt, dt_2 = 0.5f * dt;
    s->fr->ht_FB = dt_2; /* the rigid-body half step (floating-bodies.md 6) */
    float dt_p, rho0 = s->ir->rho0;
    int st = step_first_half(s, dt_2, &dt_p);
    if (st != MSPH_OK)
        return st;

    if ((st = forces_2d(s)) != MSPH_OK)
        return st;
#pragma omp parallel for num_threads(ntf) if (ntf > 1) schedule(static)
    for (int i = nb + 1; i <= np; i++) {
        symplectic_density(s, i, dt);
        s->pVol[i] = s->pm[i] / s->rhop[i];
        s->TEp[i] = s->TEp[i] + dt_2 * s->TEdot[i];
        eos_update(s, i);
    }
    if (s->si->i_DBCstep == 1) {
#pragma omp parallel for num_threads(ntb) if (ntb > 1) schedule(static)
        for (int i = 1; i <= nb; i++) {
            symplectic_density(s, i, dt);
            if (s->rhop[i] < rho0)
                s->rhop[i] = rho0;
            s->pVol[i] = s->pm[i] / s->rhop[i];
            s->TEp[i] = s->TEp[i] + dt_2 * s->TEdot[i];
            eos_update(s, i);
        }
    }
#pragma omp parallel for num_threads(ntf) if (ntf > 1) schedule(static)
    for (int i = nb + 1; i <= np; i++) {
        s->up[i] = s->uo[i] + dt * s->udot[i];
        s->wp[i] = s->wo[i] + dt * s->wdot[i];
        s->xp[i] = s->xo[i] + dt_2 * (s->uo[i] + s->up[i]);
        s->zp[i] = s->zo[i] + dt_2 * (s->wo[i] + s->wp[i]);
    }
    movingobjects_2d(s, 2); /* the gate with the old dt */
    if (ii->ivar_dt == 1) {
        variable_time_step_2d(s);
        float dt_c = s->sr->dtnew;
        s->ir->dt = dt_p < dt_c ? dt_p : dt_c;
    }
    return MSPH_OK;
}
