/* poute_2d.c -- snapshot files in the legacy layouts: np lines 7E16.8 of
 * x, z, u, w, rho, p, m; one list-directed DT line (time, dt1, dt2,
 * dtnew); Floating_Bodies.RESTART = "0 / 0"; VORT = one E16.8 per
 * particle, 0 for boundary particles (spec file-formats.md 3.1-3.3, 3.6;
 * twin of legacy_f/poute_2D.f).  File names are I4.4-numbered like the
 * legacy's ("****" above 9999).  Whole files appear at once (atomic_file);
 * the DT line is appended in one write. */
#include "poute_2d.h"

#include <stdio.h>
#include <stdlib.h>

#include "atomic_file.h"
#include "fortran_format.h"
#include "poute_microsph_2d.h"

static int io_error(struct sph_state *s, const char *name, const char *what)
{
    return msph_error_set(&s->err, MSPH_EIO, name, 0, NULL, "%s", what);
}

/* "PREFIX" + the counter in I4.4 */
static void numbered(char *out, int outsz, const char *prefix, int n)
{
    if (n >= 0 && n <= 9999)
        snprintf(out, (size_t)outsz, "%s%04d", prefix, n);
    else
        snprintf(out, (size_t)outsz, "%s****", prefix);
}

static int write_particles(struct sph_state *s, const char *name)
{
    atomic_file f;
    if (atomic_open(&f, name, &s->err) != MSPH_OK)
        return s->err.status;
    FILE *fp = f.fp;
    char line[7 * 16 + 2];
    for (int i = 1; i <= s->ii->np; i++) {
        double v[7] = {s->xp[i],   s->zp[i], s->up[i], s->wp[i],
                       s->rhop[i], s->p[i],  s->pm[i]};
        for (int k = 0; k < 7; k++)
            fort_e16_8(v[k], line + 16 * k);
        line[7 * 16] = '\n';
        line[7 * 16 + 1] = '\0';
        fputs(line, fp);
    }
    return atomic_close(&f, &s->err);
}

static int write_vorticity(struct sph_state *s, const char *name)
{
    atomic_file f;
    if (atomic_open(&f, name, &s->err) != MSPH_OK)
        return s->err.status;
    FILE *fp = f.fp;
    char field[17];
    for (int i = 1; i <= s->ii->np; i++) {
        float w = i <= s->ii->nb ? 0.0f : s->vort_a[i] - s->vort_b[i];
        fort_e16_8(w, field);
        fprintf(fp, "%s\n", field);
    }
    return atomic_close(&f, &s->err);
}

int poute_2d(struct sph_state *s, int ikind)
{
    char name[40];
    if (ikind == 1)
        numbered(name, sizeof name, "PART_", s->si->ngrab);
    else if (ikind == 2)
        numbered(name, sizeof name, "DETPART_", s->si->ngrabdet);
    else
        snprintf(name, sizeof name, "EPART");
    int st = write_particles(s, name);
    if (st != MSPH_OK)
        return st;

    FILE *fp = fopen("DT", "a");
    if (fp == NULL)
        return io_error(s, "DT", "cannot append to the file");
    char f[4][18];
    fort_list_real4(s->sr->time, f[0]);
    fort_list_real4(s->sr->dt1, f[1]);
    fort_list_real4(s->sr->dt2, f[2]);
    fort_list_real4(s->sr->dtnew, f[3]);
    fprintf(fp, "%s%s%s%s\n", f[0], f[1], f[2], f[3]);
    if (fclose(fp) != 0)
        return io_error(s, "DT", "write error");

    if (ikind == 1 && s->ii->i_vort == 1) {
        char vname[40];
        numbered(vname, sizeof vname, "VORT_", s->si->ngrab);
        if ((st = write_vorticity(s, vname)) != MSPH_OK)
            return st;
    }

    if (s->mi->i_microsph == 1 && (st = poute_microsph_2d(s, ikind)) != MSPH_OK)
        return st;

    atomic_file fb;
    if (atomic_open(&fb, "Floating_Bodies.RESTART", &s->err) != MSPH_OK)
        return s->err.status;
    char i0[13];
    fort_list_int(0, i0);
    fprintf(fb.fp, "%s\n%s\n", i0, i0);
    return atomic_close(&fb, &s->err);
}
