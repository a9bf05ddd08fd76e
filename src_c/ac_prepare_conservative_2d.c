/* ac_prepare_conservative_2d.c -- per-particle preparation of a conservative force evaluation: the zeroed rates (spec riemann-and-corrections.md 7.2; twin of legacy_f/ac_prepare_Conservative_2D.f). */
#include "ac_prepare_conservative_2d.h"


void ac_prepare_conservative_2d(struct sph_state *s, int i)
{
    s->ax[i] = 0.0f;
    s->az[i] = 0.0f;
    s->ar[i] = 0.0f;
    s->aVol[i] = 0.0f;
    s->aTE[i] = 0.0f;
}
