/* ini_conservative_2d.c -- the start-up state of the conservative formulation: V, M, P_u, P_w, E, V E of every particle (spec riemann-and-corrections.md 7.1; twin of legacy_f/ini_Conservative_2D.f). */
#include "ini_conservative_2d.h"


void ini_conservative_2d(struct sph_state *s)
{
    for (int i = 1; i <= s->ii->np; i++) {
        float v = s->pm[i] / s->rhop[i];
        s->pVol[i] = v;
        s->rhoVol[i] = s->pm[i];
        s->pMomx[i] = (v * s->rhop[i]) * s->up[i];
        s->pMomz[i] = (v * s->rhop[i]) * s->wp[i];
        s->Etot[i] = s->rhop[i] * (s->TEp[i] + 0.5f * ((s->up[i] * s->up[i]) +
                                                      (s->wp[i] * s->wp[i])));
        s->EtotVol[i] = v * s->Etot[i];
    }
}
