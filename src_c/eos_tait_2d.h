/* eos_tait_2d.h -- Tait equation of state: pressure and sound speed from
 * the density (twin of legacy_f/EoS_Tait_2D.f; spec algorithm.md 4, 17.3). */
#ifndef MSPH_EOS_TAIT_2D_H
#define MSPH_EOS_TAIT_2D_H

#include "sph_state.h"

void eos_tait_2d(const struct sph_state *s, float rho, float *pres,
                 float *cson);

#endif /* MSPH_EOS_TAIT_2D_H */
