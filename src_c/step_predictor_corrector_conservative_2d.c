/* step_predictor_corrector_conservative_2d.c -- the mid-point rule of the
 * conservative Riemann formulation in the legacy form 2 (y + dt/2 f) - y
 * on V, M, x, P and V E, the state recomputed from them; no DBC counter
 * and no rho0 clip (spec riemann-and-corrections.md 7.7; twin of
 * legacy_f/step_predictor_corrector_Conservative_2D.f). */
#include "step_predictor_corrector_conservative_2d.h"

#include "step_conservative_common.h"

int step_predictor_corrector_conservative_2d(struct sph_state *s)
{
    const struct sph_indat_i *ii = s->ii;
    int nb = ii->nb, np = ii->np, nstart = s->ci->nstart;
    float dt_2 = 0.5f * s->ir->dt;
    s->fr->ht_FB = dt_2;
    float dt_p;
    int st = step_conservative_first_half(s, dt_2, &dt_p);
    if (st != MSPH_OK)
        return st;

    if ((st = forces_2d(s)) != MSPH_OK)
        return st;
    if (ii->ivar_dt == 1) {
        variable_time_step_conservative_2d(s);
        float dt_c = s->sr->dtnew;
        s->ir->dt = dt_p < dt_c ? dt_p : dt_c;
    }
    for (int i = nstart; i <= np; i++) {
        s->pVol[i] = s->pVolo[i] + dt_2 * s->Voldot[i];
        s->rhoVol[i] = s->rhoVolo[i] + dt_2 * s->rdot[i];
        s->EtotVol[i] = s->EtotVolo[i] + dt_2 * s->TEdot[i];
    }
    for (int i = nb + 1; i <= np; i++) {
        s->xp[i] = s->xo[i] + dt_2 * s->xdot[i];
        s->zp[i] = s->zo[i] + dt_2 * s->zdot[i];
        s->pMomx[i] = s->pMomxo[i] + dt_2 * s->udot[i];
        s->pMomz[i] = s->pMomzo[i] + dt_2 * s->wdot[i];
    }
    for (int i = nstart; i <= np; i++) {
        s->pVol[i] = 2.0f * s->pVol[i] - s->pVolo[i];
        s->rhoVol[i] = 2.0f * s->rhoVol[i] - s->rhoVolo[i];
        s->rhop[i] = s->rhoVol[i] / s->pVol[i];
    }
    for (int i = nb + 1; i <= np; i++) {
        s->xp[i] = 2.0f * s->xp[i] - s->xo[i];
        s->zp[i] = 2.0f * s->zp[i] - s->zo[i];
        s->pMomx[i] = 2.0f * s->pMomx[i] - s->pMomxo[i];
        s->pMomz[i] = 2.0f * s->pMomz[i] - s->pMomzo[i];
        s->up[i] = s->pMomx[i] / s->rhoVol[i];
        s->wp[i] = s->pMomz[i] / s->rhoVol[i];
    }
    for (int i = nstart; i <= np; i++) {
        s->EtotVol[i] = 2.0f * s->EtotVol[i] - s->EtotVolo[i];
        riemann_state_conservative_2d(s, i);
    }
    movingobjects_2d(s, 2);
    return MSPH_OK;
}
