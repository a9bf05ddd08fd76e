/* riemann_state_conservative_2d.c -- E, e, p and c of particle i recomputed from V E, V, rho and the velocity (spec riemann-and-corrections.md 7.7 step 5; twin of legacy_f/riemann_state_Conservative_2D.f). */
#include "riemann_state_conservative_2d.h"

#include "eos_update.h"

void riemann_state_conservative_2d(struct sph_state *s, int i)
{
    s->Etot[i] = s->EtotVol[i] / s->pVol[i];
    s->TEp[i] = (s->Etot[i] / s->rhop[i]) -
                0.5f * ((s->up[i] * s->up[i]) + (s->wp[i] * s->wp[i]));
    eos_update(s, i);
}
