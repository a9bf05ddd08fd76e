/* dump_state_2d.h -- debugging aid: the particle state after a step
 * listed in MSPH_DUMP_STEPS (twin of legacy_f/dump_state_2D.f). */
#ifndef MSPH_DUMP_STATE_2D_H
#define MSPH_DUMP_STATE_2D_H

#include "sph_state.h"

/* iwhich: 0 dump_stepNNNN.txt, 1 _prefilter, 2 _postfilter */
int dump_state_2d(struct sph_state *s, int iwhich);

#endif /* MSPH_DUMP_STATE_2D_H */
