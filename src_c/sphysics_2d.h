/* sphysics_2d.h -- the solver: start-up and main time loop (twin of
 * legacy_f/SPHYSICS_2D.f; spec algorithm.md 14, file-formats.md 3-4). */
#ifndef MSPH_SPHYSICS_2D_H
#define MSPH_SPHYSICS_2D_H

#include "sph_state.h"

/* called after every step with the state (progress display), may be NULL */
typedef void (*sph_progress_fn)(const struct sph_state *s, void *data);

/* runs the solver in the current folder: reads INDAT, IPART (or the
 * restart files), writes PART_*, EPART, DT, ENERGY, RESTART, ...  Returns
 * MSPH_OK or an error status with s->err filled; outputs already written
 * stay intact. */
int sphysics_2d(struct sph_state *s);

/* what a program adds to the run (msph_solve.c); every member may be NULL */
struct sph_run_hooks {
    sph_progress_fn progress; /* after every step */
    /* after getdata_2D, in place of the start-up (ENERGY, cell lists, DT,
     * MovingBodyHistory.out): restores a saved state (msph --resume) */
    int (*resume)(struct sph_state *s, void *data);
    /* at the end of every step that wrote a PART file, after its ENERGY
     * and DETPART records (msph --checkpoint) */
    int (*snapshot)(struct sph_state *s, void *data);
    void *data; /* passed to each of them */
};

/* the same with the hooks (NULL: none) */
int sphysics_2d_run(struct sph_state *s, const struct sph_run_hooks *hooks);

#endif /* MSPH_SPHYSICS_2D_H */
