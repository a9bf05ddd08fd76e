/* run_folder.c -- reading a finished Micro-SPH run folder for make
 * validate: INDAT (spec file-formats.md 2.1), MICROSPH (docs/microsph.md)
 * and the snapshots PART_nnnn / CPART_nnnn through compare/legacy_files. */
#include "run_folder.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int load(const char *path, lf_file *f, msph_error *e)
{
    memset(f, 0, sizeof *f);
    f->kind = lf_kind_of_name(path);
    int st = util_read_file(path, &f->bytes, &f->nbytes, e);
    if (st != MSPH_OK)
        return st;
    return lf_parse(f, path, e);
}

int rf_read_indat(const char *dir, struct rf_indat *in, msph_error *e)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/INDAT", dir);
    lf_file f;
    int st = load(path, &f, e);
    if (st != MSPH_OK)
        return st;
    if (f.nrows < 32) {
        msph_error_set(e, MSPH_EINPUT, path, 0, NULL, "%ld lines, expected 47",
                       f.nrows);
        lf_free(&f);
        return MSPH_EINPUT;
    }
    const double *v = f.v; /* one value per line, line n at v[n - 1] */
    in->kernel = (int)v[0];
    in->viscosity = (int)v[3];
    in->ibc = (int)v[4];
    in->periodic_x = (int)v[5];
    in->lattice = (int)v[8];
    in->B = v[11];
    in->rho0 = v[15];
    in->viscos = v[16];
    in->vlx = v[18];
    in->vlz = v[20];
    in->dx = v[21];
    in->dz = v[23];
    in->h = v[24];
    in->np = (long)v[25];
    in->nb = (long)v[26];
    in->nbf = (long)v[27];
    in->tmax = v[30];
    in->out = v[31];
    in->kernel_correction = f.nrows >= 40 ? (int)v[39] : 0;
    lf_free(&f);
    return MSPH_OK;
}

int rf_read_microsph(const char *dir, struct rf_microsph *ms, msph_error *e)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/MICROSPH", dir);
    char *text;
    long n;
    int st = util_read_file(path, &text, &n, e);
    if (st != MSPH_OK)
        return st;
    memset(ms, 0, sizeof *ms);
    ms->coloured_phase = 1;
    int line = 0, have_sigma = 0;
    for (char *p = text, *next; p < text + n; p = next) {
        char *end = strchr(p, '\n');
        next = end ? end + 1 : text + n;
        if (end)
            *end = '\0';
        line++;
        char key[32];
        int used;
        if (sscanf(p, "%31s%n", key, &used) != 1)
            continue;
        const char *rest = p + used;
        int ok = 1;
        if (!strcmp(key, "wall_treatment")) {
            ok = sscanf(rest, "%d %lf %lf", &ms->wall_treatment,
                        &ms->wall_box[0], &ms->wall_box[1]) == 3;
        } else if (!strcmp(key, "sigma")) {
            ok = sscanf(rest, "%lf", &ms->sigma) == 1;
            have_sigma = ok;
        } else if (!strcmp(key, "body_force")) {
            ok = sscanf(rest, "%lf %lf", &ms->body_force[0],
                        &ms->body_force[1]) == 2;
        } else if (!strcmp(key, "coloured_phase")) {
            ok = sscanf(rest, "%d", &ms->coloured_phase) == 1;
        } else if (!strcmp(key, "region")) {
            int phase, kind;
            double a, b, c, d;
            ok = sscanf(rest, "%d %d %lf %lf %lf %lf", &phase, &kind, &a, &b,
                        &c, &d) == 6;
            if (ok && kind == 2) {
                ms->disc = (struct rf_disc){phase, a, b, c};
                ms->ndisc++;
            }
        }
        if (!ok) {
            msph_error_set(e, MSPH_EINPUT, path, line, NULL,
                           "cannot read the values of %s", key);
            free(text);
            return MSPH_EINPUT;
        }
    }
    free(text);
    if (!have_sigma)
        return msph_error_set(e, MSPH_EINPUT, path, 0, NULL, "no sigma line");
    return MSPH_OK;
}

