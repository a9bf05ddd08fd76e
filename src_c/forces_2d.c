/* forces_2d.c -- limits, cell lists, pair loop, body force (spec
 * algorithm.md 9; twin of legacy_f/forces_2D.f). */
#include "forces_2d.h"

#include "ac_2d.h"
#include "check_limits_2d.h"
#include "correct_2d.h"
#include "rebuild_cells_2d.h"

int forces_2d(struct sph_state *s)
{
    int st = check_limits_2d(s);
    if (st == MSPH_OK)
        st = rebuild_cells_2d(s);
    if (st != MSPH_OK)
        return st;
    ac_2d(s);
    correct_2d(s);
    return MSPH_OK;
}
