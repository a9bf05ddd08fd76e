/* keep_list_2d.c -- the kept boundary counts (spec algorithm.md 5.1; twin
 * of legacy_f/keep_list_2D.f). */
#include "keep_list_2d.h"

void keep_list_2d(struct sph_state *s, int iop)
{
    if (iop == 1) {
        for (int c = 1; c <= s->gi->nct; c++)
            s->nc_keep[c] = *sph_nc(s, c, 1);
    } else {
        for (int c = 1; c <= s->gi->nct_ini; c++)
            *sph_nc(s, c, 1) = s->nc_keep[c];
    }
}
