/* msph_block.c -- the optional Micro-SPH block at the start of the deck
 * (legacy_f/gen/msph_block.f; docs/microsph.md, "Deck extension"; spec
 * microsph.md 5):
 *
 *   MICRO-SPH                  first non-blank line, first word
 *   keyword values [comment]   one option per line
 *   END MICRO-SPH              first two words
 *
 * Without it (the first non-blank line starts with anything else) the
 * reader is restored to the state it had before the look, so the legacy
 * deck is read exactly as before (the Fortran gives the lines back to its
 * reader instead; the end of the input and a cut blank line are then
 * reported by ld_read as they are by the Fortran).  Inside the block,
 * blank lines and lines starting with '#' or '!' are ignored; keywords are
 * case-insensitive and each is allowed once, except region (at most
 * MS_NREGMAX) and cylinder (at most MS_NCYLMAX).  After END MICRO-SPH the
 * checks that need the number of phases are made, then rho0 and the
 * hydrostatic gravity g_hyd are set.  The regions are checked against the
 * box by msph_regions_box, once the box size is read; the geometry
 * (ceiling, cylinder, fluid_offset) by msph_geom_box, once the spacing and
 * the periodicity are read. */
#include "gen_msg.h"
#include "gen_msph.h"

static const char *const keys[MS_NKEY] = {
    "phases",  "coloured_phase", "sigma",           "eps_n", "adhesion_model",
    "beta",    "gamma",          "viscosity",       "rho0",  "c0",
    "gravity", "body_force",     "interface_label", "region", "ceiling",
    "cylinder", "fluid_offset", "wall_treatment", "viscous_eta"};

