/* cell_pairs_2d.c -- pass A from boundary cells (partner fluid), pass B
 * from fluid cells (partners boundary, then fluid); in a pass the cells
 * row by row with the visits E, N, NW, NE, then every cell's self visit,
 * then the x-periodic wrap-around visits.  The filters and the Micro-SPH
 * colour, normal and curvature passes use fluid pairs only (17.14,
 * microsph.md 2), so for them pass A and the boundary partners, which add
 * nothing, are not visited (spec algorithm.md 5.2, 12; twin of
 * legacy_f/cell_pairs_2D.f). */
#include "cell_pairs_2d.h"

#include "ac_periodic_2d.h"
#include "celij_2d.h"
#include "self_2d.h"
#include "sph_pass.h"

void cell_pairs_2d(struct sph_state *s, int iwhat)
{
    int ncx = s->gi->ncx, ncz = s->gi->ncz, nct = s->gi->nct;
    int fluid_only = sph_pass_fluid_only(iwhat);
    for (int kind_p1 = fluid_only ? 2 : 1; kind_p1 <= 2; kind_p1++) {
        int ini_kind_p2 = (kind_p1 == 1 || fluid_only) ? 2 : 1;
        for (int lz = 1; lz <= ncz; lz++) {
            for (int lx = 1; lx <= ncx; lx++) {
                int j1 = lx + (lz - 1) * ncx;
                if (*sph_nc(s, j1, kind_p1) == 0)
                    continue;
                int lx2 = lx + 1;
                if (lx2 <= ncx)
                    celij_2d(s, iwhat, j1, j1 + 1, kind_p1, ini_kind_p2, lx2);
                if (lz < ncz) {
                    int j2 = j1 + ncx;
                    celij_2d(s, iwhat, j1, j2, kind_p1, ini_kind_p2, lx2);
                    if (lx > 1)
                        celij_2d(s, iwhat, j1, j2 - 1, kind_p1, ini_kind_p2,
                                 lx2);
                    if (lx2 <= ncx)
                        celij_2d(s, iwhat, j1, j2 + 1, kind_p1, ini_kind_p2,
                                 lx2);
                }
            }
        }
        for (int j1 = 1; j1 <= nct; j1++)
            if (*sph_nc(s, j1, kind_p1) > 0)
                self_2d(s, iwhat, j1, kind_p1, ini_kind_p2);
        if (s->ii->i_periodicOBs[0] == 1)
            ac_periodic_2d(s, iwhat, kind_p1, ini_kind_p2);
    }
}
