/* riemann_save_conservative_2d.c -- the start-of-step copies of particle i in the conservative steps (spec riemann-and-corrections.md 7.7 step 2; twin of legacy_f/riemann_save_Conservative_2D.f). */
#include "riemann_save_conservative_2d.h"


void riemann_save_conservative_2d(struct sph_state *s, int i)
{
    s->xo[i] = s->xp[i];
    s->zo[i] = s->zp[i];
    s->uo[i] = s->up[i];
    s->wo[i] = s->wp[i];
    s->po[i] = s->p[i];
    s->rhoo[i] = s->rhop[i];
    s->TEo[i] = s->TEp[i];
    s->pVolo[i] = s->pVol[i];
    s->rhoVolo[i] = s->rhoVol[i];
    s->pMomxo[i] = s->pMomx[i];
    s->pMomzo[i] = s->pMomz[i];
    s->EtotVolo[i] = s->EtotVol[i];
}