/* one option line, keyword kw (1-based), the position after the keyword */
static int option(struct gen_state *g, int kw)
{
    ld_reader *rd = &g->rd;
    const char *it = keys[kw - 1];
    const int ln = rd->lineno;
    int n, ist2, n2;
    float *vr = rd->vr;

    switch (kw) {
    case 1:
        GEN_TRY(msph_vals(g, 'I', 1, 1, it, &n));
        g->ms_nph = rd->vi[0];
        if (g->ms_nph < 1 || g->ms_nph > MS_NPHMAX)
            return gen_fail(g, MSPH_EINPUT, ln, it, "N = %s must lie in 1..%s",
                            fmt_int(g->ms_nph).s, fmt_int(MS_NPHMAX).s);
        break;
    case 2:
        GEN_TRY(msph_vals(g, 'I', 1, 1, it, &n));
        g->ms_icol = rd->vi[0];
        if (g->ms_icol < 1)
            return gen_fail(g, MSPH_EINPUT, ln, it,
                            "P = %s must be >= 1 (a fluid phase)",
                            fmt_int(g->ms_icol).s);
        break;
    case 3:
        GEN_TRY(msph_vals(g, 'R', 1, 1, it, &n));
        g->ms_sigma = vr[0];
        if (g->ms_sigma < 0.f)
            return gen_fail(g, MSPH_EINPUT, ln, it, "sigma = %s must be >= 0",
                            fmt_real(g->ms_sigma).s);
        break;
    case 4:
        GEN_TRY(msph_vals(g, 'R', 1, 1, it, &n));
        g->ms_epsn = vr[0];
        if (g->ms_epsn <= 0.f)
            return gen_fail(g, MSPH_EINPUT, ln, it, "eps_n = %s must be > 0",
                            fmt_real(g->ms_epsn).s);
        break;
    case 5:
        GEN_TRY(msph_vals(g, 'I', 1, 1, it, &n));
        g->ms_iadh = rd->vi[0];
        if (g->ms_iadh != 1 && g->ms_iadh != 2)
            return gen_fail(g, MSPH_EINPUT, ln, it,
                            "model %s is not 1 (fourth-root kernel) or 2 "
                            "(Lennard-Jones-like kernel)",
                            fmt_int(g->ms_iadh).s);
        break;
    case 6:
        GEN_TRY(msph_phase_vals(g, it, g->ms_beta, &g->ms_nbeta, 0));
        break;
    case 7:
        GEN_TRY(msph_vals(g, 'R', 1, 1, it, &n));
        g->ms_gamma = vr[0];
        if (g->ms_gamma < 0.f)
            return gen_fail(g, MSPH_EINPUT, ln, it, "gamma = %s must be >= 0",
                            fmt_real(g->ms_gamma).s);
        break;
    case 8:
        GEN_TRY(msph_phase_vals(g, it, g->ms_vis, &g->ms_nvis, 0));
        break;
    case 9:
        GEN_TRY(msph_phase_vals(g, it, g->ms_rho, &g->ms_nrho, 1));
        break;
    case 10:
        GEN_TRY(msph_vals(g, 'R', 1, 1, it, &n));
        g->ms_c0 = vr[0];
        if (g->ms_c0 <= 0.f)
            return gen_fail(g, MSPH_EINPUT, ln, it, "c0 = %s must be > 0",
                            fmt_real(g->ms_c0).s);
        break;
    case 11:
        GEN_TRY(msph_vals(g, 'R', 2, 2, it, &n));
        g->ms_grav[0] = vr[0];
        g->ms_grav[1] = vr[1];
        if (g->ms_grav[1] > 0.f)
            return gen_fail(g, MSPH_EINPUT, ln, it,
                            "gz = %s points upwards: the hydrostatic "
                            "initialisation takes -gz as the gravity, so gz "
                            "must be <= 0",
                            fmt_real(g->ms_grav[1]).s);
        break;
    case 12:
        GEN_TRY(msph_vals(g, 'R', 2, 2, it, &n));
        g->ms_body[0] = vr[0];
        g->ms_body[1] = vr[1];
        break;
    case 13:
        GEN_TRY(msph_vals(g, 'R', 2, 2, it, &n));
        g->ms_label[0] = vr[0];
        g->ms_label[1] = vr[1];
        if (!(g->ms_label[0] >= 0.f && g->ms_label[0] < g->ms_label[1] &&
              g->ms_label[1] <= 2.f))
            return gen_fail(g, MSPH_EINPUT, ln, it,
                            "cmin = %s, cmax = %s: the colour interval must "
                            "satisfy 0 <= cmin < cmax <= 2",
                            fmt_real(g->ms_label[0]).s,
                            fmt_real(g->ms_label[1]).s);
        break;
    case 15:
        GEN_TRY(msph_vals(g, 'R', 1, 1, it, &n));
        g->ms_uceil = vr[0];
        break;
    case 16: {
        if (g->ms_ncyl >= MS_NCYLMAX)
            return gen_fail(g, MSPH_EINPUT, ln, it, "more than %s cylinders",
                            fmt_int(MS_NCYLMAX).s);
        int c = g->ms_ncyl++;
        g->ms_cln[c] = ln;
        GEN_TRY(msph_vals(g, 'D', 3, 3, it, &n));
        for (int k = 0; k < 3; k++)
            g->ms_cyl[c][k] = rd->vd[k];
        break;
    }
    case 17:
        GEN_TRY(msph_vals(g, 'D', 2, 2, it, &n));
        g->ms_off[0] = rd->vd[0];
        g->ms_off[1] = rd->vd[1];
        break;
    case 19:
        GEN_TRY(msph_vals(g, 'R', 1, 1, it, &n));
        g->ms_eta = vr[0];
        if (!(g->ms_eta > 0.f && g->ms_eta <= 1.f))
            return gen_fail(g, MSPH_EINPUT, ln, it,
                            "eta/h = %s must lie in (0, 1]",
                            fmt_real(g->ms_eta).s);
        break;
    case 18:
        msph_word(g, &ist2, &n2);
        if (n2 > 0 && msph_eq(rd->line + ist2, n2, "LEGACY"))
            g->ms_iwall = 0;
        else if (n2 > 0 && msph_eq(rd->line + ist2, n2, "ADAMI"))
            g->ms_iwall = 1;
        else if (n2 > 0 && msph_eq(rd->line + ist2, n2, "MORRIS"))
            g->ms_iwall = 2;
        else
            return gen_fail(g, MSPH_EINPUT, ln, it,
                            "'%.*s' is not legacy, adami or morris",
                            n2 > 40 ? 40 : n2, rd->line + ist2);
        break;
    default: {
        if (g->ms_nreg >= MS_NREGMAX)
            return gen_fail(g, MSPH_EINPUT, ln, it,
                            "more than %s regions (the solver's limit)",
                            fmt_int(MS_NREGMAX).s);
        int r = g->ms_nreg++;
        g->ms_rln[r] = ln;
        GEN_TRY(msph_vals(g, 'I', 1, 1, it, &n));
        g->ms_rph[r] = rd->vi[0];
        if (g->ms_rph[r] < 1)
            return gen_fail(g, MSPH_EINPUT, ln, it,
                            "phase %s must be >= 1 (a fluid phase)",
                            fmt_int(g->ms_rph[r]).s);
        msph_word(g, &ist2, &n2);
        if (n2 == 0)
            return gen_fail(g, MSPH_EINPUT, ln, it,
                            "the kind (rect or circle) is missing after the "
                            "phase");
        if (msph_eq(rd->line + ist2, n2, "RECT")) {
            g->ms_rkind[r] = 1;
            GEN_TRY(msph_vals(g, 'R', 4, 4, it, &n));
            for (int k = 0; k < 4; k++)
                g->ms_rval[r][k] = vr[k];
            if (!(vr[0] < vr[1]))
                return gen_fail(g, MSPH_EINPUT, ln, it,
                                "XMIN = %s must be < XMAX = %s",
                                fmt_real(vr[0]).s, fmt_real(vr[1]).s);
            if (!(vr[2] < vr[3]))
                return gen_fail(g, MSPH_EINPUT, ln, it,
                                "ZMIN = %s must be < ZMAX = %s",
                                fmt_real(vr[2]).s, fmt_real(vr[3]).s);
        } else if (msph_eq(rd->line + ist2, n2, "CIRCLE")) {
            g->ms_rkind[r] = 2;
            GEN_TRY(msph_vals(g, 'R', 3, 3, it, &n));
            for (int k = 0; k < 3; k++)
                g->ms_rval[r][k] = vr[k];
            g->ms_rval[r][3] = 0.f;
            if (!(vr[2] > 0.f))
                return gen_fail(g, MSPH_EINPUT, ln, it, "R = %s must be > 0",
                                fmt_real(vr[2]).s);
        } else {
            return gen_fail(g, MSPH_EINPUT, ln, it,
                            "kind '%.*s' is not rect or circle",
                            n2 > 40 ? 40 : n2, rd->line + ist2);
        }
        break;
    }
    }
    return MSPH_OK;
}

