/* msph_solve.h -- `msph solve`: the C solver run in a folder, the
 * counterpart of SPHYSICS_2D.  The solver modules exist once per XZ kind
 * (Makefile): msph_solve is the single-precision build, msph_solve_xz8
 * the double-precision one; msph.c chooses from precision_kind.2D.  The
 * fast mode is a third and fourth copy (suffixes _fast4, _fast8), its hot
 * modules compiled with FAST_CFLAGS (Makefile FAST_NAMES). */
#ifndef MSPH_MSPH_SOLVE_H
#define MSPH_MSPH_SOLVE_H

#include "msph_error.h"

/* the most threads a run may ask for (cell_pairs_threads_2d.h) */
enum { SOLVE_THREADS_MAX = 256 };

struct msph_solve_options {
    int progress; /* 1: one progress line on stderr */
    int summary;  /* 1: one summary line on stdout at the end */
    int threads;  /* threads of the pair visits (0, 1: serial) */
    int fast;     /* 1: the fast mode (msph_solve_fast4, msph_solve_fast8) */
    int checkpoint; /* 1: CHECKPOINT.h5 with each PART file (msph_checkpoint.h) */
    int resume;     /* 1: continue from CHECKPOINT.h5 (and keep writing it) */
};

/* runs the solver in the current folder; MSPH_OK or an error with *e */
int msph_solve(const struct msph_solve_options *opt, msph_error *e);
int msph_solve_xz8(const struct msph_solve_options *opt, msph_error *e);
/* the fast builds of the two kinds (Makefile "fast mode"): the same
 * modules compiled with FMA contraction and vector code */
int msph_solve_fast4(const struct msph_solve_options *opt, msph_error *e);
int msph_solve_fast8(const struct msph_solve_options *opt, msph_error *e);

#endif /* MSPH_MSPH_SOLVE_H */
