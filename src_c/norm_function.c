/* norm_function.c -- n from the normal pass, |n|, the interface flag
 * |n| > eps_n/h and n^ = n/|n| on the interface, 0 elsewhere (spec
 * microsph.md 2 item 2; twin of legacy_f/norm_function.f). */
#include "norm_function.h"

#include <math.h>

#include "cell_pairs_2d.h"
#include "sph_pass.h"

void norm_function(struct sph_state *s)
{
    int np = s->ii->np;
    for (int i = 1; i <= np; i++) {
        s->anx[i] = 0.0f;
        s->anz[i] = 0.0f;
        s->anorm[i] = 0.0f;
        s->unx[i] = 0.0f;
        s->unz[i] = 0.0f;
        s->i_interface[i] = 0;
    }
    cell_pairs_2d(s, SPH_PASS_NORMAL);
    float thr = s->mr->eps_n / s->ir->h;
    for (int i = s->ii->nb + 1; i <= np; i++) {
        s->anorm[i] = sqrtf(s->anx[i] * s->anx[i] + s->anz[i] * s->anz[i]);
        if (s->anorm[i] > thr) {
            s->i_interface[i] = 1;
            s->unx[i] = s->anx[i] / s->anorm[i];
            s->unz[i] = s->anz[i] / s->anorm[i];
        }
    }
}
