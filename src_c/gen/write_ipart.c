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
    /* the lines go out in blocks, one fwrite each */
    char lines[256 * (7 * 16 + 1)];
    size_t len = 0;
    for (int i = 1; i <= g->np; i++) {
        double v[7] = {g->xp[i],   g->zp[i], g->up[i], g->wp[i],
                       g->rhop[i], g->pp[i], g->pm[i]};
        len += (size_t)fort_e16_8_record(v, 7, lines + len);
        if (len + 7 * 16 + 1 > sizeof lines || i == g->np) {
            fwrite(lines, 1, len, f);
            len = 0;
        }
    }
    int rc = close_out(g, "IPART", f);
    free(buf);
    return rc;
}
