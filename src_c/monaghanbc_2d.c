/* monaghanbc_2d.c -- Monaghan-Kos repulsive wall force (spec
 * algorithm.md 7.2; the exact arithmetic of 17.8; twin of
 * legacy_f/monaghanBC_2D.f). */
#include "monaghanbc_2d.h"

#include <math.h>

void monaghanbc_2d(const struct sph_state *s, int ia, int ib, xz_t drx,
                   xz_t drz, float dux, float dwz, float *fxbp, float *fzbp)
{
    const struct sph_const_r *cr = s->cr;
    float hswl = s->ir->h_SWL;
    *fxbp = 0.0f;
    *fzbp = 0.0f;
    float psi = (float)(drx * s->xnb[ib] + drz * s->znb[ib]);
    float dxpar = (float)(drx - psi * s->xnb[ib]);
    float dzpar = (float)(drz - psi * s->znb[ib]);
    float xi = dxpar * s->tnx[ib] + dzpar * s->tnz[ib];
    float delta = xi > 0.0f ? s->deltap_fwd[ib] : s->deltap_back[ib];
    float qq;
    if (psi > 0.0f)
        qq = psi * cr->one_over_2h;
    else if (psi < 0.0f)
        qq = 0.2f * fabsf(psi) * cr->one_over_2h;
    else
        qq = s->ir->h * 0.001f * cr->one_over_2h;

    if (qq < 1.0f && psi > 0.0f && fabsf(xi) < delta) {
        float c = s->cs[ia];
        float un = dux * s->xnb[ib] + dwz * s->znb[ib];
        float aa_r;
        if (un > 0.0f)
            aa_r = (0.01f * c * c * cr->ovbeta2 - c * un * cr->ovbeta) *
                   cr->one_over_h;
        else
            aa_r = 0.01f * (c * c * cr->ovbeta2) * cr->one_over_h;
        float eps_z = (float)fabs(1.0f - s->zp[ib] / hswl);
        float dh = (s->up[ib] * s->up[ib] + s->wp[ib] * s->wp[ib]) /
                   (2.0f * fabsf(cr->grz) * hswl);
        if (eps_z > (1.0f - 0.02f))
            eps_z = 1.0f;
        else if (s->zp[ia] > hswl)
            eps_z = 0.02f + dh;
        else
            eps_z = 0.02f + eps_z + dh;
        float eps_v = un > 0.0f ? 0.0f : 40.0f * fabsf(un) / cr->cs0;
        if (eps_v > 1.0f)
            eps_v = 1.0f;
        float aap = aa_r * (eps_z + eps_v);
        float fb = 0.5f * (1.0f + cosf(cr->pi * fabsf(xi) / delta)) *
                   (aap * (1.0f - qq) / sqrtf(qq));
        *fxbp = s->xnb[ib] * fb;
        *fzbp = s->znb[ib] * fb;
    }
}
