/* write_ipart.c -- IPART: one line per particle, 7E16.8: x, z (double),
 * u, w, rho, p, m (single) (legacy_f/gen/write_IPART.f; spec
 * file-formats.md 2.2). */
#include <stdio.h>
#include <stdlib.h>

#include "fortran_format.h"
#include "gen_write.h"

int write_ipart(struct gen_state *g)
{
    FILE *f;
    GEN_TRY(open_out(g, "IPART", &f));
    char *buf = malloc(1 << 20);
    if (buf != NULL)
        setvbuf(f, buf, _IOFBF, 1 << 20);
    char line[7 * 16 + 2];
    for (int i = 1; i <= g->np; i++) {
        fort_e16_8(g->xp[i], line);
        fort_e16_8(g->zp[i], line + 16);
        fort_e16_8(g->up[i], line + 32);
        fort_e16_8(g->wp[i], line + 48);
        fort_e16_8(g->rhop[i], line + 64);
        fort_e16_8(g->pp[i], line + 80);
        fort_e16_8(g->pm[i], line + 96);
        line[112] = '\n';
        line[113] = '\0';
        fputs(line, f);
    }
    int rc = close_out(g, "IPART", f);
    free(buf);
    return rc;
}
