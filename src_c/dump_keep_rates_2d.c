/* dump_keep_rates_2d.c -- ax, az, drho/dt of the fluid particles after
 * the first force evaluation of a step (twin of
 * legacy_f/dump_keep_rates_2D.f). */
#include "dump_keep_rates_2d.h"

void dump_keep_rates_2d(struct sph_state *s)
{
    for (int i = s->ii->nb + 1; i <= s->ii->np; i++) {
        s->ax_dump[i] = s->ax[i];
        s->az_dump[i] = s->az[i];
        s->ar_dump[i] = s->ar[i];
    }
}
