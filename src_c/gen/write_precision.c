/* write_precision.c -- precision_kind.2D (a Micro-SPH addition,
 * legacy_f/gen/write_precision.f; docs/decks.md 4, spec file-formats.md
 * 5): the XZ kind the solver must use for positions, from the last deck
 * answer (1 -> 4, 2 -> 8), as '(I12,A)'. */
#include <stdio.h>

#include "fortran_format.h"
#include "gen_write.h"

int write_precision(struct gen_state *g)
{
    FILE *f;
    int kind_xz;
    char iw[13];

    if (g->i_Precision == 2)
        kind_xz = 8;
    else
        kind_xz = 4;
    GEN_TRY(open_out(g, "precision_kind.2D", &f));
    fort_iw(kind_xz, 12, iw);
    fprintf(f,
            "%s   XZ kind of the solver positions: 4 single, 8 double "
            "(deck answer 1 / 2)\n",
            iw);
    return close_out(g, "precision_kind.2D", f);
}
