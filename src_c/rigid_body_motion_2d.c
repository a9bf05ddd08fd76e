/* rigid_body_motion_2d.c -- per body: force and torque sums over its
 * particles plus gravity, the non-friction force per contact, the centre
 * moved with the old centre velocity, U, W, Omega advanced by the half
 * step ht_FB, the particles moved with their own velocities, the offsets
 * recomputed (x-periodic: wrapped) and the velocities set to U + Omega xi_z,
 * W - Omega xi_x; with repulsive boundaries the normals of nbfm+1..nb
 * afterwards (spec floating-bodies.md 5 steps 1-13; twin of
 * legacy_f/rigid_body_motion_2D.f). */
#include "rigid_body_motion_2d.h"

#include "updatenormals_2d.h"

/* the x-periodic wrap of a centre (5 step 11) */
static xz_t wrap_centre(const struct sph_state *s, xz_t xc)
{
    double xmax = s->gd->xmax_container_double;
    double xmin = s->gd->xmin_container_double;
    if (xc > s->gr->xmax_container)
        return (float)(((double)xc - xmax) + xmin);
    if (xc < s->gr->xmin_container)
        return (float)(xmax - (xmin - (double)xc));
    return xc;
}

/* the x-periodic correction of an offset (5 step 12) */
static xz_t wrap_offset(const struct sph_state *s, xz_t xi, xz_t x, xz_t xc)
{
    double xmax = s->gd->xmax_container_double;
    double xmin = s->gd->xmin_container_double;
    float half = 0.5f * s->ir->vlx;
    if (xi > half)
        xi = -(float)((xmax - (double)x) + ((double)xc - xmin));
    if (-xi > half)
        xi = (float)(((double)x - xmin) + (xmax - (double)xc));
    return xi;
}

void rigid_body_motion_2d(struct sph_state *s)
{
    struct sph_bodies_i *fi = s->fi;
    struct sph_bodies_r *fr = s->fr;
    float ht = fr->ht_FB;
    float grx = s->cr->grx, grz = s->cr->grz;
    int periodic = s->ii->i_periodicOBs[0] == 1;
    for (int k = 1; k <= fi->num_FB; k++) {
        float u_old = fr->FB_U[k], w_old = fr->FB_W[k];
        float om_old = fr->FB_Omega[k];
        xz_t xc_old = s->FB_Xc[k], zc_old = s->FB_Zc[k];
        int i1 = fi->nb_FB[k - 1] + 1, i2 = fi->nb_FB[k];
        float torque = 0.0f;
        for (int i = i1; i <= i2; i++) {
            fr->FB_Fx[k] = fr->FB_Fx[k] + s->ax[i];
            fr->FB_Fz[k] = fr->FB_Fz[k] + s->az[i];
            torque = (float)(torque +
                             (s->FB_zi[i] * s->ax[i] - s->FB_xi[i] * s->az[i]));
        }
        float m = fr->FB_M[k];
        fr->FB_Fx[k] = fr->FB_Fx[k] + m * grx;
        fr->FB_Fz[k] = fr->FB_Fz[k] + m * grz;
        float fx = fr->FB_Fx[k], fz = fr->FB_Fz[k];
        if (fi->n_fric[k] > 0) {
            fr->FB_XnF[k] = (fx - fr->FB_Xfric[k]) / (float)fi->n_fric[k];
            fr->FB_ZnF[k] = (fz - fr->FB_Zfric[k]) / (float)fi->n_fric[k];
        } else {
            fr->FB_XnF[k] = (fx + m * grx) - fr->FB_Xfric[k];
            fr->FB_ZnF[k] = (fz + m * grz) - fr->FB_Zfric[k];
        }
        float udot = fx / m, wdot = fz / m, omdot = torque / fr->FB_I[k];
        s->FB_Xc[k] = xc_old + ht * fr->FB_U[k];
        s->FB_Zc[k] = zc_old + ht * fr->FB_W[k];
        fr->FB_U[k] = u_old + ht * udot;
        fr->FB_W[k] = w_old + ht * wdot;
        fr->FB_Omega[k] = om_old + ht * omdot;
        if (periodic)
            s->FB_Xc[k] = wrap_centre(s, s->FB_Xc[k]);
        xz_t xc = s->FB_Xc[k], zc = s->FB_Zc[k];
        float ub = fr->FB_U[k], wb = fr->FB_W[k], om = fr->FB_Omega[k];
        for (int i = i1; i <= i2; i++) {
            float xdot = s->up[i], zdot = s->wp[i];
            s->xp[i] = s->xp[i] + ht * xdot;
            s->zp[i] = s->zp[i] + ht * zdot;
            s->FB_xi[i] = s->xp[i] - xc;
            s->FB_zi[i] = s->zp[i] - zc;
            if (periodic)
                s->FB_xi[i] = wrap_offset(s, s->FB_xi[i], s->xp[i], xc);
            s->up[i] = (float)(ub + om * s->FB_zi[i]);
            s->wp[i] = (float)(wb - om * s->FB_xi[i]);
        }
    }
    if (s->ii->IBC == 1)
        updatenormals_2d(s, s->ii->nbfm + 1, s->ii->nb);
}
