/* getdata_dumps_2d.h -- debugging aid: the steps listed in the
 * environment variable MSPH_DUMP_STEPS (twin of
 * legacy_f/getdata_dumps_2D.f). */
#ifndef MSPH_GETDATA_DUMPS_2D_H
#define MSPH_GETDATA_DUMPS_2D_H

#include "sph_state.h"

void getdata_dumps_2d(struct sph_state *s);

#endif /* MSPH_GETDATA_DUMPS_2D_H */
