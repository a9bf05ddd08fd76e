/* step_conservative_common.h -- what the conservative predictor-corrector
 * and symplectic steps share (spec riemann-and-corrections.md 7.7 steps
 * 1-6, 7.8 steps 1-7): the first force evaluation with dt_p, the
 * start-of-step copies, the half step of V, M, x, P, V E and the state
 * recomputed from them, the first-half moving-objects call. */
#ifndef MSPH_STEP_CONSERVATIVE_COMMON_H
#define MSPH_STEP_CONSERVATIVE_COMMON_H

#include "dump_keep_rates_2d.h"
#include "forces_2d.h"
#include "movingobjects_2d.h"
#include "riemann_save_conservative_2d.h"
#include "riemann_state_conservative_2d.h"
#include "variable_time_step_conservative_2d.h"

static inline int step_conservative_first_half(struct sph_state *s,
                                               float dt_2, float *dt_p)
{
    const struct sph_indat_i *ii = s->ii;
    int nb = ii->nb, np = ii->np, nstart = s->ci->nstart;
    int st = forces_2d(s);
    if (st != MSPH_OK)
        return st;
    *dt_p = 0.0f;
    if (ii->ivar_dt == 1) {
        variable_time_step_conservative_2d(s);
        *dt_p = s->sr->dtnew;
    }
    if (s->du->ndump > 0)
        dump_keep_rates_2d(s);
    for (int i = nstart; i <= np; i++)
        riemann_save_conservative_2d(s, i);
    for (int i = nstart; i <= np; i++) {
        s->pVol[i] = s->pVolo[i] + dt_2 * s->Voldot[i];
        s->rhoVol[i] = s->rhoVolo[i] + dt_2 * s->rdot[i];
        s->rhop[i] = s->rhoVol[i] / s->pVol[i];
    }
    for (int i = nb + 1; i <= np; i++) {
        s->xp[i] = s->xo[i] + dt_2 * s->xdot[i];
        s->zp[i] = s->zo[i] + dt_2 * s->zdot[i];
        s->pMomx[i] = s->pMomxo[i] + dt_2 * s->udot[i];
        s->pMomz[i] = s->pMomzo[i] + dt_2 * s->wdot[i];
        s->up[i] = s->pMomx[i] / s->rhoVol[i];
        s->wp[i] = s->pMomz[i] / s->rhoVol[i];
    }
    for (int i = nstart; i <= np; i++) {
        s->EtotVol[i] = s->EtotVolo[i] + dt_2 * s->TEdot[i];
        riemann_state_conservative_2d(s, i);
    }
    movingobjects_2d(s, 1);
    return MSPH_OK;
}

#endif /* MSPH_STEP_CONSERVATIVE_COMMON_H */
