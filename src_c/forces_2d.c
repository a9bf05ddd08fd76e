/* forces_2d.c -- limits, cell lists, pair loop, body force; with
 * Micro-SPH options the colour, normal and curvature passes before the
 * pair loop and the surface-tension and adhesion accelerations after it
 * (spec algorithm.md 9, microsph.md 4; twin of legacy_f/forces_2D.f). */
#include "forces_2d.h"

#include "ac_2d.h"
#include "ac_conservative_2d.h"
#include "check_limits_2d.h"
#include "cohesion_function.h"
#include "color_function.h"
#include "correct_2d.h"
#include "correct_conservative_2d.h"
#include "div_function.h"
#include "fcurv_function.h"
#include "norm_function.h"
#include "rebuild_cells_2d.h"
#include "wall_function.h"
#include "wall_restore.h"

int forces_2d(struct sph_state *s)
{
    int st = check_limits_2d(s);
    if (st == MSPH_OK)
        st = rebuild_cells_2d(s);
    if (st != MSPH_OK)
        return st;
    int msph = s->mi->i_microsph == 1;
    if (msph) {
        wall_function(s);
        color_function(s);
        norm_function(s);
        div_function(s);
    }
    int cons = s->ii->iRiemannSolver == 1;
    if (cons)
        ac_conservative_2d(s);
    else
        ac_2d(s);
    /* a failed Riemann pair (pair_visit_end) */
    if (s->ii->iRiemannSolver != 0 && s->err.status == MSPH_ERUN)
        return MSPH_ERUN;
    if (msph) {
        wall_restore(s);
        fcurv_function(s);
        cohesion_function(s);
    }
    if (cons)
        correct_conservative_2d(s);
    else
        correct_2d(s);
    return MSPH_OK;
}
