/* read_wedge_2d.c -- Tsunami_Landslide.txt line 2 (tan of the slope) and
 * the wedge motion table Benchmark_4_run30.txt of the run folder: line 1
 * the number of samples n, then n lines "t d" with d in centimetres,
 * stored as d*0.01 (spec floating-bodies.md 9, file-formats.md 2.6; twin
 * of legacy_f/read_wedge_2D.f).  The legacy's open creates the motion file
 * when it is missing and then stops at end of file; here the run is
 * refused naming the file and nothing is created. */
#include "read_wedge_2d.h"

#include <stdio.h>
#include <stdlib.h>

#include "list_directed.h"

#define WEDGE_FILE "Benchmark_4_run30.txt"

int read_wedge_2d(struct sph_state *s)
{
    msph_error *e = &s->err;
    struct sph_bodies_i *fi = s->fi;
    struct sph_bodies_r *fr = s->fr;
    char *text;
    long size;
    ld_reader rd;
    int st, flag;
    if (ld_load_file("Tsunami_Landslide.txt", &text, &size, e) != MSPH_OK)
        return msph_error_set(e, MSPH_EIO, "Tsunami_Landslide.txt", 0, NULL,
                              "cannot open the file (written by "
                              "SPHYSICSgen_2D)");
    ld_init(&rd, text, size, "Tsunami_Landslide.txt");
    st = ld_read_int(&rd, "wedge flag", &flag, e);
    if (st == MSPH_OK)
        st = ld_read_real4(&rd, "tan(slope)", &fr->tan_slope, e);
    free(text);
    if (st != MSPH_OK)
        return st;

    if (ld_load_file(WEDGE_FILE, &text, &size, e) != MSPH_OK)
        return msph_error_set(e, MSPH_EIO, WEDGE_FILE, 0, NULL,
                              "cannot open the wedge motion table, which "
                              "the sliding wedge (Tsunami_Landslide.txt line "
                              "1 = 1) needs in the run folder under this "
                              "name (floating-bodies.md 9)");
    ld_init(&rd, text, size, WEDGE_FILE);
    int n = 0;
    st = ld_read_int(&rd, "number of samples", &n, e);
    if (st == MSPH_OK && (n < 1 || n > NWEDGE_MAX))
        st = msph_error_set(e, MSPH_ELIMIT, WEDGE_FILE, rd.ln[0],
                            "number of samples", "%d: must lie in 1..%d", n,
                            NWEDGE_MAX);
    for (int k = 1; st == MSPH_OK && k <= n; k++) {
        if ((st = ld_read(&rd, "RR", "t d", e)) != MSPH_OK)
            break;
        fr->t_wedge[k] = rd.vr[0];
        fr->d_wedge[k] = rd.vr[1] * 0.01f;
    }
    free(text);
    if (st != MSPH_OK)
        return st;
    fi->n_wedge = n;
    printf("note: sliding wedge: it keeps its last velocities after the "
           "motion table ends, and needs Benchmark_4_run30.txt in the run "
           "folder (floating-bodies.md 9, 10 item 9)\n");
    return MSPH_OK;
}
