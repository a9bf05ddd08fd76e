/* celij_2d.c -- dispatch of a neighbour-cell visit (twin of
 * legacy_f/celij_2D.f). */
#include "celij_2d.h"

#include "sph_pass.h"

#include "celij_bc_dalrymple_2d.h"
#include "celij_bc_monaghan_riemannconservative_2d.h"
#include "celij_bc_monaghan_riemannnonconservative_2d.h"
#include "celij_bc_dalrymple_floatingbodies_2d.h"
#include "celij_bc_monaghan_2d.h"
#include "celij_bc_monaghan_floatingbodies_2d.h"
#include "celij_bc_monaghan_floatingbodies_riemannconservative_2d.h"
#include "coh_cal_celij.h"
#include "color_cal_celij.h"
#include "div_cal_celij.h"
#include "norm_cal_celij.h"
#include "pre_celij_kgc_2d.h"
#include "pre_celij_mls_2d.h"
#include "pre_celij_shepard_2d.h"
#include "wall_cal_celij.h"

void celij_2d(struct sph_state *s, int iwhat, int j1, int j2, int kind_p1,
              int ini_kind_p2, int lx2)
{
    if (iwhat == SPH_PASS_FORCES) {
        if (s->fi->num_FB > 0 && s->ii->IBC == 1 && s->ii->iRiemannSolver == 1)
            celij_bc_monaghan_floatingbodies_riemannconservative_2d(s, j1, j2, kind_p1,
                                                ini_kind_p2, lx2);
        else if (s->fi->num_FB > 0 && s->ii->IBC == 1)
            celij_bc_monaghan_floatingbodies_2d(s, j1, j2, kind_p1,
                                                ini_kind_p2, lx2);
        else if (s->fi->num_FB > 0)
            celij_bc_dalrymple_floatingbodies_2d(s, j1, j2, kind_p1,
                                                 ini_kind_p2, lx2);
        else if (s->ii->IBC == 1 && s->ii->iRiemannSolver == 1)
            celij_bc_monaghan_riemannconservative_2d(s, j1, j2, kind_p1, ini_kind_p2, lx2);
        else if (s->ii->IBC == 1 && s->ii->iRiemannSolver == 2)
            celij_bc_monaghan_riemannnonconservative_2d(s, j1, j2, kind_p1, ini_kind_p2, lx2);
        else if (s->ii->IBC == 1)
            celij_bc_monaghan_2d(s, j1, j2, kind_p1, ini_kind_p2, lx2);
        else
            celij_bc_dalrymple_2d(s, j1, j2, kind_p1, ini_kind_p2, lx2);
    } else if (iwhat == SPH_PASS_SHEPARD) {
        pre_celij_shepard_2d(s, j1, j2, lx2);
    } else if (iwhat <= SPH_PASS_MLS_DENSITY) {
        pre_celij_mls_2d(s, sph_pass_mls_step(iwhat), j1, j2, lx2);
    } else if (iwhat == SPH_PASS_COLOUR) {
        color_cal_celij(s, j1, j2, lx2);
    } else if (iwhat == SPH_PASS_NORMAL) {
        norm_cal_celij(s, j1, j2, lx2);
    } else if (iwhat == SPH_PASS_CURVATURE) {
        div_cal_celij(s, j1, j2, lx2);
    } else if (iwhat == SPH_PASS_KGC) {
        pre_celij_kgc_2d(s, j1, j2, kind_p1, ini_kind_p2, lx2);
    } else if (iwhat == SPH_PASS_WALL) {
        wall_cal_celij(s, j1, j2, kind_p1, ini_kind_p2, lx2);
    } else { /* SPH_PASS_ADHESION */
        coh_cal_celij(s, j1, j2, kind_p1, ini_kind_p2, lx2);
    }
}
