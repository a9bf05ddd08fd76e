/* msph_skipbl.c -- Micro-SPH block: moves the position over blanks, tabs
 * and carriage returns of the current line (legacy_f/gen/msph_skipbl.f). */
#include "gen_msph.h"

void msph_skipbl(struct gen_state *g)
{
    ld_reader *rd = &g->rd;
    while (rd->pos < rd->len) {
        char c = rd->line[rd->pos];
        if (c != ' ' && c != '\t' && c != '\r')
            break;
        rd->pos++;
    }
}
