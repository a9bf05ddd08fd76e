/* self_2d.c -- dispatch of a same-cell visit (twin of legacy_f/self_2D.f). */
#include "self_2d.h"

#include "sph_pass.h"

#include "coh_cal_selfij.h"
#include "color_cal_selfij.h"
#include "div_cal_selfij.h"
#include "norm_cal_selfij.h"
#include "pre_self_kgc_2d.h"
#include "pre_self_mls_2d.h"
#include "pre_self_shepard_2d.h"
#include "wall_cal_selfij.h"
#include "self_bc_dalrymple_2d.h"
#include "self_bc_monaghan_riemannconservative_2d.h"
#include "self_bc_monaghan_riemannnonconservative_2d.h"
#include "self_bc_dalrymple_floatingbodies_2d.h"
#include "self_bc_monaghan_2d.h"
#include "self_bc_monaghan_floatingbodies_2d.h"
#include "self_bc_monaghan_floatingbodies_riemannconservative_2d.h"

void self_2d(struct sph_state *s, int iwhat, int j1, int kind_p1,
             int ini_kind_p2)
{
    if (iwhat == SPH_PASS_FORCES) {
        if (s->fi->num_FB > 0 && s->ii->IBC == 1 && s->ii->iRiemannSolver == 1)
            self_bc_monaghan_floatingbodies_riemannconservative_2d(s, j1, kind_p1, ini_kind_p2);
        else if (s->fi->num_FB > 0 && s->ii->IBC == 1)
            self_bc_monaghan_floatingbodies_2d(s, j1, kind_p1, ini_kind_p2);
        else if (s->fi->num_FB > 0)
            self_bc_dalrymple_floatingbodies_2d(s, j1, kind_p1, ini_kind_p2);
        else if (s->ii->IBC == 1 && s->ii->iRiemannSolver == 1)
            self_bc_monaghan_riemannconservative_2d(s, j1, kind_p1, ini_kind_p2);
        else if (s->ii->IBC == 1 && s->ii->iRiemannSolver == 2)
            self_bc_monaghan_riemannnonconservative_2d(s, j1, kind_p1, ini_kind_p2);
        else if (s->ii->IBC == 1)
            self_bc_monaghan_2d(s, j1, kind_p1, ini_kind_p2);
        else
            self_bc_dalrymple_2d(s, j1, kind_p1, ini_kind_p2);
    } else if (iwhat == SPH_PASS_SHEPARD) {
        pre_self_shepard_2d(s, j1);
    } else if (iwhat <= SPH_PASS_MLS_DENSITY) {
        pre_self_mls_2d(s, sph_pass_mls_step(iwhat), j1);
    } else if (iwhat == SPH_PASS_COLOUR) {
        color_cal_selfij(s, j1);
    } else if (iwhat == SPH_PASS_NORMAL) {
        norm_cal_selfij(s, j1);
    } else if (iwhat == SPH_PASS_CURVATURE) {
        div_cal_selfij(s, j1);
    } else if (iwhat == SPH_PASS_KGC) {
        pre_self_kgc_2d(s, j1, kind_p1, ini_kind_p2);
    } else if (iwhat == SPH_PASS_WALL) {
        wall_cal_selfij(s, j1, kind_p1);
    } else { /* SPH_PASS_ADHESION */
        coh_cal_selfij(s, j1, kind_p1);
    }
}
