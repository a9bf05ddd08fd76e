/* ini_divide_2d.c -- zero counts of kind ikind in cells 1..nct (spec
 * algorithm.md 5.1; twin of legacy_f/ini_divide_2D.f). */
#include "ini_divide_2d.h"

void ini_divide_2d(struct sph_state *s, int ikind)
{
    for (int c = 1; c <= s->gi->nct; c++)
        *sph_nc(s, c, ikind) = 0;
}
