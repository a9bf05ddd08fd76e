/* write_normals.c -- NORMALS.init, Monaghan boundaries only
 * (legacy_f/gen/write_NORMALS.f; spec file-formats.md 2.3): per boundary
 * particle the normal, own index, 0, previous and next neighbour, and the
 * position rounded to single, in
 * format(2(E16.8,' '),4(I6,' '),4(E16.8,' ')): every field is followed by
 * one blank. */
#include <stdio.h>

#include "fortran_format.h"
#include "gen_write.h"

int write_normals(struct gen_state *g)
{
    FILE *f;
    char e[17], iw[8];
    GEN_TRY(open_out(g, "NORMALS.init", &f));
    for (int i = 1; i <= g->nb; i++) {
        fort_e16_8(g->xnb[i], e);
        fprintf(f, "%s ", e);
        fort_e16_8(g->znb[i], e);
        fprintf(f, "%s ", e);
        fort_iw(i, 6, iw);
        fprintf(f, "%s ", iw);
        fort_iw(0, 6, iw);
        fprintf(f, "%s ", iw);
        fort_iw(g->iprev[i], 6, iw);
        fprintf(f, "%s ", iw);
        fort_iw(g->inext[i], 6, iw);
        fprintf(f, "%s ", iw);
        fort_e16_8((float)g->xp[i], e);
        fprintf(f, "%s ", e);
        fort_e16_8((float)g->zp[i], e);
        fprintf(f, "%s \n", e);
    }
    return close_out(g, "NORMALS.init", f);
}
