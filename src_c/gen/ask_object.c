/* ask_object.c -- the "add a floating body?" question of the BOX and
 * BEACH blocks (legacy_f/gen/ask_object.f; spec deck-format.md 3.1 B9,
 * 3.2 C11, 4.6).  Floating bodies are outside the scope (issue 13): the
 * answer 1 is refused; any other answer means "no", as in the legacy
 * (check_flag).  The questions of the objects generated (walls,
 * obstacles, wavemakers, gates) are ask_flag's. */
#include "gen_deck.h"
#include "gen_msg.h"

int ask_object(struct gen_state *g, const char *item, const char *prompt,
               int *iopt)
{
    gen_log_a(g, prompt);
    GEN_TRY(ld_read(&g->rd, "I", item, g->err));
    *iopt = g->rd.vi[0];
    gen_log_list(g, "i", *iopt);
    if (*iopt == 1)
        return gen_fail(g, MSPH_ESCOPE, g->rd.ln[0], item,
                        "answer 1 is not supported by legacy_f (no "
                        "interior walls, obstacles, wavemakers, gates or "
                        "floating bodies); answer 0");
    check_flag(g, *iopt, g->rd.ln[0], item);
    return MSPH_OK;
}
