/* self_2d.c -- dispatch of a same-cell visit (twin of legacy_f/self_2D.f). */
#include "self_2d.h"

#include "coh_cal_selfij.h"
#include "color_cal_selfij.h"
#include "div_cal_selfij.h"
#include "norm_cal_selfij.h"
#include "pre_self_mls_2d.h"
#include "pre_self_shepard_2d.h"
#include "self_bc_dalrymple_2d.h"
#include "self_bc_monaghan_2d.h"

void self_2d(struct sph_state *s, int iwhat, int j1, int kind_p1,
             int ini_kind_p2)
{
    if (iwhat == 1) {
        if (s->ii->IBC == 1)
            self_bc_monaghan_2d(s, j1, kind_p1, ini_kind_p2);
        else
            self_bc_dalrymple_2d(s, j1, kind_p1, ini_kind_p2);
    } else if (iwhat == 2) {
        pre_self_shepard_2d(s, j1);
    } else if (iwhat <= 4) {
        pre_self_mls_2d(s, iwhat - 2, j1);
    } else if (iwhat == 5) {
        color_cal_selfij(s, j1);
    } else if (iwhat == 6) {
        norm_cal_selfij(s, j1);
    } else if (iwhat == 7) {
        div_cal_selfij(s, j1);
    } else {
        coh_cal_selfij(s, j1, kind_p1);
    }
}
