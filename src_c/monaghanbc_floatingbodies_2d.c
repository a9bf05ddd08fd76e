/* monaghanbc_floatingbodies_2d.c -- the wall force B(a, b) of a run with
 * floating bodies: the geometry of algorithm.md 17.8, either side of b for
 * a contact (a a boundary particle), the contact strength with c0, the
 * lattice mass factor and the rounding A'.Q, and in a contact the
 * static/dynamic friction limited by the non-friction force per contact
 * (spec floating-bodies.md 4.1-4.4; twin of
 * legacy_f/monaghanBC_FloatingBodies_2D.f). */
#include "monaghanbc_floatingbodies_2d.h"

#include <math.h>

/* the friction of a contact (4.4): adds F^fr / m_a to the force and the
 * friction sums and contact counts of the bodies of a and b */
static void contact_friction(struct sph_state *s, int ia, int ib, float fmax,
                             float prx, float dux, float dwz, float *fxbp,
                             float *fzbp)
{
    struct sph_bodies_i *fi = s->fi;
    struct sph_bodies_r *fr = s->fr;
    float chi = 1.0f - prx;
    float tab = fabsf(s->tnx[ia] * s->tnx[ib] + s->tnz[ia] * s->tnz[ib]);
    int k = s->ibody[ia];
    float mu = fr->FB_mu[k], ff;
    if (tab < 0.6f) {
        mu = 0.0f;
        *fxbp = 0.0f;
        *fzbp = 0.0f;
        ff = 0.0f;
    } else {
        ff = fmax;
    }
    float upar = dux * s->tnx[ib] + dwz * s->tnz[ib];
    float sgn = upar > 0.0f ? 1.0f : (upar < 0.0f ? -1.0f : 0.0f);
    float fs = fr->FB_XnF[k] * s->tnx[ib] + fr->FB_ZnF[k] * s->tnz[ib];
    float afs = fabsf(fs);
    float fd = mu * ff * s->pm[ia];
    float rpar = fabsf(upar) * fr->oupar_max;
    float phi;
    if (rpar < 1.0f) {
        phi = -(sgn * chi * (fd < afs ? fd : afs));
    } else if (rpar < 2.0f) {
        float fsd = afs + (fd - afs) * (rpar - 1.0f);
        phi = -(sgn * chi * (fd < fsd ? fd : fsd));
    } else {
        phi = -(sgn * chi * fd);
    }
    float fxf = phi * s->tnx[ib], fzf = phi * s->tnz[ib];
    int counts = chi > 0.5f && tab > 0.6f;
    fr->FB_Xfric[k] = fr->FB_Xfric[k] + fxf;
    fr->FB_Zfric[k] = fr->FB_Zfric[k] + fzf;
    *fxbp = *fxbp + fxf / s->pm[ia];
    *fzbp = *fzbp + fzf / s->pm[ia];
    if (counts)
        fi->n_fric[k] = fi->n_fric[k] + 1;
    if (ib > s->ii->nbfm) {
        int kb = s->ibody[ib];
        fr->FB_Xfric[kb] = fr->FB_Xfric[kb] - fxf;
        fr->FB_Zfric[kb] = fr->FB_Zfric[kb] - fzf;
        if (counts)
            fi->n_fric[kb] = fi->n_fric[kb] + 1;
    }
}

void monaghanbc_floatingbodies_2d(struct sph_state *s, int ia, int ib,
                                  xz_t drx, xz_t drz, float dux, float dwz,
                                  float *fxbp, float *fzbp)
{
    const struct sph_const_r *cr = s->cr;
    float hswl = s->ir->h_SWL;
    int contact = ia <= s->ii->nb;
    *fxbp = 0.0f;
    *fzbp = 0.0f;
    float psi = (float)(drx * s->xnb[ib] + drz * s->znb[ib]);
    float dxpar = (float)(drx - psi * s->xnb[ib]);
    float dzpar = (float)(drz - psi * s->znb[ib]);
    float xi = dxpar * s->tnx[ib] + dzpar * s->tnz[ib];
    float delta = xi > 0.0f ? s->deltap_fwd[ib] : s->deltap_back[ib];
    float prx = fabsf(xi) / delta;
    float qq;
    if (psi > 0.0f)
        qq = psi * cr->one_over_2h;
    else if (psi < 0.0f)
        qq = 0.2f * fabsf(psi) * cr->one_over_2h;
    else
        qq = s->ir->h * 0.001f * cr->one_over_2h;
    if (!(qq < 1.0f && fabsf(xi) < delta && (psi > 0.0f || contact)))
        return;

    float un = dux * s->xnb[ib] + dwz * s->znb[ib];
    float aa_r;
    if (!contact) {
        float c = s->cs[ia];
        if (un > 0.0f)
            aa_r = (0.01f * c * c * cr->ovbeta2 - c * un * cr->ovbeta) *
                   cr->one_over_h;
        else
            aa_r = 0.01f * (c * c * cr->ovbeta2) * cr->one_over_h;
    } else {
        float c = cr->cs0;
        if (un > 0.0f)
            aa_r = (0.01f * (0.5f * fabsf(c * c)) * cr->ovbeta2 -
                    c * un * cr->ovbeta) *
                   cr->one_over_h;
        else
            aa_r = (0.01f * 0.0f * cr->ovbeta2 - 10.0f * c * un * cr->ovbeta) *
                   cr->one_over_h;
        if (qq < 0.2f) {
            qq = s->ir->h * 0.001f * cr->one_over_2h;
            qq = qq * qq;
        }
    }
    float eps_z = (float)fabs(1.0f - s->zp[ib] / hswl);
    float dh = (s->up[ib] * s->up[ib] + s->wp[ib] * s->wp[ib]) /
               (2.0f * fabsf(cr->grz) * hswl);
    if (contact)
        eps_z = 1.0f + dh;
    else if (eps_z > (1.0f - 0.02f))
        eps_z = 1.0f;
    else if (s->zp[ia] > hswl)
        eps_z = 0.02f + dh;
    else
        eps_z = 0.02f + eps_z + dh;
    float eps_v = un > 0.0f ? 0.0f : 40.0f * fabsf(un) / cr->cs0;
    if (eps_v > 1.0f)
        eps_v = 1.0f;
    float aap = aa_r * (eps_z + eps_v);
    float qfac = (1.0f - qq) / sqrtf(qq);
    float mf = cr->vnorm_mass;
    float fb =
        0.5f * (1.0f + cosf(cr->pi * fabsf(xi) / delta)) * (aap * qfac) * mf;
    *fxbp = s->xnb[ib] * fb;
    *fzbp = s->znb[ib] * fb;
    if (contact)
        contact_friction(s, ia, ib, aap * qfac * mf, prx, dux, dwz, fxbp,
                         fzbp);
}
