/* pre_celij_kgc_2d.c -- KGC matrix sums over the pairs of two cells
 * (spec riemann-and-corrections.md 3.1; twin of
 * legacy_f/pre_celij_KGC_2D.f). */
#include "pre_celij_kgc_2d.h"

#include "cell_visit.h"
#include "pair_kgc_2d.h"

void pre_celij_kgc_2d(struct sph_state *s, int j1, int j2, int kind_p1,
                      int ini_kind_p2, int lx2)
{
    struct sph_visit_acc acc = {0}; /* (no monitor in this pass) */
    visit_neighbour_cells(s, &acc, j1, j2, kind_p1, ini_kind_p2, lx2,
                          pair_kgc_2d);
}
