/* ac_kc_2d.c -- KC renormalisation of the XSPH corrections: S plus the
 * self term W(0) m/rho, then ux, wx := eps X / S (no division when
 * S < 0.1) for the fluid particles (spec riemann-and-corrections.md 2
 * after-loop steps 1-3; twin of legacy_f/ac_KC_2D.f). */
#include "ac_kc_2d.h"

/* below this S the XSPH correction is left undivided (2 step 2) */
#define KC_SUM_MIN 0.1f

void ac_kc_2d(struct sph_state *s)
{
    float adh = s->cr->adh, eps = s->ir->eps;
    for (int i = s->ii->nb + 1; i <= s->ii->np; i++) {
        s->kc_sum[i] = s->kc_sum[i] + adh * s->pm[i] / s->rhop[i];
        float f = s->kc_sum[i] < KC_SUM_MIN ? 1.0f : 1.0f / s->kc_sum[i];
        s->ux[i] = eps * s->xcor[i] * f;
        s->wx[i] = eps * s->zcor[i] * f;
    }
}
