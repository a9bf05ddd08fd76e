/* write_microsph.c -- MICROSPH, only with the Micro-SPH block
 * (legacy_f/gen/write_MICROSPH.f; docs/microsph.md): the options for the
 * solver, one item per line, a keyword and its values, written as
 * gfortran's list-directed write(u,*) 'keyword', values does it (a
 * character item, then the numeric fields of compat/io/fortran_format.h).
 * viscosity and beta always hold N values: viscosity defaults to the
 * deck's viscosity value for every phase (one value = every phase), beta
 * to 0 (one value = the coloured phase only).  A circle region is written
 * as kind 2 with the values xc zc r 0.  Then, only when the block has a
 * geometry keyword (so that the file of any other block is as before), the
 * geometry: ceiling (1 and U, or 0 0), ncylinder, one line per cylinder
 * (xc zc r, REAL*8) and fluid_offset (sx sz, REAL*8; 0 0 when not
 * given). */
#include <stdio.h>

#include "fortran_format.h"
#include "gen_write.h"

/* the fields of write(f,*) 'key', values */
static void put_key(FILE *f, const char *key)
{
    char s[40];
    fort_list_char(key, s, (int)sizeof s);
    fputs(s, f);
}

static void put_int(FILE *f, int v)
{
    char s[13];
    fort_list_int(v, s);
    fputs(s, f);
}

static void put_real(FILE *f, float v)
{
    char s[18];
    fort_list_real4(v, s);
    fputs(s, f);
}

static void put_double(FILE *f, double v)
{
    char s[27];
    fort_list_real8(v, s);
    fputs(s, f);
}

/* whole lines: write(f,*) 'key', v (one integer, or n reals) */
static void line_int(FILE *f, const char *key, int v)
{
    put_key(f, key);
    put_int(f, v);
    fputc('\n', f);
}

static void line_reals(FILE *f, const char *key, int n, const float *v)
{
    put_key(f, key);
    for (int k = 0; k < n; k++)
        put_real(f, v[k]);
    fputc('\n', f);
}

static void line_doubles(FILE *f, const char *key, int n, const double *v)
{
    put_key(f, key);
    for (int k = 0; k < n; k++)
        put_double(f, v[k]);
    fputc('\n', f);
}

int write_microsph(struct gen_state *g)
{
    FILE *f;
    float vis[MS_NPHMAX], bet[MS_NPHMAX];
    int k;

    for (k = 0; k < g->ms_nph; k++) {
        if (g->ms_nvis == 0)
            vis[k] = g->viscos_val;
        else if (g->ms_nvis == 1)
            vis[k] = g->ms_vis[0];
        else
            vis[k] = g->ms_vis[k];
        if (g->ms_nbeta == 0)
            bet[k] = 0.f;
        else if (g->ms_nbeta == 1)
            bet[k] = k + 1 == g->ms_icol ? g->ms_beta[0] : 0.f;
        else
            bet[k] = g->ms_beta[k];
    }

    GEN_TRY(open_out(g, "MICROSPH", &f));
    line_int(f, "nphase", g->ms_nph);
    line_int(f, "coloured_phase", g->ms_icol);
    line_reals(f, "sigma", 1, &g->ms_sigma);
    line_reals(f, "eps_n", 1, &g->ms_epsn);
    line_int(f, "adhesion_model", g->ms_iadh);
    line_reals(f, "gamma", 1, &g->ms_gamma);
    line_reals(f, "gravity", 2, g->ms_grav);
    line_reals(f, "body_force", 2, g->ms_body);
    line_reals(f, "interface_label", 2, g->ms_label);
    line_reals(f, "viscosity", g->ms_nph, vis);
    line_reals(f, "beta", g->ms_nph, bet);
    line_int(f, "nregion", g->ms_nreg);
    for (k = 0; k < g->ms_nreg; k++) {
        put_key(f, "region");
        put_int(f, g->ms_rph[k]);
        put_int(f, g->ms_rkind[k]);
        for (int j = 0; j < 4; j++)
            put_real(f, g->ms_rval[k][j]);
        fputc('\n', f);
    }
    if (g->ms_ln[14] > 0 || g->ms_ln[15] > 0 || g->ms_ln[16] > 0) {
        put_key(f, "ceiling");
        put_int(f, g->ms_ln[14] > 0 ? 1 : 0);
        put_real(f, g->ms_uceil);
        fputc('\n', f);
        line_int(f, "ncylinder", g->ms_ncyl);
        for (k = 0; k < g->ms_ncyl; k++)
            line_doubles(f, "cylinder", 3, g->ms_cyl[k]);
        line_doubles(f, "fluid_offset", 2, g->ms_off);
    }
    /* only when given, so that every other MICROSPH stays as it was: the
     * treatment and the box N dx, L dz whose sides are the wall surfaces */
    if (g->ms_ln[17] > 0) {
        float box[2] = {(float)(g->ncx * g->dx), (float)(g->ncz * g->dz)};
        put_key(f, "wall_treatment");
        put_int(f, g->ms_iwall);
        put_real(f, box[0]);
        put_real(f, box[1]);
        fputc('\n', f);
    }
    if (g->ms_ln[18] > 0)
        line_reals(f, "viscous_eta", 1, &g->ms_eta);
    return close_out(g, "MICROSPH", f);
}
