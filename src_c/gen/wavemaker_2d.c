/* wavemaker_2d.c -- wavemaker n (spec deck-format.md 4.3;
 * moving-boundaries.md 8.3; particle-generation.md 4).  Answers: paddle
 * type (1 piston, 2 piston-flap, 3 prescribed motion), X_c; type 2:
 * paddle SWL and flap length; type 3: the motion file name (deck_word;
 * its first record's x is the paddle x: paddle_file_2d) and paddle SWL;
 * then [Z1, Z2] (double),
 * twavemaker, Nfreq and per frequency the amplitude (type 1) or stroke,
 * period, phase and start time.  stroke = 2 A(Nfreq) (piston) or the last
 * typed stroke.
 *   Dalrymple: for k = nint(Z1/dz) .. nint(Z2/dz): the point
 *   (X(k dz), k dz) if k dz > Z1, then the companion (X + dx/2,
 *   (k + 1/2) dz) if (k + 1/2) dz <= Z2, X being the value last computed
 *   for a point -- for a first row on Z1 the stale value of the legacy
 *   -O2 generator: 0 for the first wavemaker of the run, the previous
 *   wavemaker's last X for a later one (8.3, 9 item 4; W2, G14);
 *   Monaghan: one point per row, no test, linked downward (W3). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

/* one real answer */
static int ask_r(struct gen_state *g, const char *prompt, const char *it,
                 float *v)
{
    gen_log_a(g, prompt);
    GEN_TRY(ld_read(&g->rd, "R", it, g->err));
    *v = g->rd.vr[0];
    gen_log_list(g, "r", (double)*v);
    return MSPH_OK;
}

