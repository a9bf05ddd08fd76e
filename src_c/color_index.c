/* color_index.c -- boundary particles phase 0; a fluid particle takes the
 * phase of the last region (inclusive rectangle or circle) containing it,
 * phase 1 outside every region; on a restart the phases of CPART_<ngrab>,
 * which must exist (the regions no longer describe moved particles);
 * a phase without fluid particles is refused (spec microsph.md 1; twin of
 * legacy_f/color_index.f). */
#include "color_index.h"

#include <stdio.h>
#include <stdlib.h>

#include "fortran_read.h"
#include "list_directed.h"

/* the phases of a restart's side file CPART_<ngrab> */
static int phases_from_file(struct sph_state *s)
{
    char name[40];
    snprintf(name, sizeof name, "CPART_%04d", s->si->ngrab);
    char *text;
    long size;
    msph_error ignore;
    if (ld_load_file(name, &text, &size, &ignore) != MSPH_OK)
        return msph_error_set(
            &s->err, MSPH_EINPUT, name, 0, "phases",
            "cannot open the file, needed to restart a Micro-SPH run");
    long pos = 0;
    for (int i = 1; i <= s->ii->np; i++) {
        long v;
        if (pos >= size || fort_read_int(text + pos, 3, &v) != 0 || v < 0 ||
            v > s->mi->nphase) {
            free(text);
            return msph_error_set(&s->err, MSPH_EINPUT, name, i, "phase",
                                  "missing or out of range");
        }
        s->iphase[i] = (int)v;
        while (pos < size && text[pos] != '\n')
            pos++;
        pos++;
    }
    free(text);
    return MSPH_OK;
}

int color_index(struct sph_state *s)
{
    const struct sph_msph_i *mi = s->mi;
    const struct sph_msph_r *mr = s->mr;
    int nb = s->ii->nb, np = s->ii->np;
    for (int i = 1; i <= nb; i++)
        s->iphase[i] = 0;
    if (s->si->itime > 0)
        return phases_from_file(s);
    for (int i = nb + 1; i <= np; i++) {
        int ip = 1;
        for (int k = 0; k < mi->nregion; k++) {
            const float *v = mr->region_val[k];
            if (mi->iregion_kind[k] == 1) {
                if (s->xp[i] >= v[0] && s->xp[i] <= v[1] && s->zp[i] >= v[2] &&
                    s->zp[i] <= v[3])
                    ip = mi->iregion_phase[k];
            } else {
                xz_t dxr = s->xp[i] - v[0], dzr = s->zp[i] - v[1];
                if (dxr * dxr + dzr * dzr <= v[2] * v[2])
                    ip = mi->iregion_phase[k];
            }
        }
        s->iphase[i] = ip;
    }
    int count[NPHASE_MAX] = {0};
    for (int i = nb + 1; i <= np; i++)
        count[s->iphase[i] - 1]++;
    for (int k = 0; k < mi->nphase; k++) {
        if (count[k] > 0)
            continue;
        int line = 0;
        for (int r = 0; r < mi->nregion && line == 0; r++)
            if (mi->iregion_phase[r] == k + 1)
                line = mi->iregion_line[r];
        char item[32];
        snprintf(item, sizeof item, "phase %d", k + 1);
        return msph_error_set(&s->err, MSPH_EINPUT, "MICROSPH", line, item,
                              "no fluid particle is in this phase (regions)");
    }
    return MSPH_OK;
}
