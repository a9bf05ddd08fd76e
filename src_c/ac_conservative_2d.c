/* ac_conservative_2d.c -- zeroed rates, the previous rho, rho u, rho w, E
 * gradient sums kept for the MUSCL slopes, every pair visited
 * (cell_pairs_2d), the XSPH corrections; the rates stay in the
 * accumulators for correct_conservative_2d (spec
 * riemann-and-corrections.md 7.2; twin of legacy_f/ac_Conservative_2D.f). */
#include "ac_conservative_2d.h"

#include "ac_prepare_conservative_2d.h"
#include "cell_pairs_2d.h"
#include "riemann_keep_sums_2d.h"
#include "sph_pass.h"

void ac_conservative_2d(struct sph_state *s)
{
    const struct sph_indat_i *ii = s->ii;
    int nstart = s->ci->nstart, np = ii->np;
    for (int k = 1; k <= s->fi->num_FB; k++) {
        s->fr->FB_Fx[k] = 0.0f;
        s->fr->FB_Fz[k] = 0.0f;
        s->fr->FB_Xfric[k] = 0.0f;
        s->fr->FB_Zfric[k] = 0.0f;
        s->fi->n_fric[k] = 0;
    }
    for (int i = ii->nbfm + 1; i <= ii->nb; i++)
        ac_prepare_conservative_2d(s, i);
    for (int i = nstart; i <= np; i++) {
        ac_prepare_conservative_2d(s, i);
        s->xcor[i] = 0.0f;
        s->zcor[i] = 0.0f;
        riemann_keep_sums_2d(s, i);
        if (s->si->iSnapshot == 1 && ii->i_vort == 1) {
            s->vort_a[i] = 0.0f;
            s->vort_b[i] = 0.0f;
        }
    }

    cell_pairs_2d(s, SPH_PASS_FORCES);

    float eps = s->ir->eps;
    for (int i = nstart; i <= np; i++) {
        s->ux[i] = eps * s->xcor[i];
        s->wx[i] = eps * s->zcor[i];
    }
}
