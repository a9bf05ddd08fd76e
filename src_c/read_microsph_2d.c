/* read_microsph_2d.c -- MICROSPH: one item per line, a keyword and its
 * list-directed values in a fixed order (docs/microsph.md); the values are
 * converted as gfortran's list-directed READ does (compat/io/list_directed);
 * then H = 2h, the adhesion kernel factors and the capillary and viscous
 * time-step limits (spec microsph.md 3, 4; twin of
 * legacy_f/read_microsph_2D.f). */
#include "read_microsph_2d.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "adhesion_kernel.h"
#include "list_directed.h"

#define MAXTOK 40

struct mline {
    char raw[256];  /* the line as written, trailing blanks removed */
    char text[256]; /* tokenised in place */
    int line;
    int ntok;
    char tok[MAXTOK][64];
};

static int bad(struct sph_state *s, int line, const char *item, const char *msg)
{
    return msph_error_set(&s->err, MSPH_EINPUT, "MICROSPH", line, item, "%s",
                          msg);
}

/* the next line of the file split into blank-separated tokens */
/* next_line and parse are the C twins of legacy_f/msph_line_2D.f (the
 * next line of an item) and msph_check_2D.f (its keyword and values) */
static int next_line(struct sph_state *s, const char *text, long size,
                     long *pos, struct mline *ml, const char *item)
{
    if (*pos >= size)
        return bad(s, ml->line + 1, item, "missing (the file ends here)");
    long n = 0;
    while (*pos + n < size && text[*pos + n] != '\n')
        n++;
    long keep = n < 255 ? n : 255;
    memcpy(ml->text, text + *pos, (size_t)keep);
    ml->text[keep] = '\0';
    memcpy(ml->raw, ml->text, (size_t)keep + 1);
    for (long k = keep - 1; k >= 0 && (ml->raw[k] == ' ' || ml->raw[k] == '\r');
         k--)
        ml->raw[k] = '\0';
    *pos += n + 1;
    ml->line++;
    ml->ntok = 0;
    for (char *p = strtok(ml->text, " \t\r,"); p && ml->ntok < MAXTOK;
         p = strtok(NULL, " \t\r,"))
        snprintf(ml->tok[ml->ntok++], 64, "%s", p);
    return MSPH_OK;
}

/* the keyword and types ('I' int, 'R' real) of the line; value k goes
 * to iv[k] or rv[k] as its type says */
static int parse(struct sph_state *s, struct mline *ml, const char *key,
                 const char *types, int *iv, float *rv)
{
    int n = (int)strlen(types),
        ok = ml->ntok >= n + 1 && strcmp(ml->tok[0], key) == 0;
    for (int k = 0; ok && k < n; k++) {
        const char *t = ml->tok[k + 1];
        if (types[k] == 'I')
            ok = ld_conv_int(t, (int)strlen(t), &iv[k]) == 0;
        else
            ok = ld_conv_real4(t, (int)strlen(t), &rv[k]) == 0;
    }
    if (ok)
        return MSPH_OK;
    char msg[400];
    snprintf(msg, sizeof msg, "expected \"%s values...\", found \"%s\"", key,
             ml->raw);
    return bad(s, ml->line, key, msg);
}

/* the next line, which must hold key and values of the given types */
static int item(struct sph_state *s, const char *text, long size, long *pos,
                struct mline *ml, const char *key, const char *types, int *iv,
                float *rv)
{
    int st = next_line(s, text, size, pos, ml, key);
    return st == MSPH_OK ? parse(s, ml, key, types, iv, rv) : st;
}

