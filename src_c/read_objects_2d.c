/* read_objects_2d.c -- the moving-object files gate, wavemaker (and a
 * prescribed paddle's motion file), Tsunami_Landslide.txt (flag 1: the
 * sliding wedge, read_wedge_2d) and Floating_Bodies.txt (flag 1: the
 * floating bodies, read_bodies_2d), which must all exist; then the IPART
 * (or PART) positions x_ini, z_ini of the boundary particles.  Only the
 * first gate and the first wavemaker are described; a multi-frequency
 * piston with t_w(1) >= 0 is refused (the legacy gives NaN paddle
 * positions), and so is a Riemann solver with floating bodies (issue 14).
 * Prints a "note:" line for each legacy behaviour it reproduces (spec
 * moving-boundaries.md 2, 3, 9; floating-bodies.md 1, 9, 10;
 * file-formats.md 2.4-2.7; twin of legacy_f/read_objects_2D.f). */
#include "read_objects_2d.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "list_directed.h"
#include "read_bodies_2d.h"
#include "read_wedge_2d.h"

/* the next non-blank record of rd (1 at the end of the text) */
static int next_nonblank(ld_reader *rd)
{
    for (;;) {
        if (ld_next_record(rd) != 0)
            return 1;
        for (int k = 0; k < rd->len; k++)
            if (rd->line[k] != ' ' && rd->line[k] != '\t' &&
                rd->line[k] != '\r')
                return 0;
    }
}

/* 1 when the rest of the text after the current record is blank */
static int rest_blank(const ld_reader *rd)
{
    for (long k = rd->next; k < rd->size; k++)
        if (rd->text[k] != ' ' && rd->text[k] != '\t' && rd->text[k] != '\r' &&
            rd->text[k] != '\n')
            return 0;
    return 1;
}

static int read_gate(struct sph_state *s, ld_reader *rd)
{
    struct sph_objects_i *bi = s->bi;
    struct sph_objects_r *br = s->br;
    msph_error *e = &s->err;
    int st;
    if ((st = ld_read_int(rd, "first gate particle", &bi->ngate_ini, e)) ||
        (st = ld_read_int(rd, "last gate particle", &bi->ngate_end, e)) ||
        (st = ld_read(rd, "RR", "VX VZ", e)))
        return st;
    if (rd->ln[1] != rd->ln[0]) /* the legacy reads both from one line */
        return msph_error_set(e, MSPH_EINPUT, "gate", rd->ln[0], "VX VZ",
                              "not two numbers on one line");
    br->VXgate = rd->vr[0];
    br->VZgate = rd->vr[1];
    if ((st = ld_read_real4(rd, "t_gate", &br->tgate, e)))
        return st;
    if (bi->ngate_ini < 1 || bi->ngate_end > s->ii->nb ||
        bi->ngate_ini > bi->ngate_end)
        return msph_error_set(e, MSPH_EINPUT, "gate", 3, "last gate particle",
                              "the range first..last must lie in 1..nb "
                              "(INDAT line 27)");
    if (ld_next_record(rd) == 0)
        printf("note: gate: only the first gate moves, the further gate "
               "blocks are ignored (moving-boundaries.md 9 item 2)\n");
    if (br->VZgate > 0.0f)
        printf("note: gate: its z is capped at the initial top zmax_ini, "
               "the rising gate piles up there (moving-boundaries.md 9 item "
               "6)\n");
    return MSPH_OK;
}

/* the records t x u of the prescribed-motion file */
static int read_prescribed(struct sph_state *s, const char *fname)
{
    struct sph_objects_i *bi = s->bi;
    struct sph_objects_r *br = s->br;
    msph_error *e = &s->err;
    char *text;
    long size;
    if (ld_load_file(fname, &text, &size, e) != MSPH_OK)
        return msph_error_set(e, MSPH_EIO, fname, 0, NULL,
                              "cannot open the prescribed paddle motion "
                              "(named in wavemaker line 11)");
    ld_reader rd;
    ld_init(&rd, text, size, fname);
    int st = MSPH_OK;
    while (!rest_blank(&rd)) {
        if ((st = ld_read(&rd, "RRR", "t x u", e)) != MSPH_OK)
            break;
        if (bi->nprescr >= NPRESCR_MAX) {
            st = msph_error_set(e, MSPH_ELIMIT, fname, rd.ln[0], "t x u",
                                "Too many timesteps in prescribed paddle "
                                "motion");
            break;
        }
        bi->nprescr = bi->nprescr + 1;
        br->t_prescr[bi->nprescr] = rd.vr[0];
        br->x_prescr[bi->nprescr] = rd.vr[1];
        br->u_prescr[bi->nprescr] = rd.vr[2];
    }
    free(text);
    if (st == MSPH_OK)
        printf("note: wavemaker: every paddle particle takes the table's x, "
               "the paddle freezes outside the table's times "
               "(moving-boundaries.md 9 item 5)\n");
    return st;
}

