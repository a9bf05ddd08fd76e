/* gen_fail_io.c -- stop of the generator on an error while writing an
 * output file (legacy_f/gen/gen_fail_io.f: "cannot write file F: what",
 * exit status 2 = MSPH_EIO). */
#include "gen_msg.h"

int gen_fail_io(struct gen_state *g, const char *path, const char *what)
{
    return msph_error_set(g->err, MSPH_EIO, path, 0, NULL,
                          "cannot write this file: %s", what);
}
