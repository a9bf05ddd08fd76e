/* dump_keep_rates_2d.c -- ax, az, drho/dt of the fluid particles (and,
 * with floating bodies, of the body particles) after the first force
 * evaluation of a step (twin of legacy_f/dump_keep_rates_2D.f). */
#include "dump_keep_rates_2d.h"

void dump_keep_rates_2d(struct sph_state *s)
{
    /* with floating bodies also the body particles' pair sums, as in the
     * reference dumps of W5 and W6 */
    int i1 = s->fi->num_FB > 0 ? s->ii->nbfm + 1 : s->ii->nb + 1;
    for (int i = i1; i <= s->ii->np; i++) {
        s->ax_dump[i] = s->ax[i];
        s->az_dump[i] = s->az[i];
        s->ar_dump[i] = s->ar[i];
    }
}