int wavemaker_2d(struct gen_state *g, int n)
{
    ld_reader *rd = &g->rd;
    char it[128], pre[48];
    double Z1, Z2, dx = g->dx, dz = g->dz, X = 0.0;
    int k, ia, ie, j, line, type, nf, lt1 = 0;
    char it0[96];
    struct gen_wm *w, wm;

    memset(&wm, 0, sizeof wm);
    snprintf(pre, sizeof pre, "wavemaker %s", fmt_int(n).s);
    snprintf(it, sizeof it, "%s paddle type", pre);
    gen_log_a(g, " Paddle type: 1 = piston, 2 = piston-flap, 3 = piston "
                 "with prescribed motion");
    GEN_TRY(ld_read(rd, "I", it, g->err));
    type = rd->vi[0];
    line = rd->ln[0];
    gen_log_list(g, "i", type);
    if (type < 1 || type > 3)
        return gen_fail(g, MSPH_EINPUT, line, it,
                        "answer %s is not one of 1, 2, 3 (legacy stop)",
                        fmt_int(type).s);
    wm.type = type;
    snprintf(wm.name, sizeof wm.name, "noPaddleFileName");
    snprintf(it, sizeof it, "%s X_PaddleCentre", pre);
    GEN_TRY(ask_r(g, " X_PaddleCentre ?", it, &wm.xc));
    if (type == 2) {
        snprintf(it, sizeof it, "%s paddle_SWL", pre);
        GEN_TRY(ask_r(g, " Paddle still-water level ?", it, &wm.swl));
        snprintf(it, sizeof it, "%s flap_length", pre);
        GEN_TRY(ask_r(g, " Flap length (hinge below the bed) ?", it,
                      &wm.flap));
        if (wm.flap + wm.swl == 0.f)
            return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                            "flap_length + paddle_SWL is 0 (the paddle "
                            "angle divides by it)");
    } else if (type == 3) {
        snprintf(it, sizeof it, "%s motion file name", pre);
        gen_log_a(g, " Name of the prescribed-motion file ?");
        GEN_TRY(deck_word(g, wm.name, (int)sizeof wm.name - 1, it));
        gen_log_a(g, wm.name);
        GEN_TRY(paddle_file_2d(g, wm.name, rd->lineno, it, &wm.xstart));
        snprintf(it, sizeof it, "%s paddle_SWL", pre);
        GEN_TRY(ask_r(g, " Paddle still-water level ?", it, &wm.swl));
    }
    snprintf(it, sizeof it, "%s ZZmin, ZZmax", pre);
    gen_log_a(g, " ZZmin, ZZmax of the wavemaker ?");
    GEN_TRY(ld_read(rd, "DD", it, g->err));
    Z1 = rd->vd[0];
    Z2 = rd->vd[1];
    gen_log_list(g, "dd", Z1, Z2);
    if (fabs(Z1 / dz) > 1.e6 || fabs(Z2 / dz) > 1.e6)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "the wavemaker is more than 1e6 spacings long");
    if (Z2 < Z1)
        return gen_fail(g, MSPH_EINPUT, rd->ln[1], it,
                        "ZZmax is smaller than ZZmin");
    snprintf(it, sizeof it, "%s twavemaker", pre);
    GEN_TRY(ask_r(g, " Start time of the wavemaker ?", it, &wm.twm));
    snprintf(it, sizeof it, "%s number of frequencies", pre);
    gen_log_a(g, " Number of frequencies ?");
    GEN_TRY(ld_read(rd, "I", it, g->err));
    nf = rd->vi[0];
    gen_log_list(g, "i", nf);
    if (nf < 1 || nf > 1000)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not between 1 and 1000",
                        fmt_int(nf).s);
    wm.nfreq = nf;
    wm.A = calloc((size_t)nf, sizeof *wm.A);
    wm.T = calloc((size_t)nf, sizeof *wm.T);
    wm.ph = calloc((size_t)nf, sizeof *wm.ph);
    wm.tw = calloc((size_t)nf, sizeof *wm.tw);
    w = realloc(g->wms, (size_t)(g->nwm + 1) * sizeof *w);
    if (w == NULL || wm.A == NULL || wm.T == NULL || wm.ph == NULL ||
        wm.tw == NULL) {
        if (w != NULL)
            g->wms = w;
        free(wm.A);
        free(wm.T);
        free(wm.ph);
        free(wm.tw);
        return gen_fail(g, MSPH_ENOMEM, line, it, "out of memory");
    }
    g->wms = w;
    w = &g->wms[g->nwm++];
    *w = wm; /* owned by the state from here on */
    for (j = 0; j < nf; j++) {
        float v;
        if (type == 1) {
            snprintf(it, sizeof it, "%s amplitude %s", pre, fmt_int(j + 1).s);
            GEN_TRY(ask_r(g, " Amplitude ?", it, &v));
            w->A[j] = v;
            w->stroke = 2.f * v;
        } else {
            snprintf(it, sizeof it, "%s stroke %s", pre, fmt_int(j + 1).s);
            GEN_TRY(ask_r(g, " Stroke = 2*amplitude ?", it, &v));
            w->stroke = v;
        }
        snprintf(it, sizeof it, "%s period %s", pre, fmt_int(j + 1).s);
        GEN_TRY(ask_r(g, " Period ?", it, &w->T[j]));
        snprintf(it, sizeof it, "%s phase %s", pre, fmt_int(j + 1).s);
        GEN_TRY(ask_r(g, " Phase ?", it, &w->ph[j]));
        snprintf(it, sizeof it, "%s start time %s", pre, fmt_int(j + 1).s);
        GEN_TRY(ask_r(g, " Start time twinitial ?", it, &w->tw[j]));
        if (j == 0)
            lt1 = rd->ln[0];
    }
    /* the first wavemaker, the only one that moves (moving-boundaries.md
     * 9 items 1, 2): a piston with several frequencies starts its index
     * at T(0) = 0 and gives NaN positions unless t_w(1) < 0 */
    snprintf(it0, sizeof it0, "%s start time 1", pre);
    if (g->nwm == 1 && type == 1 && nf > 1 && !(w->tw[0] < 0.0f))
        return gen_fail(g, MSPH_EINPUT, lt1, it0,
                        "%s: a piston with several frequencies needs a "
                        "first start time below 0 (the legacy solver gives "
                        "NaN paddle positions otherwise, spec "
                        "moving-boundaries.md 9 item 1)",
                        fmt_real(w->tw[0]).s);

    /* the particles */
    snprintf(g->gen_item, sizeof g->gen_item, "%s", pre);
    g->gen_line = line;
    ia = g->np + 1;
    X = g->wm_x;
    for (k = fort_nint_r8(Z1 / dz); k <= fort_nint_r8(Z2 / dz); k++) {
        if (g->IBC == 1) {
            X = paddle_x_2d(w, k * dz);
            GEN_TRY(add_particle(g, X, k * dz));
        } else {
            if (k * dz > Z1) {
                X = paddle_x_2d(w, k * dz);
                GEN_TRY(add_particle(g, X, k * dz));
            }
            if ((k + 0.5f) * dz <= Z2)
                GEN_TRY(add_particle(g, X + dx / 2.f, (k + 0.5f) * dz));
        }
    }
    g->wm_x = X;
    ie = g->np;
    if (g->IBC == 1)
        link_chain_2d(g, ia, ie, -1);
    w->i1 = ia;
    w->i2 = ie;
    gen_log_list(g, "cicici", " wavemaker ", n, ": particles ", ia, " to ",
                 ie);
    return MSPH_OK;
}
