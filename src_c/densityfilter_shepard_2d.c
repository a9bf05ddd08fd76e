/* densityfilter_shepard_2d.c -- rho = sum m W / sum V W with the self
 * terms, on the cell lists of the last force evaluation and the current
 * positions (spec algorithm.md 8, 17.14; twin of
 * legacy_f/densityFilter_Shepard_2D.f). */
#include "densityfilter_shepard_2d.h"

#include "cell_pairs_2d.h"
#include "sph_pass.h"
#include "eos_update.h"

void densityfilter_shepard_2d(struct sph_state *s)
{
    int nb = s->ii->nb, np = s->ii->np;
    float adh = s->cr->adh;
    for (int i = s->ci->nstart; i <= np; i++) {
        s->sum_wab[i] = 0.0f;
        s->rhop_sum[i] = 0.0f;
    }
    cell_pairs_2d(s, SPH_PASS_SHEPARD);
    for (int i = nb + 1; i <= np; i++) {
        s->sum_wab[i] = s->sum_wab[i] + adh * s->pm[i] / s->rhop[i];
        s->rhop_sum[i] = s->rhop_sum[i] + adh * s->pm[i];
        s->rhop[i] = s->rhop_sum[i] / s->sum_wab[i];
        s->pVol[i] = s->pm[i] / s->rhop[i];
        eos_update(s, i);
    }
}
