/* links_default_2d.c -- the neighbour links of the boundary particles
 * that got none of their own (legacy_f/gen/links_default_2D.f; spec
 * particle-generation.md 3.2, moving-boundaries.md 8.1, 9 item 12): the
 * interior walls and gates keep previous = i-1, next = i+1 from their
 * generation (the Fortran marks them iprev = 0 and sets these links
 * here); the legacy defaults make particles 1 and nbf+1 their own
 * previous and particles nbf and nb their own next.  Explicit links never
 * point from these indices to i-1 / i+1 across a block end, so only
 * default links change.  Called once the deck is read, with Monaghan BC,
 * before the normals (sphysicsgen_2d, as SPHYSICSgen_2D). */
#include "gen_deck.h"
#include "gen_particles.h"

/* the sliding wedge's links are its own (wedge_2d): the last top point
 * keeps next = i + 1 also when it is particle nb (G20: a fluid particle) */
static int in_wedge(const struct gen_state *g, int i)
{
    return i >= g->iw1 && i <= g->iw2;
}

void links_default_2d(struct gen_state *g)
{
    int ends[2] = {g->nbf, g->nb}, starts[2] = {1, g->nbf + 1};
    for (int k = 0; k < 2; k++) {
        int i = ends[k];
        if (i >= 1 && i <= g->nb && g->inext[i] == i + 1 && !in_wedge(g, i))
            g->inext[i] = i;
        i = starts[k];
        if (i >= 1 && i <= g->nb && g->iprev[i] == i - 1 && !in_wedge(g, i))
            g->iprev[i] = i;
    }
}
