/* variable_time_step_2d.c -- dt1 from the largest SPH acceleration (the
 * particle found without gravity, gravity added afterwards; ties to the
 * later index; with floating bodies also the body particles' force per
 * mass, floating-bodies.md 2), dt2 from the largest sound speed and the viscous monitor
 * (spec algorithm.md 10, 17.11; twin of legacy_f/variable_time_step_2D.f). */
#include "variable_time_step_2d.h"

#include <math.h>
#include <omp.h>

/* the running maxima of the scan: the largest |a| (ties to the later
 * index: >=) and sound speed; NaNs never compare, so they are skipped */
struct vts_max {
    float fa, cs;
    int i;
};

static inline void vts_take(struct vts_max *m, float fa, float cs, int i)
{
    if (fa >= m->fa) {
        m->i = i;
        m->fa = fa;
    }
    if (cs >= m->cs)
        m->cs = cs;
}

/* the fluid scan from i1 to np.  With threads each scans one contiguous
 * block (schedule static: thread t has the t-th block) and the blocks'
 * maxima are taken in block order by the same rule, which gives the
 * serial scan's values and index: the last index of the largest value */
static struct vts_max vts_scan(const struct sph_state *s, int i1, int np)
{
    const struct vts_max none = {-1000.0f, -1000.0f, -1000};
    struct vts_max all = none;
    int nt = sph_loop_threads(s, np - i1 + 1);
#pragma omp parallel num_threads(nt) if (nt > 1)
    {
        struct vts_max mine = none;
#pragma omp for schedule(static) nowait
        for (int i = i1; i <= np; i++)
            vts_take(&mine, sqrtf(s->ax[i] * s->ax[i] + s->az[i] * s->az[i]),
                     s->cs[i], i);
        int n = omp_get_num_threads();
#pragma omp for ordered schedule(static, 1)
        for (int t = 0; t < n; t++) {
#pragma omp ordered
            vts_take(&all, mine.fa, mine.cs, mine.i);
        }
    }
    return all;
}

void variable_time_step_2d(struct sph_state *s)
{
    const struct sph_const_r *cr = s->cr;
    int i1 = s->ii->IBC == 1 ? s->ci->nstart : s->ii->nb + 1;
    struct vts_max m = vts_scan(s, i1, s->ii->np);
    float fa_max = m.fa, cs_max = m.cs;
    int i_max = m.i;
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
