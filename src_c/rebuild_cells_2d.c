/* rebuild_cells_2d.c -- moving boundary particles re-appended to the kept
 * fixed lists, fluid lists rebuilt from the particles in the domain (spec
 * algorithm.md 5.1; twin of legacy_f/rebuild_cells_2D.f). */
#include "rebuild_cells_2d.h"

#include "divide_2d.h"
#include "ini_divide_2d.h"
#include "keep_list_2d.h"

int rebuild_cells_2d(struct sph_state *s)
{
    const struct sph_indat_i *ii = s->ii;
    int st;
    if (ii->nb > ii->nbf) {
        keep_list_2d(s, 2);
        if ((st = divide_2d(s, ii->nbf + 1, ii->nb, 1)) != MSPH_OK)
            return st;
    }
    ini_divide_2d(s, 2);
    return divide_2d(s, ii->nb + 1, ii->np, 2);
}
