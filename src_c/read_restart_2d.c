/* read_restart_2d.c -- one line (I8,E16.8,I8,E16.8): step, time, PART
 * counter, dt (spec file-formats.md 3.5, 4.6; twin of
 * legacy_f/read_restart_2D.f). */
#include "read_restart_2d.h"

#include <stdlib.h>
#include <string.h>

#include "fortran_read.h"
#include "list_directed.h"

int read_restart_2d(struct sph_state *s)
{
    char *text;
    long size;
    msph_error *e = &s->err;
    if (ld_load_file("RESTART", &text, &size, e) != MSPH_OK)
        return msph_error_set(e, MSPH_EIO, "RESTART", 0, NULL,
                              "cannot open the file, needed by start option "
                              "1, 2 or 3 (INDAT line 37)");
    const char *item = "itime, time, ngrab, dt";
    if (size == 0) {
        free(text);
        return msph_error_set(e, MSPH_EINPUT, "RESTART", 1, item,
                              "missing (empty file)");
    }
    char line[49];
    long n = strcspn(text, "\n");
    if (n > 48)
        n = 48;
    memset(line, ' ', 48);
    memcpy(line, text, (size_t)n);
    line[48] = '\0';
    free(text);
    long it, ng;
    float tr, dtr;
    int blank = strspn(line, " ") == 48;
    if (blank || fort_read_int(line, 8, &it) ||
        fort_read_real4(line + 8, 16, 8, &tr) ||
        fort_read_int(line + 24, 8, &ng) ||
        fort_read_real4(line + 32, 16, 8, &dtr)) {
        char shown[49];
        memcpy(shown, line, 49);
        for (int k = 47; k >= 0 && shown[k] == ' '; k--)
            shown[k] = '\0';
        return msph_error_set(e, MSPH_EINPUT, "RESTART", 1, item,
                              "not in the layout (I8,E16.8,I8,E16.8): \"%s\"",
                              shown);
    }
    if (it < 0 || ng < 0 || ng > 9999)
        return msph_error_set(e, MSPH_EINPUT, "RESTART", 1, "itime, ngrab",
                              "must be >= 0 (and ngrab <= 9999)");
    if (it > 0) {
        if (!(dtr > 0.0f))
            return msph_error_set(e, MSPH_EINPUT, "RESTART", 1, "dt",
                                  "must be positive");
        s->si->itime = (int)it;
        s->si->ngrab = (int)ng;
        s->sr->time = tr;
        s->ir->dt = dtr;
    }
    return MSPH_OK;
}