/* END MICRO-SPH: the checks that need the number of phases N */
static int after_end(struct gen_state *g)
{
    if (g->ms_icol > g->ms_nph)
        return gen_fail(g, MSPH_EINPUT, g->ms_ln[1], "coloured_phase",
                        "P = %s is larger than the number of phases N = %s",
                        fmt_int(g->ms_icol).s, fmt_int(g->ms_nph).s);
    if (g->ms_nvis > 1 && g->ms_nvis != g->ms_nph)
        return gen_fail(g, MSPH_EINPUT, g->ms_ln[7], "viscosity",
                        "%s values for N = %s phases: give 1 value (every "
                        "phase) or N values (one per phase)",
                        fmt_int(g->ms_nvis).s, fmt_int(g->ms_nph).s);
    if (g->ms_nbeta > 1 && g->ms_nbeta != g->ms_nph)
        return gen_fail(g, MSPH_EINPUT, g->ms_ln[5], "beta",
                        "%s values for N = %s phases: give 1 value (the "
                        "coloured phase) or N values (one per phase)",
                        fmt_int(g->ms_nbeta).s, fmt_int(g->ms_nph).s);
    if (g->ms_nrho > 1 && g->ms_nrho != g->ms_nph)
        return gen_fail(g, MSPH_EINPUT, g->ms_ln[8], "rho0",
                        "%s values for N = %s phases: give 1 value or N "
                        "equal values",
                        fmt_int(g->ms_nrho).s, fmt_int(g->ms_nph).s);
    for (int k = 1; k < g->ms_nrho; k++)
        if (g->ms_rho[k] != g->ms_rho[0])
            return gen_fail(g, MSPH_EINPUT, g->ms_ln[8], "rho0",
                            "value %s = %s differs from value 1 = %s: all "
                            "phases must share rho0 (unequal densities are "
                            "not supported)",
                            fmt_int(k + 1).s, fmt_real(g->ms_rho[k]).s,
                            fmt_real(g->ms_rho[0]).s);
    for (int k = 0; k < g->ms_nreg; k++)
        if (g->ms_rph[k] > g->ms_nph)
            return gen_fail(g, MSPH_EINPUT, g->ms_rln[k], "region",
                            "phase %s is larger than the number of phases "
                            "N = %s",
                            fmt_int(g->ms_rph[k]).s, fmt_int(g->ms_nph).s);

    /* the block's rho0 everywhere, and its gravity for the hydrostatic
     * initialisation */
    if (g->ms_nrho > 0)
        g->rho0 = g->ms_rho[0];
    g->g_hyd = -g->ms_grav[1];
    gen_log_list(g, "cicicici", " Micro-SPH block, lines ", g->ms_ln_open,
                 " to ", g->rd.lineno, ": phases ", g->ms_nph, ", regions ",
                 g->ms_nreg);
    gen_log_list(
        g, "crcr", " rho0 = ", (double)g->rho0,
        ", gravity of the hydrostatic initialisation = ", (double)g->g_hyd);
    return MSPH_OK;
}

