/* write_wedge_positions_2d.c -- Benchmark_4_initialPositions.dat (the
 * twin of legacy_f/gen/write_wedge_positions_2D.f; spec file-formats.md
 * 2.9, particle-generation.md 4 "Sliding wedge"): one record per wedge
 * particle iw1..iw2 (companions included), x and z (double) in 2E18.10.
 * Written only when the deck has the wedge. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gen_write.h"

/* gfortran's E18.10 of a finite double: "  0.1755000000E+01" */
static void e18_10(double v, char out[19])
{
    char m[40], dig[16], body[40];
    int k = 0, e;
    if (v == 0) {
        snprintf(body, sizeof body, "%s0.0000000000E+00",
                 signbit(v) ? "-" : "");
    } else {
        snprintf(m, sizeof m, "%.9e", fabs(v));
        char *p = m;
        for (; *p != 'e'; p++)
            if (*p != '.')
                dig[k++] = *p;
        dig[k] = '\0';
        e = atoi(p + 1) + 1;
        if (abs(e) <= 99)
            snprintf(body, sizeof body, "%s0.%sE%c%02d", v < 0 ? "-" : "",
                     dig, e < 0 ? '-' : '+', abs(e));
        else
            snprintf(body, sizeof body, "%s0.%s%c%03d", v < 0 ? "-" : "",
                     dig, e < 0 ? '-' : '+', abs(e));
    }
    size_t n = strlen(body);
    memset(out, ' ', 18);
    memcpy(out + 18 - n, body, n);
    out[18] = '\0';
}

int write_wedge_positions_2d(struct gen_state *g)
{
    FILE *f;
    char a[19], b[19];
    GEN_TRY(open_out(g, "Benchmark_4_initialPositions.dat", &f));
    for (int i = g->iw1; i <= g->iw2; i++) {
        e18_10(g->xp[i], a);
        e18_10(g->zp[i], b);
        fprintf(f, "%s%s\n", a, b);
    }
    return close_out(g, "Benchmark_4_initialPositions.dat", f);
}
