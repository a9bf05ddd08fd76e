/* read_bodies_2d.c -- Floating_Bodies.txt (start options 0, 2) or
 * Floating_Bodies.RESTART (1, 3), list-directed: the flag, nbfm, then
 * blocks of ten records until the end of the file (body number; M; I;
 * X_dim Z_dim; density; specific weight; mu; X_c Z_c in the XZ kind;
 * U W Omega; last particle).  Body k owns nb_FB(k-1)+1..nb_FB(k) with
 * nb_FB(0) = nbfm; the offsets come from the current (IPART or PART)
 * positions and the read centre.  Refused: more than nfb_max bodies, body
 * numbers that are not 1, 2, ... in file order, a truncated block, and
 * particle ranges outside nbf+1..nb (spec floating-bodies.md 1, 7;
 * file-formats.md 2.7, 3.6; twin of legacy_f/read_bodies_2D.f). */
#include "read_bodies_2d.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "list_directed.h"

/* 1 when the rest of the text after the current record is blank */
static int rest_blank(const ld_reader *rd)
{
    for (long k = rd->next; k < rd->size; k++)
        if (rd->text[k] != ' ' && rd->text[k] != '\t' && rd->text[k] != '\r' &&
            rd->text[k] != '\n')
            return 0;
    return 1;
}

/* one block of ten records into slot k */
static int read_block(struct sph_state *s, ld_reader *rd, int k)
{
    msph_error *e = &s->err;
    struct sph_bodies_r *fr = s->fr;
    const char *xz2 = sizeof(xz_t) == 8 ? "DD" : "RR";
    int st;
    if ((st = ld_read_real4(rd, "M", &fr->FB_M[k], e)) ||
        (st = ld_read_real4(rd, "I", &fr->FB_I[k], e)) ||
        (st = ld_read(rd, "RR", "X_dim Z_dim", e)))
        return st;
    fr->FB_Xdim[k] = rd->vr[0];
    fr->FB_Zdim[k] = rd->vr[1];
    if ((st = ld_read_real4(rd, "density", &fr->FB_rho[k], e)) ||
        (st = ld_read_real4(rd, "specific weight", &fr->FB_sw[k], e)) ||
        (st = ld_read_real4(rd, "friction coefficient", &fr->FB_mu[k], e)) ||
        (st = ld_read(rd, xz2, "X_c Z_c", e)))
        return st;
    s->FB_Xc[k] = sizeof(xz_t) == 8 ? (xz_t)rd->vd[0] : (xz_t)rd->vr[0];
    s->FB_Zc[k] = sizeof(xz_t) == 8 ? (xz_t)rd->vd[1] : (xz_t)rd->vr[1];
    if ((st = ld_read(rd, "RRR", "U W Omega", e)))
        return st;
    fr->FB_U[k] = rd->vr[0];
    fr->FB_W[k] = rd->vr[1];
    fr->FB_Omega[k] = rd->vr[2];
    fr->FB_XnF[k] = 0.0f;
    fr->FB_ZnF[k] = 0.0f;
    if ((st = ld_read_int(rd, "last particle", &s->fi->nb_FB[k], e)))
        return st;
    int first = s->fi->nb_FB[k - 1] + 1, last = s->fi->nb_FB[k];
    if (last < first || last > s->ii->nb)
        return msph_error_set(e, MSPH_EINPUT, rd->file, rd->ln[0],
                              "last particle",
                              "%d: body %d must own particles %d..n with n "
                              "<= nb = %d (INDAT line 27)",
                              last, k, first, s->ii->nb);
    for (int i = first; i <= last; i++) {
        s->ibody[i] = k;
        s->FB_xi[i] = s->xp[i] - s->FB_Xc[k];
        s->FB_zi[i] = s->zp[i] - s->FB_Zc[k];
    }
    return MSPH_OK;
}

/* the legacy behaviours of floating bodies that the run reproduces
 * (floating-bodies.md 10), one note: line each, as legacy_f's
 * read_bodies_2D prints them */
