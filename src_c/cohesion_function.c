/* cohesion_function.c -- one pass over the force-evaluation pairs adding
 * the adhesion and cohesion accelerations to ax, az, then the rates;
 * nothing when every beta and gamma is 0 (spec microsph.md 3; twin of
 * legacy_f/cohesion_function.f). */
#include "cohesion_function.h"

#include "cell_pairs_2d.h"
#include "sph_pass.h"

void cohesion_function(struct sph_state *s)
{
    int any = s->mr->gamma_coh != 0.0f;
    for (int k = 0; k < s->mi->nphase; k++)
        any |= s->mr->beta_phase[k] != 0.0f;
    if (!any)
        return;
    cell_pairs_2d(s, SPH_PASS_ADHESION);
    for (int i = s->ii->nb + 1; i <= s->ii->np; i++) {
        s->udot[i] = s->ax[i];
        s->wdot[i] = s->az[i];
    }
}
