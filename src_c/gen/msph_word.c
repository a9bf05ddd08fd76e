/* msph_word.c -- Micro-SPH block: the next word of the current line (a
 * keyword, the kind of a region, END and MICRO-SPH;
 * legacy_f/gen/msph_word.f).  Blanks, tabs, CRs, commas and semicolons
 * before it are skipped; the word runs up to the next separator (blank,
 * tab, CR, comma, semicolon, '/'); a '/' is a word of its own; an empty
 * word at the end of the line.  The position is moved past it. */
#include "gen_msph.h"

static int is_sep(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == ',' || c == ';' ||
           c == '/';
}

void msph_word(struct gen_state *g, int *ist, int *n)
{
    ld_reader *rd = &g->rd;
    while (rd->pos < rd->len) {
        char c = rd->line[rd->pos];
        if (c != ' ' && c != '\t' && c != '\r' && c != ',' && c != ';')
            break;
        rd->pos++;
    }
    *ist = rd->pos;
    if (rd->pos < rd->len && rd->line[rd->pos] == '/') {
        rd->pos++;
        *n = 1;
        return;
    }
    while (rd->pos < rd->len && !is_sep(rd->line[rd->pos]))
        rd->pos++;
    *n = rd->pos - *ist;
}
