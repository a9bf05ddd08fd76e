/* check_riemann_2d.c -- refuses the Riemann options the legacy cannot run
 * meaningfully: an option other than 0, 1, 2; a Riemann solver with
 * dynamic (Dalrymple) boundaries, which the legacy never calls (11 items
 * 1, 2) or with another EoS than Tait (11 item 15); the conservative
 * formulation without laminar viscosity or with Verlet/Beeman, the
 * non-conservative one with artificial viscosity (1, 11 item 4); the
 * note: line of the conservative formulation's legacy behaviours (11
 * item 6).  A kernel correction with a Riemann solver is refused (no
 * reference; the Riemann pairs use the uncorrected gradient).  Same
 * wording as legacy_f/check_riemann_2D.f (spec riemann-and-corrections.md
 * 1, 11). */
#include "check_riemann_2d.h"

#include <stdio.h>

static int bad(struct sph_state *s, int status, int line, const char *item,
               int v, const char *why)
{
    return msph_error_set(&s->err, status, "INDAT", line, item, "%d: %s", v,
                          why);
}

int check_riemann_2d(struct sph_state *s)
{
    const struct sph_indat_i *ii = s->ii;
    const int E = MSPH_EINPUT, S = MSPH_ESCOPE;
    int r = ii->iRiemannSolver;
    if (r < 0 || r > 2)
        return bad(s, E, 41, "iRiemannSolver", r,
                   "must be 0, 1 (conservative) or 2 (non-conservative)");
    if (r == 0)
        return MSPH_OK;
    if (ii->IBC != 1)
        return bad(s, S, 41, "iRiemannSolver", r,
                   "a Riemann solver needs repulsive (Monaghan) boundaries, "
                   "INDAT line 5 IBC = 1: the legacy never calls it with "
                   "dynamic (Dalrymple) boundaries "
                   "(riemann-and-corrections.md 11 #1, #2)");
    if (ii->i_EoS != 1)
        return bad(s, S, 41, "iRiemannSolver", r,
                   "a Riemann solver needs the Tait EoS, INDAT line 10 "
                   "i_EoS = 1 (riemann-and-corrections.md 11 #15)");
    if (ii->iTVD < 0)
        return bad(s, E, 42, "iTVD", ii->iTVD, "must not be negative");
    if (r == 1 && ii->i_viscos != 2)
        return bad(s, S, 4, "i_viscos", ii->i_viscos,
                   "the conservative Riemann solver needs laminar viscosity "
                   "(2) (riemann-and-corrections.md 1)");
    if (r == 2 && ii->i_viscos == 1)
        return bad(s, S, 4, "i_viscos", ii->i_viscos,
                   "a Riemann solver needs laminar viscosity (2 or 3) "
                   "(riemann-and-corrections.md 1)");
    if (r == 1 && ii->i_algorithm != 1 && ii->i_algorithm != 3)
        return bad(s, S, 2, "i_algorithm", ii->i_algorithm,
                   "the conservative Riemann solver needs the "
                   "predictor-corrector (1) or symplectic (3) scheme "
                   "(riemann-and-corrections.md 1, 11 #4)");
    if (ii->i_kernelcorrection != 0)
        return bad(s, S, 40, "i_kernelcorrection", ii->i_kernelcorrection,
                   "a kernel correction with a Riemann solver is not "
                   "supported (no reference exercises it; the Riemann pair "
                   "routines use the uncorrected gradient)");
    if (r == 1)
        printf("note: conservative Riemann solver: as the legacy, the laminar "
               "viscous term is scaled by the volume instead of the mass, "
               "there is no wall friction, and the time step takes the "
               "momentum rate with gravity over sqrt(M) "
               "(riemann-and-corrections.md 7.5, 7.6, 11 #6)\n");
    return MSPH_OK;
}
