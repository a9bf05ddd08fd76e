/* paddle_file_2d.c -- the prescribed paddle motion
 * (legacy_f/gen/paddle_file_2D.f; spec deck-format.md 4.3,
 * moving-boundaries.md 2): the generator opens the motion file, the name
 * as given, else relative to the deck's folder, and takes the x of its
 * first record "t x u" (single) as the paddle start.  A missing or
 * unreadable file is refused, naming the deck line (line) and item (it).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

int paddle_file_2d(struct gen_state *g, const char *name, int line,
                   const char *it, float *x)
{
    char path[4200];
    char *text;
    long size;
    msph_error e2;
    ld_reader r;
    const char *sl = strrchr(g->deck, '/');
    FILE *f = fopen(name, "r");

    snprintf(path, sizeof path, "%s", name);
    if (f == NULL && name[0] != '/' && sl != NULL) {
        snprintf(path, sizeof path, "%.*s/%s", (int)(sl - g->deck), g->deck,
                 name);
        f = fopen(path, "r");
    }
    if (f == NULL)
        return gen_fail(g, MSPH_EINPUT, line, it,
                        "cannot open the motion file %s (%s)", name,
                        strerror(errno));
    fclose(f);
    memset(&e2, 0, sizeof e2);
    if (ld_load_file(path, &text, &size, &e2) != MSPH_OK)
        return gen_fail(g, MSPH_EINPUT, line, it,
                        "cannot read the motion file %s", path);
    ld_init(&r, text, size, path);
    if (ld_read(&r, "RR", "first record (time, x)", &e2) != MSPH_OK) {
        free(text);
        return gen_fail(g, MSPH_EINPUT, line, it,
                        "motion file %s: no first record 'time x u'", path);
    }
    *x = r.vr[1];
    free(text);
    return MSPH_OK;
}
