/* densityfilter_mls_2d.c -- first-order moving-least-squares density:
 * moment matrix (pass 1), its inverse's first column (lu_decomposition_2d),
 * corrected density (pass 2); the volumes are not refreshed afterwards
 * (legacy behaviour) (spec algorithm.md 8, 17.14 steps 1-5; twin of
 * legacy_f/densityFilter_MLS_2D.f). */
#include "densityfilter_mls_2d.h"

#include "cell_pairs_2d.h"
#include "sph_pass.h"
#include "eos_update.h"
#include "lu_decomposition_2d.h"

int densityfilter_mls_2d(struct sph_state *s)
{
    int nb = s->ii->nb, np = s->ii->np;
    float adh = s->cr->adh;
    int ntf = sph_loop_threads(s, np - nb);
#pragma omp parallel for num_threads(ntf) if (ntf > 1) schedule(static)
    for (int i = nb + 1; i <= np; i++) {
        s->pVol[i] = s->pm[i] / s->rhop[i];
        for (int k = 0; k < 6; k++)
            s->A_MLS[6 * i + k] = 0.0f;
        s->rhop_sum[i] = 0.0f;
    }

    cell_pairs_2d(s, SPH_PASS_MLS_MOMENTS);

    /* the self term; lu_decomposition_2d fails only for a11 = 0: without
     * such a particle the solves run on threads, with one they run in the
     * serial order, which stops at the first and reports it */
    int a11_zero = 0;
#pragma omp parallel for num_threads(ntf) if (ntf > 1) schedule(static) \
    reduction(| : a11_zero)
    for (int i = nb + 1; i <= np; i++) {
        float *a = &s->A_MLS[6 * i];
        a[0] = a[0] + adh * s->pm[i] / s->rhop[i];
        a11_zero |= a[0] == 0.0f;
    }
    int ntlu = a11_zero ? 1 : ntf, st = MSPH_OK;
    /* st: one thread's status (MSPH_OK = 0 is the identity of |) */
#pragma omp parallel for num_threads(ntlu) if (ntlu > 1) schedule(static) \
    reduction(| : st)
    for (int i = nb + 1; i <= np; i++) {
        if (st != MSPH_OK) /* the serial loop stops at the failure */
            continue;
        const float *a = &s->A_MLS[6 * i];
        float amat[3][3] = {
            {a[0], a[1], a[2]}, {a[1], a[3], a[4]}, {a[2], a[4], a[5]}};
        st = lu_decomposition_2d(s, amat, a[0], i, &s->beta0_MLS[i],
                                 &s->beta1x_MLS[i], &s->beta1z_MLS[i]);
    }
    if (st != MSPH_OK)
        return st;

    cell_pairs_2d(s, SPH_PASS_MLS_DENSITY);

#pragma omp parallel for num_threads(ntf) if (ntf > 1) schedule(static)
    for (int i = nb + 1; i <= np; i++) {
        s->rhop_sum[i] = s->rhop_sum[i] + s->beta0_MLS[i] * adh * s->pm[i];
        s->rhop[i] = s->rhop_sum[i];
        eos_update(s, i);
    }
    return MSPH_OK;
}
