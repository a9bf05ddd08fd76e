/* poute_microsph_2d.c -- one line (I3, 6E16.8, I3) per particle: phase,
 * colour, |n|, n^x, n^z, curvature, |F| of the step's last force
 * evaluation, interface label (colour in [clabel_min, clabel_max]) (spec
 * microsph.md 5, layout in docs/microsph.md; twin of
 * legacy_f/poute_microsph_2D.f). */
#include "poute_microsph_2d.h"

#include <math.h>
#include <stdio.h>

#include "atomic_file.h"
#include "fortran_format.h"

int poute_microsph_2d(struct sph_state *s, int ikind)
{
    char name[40];
    if (ikind == 1)
        snprintf(name, sizeof name, "CPART_%04d", s->si->ngrab);
    else if (ikind == 2)
        snprintf(name, sizeof name, "CDETPART_%04d", s->si->ngrabdet);
    else
        snprintf(name, sizeof name, "CEPART");
    atomic_file f;
    if (atomic_open(&f, name, &s->err) != MSPH_OK)
        return s->err.status;
    const struct sph_msph_r *mr = s->mr;
    char line[3 + 6 * 16 + 3 + 2], fld[17];
    for (int i = 1; i <= s->ii->np; i++) {
        int label = i > s->ii->nb && s->colour[i] >= mr->clabel_min &&
                    s->colour[i] <= mr->clabel_max;
        float fmag =
            sqrtf(s->fst_x[i] * s->fst_x[i] + s->fst_z[i] * s->fst_z[i]);
        double v[6] = {s->colour[i], s->anorm[i], s->unx[i],
                       s->unz[i],    s->curv[i],  fmag};
        snprintf(line, sizeof line, "%3d", s->iphase[i]);
        for (int k = 0; k < 6; k++) {
            fort_e16_8(v[k], fld);
            snprintf(line + 3 + 16 * k, 17, "%s", fld);
        }
        snprintf(line + 3 + 96, 4, "%3d", label);
        fprintf(f.fp, "%s\n", line);
    }
    return atomic_close(&f, &s->err);
}
