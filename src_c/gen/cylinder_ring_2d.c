/* cylinder_ring_2d.c -- one ring of boundary particles of cylinder k
 * (legacy_f/gen/cylinder_ring_2D.f; docs/microsph.md, boundary_cylinder_2d):
 * n = nint(2 pi r/dx) points at the angles a_j = 2 pi (j+s)/n, j = 0..n-1,
 * measured from +x anticlockwise, at (XC + r cos a_j, ZC + r sin a_j).
 * Everything in double precision, left to right as written, with
 * pi = 4 atan(1) and the libm cos and sin (no FMA: -ffp-contract=off); the
 * position is stored in double (and rounded once more when IPART is
 * written).  The Fortran evaluates the same expressions in the same order,
 * so both place the points bit for bit alike. */
#include <math.h>

#include "fortran_intrinsics.h"
#include "gen_msg.h"
#include "gen_particles.h"

int cylinder_ring_2d(struct gen_state *g, int k, double r, double s)
{
    const double pid = 4.0 * atan(1.0);
    const int n = fort_nint_r8(2.0 * pid * r / g->dx);
    for (int j = 0; j <= n - 1; j++) {
        double a = 2.0 * pid * (j + s) / n;
        GEN_TRY(add_particle(g, g->ms_cyl[k][0] + r * cos(a),
                             g->ms_cyl[k][1] + r * sin(a)));
    }
    return MSPH_OK;
}
