/* div_function.c -- k = -num/(V W(0) + den) on the interface from the
 * curvature pass, 0 elsewhere (spec microsph.md 2 item 3; twin of
 * legacy_f/div_function.f). */
#include "div_function.h"

#include "cell_pairs_2d.h"
#include "sph_pass.h"

void div_function(struct sph_state *s)
{
    int np = s->ii->np;
    for (int i = 1; i <= np; i++) {
        s->curv_num[i] = 0.0f;
        s->curv_den[i] = 0.0f;
        s->curv[i] = 0.0f;
    }
    cell_pairs_2d(s, SPH_PASS_CURVATURE);
    for (int i = s->ii->nb + 1; i <= np; i++) {
        if (s->i_interface[i] == 1) {
            s->curv_den[i] = s->curv_den[i] + s->pVol[i] * s->cr->adh;
            s->curv[i] = -s->curv_num[i] / s->curv_den[i];
        }
    }
}
