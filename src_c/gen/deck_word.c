/* deck_word.c -- a character answer (the paddle motion file name;
 * legacy_f/gen/deck_word.f; spec deck-format.md 1): the first token of
 * the next deck record, delimited by blanks, tabs, carriage returns or
 * commas, at most maxlen characters, copied into word (maxlen + 1
 * bytes).  The end of the deck, an empty line and a longer name are
 * refused (the legacy read would go on with the next line and shift the
 * deck). */
#include <stdio.h>
#include <string.h>

#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

int deck_word(struct gen_state *g, char *word, int maxlen, const char *item)
{
    ld_reader *rd = &g->rd;
    const char *s;
    int a, b;

    if (ld_next_record(rd) != 0)
        return gen_fail(g, MSPH_EINPUT, rd->lineno, item,
                        "end of the deck before this answer");
    s = rd->line;
    for (a = 0; a < rd->len && strchr(" \t\r,", s[a]) != NULL; a++)
        ;
    for (b = a; b < rd->len && strchr(" \t\r,", s[b]) == NULL; b++)
        ;
    if (b == a)
        return gen_fail(g, MSPH_EINPUT, rd->lineno, item,
                        "no file name on the line");
    if (b - a > maxlen)
        return gen_fail(g, MSPH_EINPUT, rd->lineno, item,
                        "the file name is longer than %s characters",
                        fmt_int(maxlen).s);
    snprintf(word, (size_t)maxlen + 1, "%.*s", b - a, s + a);
    return MSPH_OK;
}
