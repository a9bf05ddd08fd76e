/* notes_objects_2d.c -- one note line on the log for each legacy
 * behaviour of the moving-boundary family that the generated files
 * contain (spec moving-boundaries.md 9): further gates and wavemakers that
 * never move (item 2), fluid that the fill does not keep out of walls,
 * gates and rectangular obstacles (item 3), the default links of Monaghan
 * walls and gates (item 12).  Called once every particle is placed,
 * before the files are written (twin of legacy_f/gen/notes_objects_2D.f).
 */
#include "gen_msg.h"
#include "gen_particles.h"

void notes_objects_2d(struct gen_state *g)
{
    if (g->ngate > 1)
        gen_log_printf(g,
                       " note: gates 2..%s are generated but never move: "
                       "only the first gate reaches the solver (spec "
                       "moving-boundaries.md 9 item 2)",
                       fmt_int(g->ngate).s);
    if (g->nwm > 1)
        gen_log_printf(g,
                       " note: wavemakers 2..%s are generated but never "
                       "move: their data go to fort.66, only the first "
                       "wavemaker reaches the solver (spec "
                       "moving-boundaries.md 9 item 2)",
                       fmt_int(g->nwm).s);
    if (g->iopt_wall == 1 || g->ngate > 0 || g->nobst > 0)
        gen_log_a(g, " note: the fill does not keep fluid out of interior "
                     "walls, gates and rectangular obstacles (spec "
                     "moving-boundaries.md 9 item 3)");
    if (g->IBC == 1 && (g->iopt_wall == 1 || g->ngate > 0))
        gen_log_a(g, " note: Monaghan walls and gates get the legacy "
                     "default neighbour links: their normals point to one "
                     "side only (spec moving-boundaries.md 9 item 12)");
}
