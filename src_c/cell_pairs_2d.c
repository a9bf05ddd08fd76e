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
#include "cell_pairs_cell.h"
#include "cell_pairs_threads_2d.h"
#include "forces_gather_2d.h"
#include "self_2d.h"
#include "sph_pass.h"

void cell_pairs_2d(struct sph_state *s, int iwhat)
{
    /* msph --fast: the force pass in gather form where the run's options
     * allow it (forces_gather_2d.h); else the visits below */
    if (s->fast && iwhat == SPH_PASS_FORCES && forces_gather_supported(s) &&
        forces_gather_2d(s) == MSPH_OK)
        return;
    /* msph --threads N: the same visits, N threads (cell_pairs_threads_2d.h) */
    if (s->threads > 1 && cell_pairs_threads_2d(s, iwhat) == MSPH_OK)
        return;
    int ncx = s->gi->ncx, ncz = s->gi->ncz, nct = s->gi->nct;
    int fluid_only = sph_pass_fluid_only(iwhat);
    for (int kind_p1 = fluid_only ? 2 : 1; kind_p1 <= 2; kind_p1++) {
        int ini_kind_p2 = (kind_p1 == 1 || fluid_only) ? 2 : 1;
        for (int lz = 1; lz <= ncz; lz++)
            for (int lx = 1; lx <= ncx; lx++)
                if (*sph_nc(s, lx + (lz - 1) * ncx, kind_p1) > 0)
                    cell_pairs_cell(s, iwhat, lx, lz, kind_p1, ini_kind_p2);
        for (int j1 = 1; j1 <= nct; j1++)
            if (*sph_nc(s, j1, kind_p1) > 0)
                self_2d(s, iwhat, j1, kind_p1, ini_kind_p2);
        if (s->ii->i_periodicOBs[0] == 1)
            ac_periodic_2d(s, iwhat, kind_p1, ini_kind_p2);
    }
}
