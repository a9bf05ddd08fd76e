/* ask_object.c -- the "add a floating body?" question of the BOX and
 * BEACH blocks and the body loop it opens (legacy_f/gen/ask_object.f;
 * spec deck-format.md 3.1 B9, 3.2 C11, 4.6): while the answer is 1, one
 * floating-body sub-block (floating_body_2d), then "another floating
 * body?".  Any answer other than 1 means "no", as in the legacy
 * (check_flag).  The legacy stops at a 41st body (deck-format.md 4.6, 8):
 * refused at the "another" answer that asks for it. */
#include "gen_deck.h"
#include "gen_msg.h"

int ask_object(struct gen_state *g, const char *item, const char *prompt,
               int *iopt)
{
    int j, n;
    gen_log_a(g, prompt);
    GEN_TRY(ld_read(&g->rd, "I", item, g->err));
    *iopt = g->rd.vi[0];
    gen_log_list(g, "i", *iopt);
    check_flag(g, *iopt, g->rd.ln[0], item);
    if (*iopt != 1)
        return MSPH_OK;
    gen_log_list(g, "ci", " nbfm ", g->nbfm);
    for (n = 1;; n++) {
        GEN_TRY(floating_body_2d(g, n));
        GEN_TRY(ask_flag(g, "add another floating body",
                         " Add another floating body (1 = yes) ?", &j));
        if (j != 1)
            break;
        if (g->nbody >= GEN_NBODY_MAX)
            return gen_fail(g, MSPH_EINPUT, g->rd.ln[0],
                            "add another floating body",
                            "a body number %s: the legacy generator "
                            "stops for more than %s floating bodies (spec "
                            "deck-format.md 4.6, 8)",
                            fmt_int(GEN_NBODY_MAX + 1).s,
                            fmt_int(GEN_NBODY_MAX).s);
    }
    return MSPH_OK;
}
