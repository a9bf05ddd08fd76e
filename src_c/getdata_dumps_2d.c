/* getdata_dumps_2d.c -- MSPH_DUMP_STEPS="1,2,30" (blanks or commas) into
 * the dump list (twin of legacy_f/getdata_dumps_2D.f). */
#include "getdata_dumps_2d.h"

#include <stdlib.h>

void getdata_dumps_2d(struct sph_state *s)
{
    struct sph_dumps *du = s->du;
    du->ndump = 0;
    const char *env = getenv("MSPH_DUMP_STEPS");
    if (env == NULL)
        return;
    const char *p = env;
    while (*p != '\0' && du->ndump < NDUMP_MAX) {
        char *end;
        long v = strtol(p, &end, 10);
        if (end == p) {
            p++;
            continue;
        }
        du->idump_steps[du->ndump++] = (int)v;
        p = end;
    }
}
