/* obstacle_2d.c -- obstacle n (legacy_f/gen/obstacle_2D.f; spec
 * deck-format.md 4.2): the shape, then the rectangular block
 * (rect_obstacle_2d) or the trapezoid (trapezoid_2d).  last_trap
 * remembers whether the last obstacle was a trapezoid (only then does the
 * fill avoid the trapezoids, fill_exclude_2d). */
#include <stdio.h>

#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

int obstacle_2d(struct gen_state *g, int n)
{
    ld_reader *rd = &g->rd;
    char it[128];
    int shape, line;

    snprintf(it, sizeof it, "obstacle %s shape", fmt_int(n).s);
    gen_log_a(g, " Obstacle: 1 = rectangular, 2 = trapezoid");
    GEN_TRY(ld_read(rd, "I", it, g->err));
    shape = rd->vi[0];
    line = rd->ln[0];
    gen_log_list(g, "i", shape);
    if (shape == 1) {
        GEN_TRY(rect_obstacle_2d(g, n, line));
        g->last_trap = 0;
    } else if (shape == 2) {
        GEN_TRY(trapezoid_2d(g, n, line));
        g->last_trap = 1;
    } else {
        return gen_fail(g, MSPH_EINPUT, line, it,
                        "answer %s is not 1 (rectangular) or 2 (trapezoid) "
                        "(legacy stop)",
                        fmt_int(shape).s);
    }
    return MSPH_OK;
}
