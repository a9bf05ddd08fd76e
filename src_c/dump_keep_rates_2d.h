/* dump_keep_rates_2d.h -- debugging aid: keeps the first-stage rates for
 * dump_state_2d (twin of legacy_f/dump_keep_rates_2D.f). */
#ifndef MSPH_DUMP_KEEP_RATES_2D_H
#define MSPH_DUMP_KEEP_RATES_2D_H

#include "sph_state.h"

void dump_keep_rates_2d(struct sph_state *s);

#endif /* MSPH_DUMP_KEEP_RATES_2D_H */
