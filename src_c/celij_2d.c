/* celij_2d.c -- dispatch of a neighbour-cell visit (twin of
 * legacy_f/celij_2D.f). */
#include "celij_2d.h"

#include "celij_bc_dalrymple_2d.h"
#include "celij_bc_monaghan_2d.h"
#include "coh_cal_celij.h"
#include "color_cal_celij.h"
#include "div_cal_celij.h"
#include "norm_cal_celij.h"
#include "pre_celij_mls_2d.h"
#include "pre_celij_shepard_2d.h"

void celij_2d(struct sph_state *s, int iwhat, int j1, int j2, int kind_p1,
              int ini_kind_p2, int lx2)
{
    if (iwhat == 1) {
        if (s->ii->IBC == 1)
            celij_bc_monaghan_2d(s, j1, j2, kind_p1, ini_kind_p2, lx2);
        else
            celij_bc_dalrymple_2d(s, j1, j2, kind_p1, ini_kind_p2, lx2);
    } else if (iwhat == 2) {
        pre_celij_shepard_2d(s, j1, j2, lx2);
    } else if (iwhat <= 4) {
        pre_celij_mls_2d(s, iwhat - 2, j1, j2, lx2);
    } else if (iwhat == 5) {
        color_cal_celij(s, j1, j2, lx2);
    } else if (iwhat == 6) {
        norm_cal_celij(s, j1, j2, lx2);
    } else if (iwhat == 7) {
        div_cal_celij(s, j1, j2, lx2);
    } else {
        coh_cal_celij(s, j1, j2, kind_p1, ini_kind_p2, lx2);
    }
}
