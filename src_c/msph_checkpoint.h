/* msph_checkpoint.h -- the exact checkpoint of msph (issue 17; not a
 * legacy routine, no twin in legacy_f): the whole solver state of
 * sph_fields.h in binary (HDF5), written with each PART snapshot by
 * `msph solve --checkpoint` and read by `msph solve --resume`, which then
 * continues byte-identically to the uninterrupted run.  File layout and
 * guarantees: docs/checkpoint.md.  Kind-dependent (MSPH_XZ_KIND). */
#ifndef MSPH_MSPH_CHECKPOINT_H
#define MSPH_MSPH_CHECKPOINT_H

#include "sph_state.h"

/* the file, in the run folder */
#define MSPH_CHECKPOINT_FILE "CHECKPOINT.h5"
/* the format version written and the one read */
enum { MSPH_CHECKPOINT_VERSION = 1 };

/* writes CHECKPOINT.h5 atomically (CHECKPOINT.h5.partial, renamed when
 * complete) from the state at the end of a step; MSPH_OK or MSPH_EIO with
 * s->err */
int msph_checkpoint_write(struct sph_state *s);

/* after getdata_2D: checks CHECKPOINT.h5 against the run folder (format
 * version, XZ kind, INDAT, particle counts, the lengths of the appended
 * files), restores the state and truncates DT, ENERGY and
 * MovingBodyHistory.out to their lengths at the checkpoint.  MSPH_OK, or
 * an error naming the file and what is wrong (MSPH_ENOENT: no checkpoint;
 * MSPH_EINPUT: another kind, version or run, or a damaged file). */
int msph_checkpoint_resume(struct sph_state *s);

#endif /* MSPH_MSPH_CHECKPOINT_H */
