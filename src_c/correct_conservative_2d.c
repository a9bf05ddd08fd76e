/* correct_conservative_2d.c -- the rates of V, M, P_u, P_w and V E from
 * the pair-loop sums times the volume, gravity times M, and the XSPH
 * advection velocity (spec riemann-and-corrections.md 7.5, 11 item 6;
 * twin of legacy_f/correct_Conservative_2D.f). */
#include "correct_conservative_2d.h"

void correct_conservative_2d(struct sph_state *s)
{
    int nb = s->ii->nb, np = s->ii->np;
    const struct sph_const_r *cr = s->cr;
    for (int i = nb + 1; i <= np; i++) {
        float fl = (float)s->iflag[i];
        float v = s->pVol[i];
        s->Voldot[i] = v * s->aVol[i];
        s->rdot[i] = v * s->ar[i];
        s->udot[i] = (v * s->ax[i]) + ((s->rhoVol[i] * cr->grx) * fl);
        s->wdot[i] = (v * s->az[i]) + ((s->rhoVol[i] * cr->grz) * fl);
        s->TEdot[i] = v * s->aTE[i];
    }
    for (int i = nb + 1; i <= np; i++) {
        s->xdot[i] = s->up[i] + s->ux[i];
        s->zdot[i] = s->wp[i] + s->wx[i];
    }
}
