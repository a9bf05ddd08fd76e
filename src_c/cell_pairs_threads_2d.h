/* cell_pairs_threads_2d.h -- cell_pairs_2d's visits shared among
 * s->threads threads, with every particle's sums taken in the serial
 * order, so that the bits are those of the serial visit (docs/
 * performance.md "Threads").  msph only: not a legacy routine. */
#ifndef MSPH_CELL_PAIRS_THREADS_2D_H
#define MSPH_CELL_PAIRS_THREADS_2D_H

#include "sph_state.h"


/* the visits of pass iwhat (cell_pairs_2d.h) with s->threads threads;
 * MSPH_ENOMEM, and nothing visited, when the scratch of the threads
 * cannot be allocated (the caller then visits serially) */
int cell_pairs_threads_2d(struct sph_state *s, int iwhat);

#endif /* MSPH_CELL_PAIRS_THREADS_2D_H */
