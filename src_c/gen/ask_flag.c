/* ask_flag.c -- a yes/no question of the object loops ("add a wall?",
 * "another wall?", "water in the flat region?" ...;
 * legacy_f/gen/ask_flag.f; spec deck-format.md 3.1, 3.2): 1 = yes, any
 * other answer means no (check_flag). */
#include "gen_deck.h"
#include "gen_msg.h"

int ask_flag(struct gen_state *g, const char *item, const char *prompt,
             int *iopt)
{
    gen_log_a(g, prompt);
    GEN_TRY(ld_read(&g->rd, "I", item, g->err));
    *iopt = g->rd.vi[0];
    gen_log_list(g, "i", *iopt);
    check_flag(g, *iopt, g->rd.ln[0], item);
    return MSPH_OK;
}