static void body_notes(const struct sph_state *s, int restart)
{
    const struct sph_bodies_i *fi = s->fi;
    const struct sph_indat_i *ii = s->ii;
    if (ii->i_algorithm != 2) {
        if (!restart)
            printf("note: floating bodies: the bodies do not move in step 1 "
                   "of a new run (floating-bodies.md 6, 10 item 1)\n");
        printf("note: floating bodies: body particles are moved with their "
               "own velocities, the bodies are not kept rigid "
               "(floating-bodies.md 5, 10 item 10)\n");
    } else {
        printf("note: floating bodies: with Verlet the half step is never "
               "set, the bodies stay frozen with their initial velocities "
               "(floating-bodies.md 8, 10 item 8)\n");
    }
    int spin = 0;
    for (int k = 1; k <= fi->num_FB; k++)
        spin |= s->fr->FB_Omega[k] != 0.0f;
    if (spin && !restart)
        printf("note: floating bodies: the solver applies Omega clockwise, "
               "the generator anticlockwise (floating-bodies.md 1, 5, 10 "
               "item 2)\n");
    if (ii->IBC == 2) {
        printf("note: floating bodies: the body force mixes pressure forces "
               "and per-unit-mass viscous terms (floating-bodies.md 3.2, 10 "
               "item 3)\n");
    } else {
        printf("note: floating bodies: the wall force of floating-body "
               "builds has the lattice factor and another rounding, also for "
               "fluid-wall pairs (floating-bodies.md 4.3, 10 item 4)\n");
        printf("note: floating bodies: fluid pairs use m_j in the XSPH of j "
               "(neighbour visits) and T_j in the energy of i (self visits) "
               "(floating-bodies.md 3.3, 10 item 5)\n");
        printf("note: floating bodies: contact forces are scaled by the "
               "partner's mass, friction per unit mass then by the partner's "
               "mass (floating-bodies.md 4.4, 10 item 6)\n");
        printf("note: floating bodies: without friction contacts X_nF, Z_nF "
               "count gravity twice (floating-bodies.md 5 step 7, 10 item "
               "7)\n");
    }
    /* pairs of (nearly) coincident particles of one body: the duplicated
     * corners of square bodies */
    int dup = 0;
    float tol = 1.e-4f * s->ir->dx;
    for (int k = 1; k <= fi->num_FB; k++)
        for (int i = fi->nb_FB[k - 1] + 1; i <= fi->nb_FB[k]; i++)
            for (int j = i + 1; j <= fi->nb_FB[k]; j++)
                if (fabs(s->xp[i] - s->xp[j]) < tol &&
                    fabs(s->zp[i] - s->zp[j]) < tol)
                    dup = dup + 1;
    if (dup > 0)
        printf("note: floating bodies: %d duplicated corner particles of "
               "square bodies (floating-bodies.md 10 item 12)\n",
               dup);
    if (restart)
        printf("note: floating bodies: the restart takes the bodies from "
               "Floating_Bodies.RESTART, last written with the final EPART, "
               "and the particles from the last PART (floating-bodies.md 7, "
               "10 item 13a)\n");
}

