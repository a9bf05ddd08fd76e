/* msph_phase_vals.c -- Micro-SPH block: the values of a keyword that takes
 * one value or one per phase (beta, viscosity, rho0;
 * legacy_f/gen/msph_phase_vals.f; docs/microsph.md, "Keywords"): 1 to
 * MS_NPHMAX REAL*4 values (msph_vals) into v[0..*nv-1], each >= 0, or
 * > 0 when strict; a value out of range is refused naming the keyword and
 * the value's position. */
#include "gen_msg.h"
#include "gen_msph.h"

int msph_phase_vals(struct gen_state *g, const char *item, float *v, int *nv,
                    int strict)
{
    const int ln = g->rd.lineno;
    GEN_TRY(msph_vals(g, 'R', 1, MS_NPHMAX, item, nv));
    for (int k = 0; k < *nv; k++) {
        v[k] = g->rd.vr[k];
        if (strict ? v[k] <= 0.f : v[k] < 0.f)
            return gen_fail(g, MSPH_EINPUT, ln, item, "value %s = %s must be %s 0",
                            fmt_int(k + 1).s, fmt_real(v[k]).s,
                            strict ? ">" : ">=");
    }
    return MSPH_OK;
}
