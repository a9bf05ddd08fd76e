/* dump_state_2d.c -- index, x, z, u, w, rho, p and, for fluid particles
 * (and floating-body particles), the first-stage ax, az, drho/dt, in the
 * layout of the instrumented legacy solver's dumps
 * (../shared/sphysics-ref/V1_.../dumps: Fortran (i6, 1pe17.8e3) fields,
 * positions 1pe26.16e3 when double; twin of legacy_f/dump_state_2D.f). */
#include "dump_state_2d.h"

#include <stdio.h>
#include <string.h>

/* Fortran 1PE<w>.<d>E3: d.ddd...E+eee right-justified in w */
static void fmt_1pe(double v, int w, int d, char *out)
{
    char m[40], body[64];
    snprintf(m, sizeof m, "%.*E", d, v);
    char *e = strchr(m, 'E');
    int ex = 0;
    sscanf(e + 1, "%d", &ex);
    *e = '\0';
    snprintf(body, sizeof body, "%sE%c%03d", m, ex < 0 ? '-' : '+',
             ex < 0 ? -ex : ex);
    int n = (int)strlen(body);
    memset(out, ' ', (size_t)w);
    memcpy(out + (n < w ? w - n : 0), body, (size_t)(n < w ? n : w));
    out[w] = '\0';
}

int dump_state_2d(struct sph_state *s, int iwhich)
{
    const struct sph_dumps *du = s->du;
    int want = 0;
    for (int k = 0; k < du->ndump; k++)
        if (du->idump_steps[k] == s->si->itime)
            want = 1;
    if (!want)
        return MSPH_OK;
    const char *suffix[] = {"", "_prefilter", "_postfilter"};
    char name[64];
    snprintf(name, sizeof name, "dump_step%04d%s.txt", s->si->itime,
             suffix[iwhich]);
    FILE *fp = fopen(name, "w");
    if (fp == NULL)
        return msph_error_set(&s->err, MSPH_EIO, name, 0, NULL,
                              "cannot create the file");
    fprintf(fp, "# i x z u w rho p ax az drhodt\n");
    int wx = MSPH_XZ_KIND == 8 ? 26 : 17, dx = MSPH_XZ_KIND == 8 ? 16 : 8;
    char f[32];
    for (int i = 1; i <= s->ii->np; i++) {
        fprintf(fp, "%6d", i);
        double xz[2] = {s->xp[i], s->zp[i]};
        for (int k = 0; k < 2; k++) {
            fmt_1pe(xz[k], wx, dx, f);
            fputs(f, fp);
        }
        double v[7] = {s->up[i],      s->wp[i],      s->rhop[i],   s->p[i],
                       s->ax_dump[i], s->az_dump[i], s->ar_dump[i]};
        int rates = i > s->ii->nb || (s->fi->num_FB > 0 && i > s->ii->nbfm);
        int n = rates ? 7 : 4;
        for (int k = 0; k < n; k++) {
            fmt_1pe(v[k], 17, 8, f);
            fputs(f, fp);
        }
        fputc('\n', fp);
    }
    if (fclose(fp) != 0)
        return msph_error_set(&s->err, MSPH_EIO, name, 0, NULL, "write error");
    return MSPH_OK;
}
