/* color_function.c -- c_a = V_a chi_a W(0) + sum_b V_b chi_b W_ab over
 * fluid neighbours (chi = 1 in the coloured phase), the self term after
 * the pair pass; 0 for boundary particles (spec microsph.md 2 item 1; twin
 * of legacy_f/color_function.f). */
#include "color_function.h"

#include "cell_pairs_2d.h"
#include "sph_pass.h"

void color_function(struct sph_state *s)
{
    int np = s->ii->np, P = s->mi->icolour_phase;
    for (int i = 1; i <= np; i++)
        s->colour[i] = 0.0f;
    cell_pairs_2d(s, SPH_PASS_COLOUR);
    for (int i = s->ii->nb + 1; i <= np; i++)
        if (s->iphase[i] == P)
            s->colour[i] = s->colour[i] + s->pVol[i] * s->cr->adh;
}
