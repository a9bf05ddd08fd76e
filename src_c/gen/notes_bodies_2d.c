/* notes_bodies_2d.c -- one note line on the log for each legacy
 * behaviour of the floating-body and wedge family that the generated
 * files contain (spec floating-bodies.md 10 items 2, 9, 12,
 * deck-format.md 4.6, particle-generation.md 4; the moment of inertia of
 * an Antifer body, which is not the legacy's).  Called once every
 * particle is placed, before the files are written (twin of
 * legacy_f/gen/notes_bodies_2D.f: same conditions, wording and order).
 */
#include "gen_msg.h"
#include "gen_particles.h"

void notes_bodies_2d(struct gen_state *g)
{
    int k, kom = 0;
    for (k = g->nbody; k >= 1; k--)
        if (g->bodies[k - 1].om != 0.f)
            kom = k;
    if (kom > 0)
        gen_log_printf(g,
                       " note: floating body %s: Omega = %s is applied "
                       "anticlockwise to the IPART velocities (u = U - "
                       "Omega (z - Z_c), w = W + Omega (x - X_c)) but the "
                       "solver turns the body clockwise with the same "
                       "number (spec floating-bodies.md 10 item 2)",
                       fmt_int(kom).s, fmt_real(g->bodies[kom - 1].om).s);
    for (k = 1; k <= g->nbody; k++)
        if (g->bodies[k - 1].type == 2)
            gen_log_printf(g,
                           " note: floating body %s (Antifer): its moment of "
                           "inertia I = %s (line 5 of its block in "
                           "Floating_Bodies.txt) follows the formula of spec "
                           "deck-format.md 5, which does not give the "
                           "legacy's value (G17: 3.08613801 where it gives "
                           "1.50922847); every other number and particle is "
                           "the legacy's (docs/fidelity.md, issue 13)",
                           fmt_int(k).s, fmt_real(g->bodies[k - 1].I).s);
    if (g->nbody > 0)
        gen_log_a(g, " note: every floating body has its corner particles "
                     "twice, the start corner only nearly coincident (spec "
                     "floating-bodies.md 10 item 12)");
    if (g->nbody > 21)
        gen_log_printf(g,
                       " note: %s floating bodies: the solver reads at most "
                       "21 and stops at start-up (spec deck-format.md 4.6)",
                       fmt_int(g->nbody).s);
    if (g->iopt_RaichlenWedge == 1)
        gen_log_a(g, " note: the solver moves the wedge with "
                     "Benchmark_4_run30.txt, which the run folder must "
                     "hold, and the wedge keeps its last velocity after the "
                     "table ends (spec floating-bodies.md 10 item 9)");
    if (g->iopt_RaichlenWedge == 1 && g->IBC == 1)
        gen_log_printf(g,
                       " note: Monaghan wedge: every top-face particle is "
                       "linked to n-1 and n+1, the last one (%s) to the "
                       "particle created after the wedge (spec "
                       "particle-generation.md 4)",
                       fmt_int(g->iw2).s);
}
