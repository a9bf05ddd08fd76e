/* read_particles_2d.c -- the fixed 7E16.8 layout x, z, u, w, rho, p, m
 * (the pressure is recomputed later from rho); every field present and a
 * number, rho and m positive; x, z read into the XZ kind, the rest into
 * single (spec file-formats.md 2.2; twin of legacy_f/read_particles_2D.f).
 * The file is read in blocks (line_reader), each field through the fast
 * path of fortran_read first; the error checks run only for the fields it
 * does not take. */
#include "read_particles_2d.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fortran_read.h"
#include "line_reader.h"

/* a position field, rounded once from the text to the XZ kind (single:
 * the value already read into v4) */
static void read_xz(const char *f, float v4, xz_t *v)
{
    if (MSPH_XZ_KIND == 8) {
        double d;
        if (fort_read_real8(f, 16, 8, &d) == 0)
            *v = (xz_t)d;
    } else {
        *v = v4;
    }
}

int read_particles_2d(struct sph_state *s, int ifile)
{
    static const char *names[7] = {"x", "z", "u", "w", "rho", "p", "m"};
    char fname[40];
    if (ifile == 0)
        snprintf(fname, sizeof fname, "IPART");
    else
        snprintf(fname, sizeof fname, "PART_%04d", ifile);
    msph_error *e = &s->err;
    line_reader lr;
    if (lr_open(&lr, fname) != 0)
        return msph_error_set(e, MSPH_EIO, fname, 0, "particles",
                              "cannot open the file");
    int st = MSPH_OK;
    for (int i = 1; i <= s->ii->np && st == MSPH_OK; i++) {
        const char *text;
        size_t n;
        int got = lr_next(&lr, &text, &n);
        if (got < 0) {
            st = msph_error_set(e, MSPH_EIO, fname, 0, "particles",
                                "cannot open the file");
            break;
        }
        if (got == 0) {
            st = msph_error_set(e, MSPH_EINPUT, fname, i, "particle",
                                "missing: the file ends before the np "
                                "particles that INDAT line 26 announces");
            break;
        }
        /* the line in place when it has the 112 columns, else a copy
         * padded with blanks */
        const char *line = text;
        char padded[7 * 16 + 1];
        if (n < 112) {
            memset(padded, ' ', sizeof padded);
            memcpy(padded, line, n);
            padded[112] = '\0';
            line = padded;
        }
        float v[7];
        for (int k = 0; k < 7 && st == MSPH_OK; k++) {
            if (fort_read_real4_quick(line + 16 * k, 16, 8, &v[k]) == 0)
                continue;
            char field[17], item[32];
            memcpy(field, line + 16 * k, 16);
            field[16] = '\0';
            snprintf(item, sizeof item, "field %d (%s)", k + 1, names[k]);
            if (strspn(field, " \t\r") == 16)
                st = msph_error_set(e, MSPH_EINPUT, fname, i, item,
                                    "blank (each of the 7 fields has 16 "
                                    "columns)");
            else if (fort_read_real4(field, 16, 8, &v[k]) || v[k] != v[k])
                st = msph_error_set(e, MSPH_EINPUT, fname, i, item,
                                    "not a number: \"%s\"", field);
        }
        if (st != MSPH_OK)
            break;
        read_xz(line, v[0], &s->xp[i]);
        read_xz(line + 16, v[1], &s->zp[i]);
        s->up[i] = v[2];
        s->wp[i] = v[3];
        s->rhop[i] = v[4];
        s->p[i] = v[5];
        s->pm[i] = v[6];
        if (!(s->rhop[i] > 0.0f))
            st = msph_error_set(e, MSPH_EINPUT, fname, i, "field 5 (rho)",
                                "density must be positive");
        else if (!(s->pm[i] > 0.0f))
            st = msph_error_set(e, MSPH_EINPUT, fname, i, "field 7 (m)",
                                "mass must be positive");
    }
    lr_close(&lr);
    return st;
}
