/* step_verlet_2d.c -- leapfrog over two steps with an Euler "mixing" step
 * every ndt_VerletPerform steps; with a variable dt this step already uses
 * the new dt; boundary densities (dynamic boundaries) every step,
 * unclipped (spec algorithm.md 9.2, 17.13; twin of
 * legacy_f/step_verlet_2D.f). */
#include "step_verlet_2d.h"

#include "dump_keep_rates_2d.h"
#include "eos_update.h"
#include "forces_2d.h"
#include "movingobjects_2d.h"
#include "variable_time_step_2d.h"

int step_verlet_2d(struct sph_state *s)
{
    const struct sph_indat_i *ii = s->ii;
    int nb = ii->nb, np = ii->np, nstart = s->ci->nstart;
    int ntf = sph_loop_threads(s, np - nb), nts = sph_loop_threads(s, np - nstart + 1);
    int st = forces_2d(s);
    if (st != MSPH_OK)
        return st;
    if (ii->ivar_dt == 1) {
        variable_time_step_2d(s);
        s->ir->dt = s->sr->dtnew;
    }
    if (s->du->ndump > 0)
        dump_keep_rates_2d(s);
    float dt = s->ir->dt;
    float dt_sq2 = 0.5f * dt * dt;
    float twodt = 2.0f * dt;

#pragma omp parallel for num_threads(nts) if (nts > 1) schedule(static)
    for (int i = nstart; i <= np; i++) {
        s->um1[i] = s->uo[i];
        s->wm1[i] = s->wo[i];
        s->xo[i] = s->xp[i];
        s->zo[i] = s->zp[i];
        s->uo[i] = s->up[i];
        s->wo[i] = s->wp[i];
        s->rhom1[i] = s->rhoo[i];
        s->rhoo[i] = s->rhop[i];
        s->TEm1[i] = s->TEo[i];
        s->TEo[i] = s->TEp[i];
    }
    struct sph_step_i *si = s->si;
    si->icount_Verlet = si->icount_Verlet + 1;
    int mixing = 0;
    if (si->icount_Verlet % ii->ndt_VerletPerform == 0) {
        mixing = 1;
        si->icount_Verlet = 0;
    }
#pragma omp parallel for num_threads(ntf) if (ntf > 1) schedule(static)
    for (int i = nb + 1; i <= np; i++) {
        s->xp[i] = s->xo[i] + s->xdot[i] * dt + s->udot[i] * dt_sq2;
        s->zp[i] = s->zo[i] + s->zdot[i] * dt + s->wdot[i] * dt_sq2;
        if (!mixing) {
            s->up[i] = s->um1[i] + twodt * s->udot[i];
            s->wp[i] = s->wm1[i] + twodt * s->wdot[i];
        } else {
            s->up[i] = s->uo[i] + s->udot[i] * dt;
            s->wp[i] = s->wo[i] + s->wdot[i] * dt;
        }
    }
#pragma omp parallel for num_threads(nts) if (nts > 1) schedule(static)
    for (int i = nstart; i <= np; i++) {
        if (!mixing) {
            s->rhop[i] = s->rhom1[i] + twodt * s->rdot[i];
            s->pVol[i] = s->pm[i] / s->rhop[i];
            s->TEp[i] = s->TEm1[i] + twodt * s->TEdot[i];
        } else {
            s->rhop[i] = s->rhoo[i] + dt * s->rdot[i];
            s->pVol[i] = s->pm[i] / s->rhop[i];
            s->TEp[i] = s->TEo[i] + dt * s->TEdot[i];
        }
        eos_update(s, i);
    }
    movingobjects_2d(s, 2);
    return MSPH_OK;
}
