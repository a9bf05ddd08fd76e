/* write_side_files.c -- the small files of the generator
 * (legacy_f/gen/write_side_files.f; spec file-formats.md 2.4-2.9):
 * matlabin, gate, obstacle, wavemaker, Floating_Bodies.txt,
 * Tsunami_Landslide.txt (list-directed), and RESTART for start option 2
 * ('(I8,E16.8,I8,E16.8)': 0, 0.0, 0, dt). */
#include <stdio.h>

#include "fortran_format.h"
#include "gen_write.h"

int write_side_files(struct gen_state *g)
{
    FILE *f;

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
    GEN_TRY(close_out(g, "gate", f));

    GEN_TRY(open_out(g, "obstacle", &f));
    put_list_int(f, g->iopt_obst);
    GEN_TRY(close_out(g, "obstacle", f));

    GEN_TRY(open_out(g, "wavemaker", &f));
    put_list_int(f, g->iopt_wavemaker);
    GEN_TRY(close_out(g, "wavemaker", f));

    GEN_TRY(open_out(g, "Floating_Bodies.txt", &f));
    put_list_int(f, g->iopt_FB);
    put_list_int(f, g->nbfm);
    GEN_TRY(close_out(g, "Floating_Bodies.txt", f));

    GEN_TRY(open_out(g, "Tsunami_Landslide.txt", &f));
    put_list_int(f, g->iopt_RaichlenWedge);
    return close_out(g, "Tsunami_Landslide.txt", f);
}
