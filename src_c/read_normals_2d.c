/* read_normals_2d.c -- one list-directed line per boundary particle:
 * normal, index, rank, previous and next neighbour, position; only the
 * links are kept, the normals are recomputed by updatenormals_2d (spec
 * file-formats.md 2.3, algorithm.md 2 item 7; twin of
 * legacy_f/read_normals_2D.f).  A link to a fluid particle (nb+1..np: the
 * generator's Monaghan wedge top face, particle-generation.md 4) is kept,
 * as the legacy does, with a note: line. */
#include "read_normals_2d.h"

#include <stdio.h>
#include <stdlib.h>

#include "list_directed.h"

int read_normals_2d(struct sph_state *s)
{
    msph_error *e = &s->err;
    const char *f = "NORMALS.init";
    char *text;
    long size;
    if (ld_load_file(f, &text, &size, e) != MSPH_OK)
        return msph_error_set(e, MSPH_EIO, f, 0, NULL,
                              "cannot open the file, needed with repulsive "
                              "boundaries (INDAT line 5, IBC = 1)");
    ld_reader rd;
    ld_init(&rd, text, size, f);
    int st = MSPH_OK;
    int nfl = 0, ifl = 0;
    for (int i = 1; i <= s->ii->nb; i++) {
        if (rd.next >= rd.size) {
            st = msph_error_set(e, MSPH_EINPUT, f, i, "boundary particle",
                                "missing: the file ends before the nb "
                                "boundary particles of INDAT line 27");
            break;
        }
        if (ld_read(&rd, "RRIIIIRR", "nx, nz, i, rank, previous, next, x, z",
                    e) != MSPH_OK) {
            st = MSPH_EINPUT;
            break;
        }
        int line = rd.ln[0];
        if (rd.vi[2] != i) {
            st = msph_error_set(e, MSPH_EINPUT, f, line, "index",
                                "does not match the line number");
            break;
        }
        int prv = rd.vi[4], nxt = rd.vi[5];
        if (prv < 1 || prv > s->ii->np || nxt < 1 || nxt > s->ii->np) {
            st = msph_error_set(e, MSPH_EINPUT, f, line,
                                "previous/next neighbour", "must lie in 1..np");
            break;
        }
        if (prv > s->ii->nb || nxt > s->ii->nb) {
            nfl++;
            if (ifl == 0)
                ifl = i;
        }
        s->iBP_prev[i] = prv;
        s->iBP_next[i] = nxt;
    }
    free(text);
    if (st == MSPH_OK && nfl > 0)
        printf("note: NORMALS.init: %d boundary particle(s) (the first: %d) "
               "link to a fluid particle, whose position then enters their "
               "normal (the Monaghan wedge's top-face links, "
               "particle-generation.md 4)\n",
               nfl, ifl);
    return st;
}
