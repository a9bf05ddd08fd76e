/* celij_bc_dalrymple_2d.c -- neighbour-cell visit of the force evaluation
 * with dynamic (Dalrymple) boundaries: pair_dalrymple_2d over the pairs of the
 * two cells (spec algorithm.md 5.2, 17.5; twin of
 * legacy_f/celij_BC_Dalrymple_2D.f). */
#include "celij_bc_dalrymple_2d.h"

#include "cell_visit.h"
#include "pair_dalrymple_2d.h"

void celij_bc_dalrymple_2d(struct sph_state *s, int j1, int j2, int kind_p1,
                           int ini_kind_p2, int lx2)
{
    struct sph_visit_acc acc = pair_visit_start();
    /* the kernel correction selects the pair function (sph_pass.h) */
    int kcor = s->ii->i_kernelcorrection;
    if (kcor == SPH_KERCOR_KGC)
        visit_neighbour_cells(s, &acc, j1, j2, kind_p1, ini_kind_p2, lx2,
                              pair_dalrymple_kgc_2d);
    else if (kcor == SPH_KERCOR_KC)
        visit_neighbour_cells(s, &acc, j1, j2, kind_p1, ini_kind_p2, lx2,
                              pair_dalrymple_kc_2d);
    else
        visit_neighbour_cells(s, &acc, j1, j2, kind_p1, ini_kind_p2, lx2,
                              pair_dalrymple_2d);
    pair_visit_end(s, &acc);
}
