/* riemann_keep_sums_2d.c -- the gradient sums of particle i kept as the previous evaluation's (the MUSCL slopes) and the Riemann sums zeroed (spec riemann-and-corrections.md 5.1, 7.2; twin of legacy_f/riemann_keep_sums_2D.f). */
#include "riemann_keep_sums_2d.h"


void riemann_keep_sums_2d(struct sph_state *s, int i)
{
    s->dudx_o[i] = s->dudx[i];
    s->dudz_o[i] = s->dudz[i];
    s->dwdx_o[i] = s->dwdx[i];
    s->dwdz_o[i] = s->dwdz[i];
    s->drhodx_o[i] = s->drhodx[i];
    s->drhodz_o[i] = s->drhodz[i];
    s->dTEdx_o[i] = s->dTEdx[i];
    s->dTEdz_o[i] = s->dTEdz[i];
    s->drudx_o[i] = s->drudx[i];
    s->drudz_o[i] = s->drudz[i];
    s->drwdx_o[i] = s->drwdx[i];
    s->drwdz_o[i] = s->drwdz[i];
    s->dEdx_o[i] = s->dEdx[i];
    s->dEdz_o[i] = s->dEdz[i];
    s->drhodx[i] = 0.0f;
    s->drhodz[i] = 0.0f;
    s->dTEdx[i] = 0.0f;
    s->dTEdz[i] = 0.0f;
    s->drudx[i] = 0.0f;
    s->drudz[i] = 0.0f;
    s->drwdx[i] = 0.0f;
    s->drwdz[i] = 0.0f;
    s->dEdx[i] = 0.0f;
    s->dEdz[i] = 0.0f;
}
