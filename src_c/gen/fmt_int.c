/* fmt_int.c -- an integer as left-adjusted text for messages
 * (legacy_f/gen/fmt_int.f: I24, adjustl, trimmed by the callers). */
#include <stdio.h>

#include "gen_msg.h"

struct fmt_txt fmt_int(int ival)
{
    struct fmt_txt t;
    snprintf(t.s, sizeof t.s, "%d", ival);
    return t;
}
