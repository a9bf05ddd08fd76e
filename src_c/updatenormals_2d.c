/* updatenormals_2d.c -- from the two linked neighbours (the positions
 * rounded to single, a self link replaced by the mirror image of the other
 * neighbour, floating-bodies.md 5 step 13): n = (-d_z, d_x)/|d| with
 * d = d_fwd + d_back, t = (n_z, -n_x), spacings |d_fwd|, |d_back| (0.001 h
 * when zero) (spec algorithm.md 7.2, particle-generation.md 3.2; twin of
 * legacy_f/updateNormals_2D.f). */
#include "updatenormals_2d.h"

#include <math.h>

void updatenormals_2d(struct sph_state *s, int n1, int n2)
{
    for (int ib = n1; ib <= n2; ib++) {
        int ip = s->iBP_prev[ib], iq = s->iBP_next[ib];
        /* the positions rounded to single (also in double-XZ builds), a
         * missing neighbour mirrored as a point, then the differences
         * (floating-bodies.md 5 step 13) */
        float xb = (float)s->xp[ib], zb = (float)s->zp[ib];
        float xp = (float)s->xp[ip], zp = (float)s->zp[ip];
        float xq = (float)s->xp[iq], zq = (float)s->zp[iq];
        if (ip == ib) {
            xp = xb - (xq - xb);
            zp = zb - (zq - zb);
        }
        if (iq == ib) {
            xq = xb + (xb - xp);
            zq = zb + (zb - zp);
        }
        float dxf = xq - xb, dzf = zq - zb;
        float dxb = xb - xp, dzb = zb - zp;
        float dxs = dxf + dxb, dzs = dzf + dzb;
        float rn = sqrtf(dxs * dxs + dzs * dzs);
        if (rn > 0.0f) {
            s->xnb[ib] = -dzs / rn;
            s->znb[ib] = dxs / rn;
        } else {
            s->xnb[ib] = 0.0f;
            s->znb[ib] = 0.0f;
        }
        s->tnx[ib] = s->znb[ib];
        s->tnz[ib] = -s->xnb[ib];
        s->deltap_fwd[ib] = sqrtf(dxf * dxf + dzf * dzf);
        s->deltap_back[ib] = sqrtf(dxb * dxb + dzb * dzb);
        if (s->deltap_fwd[ib] == 0.0f)
            s->deltap_fwd[ib] = 0.001f * s->ir->h;
        if (s->deltap_back[ib] == 0.0f)
            s->deltap_back[ib] = 0.001f * s->ir->h;
    }
}