static int read_wavemaker(struct sph_state *s, ld_reader *rd)
{
    struct sph_objects_i *bi = s->bi;
    struct sph_objects_r *br = s->br;
    msph_error *e = &s->err;
    const char *f = "wavemaker";
    float dummy, phase;
    int st;
    if ((st = ld_read_int(rd, "paddle type", &bi->i_paddleType, e)))
        return st;
    if (bi->i_paddleType < 1 || bi->i_paddleType > 3)
        return msph_error_set(e, MSPH_EINPUT, f, rd->ln[0], "paddle type",
                              "must be 1 (piston), 2 (piston-flap) or 3 "
                              "(prescribed motion)");
    if ((st = ld_read_int(rd, "first paddle particle", &bi->nwavemaker_ini,
                          e)) ||
        (st = ld_read_int(rd, "last paddle particle", &bi->nwavemaker_end,
                          e)))
        return st;
    if (bi->nwavemaker_ini < 1 || bi->nwavemaker_end > s->ii->nb ||
        bi->nwavemaker_ini > bi->nwavemaker_end)
        return msph_error_set(e, MSPH_EINPUT, f, rd->ln[0],
                              "last paddle particle",
                              "the range first..last must lie in 1..nb "
                              "(INDAT line 27)");
    if ((st = ld_read_real4(rd, "X_PaddleCentre", &br->X_PaddleCentre, e)) ||
        (st = ld_read_real4(rd, "X_start", &dummy, e)) ||
        (st = ld_read_real4(rd, "paddle SWL", &br->paddle_SWL, e)) ||
        (st = ld_read_real4(rd, "flap length", &br->flap_length, e)) ||
        (st = ld_read_real4(rd, "stroke", &br->stroke, e)) ||
        (st = ld_read_real4(rd, "twavemaker", &dummy, e)))
        return st;
    if (next_nonblank(rd) != 0)
        return msph_error_set(e, MSPH_EINPUT, f, rd->lineno + 1,
                              "paddle file name",
                              "missing (the file ends here)");
    /* the name: the first token of the record, at most 40 characters */
    char fname[41];
    int k = 0, n = 0;
    while (k < rd->len && (rd->line[k] == ' ' || rd->line[k] == '\t'))
        k++;
    while (k < rd->len && rd->line[k] != ' ' && rd->line[k] != '\t' &&
           rd->line[k] != '\r' && rd->line[k] != ',' && rd->line[k] != '/') {
        if (n < 40)
            fname[n++] = rd->line[k];
        k++;
    }
    fname[n] = '\0';
    if ((st = ld_read_int(rd, "Nfreq", &bi->Nfreq, e)))
        return st;
    if (bi->Nfreq < 1 || bi->Nfreq >= NFREQ_MAX)
        return msph_error_set(e, MSPH_EINPUT, f, rd->ln[0], "Nfreq",
                              "must lie in 1..20");
    for (int j = 1; j <= bi->Nfreq; j++) {
        if ((st = ld_read_real4(rd, "A(n)", &br->A_wavem[j], e)) ||
            (st = ld_read_real4(rd, "T(n)", &br->T_wavem[j], e)) ||
            (st = ld_read_real4(rd, "phase(n)", &phase, e)) ||
            (st = ld_read_real4(rd, "t_w(n)", &br->tw_wavem[j], e)))
            return st;
        if (j == 1 && bi->i_paddleType == 1 && bi->Nfreq > 1 &&
            br->tw_wavem[1] >= 0.0f)
            return msph_error_set(e, MSPH_ESCOPE, f, rd->ln[0], "t_w(1)",
                                  "a piston with several frequencies needs "
                                  "t_w(1) < 0: the legacy divides by T(0) = "
                                  "0 and gives NaN paddle positions at step "
                                  "1 (moving-boundaries.md 6.3, 9 item 1)");
    }
    br->A_wavem[bi->Nfreq + 1] = br->A_wavem[bi->Nfreq];
    br->T_wavem[bi->Nfreq + 1] = br->T_wavem[bi->Nfreq];
    br->tw_wavem[bi->Nfreq + 1] = 100.0f * s->ir->tmax;
    if (bi->i_paddleType == 3)
        return read_prescribed(s, fname);
    return MSPH_OK;
}

