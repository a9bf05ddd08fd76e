/* read_objects_2d.c -- gate, wavemaker, Tsunami_Landslide.txt and
 * Floating_Bodies.txt must exist; a flag of 1 (moving objects, floating
 * bodies) is outside the scope (spec file-formats.md 2.4-2.7; twin of
 * legacy_f/read_objects_2D.f). */
#include "read_objects_2d.h"

#include <stdlib.h>

#include "list_directed.h"

int read_objects_2d(struct sph_state *s)
{
    static const char *files[4] = {"gate", "wavemaker", "Tsunami_Landslide.txt",
                                   "Floating_Bodies.txt"};
    msph_error *e = &s->err;
    for (int k = 0; k < 4; k++) {
        char *text;
        long size;
        if (ld_load_file(files[k], &text, &size, e) != MSPH_OK)
            return msph_error_set(e, MSPH_EIO, files[k], 0, NULL,
                                  "cannot open the file (written by "
                                  "SPHYSICSgen_2D)");
        ld_reader rd;
        ld_init(&rd, text, size, files[k]);
        int flag = 0;
        int st = ld_read_int(&rd, "object flag", &flag, e);
        int line = rd.ln[0];
        free(text);
        if (st != MSPH_OK)
            return st;
        if (flag == 1)
            return msph_error_set(e, MSPH_ESCOPE, files[k], line, "object flag",
                                  "1: moving objects and floating bodies "
                                  "are not supported");
    }
    return MSPH_OK;
}
