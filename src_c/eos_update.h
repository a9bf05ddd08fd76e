/* eos_update.h -- pressure and sound speed of particle i from its
 * density (the EoS call after each density update of the step routines). */
#ifndef MSPH_EOS_UPDATE_H
#define MSPH_EOS_UPDATE_H

#include "eos_tait_2d.h"

static inline void eos_update(struct sph_state *s, int i)
{
    eos_tait_2d(s, s->rhop[i], &s->p[i], &s->cs[i]);
}

#endif /* MSPH_EOS_UPDATE_H */
