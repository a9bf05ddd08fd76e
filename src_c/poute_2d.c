/* poute_2d.c -- snapshot files in the legacy layouts: np lines 7E16.8 of
 * x, z, u, w, rho, p, m; one list-directed DT line (time, dt1, dt2,
 * dtnew); Floating_Bodies.RESTART (the flag, nbfm and the bodies'
 * current state, list-directed; "0 / 0" without bodies); VORT = one E16.8 per
 * particle, 0 for boundary particles, with DETPART and EPART the legacy's
 * stray copies (riemann-and-corrections.md 10) (spec
 * file-formats.md 3.1-3.3, 3.6; twin of legacy_f/poute_2D.f).  File names are
 * I4.4-numbered like the legacy's; snapshot 10000 stops the run (the legacy
 * wrote PART_**** over and over).  Whole files appear at
 * once (atomic_file); the DT line is appended in one write. */
#include "poute_2d.h"

#include <stdio.h>
#include <stdlib.h>

#include "atomic_file.h"
#include "fortran_format.h"
#include "poute_microsph_2d.h"

static int io_error(struct sph_state *s, const char *name, const char *what)
{
    return msph_error_set(&s->err, MSPH_EIO, name, 0, NULL, "%s", what);
}

/* "PREFIX" + the counter in I4.4 */
static void numbered(char *out, int outsz, const char *prefix, int n)
{
    if (n >= 0 && n <= 9999)
        snprintf(out, (size_t)outsz, "%s%04d", prefix, n);
    else
        snprintf(out, (size_t)outsz, "%s****", prefix);
}

/* the particle lines go out in blocks of this many, one fwrite each */
#define LINES_PER_WRITE 256

static int write_particles(struct sph_state *s, const char *name)
{
    atomic_file f;
    if (atomic_open(&f, name, &s->err) != MSPH_OK)
        return s->err.status;
    char buf[LINES_PER_WRITE * (7 * 16 + 1)];
    size_t len = 0;
    /* the 7th column: the integrated mass M of the conservative Riemann
     * formulation (riemann-and-corrections.md 7.9; the legacy's
     * poute_Conservative_2D), else the mass */
    const float *mass = s->ii->iRiemannSolver == 1 ? s->rhoVol : s->pm;
    for (int i = 1; i <= s->ii->np; i++) {
        double v[7] = {s->xp[i],   s->zp[i], s->up[i], s->wp[i],
                       s->rhop[i], s->p[i],  mass[i]};
        len += (size_t)fort_e16_8_record(v, 7, buf + len);
        if (len + 7 * 16 + 1 > sizeof buf || i == s->ii->np) {
            fwrite(buf, 1, len, f.fp);
            len = 0;
        }
    }
    return atomic_close(&f, &s->err);
}

/* the np vorticity lines */
static void vorticity_lines(const struct sph_state *s, FILE *fp)
{
    char buf[LINES_PER_WRITE * (16 + 1)];
    size_t len = 0;
    for (int i = 1; i <= s->ii->np; i++) {
        float w = i <= s->ii->nb ? 0.0f : s->vort_a[i] - s->vort_b[i];
        double d = w;
        len += (size_t)fort_e16_8_record(&d, 1, buf + len);
        if (len + 16 + 1 > sizeof buf || i == s->ii->np) {
            fwrite(buf, 1, len, fp);
            len = 0;
        }
    }
}

static int write_vorticity(struct sph_state *s, const char *name)
{
    atomic_file f;
    if (atomic_open(&f, name, &s->err) != MSPH_OK)
        return s->err.status;
    vorticity_lines(s, f.fp);
    return atomic_close(&f, &s->err);
}

/* a DETPART's vorticity, appended to MovingBodyHistory.out as the legacy
 * writes it (riemann-and-corrections.md 10) */
static int append_vorticity(struct sph_state *s, const char *name)
{
    FILE *fp = fopen(name, "a");
    if (fp == NULL)
        return io_error(s, name, "cannot append to the file");
    vorticity_lines(s, fp);
    if (fclose(fp) != 0)
        return io_error(s, name, "write error");
    return MSPH_OK;
}

/* one list-directed record of n REAL*4 values */
static void list_reals(FILE *fp, int n, const float *v)
{
    char f[18];
    for (int k = 0; k < n; k++) {
        fort_list_real4(v[k], f);
        fputs(f, fp);
    }
    fputc('\n', fp);
}

