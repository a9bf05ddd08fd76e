/* ac_prepare_2d.c -- p/rho^2 and zeroed sums of particle i (spec
 * algorithm.md 17.4; twin of legacy_f/ac_prepare_2D.f). */
#include "ac_prepare_2d.h"

void ac_prepare_2d(struct sph_state *s, int i)
{
    s->pr[i] = s->p[i] / (s->rhop[i] * s->rhop[i]);
    s->ax[i] = 0.0f;
    s->az[i] = 0.0f;
    s->ar[i] = 0.0f;
    s->xcor[i] = 0.0f;
    s->zcor[i] = 0.0f;
    s->aTE[i] = 0.0f;
}
