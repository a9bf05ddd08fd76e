/* fcurv_function.c -- F = sigma k n per unit volume for every fluid
 * particle; F/rho added to ax, az (and the rates) of those in the domain
 * (spec microsph.md 2 item 4; twin of legacy_f/fcurv_function.f). */
#include "fcurv_function.h"

void fcurv_function(struct sph_state *s)
{
    float sigma = s->mr->sigma_st;
    for (int i = s->ii->nb + 1; i <= s->ii->np; i++) {
        s->fst_x[i] = sigma * s->curv[i] * s->anx[i];
        s->fst_z[i] = sigma * s->curv[i] * s->anz[i];
        if (s->iflag[i] == 1) {
            s->ax[i] = s->ax[i] + s->fst_x[i] / s->rhop[i];
            s->az[i] = s->az[i] + s->fst_z[i] / s->rhop[i];
            s->udot[i] = s->ax[i];
            s->wdot[i] = s->az[i];
        }
    }
}
