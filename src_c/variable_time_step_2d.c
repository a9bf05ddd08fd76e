/* variable_time_step_2d.c -- dt1 from the largest SPH acceleration (the
 * particle found without gravity, gravity added afterwards; ties to the
 * later index; with floating bodies also the body particles' force per
 * mass, floating-bodies.md 2), dt2 from the largest sound speed and the viscous monitor
 * (spec algorithm.md 10, 17.11; twin of legacy_f/variable_time_step_2D.f). */
#include "variable_time_step_2d.h"

#include <math.h>

void variable_time_step_2d(struct sph_state *s)
{
    const struct sph_const_r *cr = s->cr;
    float fa_max = -1000.0f, cs_max = -1000.0f;
    int i_max = -1000;
    int i1 = s->ii->IBC == 1 ? s->ci->nstart : s->ii->nb + 1;
    for (int i = i1; i <= s->ii->np; i++) {
        float fa = sqrtf(s->ax[i] * s->ax[i] + s->az[i] * s->az[i]);
        if (fa >= fa_max) {
            i_max = i;
            fa_max = fa;
        }
        if (s->cs[i] >= cs_max)
            cs_max = s->cs[i];
    }
    if (s->fi->num_FB > 0) {
        /* the body particles: their a is a force (floating-bodies.md 2) */
        for (int i = s->ii->nbfm + 1; i <= s->ii->nb; i++) {
            float fa =
                sqrtf(s->ax[i] * s->ax[i] + s->az[i] * s->az[i]) / s->pm[i];
            if (fa >= fa_max) {
                i_max = i;
                fa_max = fa;
            }
            if (s->cs[i] >= cs_max)
                cs_max = s->cs[i];
            float v = sqrtf(s->up[i] * s->up[i] + s->wp[i] * s->wp[i]);
            if (v >= cs_max)
                cs_max = v;
        }
        if (!(fa_max > 0.0f))
            i_max = 0;
    }
    float y;
    if (s->mi->i_microsph == 1) {
        /* Micro-SPH: the body force enters like gravity (microsph.md 4) */
        float bx = s->mr->body_fx, bz = s->mr->body_fz;
        float gx = i_max > 0 ? s->ax[i_max] + cr->grx + bx : cr->grx + bx;
        float gz = i_max > 0 ? s->az[i_max] + cr->grz + bz : cr->grz + bz;
        y = gx * gx + gz * gz;
    } else if (i_max > 0) {
        float gx = s->ax[i_max] + cr->grx, gz = s->az[i_max] + cr->grz;
        y = gx * gx + gz * gz;
    } else {
        y = cr->grx * cr->grx + cr->grz * cr->grz;
    }
    float h = s->ir->h;
    float sy = powf(y, 0.25f);
    struct sph_step_r *sr = s->sr;
    sr->dt1 = sqrtf(h) / sy;
    if (cs_max > 0.0f)
        sr->dt2 = h / (cs_max + h * sr->visc_dt);
    else
        sr->dt2 = sr->dt1;
    sr->dtnew = s->ir->CFL_number * (sr->dt1 < sr->dt2 ? sr->dt1 : sr->dt2);
    if (s->mi->i_microsph == 1) {
        /* capillary and viscous limits (thesis Eq. 30, microsph.md 4) */
        const struct sph_msph_r *mr = s->mr;
        if (mr->dt_capillary > 0.0f && mr->dt_capillary < sr->dtnew)
            sr->dtnew = mr->dt_capillary;
        if (mr->dt_viscous > 0.0f && mr->dt_viscous < sr->dtnew)
            sr->dtnew = mr->dt_viscous;
    }
}