static int read_items(struct sph_state *s, const char *text, long size)
{
    int st;
    struct sph_msph_i *mi = s->mi;
    struct sph_msph_r *mr = s->mr;
    struct mline ml = {.line = 0};
    long pos = 0;
    int iv[8];
    float rv[8];
    char types[16];
    if ((st = item(s, text, size, &pos, &ml, "nphase", "I", iv, rv)) != MSPH_OK)
        return st;
    mi->nphase = iv[0];
    if (mi->nphase < 1 || mi->nphase > NPHASE_MAX)
        return bad(s, ml.line, "nphase", "must lie in 1..8");
    if ((st = item(s, text, size, &pos, &ml, "coloured_phase", "I", iv, rv)) !=
        MSPH_OK)
        return st;
    mi->icolour_phase = iv[0];
    if (mi->icolour_phase < 1 || mi->icolour_phase > mi->nphase)
        return bad(s, ml.line, "coloured_phase", "must lie in 1..nphase");
    if ((st = item(s, text, size, &pos, &ml, "sigma", "R", iv, rv)) != MSPH_OK)
        return st;
    mr->sigma_st = rv[0];
    if (!(mr->sigma_st >= 0.0f))
        return bad(s, ml.line, "sigma", "must not be negative");
    if ((st = item(s, text, size, &pos, &ml, "eps_n", "R", iv, rv)) != MSPH_OK)
        return st;
    mr->eps_n = rv[0];
    if (!(mr->eps_n > 0.0f))
        return bad(s, ml.line, "eps_n", "must be positive");
    if ((st = item(s, text, size, &pos, &ml, "adhesion_model", "I", iv, rv)) !=
        MSPH_OK)
        return st;
    mi->i_adhesion_model = iv[0];
    if (mi->i_adhesion_model != 1 && mi->i_adhesion_model != 2)
        return bad(s, ml.line, "adhesion_model", "must be 1 or 2");
    if ((st = item(s, text, size, &pos, &ml, "gamma", "R", iv, rv)) != MSPH_OK)
        return st;
    mr->gamma_coh = rv[0];
    if (!(mr->gamma_coh >= 0.0f))
        return bad(s, ml.line, "gamma", "must not be negative");
    if ((st = item(s, text, size, &pos, &ml, "gravity", "RR", iv, rv)) !=
        MSPH_OK)
        return st;
    s->cr->grx = rv[0];
    s->cr->grz = rv[1];
    if ((st = item(s, text, size, &pos, &ml, "body_force", "RR", iv, rv)) !=
        MSPH_OK)
        return st;
    mr->body_fx = rv[0];
    mr->body_fz = rv[1];
    if ((st = item(s, text, size, &pos, &ml, "interface_label", "RR", iv,
                   rv)) != MSPH_OK)
        return st;
    mr->clabel_min = rv[0];
    mr->clabel_max = rv[1];
    int np = mi->nphase;
    memset(types, 'R', (size_t)np);
    types[np] = '\0';
    if ((st = item(s, text, size, &pos, &ml, "viscosity", types, iv, rv)) !=
        MSPH_OK)
        return st;
    memcpy(mr->visc_phase, rv, (size_t)np * sizeof(float));
    if ((st = item(s, text, size, &pos, &ml, "beta", types, iv, rv)) != MSPH_OK)
        return st;
    memcpy(mr->beta_phase, rv, (size_t)np * sizeof(float));
    mi->i_visc_phases = 0;
    for (int k = 0; k < np; k++) {
        if (!(mr->visc_phase[k] >= 0.0f))
            return bad(s, ml.line - 1, "viscosity", "must not be negative");
        if (!(mr->beta_phase[k] >= 0.0f))
            return bad(s, ml.line, "beta", "must not be negative");
        if (mr->visc_phase[k] != mr->visc_phase[0])
            mi->i_visc_phases = 1;
    }
    if ((st = item(s, text, size, &pos, &ml, "nregion", "I", iv, rv)) !=
        MSPH_OK)
        return st;
    mi->nregion = iv[0];
    if (mi->nregion < 0 || mi->nregion > NREGION_MAX)
        return bad(s, ml.line, "nregion", "must lie in 0..32");
    for (int k = 0; k < mi->nregion; k++) {
        if ((st = item(s, text, size, &pos, &ml, "region", "IIRRRR", iv, rv)) !=
            MSPH_OK)
            return st;
        mi->iregion_phase[k] = iv[0];
        mi->iregion_kind[k] = iv[1];
        if (iv[0] < 1 || iv[0] > np)
            return bad(s, ml.line, "region phase", "must lie in 1..nphase");
        if (iv[1] != 1 && iv[1] != 2)
            return bad(s, ml.line, "region kind",
                       "must be 1 (rectangle) or 2 (circle)");
        memcpy(mr->region_val[k], rv + 2, 4 * sizeof(float)); /* after IPHASE, KIND */
        mi->iregion_line[k] = ml.line;
    }
    /* the geometry lines that may follow (ceiling, ncylinder, cylinder,
     * fluid_offset) describe what the generator put into IPART; they are
     * not needed here and are skipped; the wall treatment, the last line
     * when the block gave one (docs/microsph.md "Wall treatment") */
    mi->i_wall = 0;
    mi->i_wall_top = 0;
    mi->n_wall_cyl = 0;
    mr->visc_eta = 0.0f;
    while (pos < size) {
        if ((st = next_line(s, text, size, &pos, &ml, "wall_treatment")) !=
            MSPH_OK)
            return st;
        const char *key = ml.ntok > 0 ? ml.tok[0] : "";
        if (strcmp(key, "ceiling") == 0) {
            if ((st = parse(s, &ml, "ceiling", "IR", iv, rv)) != MSPH_OK)
                return st;
            mi->i_wall_top = iv[0] == 1;
        } else if (strcmp(key, "cylinder") == 0) {
            if ((st = parse(s, &ml, "cylinder", "RRR", iv, rv)) != MSPH_OK)
                return st;
            if (mi->n_wall_cyl >= NPHASE_MAX)
                return bad(s, ml.line, "cylinder", "more than 8 cylinders");
            int k = mi->n_wall_cyl++;
            mr->wall_cx[k] = rv[0];
            mr->wall_cz[k] = rv[1];
            mr->wall_cr[k] = rv[2];
        } else if (strcmp(key, "viscous_eta") == 0) {
            if ((st = parse(s, &ml, "viscous_eta", "R", iv, rv)) != MSPH_OK)
                return st;
            if (!(rv[0] > 0.0f && rv[0] <= 1.0f))
                return bad(s, ml.line, "viscous_eta", "must lie in (0, 1]");
            mr->visc_eta = rv[0];
        } else if (strcmp(key, "wall_treatment") == 0) {
            if ((st = parse(s, &ml, "wall_treatment", "IRR", iv, rv)) !=
                MSPH_OK)
                return st;
            if (iv[0] < 0 || iv[0] > 2)
                return bad(s, ml.line, "wall_treatment", "must lie in 0..2");
            mi->i_wall = iv[0];
            mr->wall_xw = rv[1];
            mr->wall_zw = rv[2];
        }
    }
    return MSPH_OK;
}

