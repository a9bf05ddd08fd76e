/* write_side_files.c -- the small files of the generator
 * (legacy_f/gen/write_side_files.f; spec file-formats.md 2.4-2.9):
 * matlabin, gate, obstacle, wavemaker (and fort.66 for the wavemakers
 * after the first; moving-boundaries.md 8.2-8.4), Floating_Bodies.txt,
 * Tsunami_Landslide.txt (list-directed; the bodies' blocks, the wedge's
 * tan(beta), Benchmark_4_initialPositions.dat through
 * write_wedge_positions_2d), and RESTART for start option 2
 * ('(I8,E16.8,I8,E16.8)': 0, 0.0, 0, dt). */
#include <stdio.h>

#include "fortran_format.h"
#include "gen_write.h"

static void put_list_real8(FILE *f, double v)
{
    char s[27];
    fort_list_real8(v, s);
    fputs(s, f);
    fputc('\n', f);
}

/* one wavemaker block (file-formats.md 2.5) */
static void put_wavemaker(FILE *f, const struct gen_wm *w)
{
    char pad[41], name[64];
    put_list_int(f, w->type);
    put_list_int(f, w->i1);
    put_list_int(f, w->i2);
    put_list_real4(f, w->xc);
    put_list_real4(f, w->stroke / 2.f);
    put_list_real4(f, w->swl);
    put_list_real4(f, w->flap);
    put_list_real4(f, w->stroke);
    put_list_real4(f, w->twm);
    snprintf(pad, sizeof pad, "%-40s", w->name);
    fort_list_char(pad, name, sizeof name);
    fprintf(f, "%s\n", name);
    put_list_int(f, w->nfreq);
    for (int j = 0; j < w->nfreq; j++) {
        put_list_real4(f, w->type == 1 ? w->A[j] : 0.f);
        put_list_real4(f, w->T[j]);
        put_list_real4(f, w->ph[j]);
        put_list_real4(f, w->tw[j]);
    }
}

int write_side_files(struct gen_state *g)
{
    FILE *f;
    int k;

    GEN_TRY(open_out(g, "matlabin", &f));
    put_list_int(f, g->np);
    put_list_real4(f, g->vlx);
    put_list_real4(f, g->vly);
    put_list_real4(f, g->vlz);
    put_list_real4(f, g->out);
    put_list_int(f, g->nb);
    put_list_int(f, g->nbf);
    GEN_TRY(close_out(g, "matlabin", f));

    if (g->i_restartRun == 2) {
        char i8[9], e16[17];
        GEN_TRY(open_out(g, "RESTART", &f));
        fort_i8(0, i8);
        fputs(i8, f);
        fort_e16_8(0.0f, e16);
        fputs(e16, f);
        fputs(i8, f);
        fort_e16_8(g->dt, e16);
        fputs(e16, f);
        fputc('\n', f);
        GEN_TRY(close_out(g, "RESTART", f));
    }

    GEN_TRY(open_out(g, "gate", &f));
    put_list_int(f, g->iopt_gate);
    for (k = 0; k < g->ngate; k++) {
        const struct gen_gate *q = &g->gates[k];
        char a[18], b[18];
        put_list_int(f, q->i1);
        put_list_int(f, q->i2);
        fort_list_real4(q->vx, a);
        fort_list_real4(q->vz, b);
        fprintf(f, "%s%s\n", a, b);
        put_list_real4(f, q->tgate);
    }
    GEN_TRY(close_out(g, "gate", f));

    GEN_TRY(open_out(g, "obstacle", &f));
    put_list_int(f, g->iopt_obst);
    for (k = 0; k < g->nobst; k++) {
        const struct gen_obst *o = &g->obsts[k];
        put_list_int(f, 1);
        put_list_real8(f, o->x1);
        put_list_real8(f, o->x2);
        put_list_real4(f, 0.f);
        put_list_real4(f, 0.f);
        put_list_real4(f, o->zinf);
        put_list_real8(f, o->z2);
        put_list_real4(f, o->s);
    }
    GEN_TRY(close_out(g, "obstacle", f));

    /* the first wavemaker's block follows the flag; the legacy closes the
     * file after it, so the further blocks go to fort.66 (8.3) */
    GEN_TRY(open_out(g, "wavemaker", &f));
    put_list_int(f, g->iopt_wavemaker);
    if (g->nwm > 0)
        put_wavemaker(f, &g->wms[0]);
    GEN_TRY(close_out(g, "wavemaker", f));
    if (g->nwm > 1) {
        GEN_TRY(open_out(g, "fort.66", &f));
        for (k = 1; k < g->nwm; k++)
            put_wavemaker(f, &g->wms[k]);
        GEN_TRY(close_out(g, "fort.66", f));
    }

    /* the bodies' blocks (file-formats.md 2.7; Omega as in the deck) */
    GEN_TRY(open_out(g, "Floating_Bodies.txt", &f));
    put_list_int(f, g->iopt_FB);
    put_list_int(f, g->nbfm);
    for (k = 0; k < g->nbody; k++) {
        const struct gen_body *b = &g->bodies[k];
        char a[18], c[18], d[18];
        put_list_int(f, k + 1);
        put_list_real4(f, b->M);
        put_list_real4(f, b->I);
        fort_list_real4(b->xdim, a);
        fort_list_real4(b->zdim, c);
        fprintf(f, "%s%s\n", a, c);
        put_list_real4(f, b->rho);
        put_list_real4(f, b->sw);
        put_list_real4(f, b->fric);
        fort_list_real4(b->xc, a);
        fort_list_real4(b->zc, c);
        fprintf(f, "%s%s\n", a, c);
        fort_list_real4(b->u, a);
        fort_list_real4(b->w, c);
        fort_list_real4(b->om, d);
        fprintf(f, "%s%s%s\n", a, c, d);
        put_list_int(f, b->ilast);
    }
    GEN_TRY(close_out(g, "Floating_Bodies.txt", f));

    /* the wedge flag and tan(beta) (file-formats.md 2.6) */
    GEN_TRY(open_out(g, "Tsunami_Landslide.txt", &f));
    put_list_int(f, g->iopt_RaichlenWedge);
    if (g->iopt_RaichlenWedge == 1)
        put_list_real4(f, g->tan_wedge);
    GEN_TRY(close_out(g, "Tsunami_Landslide.txt", f));
    if (g->iw2 >= g->iw1)
        GEN_TRY(write_wedge_positions_2d(g));
    return MSPH_OK;
}
