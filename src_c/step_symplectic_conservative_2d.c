/* step_symplectic_conservative_2d.c -- half step as in the conservative
 * predictor-corrector, rates at the half state, V and M by the symplectic
 * quotients, momenta, velocity, position without the XSPH term, V E, and
 * last (variable dt) the second time step (spec riemann-and-corrections.md
 * 7.8; twin of legacy_f/step_symplectic_Conservative_2D.f). */
#include "step_symplectic_conservative_2d.h"

#include "step_conservative_common.h"

int step_symplectic_conservative_2d(struct sph_state *s)
{
    const struct sph_indat_i *ii = s->ii;
    int nb = ii->nb, np = ii->np, nstart = s->ci->nstart;
    float dt = s->ir->dt, dt_2 = 0.5f * dt;
    s->fr->ht_FB = dt_2;
    float dt_p;
    int st = step_conservative_first_half(s, dt_2, &dt_p);
    if (st != MSPH_OK)
        return st;

    if ((st = forces_2d(s)) != MSPH_OK)
        return st;
    for (int i = nstart; i <= np; i++) {
        float eps = s->Voldot[i] / s->pVol[i];
        s->pVol[i] = (s->pVolo[i] * (2.0f + (eps * dt))) / (2.0f - (eps * dt));
        float m2 = 2.0f * s->rhoVol[i];
        s->rhoVol[i] =
            (s->rhoVolo[i] * (m2 + (s->rdot[i] * dt))) / (m2 - (s->rdot[i] * dt));
        s->rhop[i] = s->rhoVol[i] / s->pVol[i];
    }
    for (int i = nb + 1; i <= np; i++) {
        s->pMomx[i] = s->pMomxo[i] + dt * s->udot[i];
        s->pMomz[i] = s->pMomzo[i] + dt * s->wdot[i];
        s->up[i] = s->pMomx[i] / s->rhoVol[i];
        s->wp[i] = s->pMomz[i] / s->rhoVol[i];
        s->xp[i] = s->xo[i] + dt_2 * (s->uo[i] + s->up[i]);
        s->zp[i] = s->zo[i] + dt_2 * (s->wo[i] + s->wp[i]);
    }
    for (int i = nstart; i <= np; i++) {
        s->EtotVol[i] = s->EtotVol[i] + dt_2 * s->TEdot[i];
        riemann_state_conservative_2d(s, i);
    }
    movingobjects_2d(s, 2); /* the gate with the old dt */
    if (ii->ivar_dt == 1) {
        variable_time_step_conservative_2d(s);
        float dt_c = s->sr->dtnew;
        s->ir->dt = dt_p < dt_c ? dt_p : dt_c;
    }
    return MSPH_OK;
}