int read_microsph_2d(struct sph_state *s)
{
    struct sph_msph_i *mi = s->mi;
    struct sph_msph_r *mr = s->mr;
    mi->i_microsph = 0;
    mi->i_visc_phases = 0;
    mr->visc_pair = s->ir->viscos_val;
    char *text;
    long size;
    msph_error ignore;
    if (ld_load_file("MICROSPH", &text, &size, &ignore) != MSPH_OK)
        return MSPH_OK;
    mi->i_microsph = 1;
    int st = read_items(s, text, size);
    free(text);
    if (st != MSPH_OK)
        return st;
    if (s->ii->IBC == 1 && s->cr->grz == 0.0f)
        return bad(s, 7, "gravity",
                   "repulsive (Monaghan) boundaries need g_z /= 0");

    float h = s->ir->h, pi_s = 4.0f * atanf(1.0f);
    adhesion_kernel_constants(mr, h);
    mr->dt_capillary = 0.0f;
    if (mr->sigma_st > 0.0f)
        mr->dt_capillary = 0.25f * sqrtf(s->ir->rho0 * h * h * h /
                                         (2.0f * pi_s * mr->sigma_st));
    float vmax = 0.0f;
    for (int k = 0; k < mi->nphase; k++)
        if (mr->visc_phase[k] > vmax)
            vmax = mr->visc_phase[k];
    mr->dt_viscous = 0.0f;
    if (s->ii->i_viscos >= 2 && vmax > 0.0f)
        mr->dt_viscous = 0.125f * h * h / vmax;
    mr->visc_pair = mr->visc_phase[0];
    return MSPH_OK;
}
