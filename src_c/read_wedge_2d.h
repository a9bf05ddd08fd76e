/* read_wedge_2d.h -- the sliding wedge's slope and motion table (twin of
 * legacy_f/read_wedge_2D.f; spec floating-bodies.md 9, file-formats.md
 * 2.6). */
#ifndef MSPH_READ_WEDGE_2D_H
#define MSPH_READ_WEDGE_2D_H

#include "sph_state.h"

/* tan_slope from Tsunami_Landslide.txt line 2, n_wedge, t_wedge, d_wedge
 * from Benchmark_4_run30.txt (a missing file, more than nwedge_max
 * samples or a short table are refused); status */
int read_wedge_2d(struct sph_state *s);

#endif /* MSPH_READ_WEDGE_2D_H */
