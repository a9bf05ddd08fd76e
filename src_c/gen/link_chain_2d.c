/* link_chain_2d.c -- the Monaghan links of an open polyline ia..ie
 * (legacy_f/gen/link_chain_2D.f; spec particle-generation.md 3.2,
 * moving-boundaries.md 8.4): idir = 1 forward (previous = i-1,
 * next = i+1; the first its own previous, the last its own next),
 * idir = -1 backward (previous = i+1, next = i-1; the first its own
 * next, the last its own previous).  An empty range (ie < ia) sets
 * nothing. */
#include "gen_deck.h"
#include "gen_particles.h"

void link_chain_2d(struct gen_state *g, int ia, int ie, int idir)
{
    for (int j = ia; j <= ie; j++) {
        int lo = j > ia ? j - 1 : j, hi = j < ie ? j + 1 : j;
        g->iprev[j] = idir == 1 ? lo : hi;
        g->inext[j] = idir == 1 ? hi : lo;
    }
}
