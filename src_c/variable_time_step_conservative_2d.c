/* variable_time_step_conservative_2d.c -- dt1 from the momentum rate of the
 * particle with the largest non-gravity force, gravity included and the
 * mass under a square root; dt2 from the largest sound speed and the
 * viscous monitor (spec riemann-and-corrections.md 7.6, 11 item 6; twin
 * of legacy_f/variable_time_step_Conservative_2D.f). */
#include "variable_time_step_conservative_2d.h"

#include <math.h>

void variable_time_step_conservative_2d(struct sph_state *s)
{
    const struct sph_const_r *cr = s->cr;
    float f_max = -1000.0f, cs_max = -1000.0f;
    int i_max = -1000;
    int i1 = s->ii->IBC == 1 ? s->ci->nstart : s->ii->nb + 1;
    for (int i = i1; i <= s->ii->np; i++) {
        float tx = s->udot[i] - (s->rhoVol[i] * cr->grx);
        float tz = s->wdot[i] - (s->rhoVol[i] * cr->grz);
        float f = sqrtf((tx * tx) + (tz * tz));
        if (f >= f_max) {
            i_max = i;
            f_max = f;
        }
        if (s->cs[i] >= cs_max)
            cs_max = s->cs[i];
    }
    if (s->fi->num_FB > 0) {
        /* the body particles, as variable_time_step_2d but without the
         * division by m (7.6) */
        for (int i = s->ii->nbfm + 1; i <= s->ii->nb; i++) {
            float f = sqrtf(s->ax[i] * s->ax[i] + s->az[i] * s->az[i]);
            if (f >= f_max) {
                i_max = i;
                f_max = f;
            }
            if (s->cs[i] >= cs_max)
                cs_max = s->cs[i];
            float v = sqrtf(s->up[i] * s->up[i] + s->wp[i] * s->wp[i]);
            if (v >= cs_max)
                cs_max = v;
        }
        if (!(f_max > 0.0f))
            i_max = 0;
    }
    float h = s->ir->h;
    float sy;
    if (i_max > 0) {
        /* the legacy's momentum rates overwrite the force sums in place,
         * so a body particle's "rate" is its force sum a (7.1, 7.5) */
        int body = i_max <= s->ii->nb;
        float px = body ? s->ax[i_max] : s->udot[i_max];
        float pz = body ? s->az[i_max] : s->wdot[i_max];
        sy = powf((px * px) + (pz * pz), 0.25f) / sqrtf(s->rhoVol[i_max]);
    } else {
        sy = powf((cr->grx * cr->grx) + (cr->grz * cr->grz), 0.25f);
    }
    struct sph_step_r *sr = s->sr;
    sr->dt1 = sqrtf(h) / sy;
    if (cs_max > 0.0f)
        sr->dt2 = h / (cs_max + h * sr->visc_dt);
    else
        sr->dt2 = sr->dt1;
    sr->dtnew = s->ir->CFL_number * (sr->dt1 < sr->dt2 ? sr->dt1 : sr->dt2);
}
