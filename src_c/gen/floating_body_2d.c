/* floating_body_2d.c -- one floating-body sub-block of the deck
 * (legacy_f/gen/floating_body_2D.f; spec deck-format.md 4.6 for the
 * answers and the stops, 5 for density, M, I and the centre): body type
 * (1 square, 2 Antifer; 3, 4 and any other are legacy stops, refused
 * here with the words of legacy_f; 2 with the moment of inertia of the
 * spec's formula, not the legacy's: a note, notes_bodies_2d),
 * sizes, specific weight, bottom-left corner, CoG shift, U, W, angle and
 * Omega, friction; then the particles (body_square_2d, body_antifer_2d,
 * particle-generation.md 4).  All single (REAL*4), every operation
 * rounded to single as the spec writes it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

/* reads nv single answers (format "R", "RR", "RRR") into v */
static int ask_reals(struct gen_state *g, const char *fmt, const char *it,
                     const char *prompt, float *v, int *line)
{
    gen_log_a(g, prompt);
    GEN_TRY(ld_read(&g->rd, fmt, it, g->err));
    for (int k = 0; fmt[k] != '\0'; k++)
        v[k] = g->rd.vr[k];
    *line = g->rd.ln[0];
    return MSPH_OK;
}

/* Antifer: the sizes snapped to the grid (deck-format.md 5); *bs, *ts, *hs
 * the snapped bottom, top, height */
static void antifer_snap(const struct gen_state *g, float xbl, float zbl,
                         float bot, float top, float hgt, float *bs,
                         float *ts, float *hs)
{
    float r = 0.5f * (1.f - top / bot);
    int ib1 = fort_nint_r8(xbl / g->dx), ib2 = fort_nint_r8((xbl + bot) / g->dx);
    int it1 = fort_nint_r8((xbl + r * bot) / g->dx);
    int it2 = fort_nint_r8((xbl + bot - r * bot) / g->dx);
    int k1 = fort_nint_r8(zbl / g->dz), k2 = fort_nint_r8((zbl + hgt) / g->dz);
    *bs = (float)((ib2 - ib1) * g->dx);
    *ts = (float)((it2 - it1) * g->dx);
    *hs = (float)((k2 - k1) * g->dz);
}