int read_objects_2d(struct sph_state *s)
{
    static const char *files[4] = {"gate", "wavemaker", "Tsunami_Landslide.txt",
                                   "Floating_Bodies.txt"};
    msph_error *e = &s->err;
    struct sph_objects_i *bi = s->bi;
    struct sph_objects_r *br = s->br;
    const struct sph_indat_i *ii = s->ii;
    for (int k = 0; k < 4; k++) {
        char *text;
        long size;
        if (ld_load_file(files[k], &text, &size, e) != MSPH_OK)
            return msph_error_set(e, MSPH_EIO, files[k], 0, NULL,
                                  "cannot open the file (written by "
                                  "SPHYSICSgen_2D)");
        ld_reader rd;
        ld_init(&rd, text, size, files[k]);
        int flag = 0;
        int st = ld_read_int(&rd, "object flag", &flag, e);
        if (st == MSPH_OK && k == 0) {
            bi->iopt_gate = flag;
            bi->ngate_ini = 1;
            bi->ngate_end = 0;
            if (flag == 1)
                st = read_gate(s, &rd);
        } else if (st == MSPH_OK && k == 1) {
            bi->iopt_wavemaker = flag;
            bi->nwavemaker_ini = 1;
            bi->nwavemaker_end = 0;
            bi->Nfreq = 0;
            bi->kw = 0;
            bi->kw1 = 1;
            bi->nprescr = 0;
            for (int n = 0; n <= NFREQ_MAX; n++) {
                br->A_wavem[n] = 0.0f;
                br->T_wavem[n] = 0.0f;
                br->tw_wavem[n] = 0.0f;
            }
            if (flag == 1)
                st = read_wavemaker(s, &rd);
        } else if (st == MSPH_OK && k == 2) {
            s->fi->iopt_RaichlenWedge = flag;
        } else if (st == MSPH_OK) {
            s->fi->iopt_FloatingBodies = flag;
        }
        free(text);
        if (st != MSPH_OK)
            return st;
        if (k == 2 && flag == 1 && (st = read_wedge_2d(s)) != MSPH_OK)
            return st;
        if (k == 3 && flag == 1) {
            if ((st = read_bodies_2d(s)) != MSPH_OK)
                return st;
        }
    }

    for (int i = 1; i <= ii->nb; i++) {
        s->x_ini[i] = (float)s->xp[i];
        s->z_ini[i] = (float)s->zp[i];
    }
    /* moving-boundary particles that neither the gate nor the paddle moves
     * (a second gate or wavemaker) */
    int nmove = 0;
    for (int i = ii->nbf + 1; i <= ii->nb; i++)
        if ((i < bi->ngate_ini || i > bi->ngate_end) &&
            (i < bi->nwavemaker_ini || i > bi->nwavemaker_end))
            nmove = nmove + 1;
    if ((bi->iopt_gate == 1 || bi->iopt_wavemaker == 1) && nmove > 0)
        printf("note: %d moving-boundary particles never move (only the "
               "first gate and the first wavemaker do: moving-boundaries.md 9 "
               "item 2)\n",
               nmove);
    /* paddle particles away from the paddle line (the generator's stale
     * companion of the first Dalrymple row) */
    int nfar = 0;
    if (bi->iopt_wavemaker == 1) {
        for (int i = bi->nwavemaker_ini; i <= bi->nwavemaker_end; i++) {
            float xl = br->X_PaddleCentre;
            if (bi->i_paddleType == 2) {
                float zs = (float)s->zp[i];
                xl = br->X_PaddleCentre +
                     (0.5f * (1.0f + (zs - br->paddle_SWL) /
                                         (br->paddle_SWL + br->flap_length))) *
                         br->stroke;
            } else if (bi->i_paddleType == 3) {
                xl = br->x_prescr[1];
            }
            if (fabsf(s->x_ini[i] - xl) > s->ir->dx)
                nfar = nfar + 1;
        }
    }
    if (nfar > 0)
        printf("note: wavemaker: %d paddle particles lie more than dx from "
               "the paddle line and move with it (the generator's stale "
               "companion: moving-boundaries.md 9 item 4)\n",
               nfar);
    return MSPH_OK;
}
