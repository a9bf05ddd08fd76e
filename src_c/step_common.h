/* step_common.h -- the pieces the predictor-corrector and the symplectic
 * step share (spec algorithm.md 17.12 steps 1-5, 17.13): the first force
 * evaluation with dt_p, the start-of-step copies, the fluid and boundary
 * half steps, the half-step positions and velocities, and the first-half
 * moving-objects call. */
#ifndef MSPH_STEP_COMMON_H
#define MSPH_STEP_COMMON_H

#include "dump_keep_rates_2d.h"
#include "eos_update.h"
#include "forces_2d.h"
#include "movingobjects_2d.h"
#include "variable_time_step_2d.h"

/* steps 1-5 of 17.12 with half step dt_2; sets *dt_p */
static inline int step_first_half(struct sph_state *s, float dt_2, float *dt_p)
{
    const struct sph_indat_i *ii = s->ii;
    int nb = ii->nb, np = ii->np;
    int ntf = sph_loop_threads(s, np - nb), ntb = sph_loop_threads(s, nb);
    int nts = sph_loop_threads(s, np - s->ci->nstart + 1);
    int st = forces_2d(s);
    if (st != MSPH_OK)
        return st;
    *dt_p = 0.0f;
    if (ii->ivar_dt == 1) {
        variable_time_step_2d(s);
        *dt_p = s->sr->dtnew;
    }
    if (s->du->ndump > 0)
        dump_keep_rates_2d(s);

#pragma omp parallel for num_threads(nts) if (nts > 1) schedule(static)
    for (int i = s->ci->nstart; i <= np; i++) {
        s->xo[i] = s->xp[i];
        s->zo[i] = s->zp[i];
        s->uo[i] = s->up[i];
        s->wo[i] = s->wp[i];
        s->po[i] = s->p[i];
        s->rhoo[i] = s->rhop[i];
        s->TEo[i] = s->TEp[i];
    }
#pragma omp parallel for num_threads(ntf) if (ntf > 1) schedule(static)
    for (int i = nb + 1; i <= np; i++) {
        s->rhop[i] = s->rhoo[i] + dt_2 * s->rdot[i];
        s->pVol[i] = s->pm[i] / s->rhop[i];
        s->TEp[i] = s->TEo[i] + dt_2 * s->TEdot[i];
        eos_update(s, i);
    }

    struct sph_step_i *si = s->si;
    si->i_DBCstep = 0;
    if (ii->IBC == 2) {
        si->icount_DBC = si->icount_DBC + 1;
        if (si->icount_DBC % ii->ndt_DBCPerform == 0) {
            si->i_DBCstep = 1;
            si->icount_DBC = 0;
            float rho0 = s->ir->rho0;
#pragma omp parallel for num_threads(ntb) if (ntb > 1) schedule(static)
            for (int i = 1; i <= nb; i++) {
                s->rhop[i] = s->rhoo[i] + dt_2 * s->rdot[i];
                if (s->rhop[i] < rho0)
                    s->rhop[i] = rho0;
                s->pVol[i] = s->pm[i] / s->rhop[i];
                s->TEp[i] = s->TEo[i] + dt_2 * s->TEdot[i];
                eos_update(s, i);
            }
        }
    }
#pragma omp parallel for num_threads(ntf) if (ntf > 1) schedule(static)
    for (int i = nb + 1; i <= np; i++) {
        s->xp[i] = s->xo[i] + dt_2 * s->xdot[i];
        s->zp[i] = s->zo[i] + dt_2 * s->zdot[i];
        s->up[i] = s->uo[i] + dt_2 * s->udot[i];
        s->wp[i] = s->wo[i] + dt_2 * s->wdot[i];
    }
    movingobjects_2d(s, 1); /* step 6: floating bodies only */
    return MSPH_OK;
}

#endif /* MSPH_STEP_COMMON_H */