int floating_body_2d(struct gen_state *g, int n)
{
    char it[64];
    float v[3], dim[3], sw, cor[2], sh[2], uw[2], ao[2], fr;
    float theta, cs, sn, hgt;
    int itype, line, ltype, ldim, i0;
    struct gen_body *b;

    snprintf(it, sizeof it, "floating body type");
    gen_log_a(g, " Which type of floating object: (1) square, (2) Antifer, "
                 "(3) tetrapod ?");
    GEN_TRY(ld_read(&g->rd, "I", it, g->err));
    itype = g->rd.vi[0];
    ltype = g->rd.ln[0];
    gen_log_list(g, "i", itype);
    if (itype == 3)
        return gen_fail(g, MSPH_EINPUT, ltype, it,
                        "body type 3 (tetrapod): not coded in SPHysics: "
                        "the legacy generator prints \"Invalid Option / "
                        "Not yet coded\" and stops (status 0) with only "
                        "the small side files written, no INDAT or IPART "
                        "(spec deck-format.md 4.6); refused here so that "
                        "no partial run folder is left; answer 1 or 2");
    if (itype == 4)
        return gen_fail(g, MSPH_EINPUT, ltype, it,
                        "body type 4 (a new shape): not coded in SPHysics: "
                        "the legacy generator prints \"You will need to "
                        "write your own subroutine for a new shape\" and "
                        "stops (status 0) with only the small side files "
                        "written, no INDAT or IPART (spec deck-format.md "
                        "4.6); refused here so that no partial run folder "
                        "is left; answer 1 or 2");
    if (itype != 1 && itype != 2)
        return gen_fail(g, MSPH_EINPUT, ltype, it,
                        "body type %s is not a legacy option: the legacy "
                        "generator prints \"Invalid Option / Not yet "
                        "coded\" and stops with only the small side files "
                        "written (spec deck-format.md 4.6); answer 1 "
                        "(square) or 2 (Antifer)",
                        fmt_int(itype).s);
    if (itype == 1) {
        snprintf(it, sizeof it, "floating body X, Z dimensions");
        GEN_TRY(ask_reals(g, "RR", it, " Square: X and Z dimensions ?", dim,
                          &line));
        gen_log_list(g, "rr", (double)dim[0], (double)dim[1]);
        hgt = dim[1];
    } else {
        snprintf(it, sizeof it, "Antifer bottom length, top length, height");
        GEN_TRY(ask_reals(g, "RRR", it,
                          " Antifer: bottom length, top length, height ?",
                          dim, &line));
        gen_log_list(g, "rrr", (double)dim[0], (double)dim[1],
                     (double)dim[2]);
        hgt = dim[2];
        if (dim[1] <= 0.f || dim[1] > dim[0])
            return gen_fail(g, MSPH_EINPUT, g->rd.ln[1], it,
                            "top length %s must lie in (0, bottom length]",
                            fmt_real(dim[1]).s);
    }
    ldim = line;
    if (dim[0] <= 0.f || hgt <= 0.f)
        return gen_fail(g, MSPH_EINPUT, line, it,
                        "the sizes must be > 0 (the solver divides by the "
                        "mass and the inertia)");
    snprintf(it, sizeof it, "floating body specific weight");
    GEN_TRY(ask_reals(g, "R", it, " Specific weight ?", v, &line));
    sw = v[0];
    gen_log_list(g, "r", (double)sw);
    if (sw <= 0.f)
        return gen_fail(g, MSPH_EINPUT, line, it,
                        "answer %s must be > 0 (the solver divides by the "
                        "body mass)",
                        fmt_real(sw).s);
    snprintf(it, sizeof it, "floating body bottom-left corner x, z");
    GEN_TRY(ask_reals(g, "RR", it, " Bottom-left corner x, z ?", cor,
                      &line));
    gen_log_list(g, "rr", (double)cor[0], (double)cor[1]);
    if (fabs(cor[0] / g->dx) > 1.e6 || fabs(cor[1] / g->dz) > 1.e6 ||
        (cor[0] + dim[0]) / g->dx > 1.e6 || (cor[1] + hgt) / g->dz > 1.e6)
        return gen_fail(g, MSPH_EINPUT, line, it,
                        "the body is more than 1e6 spacings away from the "
                        "origin");
    snprintf(it, sizeof it, "floating body centre-of-gravity shift x, z");
    GEN_TRY(ask_reals(g, "RR", it, " Shift of the centre of gravity x, z ?",
                      sh, &line));
    gen_log_list(g, "rr", (double)sh[0], (double)sh[1]);
    snprintf(it, sizeof it, "floating body initial U, W");
    GEN_TRY(ask_reals(g, "RR", it, " Initial velocity U, W ?", uw, &line));
    gen_log_list(g, "rr", (double)uw[0], (double)uw[1]);
    snprintf(it, sizeof it, "floating body initial angle, Omega");
    GEN_TRY(ask_reals(g, "RR", it,
                      " Initial angle (degrees) and angular rate Omega ?",
                      ao, &line));
    gen_log_list(g, "rr", (double)ao[0], (double)ao[1]);
    snprintf(it, sizeof it, "floating body friction coefficient");
    GEN_TRY(ask_reals(g, "R", it, " Friction coefficient ?", v, &line));
    fr = v[0];
    gen_log_list(g, "r", (double)fr);
    /* the Antifer's height snapped to the grid (deck-format.md 5) */
    if (itype == 2 &&
        fort_nint_r8((cor[1] + hgt) / g->dz) <= fort_nint_r8(cor[1] / g->dz))
        return gen_fail(g, MSPH_EINPUT, ldim,
                        "Antifer bottom length, top length, height",
                        "the height snaps to 0 spacings (nint of the corner "
                        "and top over dz): the legacy slope step divides "
                        "by 0");

    b = realloc(g->bodies, (size_t)(g->nbody + 1) * sizeof *b);
    if (b == NULL)
        return gen_fail(g, MSPH_ENOMEM, ltype, it, "out of memory");
    g->bodies = b;
    b = &g->bodies[g->nbody++];
    b->rho = g->rho0 * sw;
    b->sw = sw;
    b->fric = fr;
    b->u = uw[0];
    b->w = uw[1];
    b->om = ao[1];
    b->xdim = dim[0];
    b->zdim = itype == 1 ? dim[1] : dim[2];
    /* the angle: above 180 reduced once by 360 (4.6) */
    if (ao[0] > 180.f)
        ao[0] = ao[0] - 360.f;
    theta = ao[0] * g->pi / 180.f;
    cs = cosf(theta);
    sn = sinf(theta);
    b->type = itype;
    b->cs = cs;
    b->sn = sn;

    snprintf(g->gen_item, sizeof g->gen_item, "floating body");
    g->gen_line = ltype;
    i0 = g->np + 1;
    if (itype == 1) {
        float X = dim[0], Z = dim[1];
        b->M = b->rho * (X * Z);
        b->xc = (cor[0] + 0.5f * X) + sh[0];
        b->zc = (cor[1] + 0.5f * Z) + sh[1];
        b->I = (b->M * (X * X + Z * Z)) / 12.f;
        b->I = b->I + b->M * (sh[0] * sh[0] + sh[1] * sh[1]);
        b->xr = b->xc;
        b->zr = b->zc;
        b->sx = X;
        b->sz = Z;
        GEN_TRY(body_square_2d(g, b, cor[0], cor[1], X, Z, theta));
    } else {
        float bs, ts, hs, a, bb, H, zG, x0, z0;
        antifer_snap(g, cor[0], cor[1], dim[0], dim[1], dim[2], &bs, &ts,
                     &hs);
        a = ts;
        bb = bs;
        H = hs;
        x0 = (float)(fort_nint_r8(cor[0] / g->dx) * g->dx);
        z0 = (float)(fort_nint_r8(cor[1] / g->dz) * g->dz);
        b->M = b->rho * 0.5f * H * (bb + a);
        /* the powers as legacy_f's a**3 = (a a) a, a**4 = (a a)(a a) */
        float a3 = (a * a) * a, a4 = (a * a) * (a * a);
        float b3 = (bb * bb) * bb, b4 = (bb * bb) * (bb * bb);
        b->I = b->rho *
               (16.f * H * H * a * bb + 4.f * H * H * bb * bb +
                4.f * H * H * a * a + 3.f * a4 + 6.f * a * a * bb * bb +
                6.f * a3 * bb + 6.f * a * b3 + 3.f * b4) /
               (144.f * (a + bb));
        b->I = b->I + b->M * (sh[0] * sh[0] + sh[1] * sh[1]);
        zG = H * (2.f * a + bb) / (3.f * (a + bb));
        b->xc = x0 + 0.5f * bb * cs - zG * sn + sh[0];
        b->zc = z0 + 0.5f * bb * sn + zG * cs + sh[1];
        b->xr = x0;
        b->zr = z0;
        b->sx = bb;
        b->st = a;
        b->sz = H;
        b->r = 0.5f * (1.f - dim[1] / dim[0]);
        GEN_TRY(body_antifer_2d(g, b, cor[0], cor[1], dim[0], dim[1], dim[2],
                                theta));
    }
    b->ilast = g->np;
    gen_log_list(g, "cicici", " floating body ", n, ": particles ", i0,
                 " to ", b->ilast);
    gen_log_list(g, "crcrcr", " M = ", (double)b->M, " I = ", (double)b->I,
                 " Xc = ", (double)b->xc);
    return MSPH_OK;
}
