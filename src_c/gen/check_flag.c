/* check_flag.c -- a yes/no answer other than 0 or 1 is taken as "no", as
 * by the legacy (legacy_f/gen/check_flag.f; spec deck-format.md 1: flags
 * are compared with 1); a note on the log says so. */
#include "gen_deck.h"
#include "gen_msg.h"

void check_flag(struct gen_state *g, int iflag, int iline, const char *item)
{
    if (iflag != 0 && iflag != 1)
        gen_log_printf(g,
                       " note: deck line %d: %s: answer %s taken as 0 "
                       "(no)",
                       iline, item, fmt_int(iflag).s);
}