/* one list-directed record of an XZ-kind pair */
static void list_xz(FILE *fp, xz_t a, xz_t b)
{
    char f[2][27];
    if (sizeof(xz_t) == 8) {
        fort_list_real8(a, f[0]);
        fort_list_real8(b, f[1]);
    } else {
        fort_list_real4((float)a, f[0]);
        fort_list_real4((float)b, f[1]);
    }
    fprintf(fp, "%s%s\n", f[0], f[1]);
}

/* Floating_Bodies.RESTART: the flag, nbfm and the bodies with their
 * current centre and velocities (file-formats.md 3.6) */
static int write_bodies(struct sph_state *s)
{
    const struct sph_bodies_i *fi = s->fi;
    const struct sph_bodies_r *fr = s->fr;
    atomic_file fb;
    if (atomic_open(&fb, "Floating_Bodies.RESTART", &s->err) != MSPH_OK)
        return s->err.status;
    FILE *fp = fb.fp;
    char iv[13];
    fort_list_int(fi->num_FB > 0 ? fi->iopt_FloatingBodies : 0, iv);
    fprintf(fp, "%s\n", iv);
    fort_list_int(s->ii->nbfm, iv);
    fprintf(fp, "%s\n", iv);
    for (int k = 1; k <= fi->num_FB; k++) {
        fort_list_int(k, iv);
        fprintf(fp, "%s\n", iv);
        list_reals(fp, 1, &fr->FB_M[k]);
        list_reals(fp, 1, &fr->FB_I[k]);
        list_reals(fp, 2, (const float[]){fr->FB_Xdim[k], fr->FB_Zdim[k]});
        list_reals(fp, 1, &fr->FB_rho[k]);
        list_reals(fp, 1, &fr->FB_sw[k]);
        list_reals(fp, 1, &fr->FB_mu[k]);
        list_xz(fp, s->FB_Xc[k], s->FB_Zc[k]);
        list_reals(fp, 3,
                   (const float[]){fr->FB_U[k], fr->FB_W[k], fr->FB_Omega[k]});
        fort_list_int(fi->nb_FB[k], iv);
        fprintf(fp, "%s\n", iv);
    }
    return atomic_close(&fb, &s->err);
}

int poute_2d(struct sph_state *s, int ikind)
{
    char name[40];
    /* the 4-digit names are used up: stop before a PART_**** (issue 17) */
    int n = ikind == 1 ? s->si->ngrab : ikind == 2 ? s->si->ngrabdet : 0;
    if (n > SPH_SNAPSHOTS_MAX)
        return msph_error_set(&s->err, MSPH_ELIMIT, NULL, 0,
                              ikind == 1 ? "PART" : "DETPART",
                              "snapshot %d at step %d, time %g s: the "
                              "4-digit names stop at %d; the run stops "
                              "(the earlier snapshots are kept; raise the "
                              "output interval, INDAT line %d)",
                              n, s->si->itime, (double)s->sr->time,
                              SPH_SNAPSHOTS_MAX, ikind == 1 ? 32 : 34);
    if (ikind == 1)
        numbered(name, sizeof name, "PART_", s->si->ngrab);
    else if (ikind == 2)
        numbered(name, sizeof name, "DETPART_", s->si->ngrabdet);
    else
        snprintf(name, sizeof name, "EPART");
    int st = write_particles(s, name);
    if (st != MSPH_OK)
        return st;

    FILE *fp = fopen("DT", "a");
    if (fp == NULL)
        return io_error(s, "DT", "cannot append to the file");
    char f[4][18];
    fort_list_real4(s->sr->time, f[0]);
    fort_list_real4(s->sr->dt1, f[1]);
    fort_list_real4(s->sr->dt2, f[2]);
    fort_list_real4(s->sr->dtnew, f[3]);
    fprintf(fp, "%s%s%s%s\n", f[0], f[1], f[2], f[3]);
    if (fclose(fp) != 0)
        return io_error(s, "DT", "write error");

    /* the vorticity: VORT_<ngrab> with PART; the legacy's stray copies
     * with DETPART (MovingBodyHistory.out) and EPART (fort.34)
     * (riemann-and-corrections.md 10, 11 item 12) */
    if (s->ii->i_vort == 1) {
        char vname[40];
        numbered(vname, sizeof vname, "VORT_", s->si->ngrab);
        if (ikind == 1)
            st = write_vorticity(s, vname);
        else if (ikind == 2)
            st = append_vorticity(s, "MovingBodyHistory.out");
        else
            st = write_vorticity(s, "fort.34");
        if (st != MSPH_OK)
            return st;
    }

    if (s->mi->i_microsph == 1 && (st = poute_microsph_2d(s, ikind)) != MSPH_OK)
        return st;

    return write_bodies(s);
}
