/* ac_2d.c -- prepares p/rho^2 and zeroes the sums, visits every pair
 * (cell_pairs_2d) and stores the rates (spec algorithm.md 5.3, 5.6, 17.4,
 * 17.10 first paragraph; the kernel corrections' passes, ac_kgc_2d before
 * and ac_kc_2d after the pair loop: riemann-and-corrections.md 2, 3, 8;
 * twin of legacy_f/ac_2D.f). */
#include "ac_2d.h"

#include "ac_kc_2d.h"
#include "ac_kgc_2d.h"
#include "ac_prepare_2d.h"
#include "cell_pairs_2d.h"
#include "riemann_keep_sums_2d.h"
#include "sph_pass.h"

void ac_2d(struct sph_state *s)
{
    const struct sph_indat_i *ii = s->ii;
    int nstart = s->ci->nstart, np = ii->np;
    /* the per-evaluation body sums (floating-bodies.md 1) */
    for (int k = 1; k <= s->fi->num_FB; k++) {
        s->fr->FB_Fx[k] = 0.0f;
        s->fr->FB_Fz[k] = 0.0f;
        s->fr->FB_Xfric[k] = 0.0f;
        s->fr->FB_Zfric[k] = 0.0f;
        s->fi->n_fric[k] = 0;
    }
    if (ii->i_kernelcorrection == SPH_KERCOR_KGC)
        ac_kgc_2d(s);
    int ntb = sph_loop_threads(s, ii->nb - ii->nbfm);
    int nts = sph_loop_threads(s, np - nstart + 1);
#pragma omp parallel for num_threads(ntb) if (ntb > 1) schedule(static)
    for (int i = ii->nbfm + 1; i <= ii->nb; i++)
        ac_prepare_2d(s, i);
#pragma omp parallel for num_threads(nts) if (nts > 1) schedule(static)
    for (int i = nstart; i <= np; i++) {
        ac_prepare_2d(s, i);
        if (ii->iRiemannSolver == 2)
            riemann_keep_sums_2d(s, i);
        s->dudx[i] = 0.0f;
        s->dudz[i] = 0.0f;
        s->dwdx[i] = 0.0f;
        s->dwdz[i] = 0.0f;
        if (s->si->iSnapshot == 1 && ii->i_vort == 1) {
            s->vort_a[i] = 0.0f;
            s->vort_b[i] = 0.0f;
        }
        if (ii->i_kernelcorrection == SPH_KERCOR_KC)
            s->kc_sum[i] = 0.0f;
    }

    cell_pairs_2d(s, SPH_PASS_FORCES);

    float eps = s->ir->eps;
#pragma omp parallel for num_threads(nts) if (nts > 1) schedule(static)
    for (int i = nstart; i <= np; i++) {
        s->udot[i] = s->ax[i];
        s->wdot[i] = s->az[i];
        s->rdot[i] = s->ar[i];
        s->ux[i] = eps * s->xcor[i];
        s->wx[i] = eps * s->zcor[i];
        s->TEdot[i] = s->aTE[i];
    }
    if (ii->i_kernelcorrection == SPH_KERCOR_KC)
        ac_kc_2d(s);
}