int rf_count_frames(const char *dir)
{
    int k = 0;
    for (;;) {
        char path[1024];
        snprintf(path, sizeof path, "%s/PART_%04d", dir, k + 1);
        if (util_path_type(path) != 2)
            return k;
        k++;
    }
}

int rf_load_frame(const char *dir, int k, long np, struct rf_frame *f,
                  msph_error *e)
{
    char path[1024];
    memset(f, 0, sizeof *f);
    const char *name[2] = {"PART", "CPART"};
    lf_file *t[2] = {&f->part, &f->cpart};
    int ncols[2] = {7, 8};
    for (int w = 0; w < 2; w++) {
        snprintf(path, sizeof path, "%s/%s_%04d", dir, name[w], k);
        int st = load(path, t[w], e);
        if (st == MSPH_OK && (t[w]->nrows != np || t[w]->ncols != ncols[w]))
            st = msph_error_set(e, MSPH_EINPUT, path, 0, NULL,
                                "%ld rows of %d columns, expected %ld of %d",
                                t[w]->nrows, t[w]->ncols, np, ncols[w]);
        if (st != MSPH_OK) {
            rf_free_frame(f);
            return st;
        }
    }
    return MSPH_OK;
}

void rf_free_frame(struct rf_frame *f)
{
    lf_free(&f->part);
    lf_free(&f->cpart);
}

/* a particle table DIR/NAME with np rows of 7 columns */
static int load_table(const char *dir, const char *name, long np, lf_file *t,
                      msph_error *e)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    int st = load(path, t, e);
    if (st == MSPH_OK && (t->nrows != np || t->ncols != 7))
        st = msph_error_set(e, MSPH_EINPUT, path, 0, NULL,
                            "%ld rows of %d columns, expected %ld of 7",
                            t->nrows, t->ncols, np);
    if (st != MSPH_OK)
        lf_free(t);
    return st;
}

int rf_load_part(const char *dir, int k, long np, lf_file *part,
                 msph_error *e)
{
    char name[32];
    snprintf(name, sizeof name, "PART_%04d", k);
    return load_table(dir, name, np, part, e);
}

int rf_load_ipart(const char *dir, long np, lf_file *ipart, msph_error *e)
{
    return load_table(dir, "IPART", np, ipart, e);
}

void rf_free_part(lf_file *part) { lf_free(part); }

int rf_read_times(const char *dir, double **t, int *n, msph_error *e)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/DT", dir);
    char *text;
    long nbytes;
    int st = util_read_file(path, &text, &nbytes, e);
    if (st != MSPH_OK)
        return st;
    long cap = 1;
    for (long i = 0; i < nbytes; i++)
        cap += text[i] == '\n';
    *t = malloc(cap * sizeof **t);
    *n = 0;
    if (!*t) {
        free(text);
        return msph_error_set(e, MSPH_ENOMEM, path, 0, NULL, "out of memory");
    }
    int line = 0;
    for (char *p = text, *next; p < text + nbytes; p = next) {
        char *end = memchr(p, '\n', text + nbytes - p);
        next = end ? end + 1 : text + nbytes;
        if (end)
            *end = '\0';
        if (++line == 1)
            continue; /* the header " time dt1 dt2 dt_new" */
        double v;
        if (sscanf(p, "%lf", &v) != 1) {
            if (strspn(p, " \r\t") == strlen(p))
                continue;
            msph_error_set(e, MSPH_EINPUT, path, line, NULL,
                           "no time in the first column");
            free(*t);
            *t = NULL;
            free(text);
            return MSPH_EINPUT;
        }
        (*t)[(*n)++] = v;
    }
    free(text);
    return MSPH_OK;
}
