/* pre_celij_shepard_2d.c -- Shepard sums over the fluid pairs of two
 * cells (spec algorithm.md 8, 17.14; twin of
 * legacy_f/pre_celij_Shepard_2D.f). */
#include "pre_celij_shepard_2d.h"

#include "cell_visit.h"
#include "pair_shepard_2d.h"

void pre_celij_shepard_2d(struct sph_state *s, int j1, int j2, int lx2)
{
    struct sph_visit_acc acc = {0}; /* (no monitor in this pass) */
    visit_neighbour_cells(s, &acc, j1, j2, 2, 2, lx2, pair_shepard_2d);
}
