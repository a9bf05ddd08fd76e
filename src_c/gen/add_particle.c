/* add_particle.c -- appends particle np+1 at (x, z) with zero velocity
 * (legacy_f/gen/add_particle.f; particle numbering of spec
 * particle-generation.md 2).  Unlike the Fortran there is no np < 100000
 * limit: the arrays grow (doubling); only running out of memory (or of
 * INTEGER particle numbers) stops, naming the answer being generated
 * (gen_item, gen_line). */
#include <limits.h>
#include <stdlib.h>

#include "gen_msg.h"
#include "gen_state.h"

/* realloc of one array to n elements; returns 1 from the caller on
 * failure (the arrays already grown keep their contents) */
#define GROW(p)                                                                \
    do {                                                                       \
        void *q_ = realloc((p), n * sizeof *(p));                              \
        if (q_ == NULL)                                                        \
            return 1;                                                          \
        (p) = q_;                                                              \
    } while (0)

static int grow_arrays(struct gen_state *g)
{
    if (g->cap >= INT_MAX / 2)
        return 1;
    int ncap = g->cap < 1024 ? 1024 : 2 * g->cap;
    size_t n = (size_t)ncap + 1; /* element 0 unused */
    GROW(g->xp);
    GROW(g->zp);
    GROW(g->up);
    GROW(g->wp);
    GROW(g->rhop);
    GROW(g->pp);
    GROW(g->pm);
    GROW(g->iprev);
    GROW(g->inext);
    g->cap = ncap;
    return 0;
}

int add_particle(struct gen_state *g, double x, double z)
{
    if (g->np + 1 > g->cap && grow_arrays(g))
        return gen_fail(g, MSPH_ENOMEM, g->gen_line, g->gen_item,
                        "out of memory: the particles of this answer make "
                        "np reach %s particles",
                        fmt_int(g->np + 1).s);
    g->np = g->np + 1;
    int np = g->np;
    g->xp[np] = x;
    g->zp[np] = z;
    g->up[np] = 0.f;
    g->wp[np] = 0.f;
    g->rhop[np] = g->rho0;
    g->pp[np] = 0.f;
    g->pm[np] = 0.f;
    g->iprev[np] = np;
    g->inext[np] = np;
    return MSPH_OK;
}
