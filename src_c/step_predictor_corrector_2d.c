/* step_predictor_corrector_2d.c -- explicit mid-point rule kept in the
 * legacy form 2 (y + dt/2 f) - y, with the density update of the dynamic
 * boundary particles every ndt_DBCPerform steps, clipped at rho0; with a
 * variable dt, dt leaves as the size of the next step (spec algorithm.md
 * 7.1, 9.1, 17.12; twin of legacy_f/step_predictor_corrector_2D.f). */
#include "step_predictor_corrector_2d.h"

#include "step_common.h"

int step_predictor_corrector_2d(struct sph_state *s)
{
    const struct sph_indat_i *ii = s->ii;
    int nb = ii->nb, np = ii->np;
    int ntf = sph_loop_threads(s, np - nb), ntb = sph_loop_threads(s, nb);
    float dt_2 = 0.5f * s->ir->dt;
    s->fr->ht_FB = dt_2; /* the rigid-body half step (floating-bodies.md 6) */
    float dt_p, rho0 = s->ir->rho0;
    int st = step_first_half(s, dt_2, &dt_p);
    if (st != MSPH_OK)
        return st;

    /* corrector: rates at the half-step state */
    if ((st = forces_2d(s)) != MSPH_OK)
        return st;
    if (ii->ivar_dt == 1) {
        variable_time_step_2d(s);
        float dt_c = s->sr->dtnew;
        s->ir->dt = dt_p < dt_c ? dt_p : dt_c;
    }

    /* the loops below in one parallel region without waits: each loop's
     * particles are its own, and loops over the same range with the
     * static schedule give every thread the same particles (OpenMP), so
     * a thread reads only what it wrote itself */
    int dbc = s->si->i_DBCstep == 1;
    int nt = ntf > ntb ? ntf : ntb;
#pragma omp parallel num_threads(nt) if (nt > 1)
    {
#pragma omp for schedule(static) nowait
        for (int i = nb + 1; i <= np; i++) {
            s->rhop[i] = s->rhoo[i] + dt_2 * s->rdot[i];
            s->TEp[i] = s->TEo[i] + dt_2 * s->TEdot[i];
        }
        if (dbc) {
#pragma omp for schedule(static) nowait
            for (int i = 1; i <= nb; i++) {
                s->rhop[i] = s->rhoo[i] + dt_2 * s->rdot[i];
                if (s->rhop[i] < rho0)
                    s->rhop[i] = rho0;
                s->TEp[i] = s->TEo[i] + dt_2 * s->TEdot[i];
            }
        }
#pragma omp for schedule(static) nowait
        for (int i = nb + 1; i <= np; i++) {
            s->xp[i] = s->xo[i] + dt_2 * s->xdot[i];
            s->zp[i] = s->zo[i] + dt_2 * s->zdot[i];
            s->up[i] = s->uo[i] + dt_2 * s->udot[i];
            s->wp[i] = s->wo[i] + dt_2 * s->wdot[i];
        }
#pragma omp for schedule(static) nowait
        for (int i = nb + 1; i <= np; i++) {
            s->rhop[i] = 2.0f * s->rhop[i] - s->rhoo[i];
            s->pVol[i] = s->pm[i] / s->rhop[i];
            s->TEp[i] = 2.0f * s->TEp[i] - s->TEo[i];
            eos_update(s, i);
        }
        if (dbc) {
#pragma omp for schedule(static) nowait
            for (int i = 1; i <= nb; i++) {
                s->rhop[i] = 2.0f * s->rhop[i] - s->rhoo[i];
                if (s->rhop[i] < rho0)
                    s->rhop[i] = rho0;
                s->pVol[i] = s->pm[i] / s->rhop[i];
                s->TEp[i] = 2.0f * s->TEp[i] - s->TEo[i];
                eos_update(s, i);
            }
        }
#pragma omp for schedule(static) nowait
        for (int i = nb + 1; i <= np; i++) {
            s->xp[i] = 2.0f * s->xp[i] - s->xo[i];
            s->zp[i] = 2.0f * s->zp[i] - s->zo[i];
            s->up[i] = 2.0f * s->up[i] - s->uo[i];
            s->wp[i] = 2.0f * s->wp[i] - s->wo[i];
        }
    }
    movingobjects_2d(s, 2);
    return MSPH_OK;
}
