/* check_indat_2d.c -- legacy limits, values the solver cannot use and
 * options outside the scope (docs/decks.md), with the same wording as
 * legacy_f/check_indat_2D.f; the line is the item's INDAT line (spec
 * deck-format.md 6). */
#include "check_indat_2d.h"

#include <stdio.h>

#include "check_riemann_2d.h"

/* the C twins of legacy_f/indat_bad_2D.f and indat_bad_real_2D.f: the
 * record of an unusable INDAT value (the legacy stops; C returns) */
static int bad_int(struct sph_state *s, int status, int line, const char *item,
                   int v, const char *why)
{
    return msph_error_set(&s->err, status, "INDAT", line, item, "%d: %s", v,
                          why);
}

static int bad_real(struct sph_state *s, int line, const char *item, float v,
                    const char *why)
{
    return msph_error_set(&s->err, MSPH_EINPUT, "INDAT", line, item, "%.7g: %s",
                          (double)v, why);
}

int check_indat_2d(struct sph_state *s)
{
    const struct sph_indat_i *ii = s->ii;
    const struct sph_indat_r *ir = s->ir;
    const int E = MSPH_EINPUT, S = MSPH_ESCOPE;
    int k = ii->i_kernel;
    if (k != 1 && k != 2 && k != 3 && k != 5)
        return bad_int(s, E, 1, "i_kernel", k, "kernel must be 1, 2, 3 or 5");
    if (ii->i_algorithm == 4)
        return bad_int(s, S, 2, "i_algorithm", 4,
                       "Beeman is not supported (the legacy Beeman has "
                       "dt = 0)");
    if (ii->i_algorithm < 1 || ii->i_algorithm > 3)
        return bad_int(s, E, 2, "i_algorithm", ii->i_algorithm,
                       "time stepping must be 1, 2 or 3");
    if (ii->i_densityFilter < 0 || ii->i_densityFilter > 2)
        return bad_int(s, E, 3, "i_densityFilter", ii->i_densityFilter,
                       "density filter must be 0, 1 or 2");
    if (ii->i_viscos < 1 || ii->i_viscos > 3)
        return bad_int(s, E, 4, "i_viscos", ii->i_viscos,
                       "viscosity must be 1, 2 or 3");
    if (ii->IBC != 1 && ii->IBC != 2)
        return bad_int(s, E, 5, "IBC", ii->IBC,
                       "boundary condition must be 1 or 2");
    if (ii->i_periodicOBs[0] != 0 && ii->i_periodicOBs[0] != 1)
        return bad_int(s, E, 6, "i_periodicOBs(1)", ii->i_periodicOBs[0],
                       "periodicity flag must be 0 or 1");
    if (ii->i_EoS != 1)
        return bad_int(s, S, 10, "i_EoS", ii->i_EoS,
                       "only the Tait EoS (1) is supported (2 and 3 are "
                       "broken in the legacy code)");
    if (!(ir->gamma >= 1.0f && ir->gamma <= 20.0f))
        return bad_real(s, 13, "gamma", ir->gamma, "must lie in [1, 20]");
    if (!(ir->rho0 > 0.0f))
        return bad_real(s, 16, "rho0", ir->rho0, "must be positive");
    if (!(ir->B > 0.0f))
        return bad_real(s, 12, "B", ir->B, "must be positive");
    if (ii->IBC == 1 && !(ir->coef > 0.0f))
        return bad_real(s, 14, "coef", ir->coef,
                        "must be positive with repulsive boundaries");
    if (ii->IBC == 1 && !(ir->h_SWL != 0.0f))
        return bad_real(s, 11, "h_SWL", ir->h_SWL,
                        "must not be 0 with repulsive boundaries");
    if (!(ir->dx > 0.0f))
        return bad_real(s, 22, "dx", ir->dx, "must be positive");
    if (!(ir->dz > 0.0f))
        return bad_real(s, 24, "dz", ir->dz, "must be positive");
    if (!(ir->h > 0.0f))
        return bad_real(s, 25, "h", ir->h, "must be positive");
    if (!s->dynamic && ii->np >= NPAR)
        return bad_int(s, MSPH_ELIMIT, 26, "np", ii->np,
                       "over the legacy limit np < 100000 (use msph)");
    if (!s->dynamic && ii->nb >= NB_MAX)
        return bad_int(s, MSPH_ELIMIT, 27, "nb", ii->nb,
                       "over the legacy limit nb < 12000 (use msph)");
    if (ii->nb < 0 || ii->nb > ii->np)
        return bad_int(s, E, 27, "nb", ii->nb, "must lie in 0..np");
    if (ii->np < 1)
        return bad_int(s, E, 26, "np", ii->np, "must be at least 1");
    if (ii->nbf < 0 || ii->nbf > ii->nb)
        return bad_int(s, E, 28, "nbf", ii->nbf, "must lie in 0..nb");
    if (!(ir->dt > 0.0f))
        return bad_real(s, 30, "dt", ir->dt, "must be positive");
    if (!(ir->out > 0.0f))
        return bad_real(s, 32, "out", ir->out, "must be positive");
    /* the PART snapshots the run asks for, against the 4-digit names: at
     * most one per step, so with a fixed time step the smaller of the
     * output times and the steps; with a variable one the steps are not
     * known: a warning, and poute_2d stops at snapshot 10000 */
    double nsnap = ((double)ir->tmax - (double)ir->trec_ini) / (double)ir->out;
    double nstep = (double)ir->tmax / (double)ir->dt;
    if (ii->ivar_dt != 1 && nstep < nsnap)
        nsnap = nstep;
    if (nsnap >= SPH_SNAPSHOTS_MAX + 1.0) {
        char count[24] = "over 1000000000";
        if (nsnap < 1e9)
            snprintf(count, sizeof count, "%d", (int)nsnap);
        if (ii->ivar_dt == 1) {
            printf("warning: INDAT line 32: out = %.7g s: tmax = %.7g s "
                   "(line 31) asks for up to %s snapshots; the 4-digit "
                   "names PART_nnnn stop at %d, and the run stops there if "
                   "the time step lets it get so far\n",
                   (double)ir->out, (double)ir->tmax, count,
                   SPH_SNAPSHOTS_MAX);
        } else {
            return msph_error_set(&s->err, MSPH_EINPUT, "INDAT", 32, "out",
                                  "%.7g: tmax = %.7g s (line 31) and the "
                                  "fixed time step ask for %s snapshots, "
                                  "more than the %d that the 4-digit names "
                                  "PART_nnnn hold: raise the output interval "
                                  "or lower tmax",
                                  (double)ir->out, (double)ir->tmax, count,
                                  SPH_SNAPSHOTS_MAX);
        }
    }
    if (ii->i_restartRun < 0 || ii->i_restartRun > 3)
        return bad_int(s, E, 37, "i_restartRun", ii->i_restartRun,
                       "start option must be 0, 1, 2 or 3");
    if (ii->ivar_dt == 1 && !(ir->CFL_number > 0.0f))
        return bad_real(s, 38, "CFL_number", ir->CFL_number,
                        "must be positive with a variable time step");
    if (ii->i_kernelcorrection < 0 || ii->i_kernelcorrection > 2)
        return bad_int(s, E, 40, "i_kernelcorrection", ii->i_kernelcorrection,
                       "must be 0, 1 (KC) or 2 (KGC)");
    int st = check_riemann_2d(s);
    if (st != MSPH_OK)
        return st;
    if (ii->i_algorithm == 2 && ii->ndt_VerletPerform < 1)
        return bad_int(s, E, 45, "ndt_VerletPerform", ii->ndt_VerletPerform,
                       "must be at least 1 with Verlet");
    if (ii->i_densityFilter > 0 && ii->ndt_FilterPerform < 1)
        return bad_int(s, E, 46, "ndt_FilterPerform", ii->ndt_FilterPerform,
                       "must be at least 1 with a filter");
    if (ii->IBC == 2 && ii->ndt_DBCPerform < 1)
        return bad_int(s, E, 47, "ndt_DBCPerform", ii->ndt_DBCPerform,
                       "must be at least 1 with dynamic boundaries");
    /* legacy behaviours kept, one note: line each, as legacy_f's
     * (riemann-and-corrections.md 3.3, 10, 11 items 12 and 13) */
    if (ii->i_kernelcorrection == 2 && ii->IBC != 1)
        printf("note: KGC with dynamic boundaries: boundary particles keep "
               "the uncorrected kernel gradient, so the pair terms are not "
               "antisymmetric (riemann-and-corrections.md 3.3, 11 item "
               "13)\n");
    if (ii->i_vort == 1)
        printf("note: vorticity output: the vorticity of DETPART goes to "
               "MovingBodyHistory.out and of EPART to fort.34, stale copies "
               "of the last PART step's (riemann-and-corrections.md 10, 11 "
               "item 12)\n");
    return MSPH_OK;
}
