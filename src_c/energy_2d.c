/* energy_2d.c -- time, then kinetic, potential (g = 9.81, from z = 0) and
 * thermal energy of the fluid, then of the boundary particles nstart..nb;
 * single-precision sums in index order, one 7E16.8 record (spec
 * algorithm.md 17.16, file-formats.md 3.4; twin of legacy_f/energy_2D.f). */
#include "energy_2d.h"

#include <stdio.h>

#include "fortran_format.h"

/* the three sums over particles i1..i2 */
static void energy_sums(const struct sph_state *s, int i1, int i2, float sum[3])
{
    const float gg = 9.81f;
    float ek = 0.0f, ep = 0.0f, et = 0.0f;
    for (int i = i1; i <= i2; i++) {
        ek = ek + 0.5f * s->pm[i] * (s->up[i] * s->up[i] + s->wp[i] * s->wp[i]);
        ep = (float)(ep + gg * s->pm[i] * s->zp[i]);
        et = et + s->TEp[i] * s->pm[i];
    }
    sum[0] = ek;
    sum[1] = ep;
    sum[2] = et;
}

int energy_2d(struct sph_state *s)
{
    float b[3], f[3];
    energy_sums(s, s->ci->nstart, s->ii->nb, b);
    energy_sums(s, s->ii->nb + 1, s->ii->np, f);
    double rec[7] = {s->sr->time, f[0], f[1], f[2], b[0], b[1], b[2]};
    FILE *fp = fopen("ENERGY", "a");
    if (fp == NULL)
        return msph_error_set(&s->err, MSPH_EIO, "ENERGY", 0, NULL,
                              "cannot append to the file");
    char field[17];
    for (int k = 0; k < 7; k++) {
        fort_e16_8(rec[k], field);
        fputs(field, fp);
    }
    fputc('\n', fp);
    if (fclose(fp) != 0)
        return msph_error_set(&s->err, MSPH_EIO, "ENERGY", 0, NULL,
                              "write error");
    return MSPH_OK;
}