int msph_block(struct gen_state *g)
{
    ld_reader *rd = &g->rd;
    const ld_reader saved = *rd;
    int ist, n, ist2, n2;

    /* the first non-blank line: is it MICRO-SPH ?  (the end of the input
     * and a cut blank line are left to the legacy reader) */
    for (;;) {
        if (ld_next_record(rd) != 0) {
            *rd = saved;
            return MSPH_OK;
        }
        msph_skipbl(g);
        if (rd->pos < rd->len)
            break;
        if (rd->trunc) {
            *rd = saved;
            return MSPH_OK;
        }
    }
    msph_word(g, &ist, &n);
    if (!msph_eq(rd->line + ist, n, "MICRO-SPH")) {
        *rd = saved;
        return MSPH_OK;
    }
    g->i_msph = 1;
    g->ms_ln_open = rd->lineno;
    gen_log_a(g, " Micro-SPH block (docs/microsph.md)");

    /* the option lines, up to END MICRO-SPH */
    for (;;) {
        const char *hint = ld_cr_hint(rd);
        if (ld_next_record(rd) != 0)
            return gen_fail(g, MSPH_EINPUT, rd->lineno + 1, "Micro-SPH block",
                            "end of input inside the block opened on line "
                            "%s: END MICRO-SPH is missing%s",
                            fmt_int(g->ms_ln_open).s, hint);
        msph_skipbl(g);
        if (rd->pos >= rd->len)
            continue;
        char c = rd->line[rd->pos];
        if (c == '#' || c == '!')
            continue;
        if (rd->trunc)
            return gen_fail(g, MSPH_EINPUT, rd->lineno, "Micro-SPH block",
                            "line longer than %s characters",
                            fmt_int(LD_LINE_MAX).s);
        msph_word(g, &ist, &n);
        if (msph_eq(rd->line + ist, n, "END")) {
            msph_word(g, &ist2, &n2);
            if (msph_eq(rd->line + ist2, n2, "MICRO-SPH"))
                break;
            return gen_fail(g, MSPH_EINPUT, rd->lineno, "Micro-SPH block",
                            "'END' must be followed by MICRO-SPH (END "
                            "MICRO-SPH closes the block)");
        }
        int kw = 0;
        for (int k = 0; k < MS_NKEY; k++)
            if (msph_eq(rd->line + ist, n, keys[k]))
                kw = k + 1;
        if (kw == 0)
            return gen_fail(g, MSPH_EINPUT, rd->lineno, "Micro-SPH block",
                            "unknown keyword '%.*s' (known: phases, "
                            "coloured_phase, sigma, eps_n, adhesion_model, "
                            "beta, gamma, viscosity, rho0, c0, gravity, "
                            "body_force, interface_label, region, ceiling, "
                            "cylinder, fluid_offset, wall_treatment, viscous_eta)%s",
                            n > 40 ? 40 : n, rd->line + ist,
                            msph_isnum(rd->line + ist, n)
                                ? "; a number: is END MICRO-SPH missing "
                                  "before the legacy answers?"
                                : "");
        if (kw != 14 && kw != 16 && g->ms_ln[kw - 1] > 0)
            return gen_fail(g, MSPH_EINPUT, rd->lineno, keys[kw - 1],
                            "given twice (first on line %s)",
                            fmt_int(g->ms_ln[kw - 1]).s);
        if (g->ms_ln[kw - 1] == 0)
            g->ms_ln[kw - 1] = rd->lineno;
        GEN_TRY(option(g, kw));
    }
    return after_end(g);
}
