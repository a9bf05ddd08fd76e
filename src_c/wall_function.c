/* wall_function.c -- wall_treatment adami or morris (docs/microsph.md
 * "Wall treatment"; Adami, Hu & Adams 2012; Morris, Fox & Zhu 1997): the
 * distance d of every particle to the wall surfaces (wall_distance), then
 * one pass over the boundary-fluid pairs (SPH_PASS_WALL, pair_wall_2d)
 * gives each boundary particle b its Shepard sums, then
 *   v~_b = sum_f v_f W_bf / sum_f W_bf                       (Eq. 22)
 *   adami:  v_b = 2 v_prescribed - v~_b                      (Eq. 23)
 *   morris: v_b = v_prescribed - (d_b/d~_b) (v~_b - v_prescribed),
 *           d~_b = sum_f d_f W_bf / sum_f W_bf (Morris' d_B/d_A
 *           extrapolation, in Shepard form), the ratio at most
 *           WALL_RATIO_MAX
 * (the velocity the force pass sees)
 *   p_b  = (sum_f p_f W_bf + g . sum_f rho_f (x_b - x_f) W_bf)
 *          / sum_f W_bf                        (Eq. 27, a fixed wall: a_w = 0)
 *   rho_b = rho0 (p_b/B + 1)^(1/gamma), the Tait EoS inverted   (Eq. 28)
 * with g the gravity plus the body force; p_b and c_b then from the EoS of
 * rho_b.  A wall particle without fluid neighbours keeps its prescribed
 * velocity and gets p = 0, rho = rho0.  wall_restore puts the prescribed
 * velocity back after the force pass.  Nothing with the legacy walls.
 * Twin of legacy_f/wall_function.f. */
#include "wall_function.h"

#include <math.h>

#include "cell_pairs_2d.h"
#include "eos_tait_2d.h"
#include "sph_pass.h"

/* the smallest p/B + 1 inverted: a wall pressure below -B (tension beyond
 * the EoS' range) is taken as -0.999 B */
#define WALL_RATIO_MIN 1.0e-3f
/* the largest d_b/d~_b of the morris extrapolation */
#define WALL_RATIO_MAX 8.0f
/* a boundary particle within this fraction of R outside a cylinder's
 * surface belongs to the cylinder */
#define WALL_CYL_TOL 1.0e-4f

/* distance of particle i to the wall surfaces (docs/microsph.md "Wall
 * treatment"): a fluid particle's to the nearest surface (0 when
 * outside); a boundary particle's depth into its wall (a cylinder's
 * R - r, else the distance outside the box) */
static float wall_distance(const struct sph_state *s, int i)
{
    const struct sph_msph_r *mr = s->mr;
    float x = (float)s->xp[i], z = (float)s->zp[i];
    float X = mr->wall_xw, Z = mr->wall_zw;
    int per = s->ii->i_periodicOBs[0] == 1, top = s->mi->i_wall_top == 1;
    int bnd = i <= s->ii->nb;
    float d = z;
    if (top)
        d = fminf(d, Z - z);
    if (!per)
        d = fminf(d, fminf(x, X - x));
    for (int k = 0; k < s->mi->n_wall_cyl; k++) {
        float ddx = x - mr->wall_cx[k], ddz = z - mr->wall_cz[k];
        float dc = sqrtf(ddx * ddx + ddz * ddz) - mr->wall_cr[k];
        if (bnd && dc < WALL_CYL_TOL * mr->wall_cr[k])
            return fmaxf(-dc, 0.0f);
        d = fminf(d, dc);
    }
    if (!bnd)
        return fmaxf(d, 0.0f);
    float ox = per ? 0.0f : fmaxf(fmaxf(-x, x - X), 0.0f);
    float oz = fmaxf(-z, 0.0f);
    if (top)
        oz = fmaxf(oz, z - Z);
    return sqrtf(ox * ox + oz * oz);
}

void wall_function(struct sph_state *s)
{
    if (s->mi->i_wall < 1)
        return;
    int nb = s->ii->nb;
    for (int i = 1; i <= s->ii->np; i++)
        s->wall_d[i] = wall_distance(s, i);
    for (int b = 1; b <= nb; b++) {
        s->wall_sd[b] = 0.0f;
        s->wall_sw[b] = 0.0f;
        s->wall_su[b] = 0.0f;
        s->wall_sv[b] = 0.0f;
        s->wall_sp[b] = 0.0f;
        s->wall_sx[b] = 0.0f;
        s->wall_sz[b] = 0.0f;
    }
    s->mi->i_wall_stage = 1;
    cell_pairs_2d(s, SPH_PASS_WALL);
    float gx = s->cr->grx + s->mr->body_fx;
    float gz = s->cr->grz + s->mr->body_fz;
    float rho0 = s->ir->rho0, B = s->ir->B;
    float ogam = 1.0f / (float)s->ci->i_gamma;
    for (int b = 1; b <= nb; b++) {
        float u0 = s->up[b], w0 = s->wp[b];
        float sw = s->wall_sw[b], ut = u0, wt = w0, pw = 0.0f;
        s->wall_u0[b] = u0;
        s->wall_w0[b] = w0;
        if (sw > 0.0f) {
            ut = s->wall_su[b] / sw;
            wt = s->wall_sv[b] / sw;
            pw = (s->wall_sp[b] + (gx * s->wall_sx[b] + gz * s->wall_sz[b])) /
                 sw;
        }
        float ex = 1.0f; /* adami */
        if (s->mi->i_wall == 2) {
            float dt = sw > 0.0f ? s->wall_sd[b] / sw : 0.0f;
            ex = dt > 0.0f ? s->wall_d[b] / dt : 0.0f;
            if (ex > WALL_RATIO_MAX)
                ex = WALL_RATIO_MAX;
        }
        s->up[b] = u0 - ex * (ut - u0);
        s->wp[b] = w0 - ex * (wt - w0);
        float ratio = pw / B + 1.0f;
        if (ratio < WALL_RATIO_MIN)
            ratio = WALL_RATIO_MIN;
        float rho = rho0 * powf(ratio, ogam);
        s->rhop[b] = rho;
        s->rhoo[b] = rho;
        s->pVol[b] = s->pm[b] / rho;
        eos_tait_2d(s, rho, &s->p[b], &s->cs[b]);
    }
}
