/* self_bc_dalrymple_2d.c -- same-cell visit of the force evaluation with
 * dynamic (Dalrymple) boundaries: pair_dalrymple_2d over the pairs of one cell
 * (spec algorithm.md 5.2, 17.5; twin of legacy_f/self_BC_Dalrymple_2D.f). */
#include "self_bc_dalrymple_2d.h"

#include "cell_visit.h"
#include "pair_dalrymple_2d.h"

void self_bc_dalrymple_2d(struct sph_state *s, int j1, int kind_p1,
                          int ini_kind_p2)
{
    (void)ini_kind_p2; /* the partner of a same-cell visit is fluid */
    struct sph_visit_acc acc = pair_visit_start();
    /* the kernel correction selects the pair function (sph_pass.h) */
    int kcor = s->ii->i_kernelcorrection;
    if (kcor == SPH_KERCOR_KGC)
        visit_same_cell(s, &acc, j1, kind_p1, pair_dalrymple_kgc_2d);
    else if (kcor == SPH_KERCOR_KC)
        visit_same_cell(s, &acc, j1, kind_p1, pair_dalrymple_kc_2d);
    else
        visit_same_cell(s, &acc, j1, kind_p1, pair_dalrymple_2d);
    pair_visit_end(s, &acc);
}