int read_bodies_2d(struct sph_state *s)
{
    /* the non-conservative Riemann formulation with bodies: no reference
     * run exercises it (floating-bodies.md 3.4), refused; the conservative
     * one runs (Dalrymple boundaries are refused by check_riemann_2d) */
    if (s->ii->iRiemannSolver == 2)
        return msph_error_set(&s->err, MSPH_ESCOPE, "INDAT", 41,
                              "iRiemannSolver",
                              "the non-conservative Riemann solver with "
                              "floating bodies is not supported");
    /* KGC with bodies: no reference exercises it and the gradient of a
     * body particle's reactions is not specified
     * (riemann-and-corrections.md 3.3, 12), refused */
    if (s->ii->i_kernelcorrection == 2)
        return msph_error_set(&s->err, MSPH_ESCOPE, "INDAT", 40,
                              "i_kernelcorrection",
                              "the kernel-gradient correction with floating "
                              "bodies is not supported");
    struct sph_bodies_i *fi = s->fi;
    struct sph_bodies_r *fr = s->fr;
    struct sph_indat_i *ii = s->ii;
    msph_error *e = &s->err;
    /* a restart with a positive step counter (file-formats.md 4.6) */
    int restart = s->si->itime > 0;
    const char *fname =
        restart ? "Floating_Bodies.RESTART" : "Floating_Bodies.txt";
    char *text;
    long size;
    if (ld_load_file(fname, &text, &size, e) != MSPH_OK)
        return msph_error_set(e, MSPH_EIO, fname, 0, NULL,
                              restart ? "cannot open the file (written by "
                                        "the run that is restarted)"
                                      : "cannot open the file (written by "
                                        "SPHYSICSgen_2D)");
    ld_reader rd;
    ld_init(&rd, text, size, fname);
    int flag = 0, nbfm = 0;
    int st = ld_read_int(&rd, "floating-body flag", &flag, e);
    if (st == MSPH_OK)
        st = ld_read_int(&rd, "nbfm", &nbfm, e);
    if (st == MSPH_OK && flag != 1)
        st = msph_error_set(e, MSPH_EINPUT, fname, rd.ln[0] - 1,
                            "floating-body flag",
                            "%d: the bodies of a restart need flag 1 "
                            "(Floating_Bodies.txt has 1)",
                            flag);
    if (st == MSPH_OK && (nbfm < ii->nbf || nbfm >= ii->nb))
        st = msph_error_set(e, MSPH_EINPUT, fname, rd.ln[0], "nbfm",
                            "%d: must lie in nbf..nb-1 = %d..%d (INDAT lines "
                            "27, 28)",
                            nbfm, ii->nbf, ii->nb - 1);
    if (st == MSPH_OK) {
        ii->nbfm = nbfm;
        fi->nb_FB[0] = nbfm;
        fi->num_FB = 0;
        for (int i = 1; i <= ii->nb; i++)
            s->ibody[i] = 0;
    }
    while (st == MSPH_OK && !rest_blank(&rd)) {
        int k;
        if ((st = ld_read_int(&rd, "body number", &k, e)) != MSPH_OK)
            break;
        if (k > NFB_MAX || k != fi->num_FB + 1) {
            st = msph_error_set(e, MSPH_EINPUT, fname, rd.ln[0],
                                "body number",
                                k > NFB_MAX ? "%d: at most %d floating bodies"
                                            : "%d: the bodies must be "
                                              "numbered 1, 2, ... in file "
                                              "order (%d expected)",
                                k, k > NFB_MAX ? NFB_MAX : fi->num_FB + 1);
            if (k > NFB_MAX)
                st = e->status = MSPH_ELIMIT;
            break;
        }
        if ((st = read_block(s, &rd, k)) != MSPH_OK)
            break;
        fi->num_FB = k;
    }
    free(text);
    if (st != MSPH_OK)
        return st;
    if (fi->num_FB == 0)
        return msph_error_set(e, MSPH_EINPUT, fname, rd.lineno, NULL,
                              "flag 1 but no body block");
    fr->upar_max = s->cr->cs0 * 1.e-4f;
    fr->oupar_max = 1.0f / fr->upar_max;
    if (s->ii->IBC == 1 && s->ii->i_periodicOBs[0] == 1)
        return msph_error_set(&s->err, MSPH_ESCOPE, "INDAT", 6,
                              "i_periodicOBs(1)",
                              "x-periodic floating bodies with repulsive "
                              "boundaries are not supported (the wrapped "
                              "normals of floating-bodies.md 5 step 13 are "
                              "not described exactly)");
    body_notes(s, restart);
    return MSPH_OK;
}
