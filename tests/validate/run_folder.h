/* run_folder.h -- what make validate reads from a finished Micro-SPH run
 * folder: INDAT values (spec file-formats.md 2.1), the MICROSPH options
 * (docs/microsph.md "The MICROSPH file") and the snapshots PART_nnnn with
 * their side files CPART_nnnn, parsed with msph-compare's readers
 * (compare/legacy_files.h).  The readers return an msph_status and fill
 * the msph_error (compat/io/msph_error.h) naming the file and line. */
#ifndef MSPH_RUN_FOLDER_H
#define MSPH_RUN_FOLDER_H

#include "legacy_files.h"

/* the INDAT values the metrics need (line numbers of file-formats.md 2.1) */
struct rf_indat {
    int kernel;      /* line 1 */
    int viscosity;   /* line 4: 1 artificial, 2 laminar, 3 laminar + SPS */
    int ibc;         /* line 5: 1 Monaghan, 2 Dalrymple */
    int periodic_x;  /* line 6 */
    int lattice;     /* line 9 */
    double B;        /* line 12 */
    double rho0;     /* line 16 */
    double viscos;   /* line 17, nu (laminar, SPS) or alpha (artificial) */
    double vlx, vlz; /* lines 19, 21 */
    double dx, dz;   /* lines 22, 24 */
    double h;        /* line 25 */
    long np, nb;     /* lines 26, 27 */
    long nbf;        /* line 28 */
    double tmax;     /* line 31 */
    double out;      /* line 32, the snapshot interval */
    int kernel_correction; /* line 40 */
};

/* a circular region of MICROSPH (kind 2): phase, centre, radius */
struct rf_disc {
    int phase;
    double xc, zc, R;
};

struct rf_microsph {
    double sigma;
    double body_force[2]; /* fx, fz */
    int coloured_phase;
    int ndisc;
    struct rf_disc disc; /* the last circle region (it overrides the others) */
    int wall_treatment;  /* MICROSPH wall_treatment: 0 none / legacy, 1, 2 */
    double wall_box[2];  /* its box N dx, L dz: the wall surfaces */
};

/* one snapshot: PART_nnnn (columns x z u w rho p m) and CPART_nnnn
 * (phase colour nabs nx nz curv fabs label), np rows each */
struct rf_frame {
    lf_file part, cpart;
};

int rf_read_indat(const char *dir, struct rf_indat *in, msph_error *e);
int rf_read_microsph(const char *dir, struct rf_microsph *ms, msph_error *e);

/* the number of snapshots PART_0001, PART_0002, ... present in dir */
int rf_count_frames(const char *dir);

/* loads snapshot k (1-based) and checks that both files have np rows */
int rf_load_frame(const char *dir, int k, long np, struct rf_frame *f,
                  msph_error *e);
void rf_free_frame(struct rf_frame *f);

/* snapshot k (1-based) of a run with or without Micro-SPH options: PART_k
 * only (columns x z u w rho p m), checked to have np rows */
int rf_load_part(const char *dir, int k, long np, lf_file *part,
                 msph_error *e);

/* the initial particles IPART (the same columns), checked to have np rows */
int rf_load_ipart(const char *dir, long np, lf_file *ipart, msph_error *e);
void rf_free_part(lf_file *part);

/* the times of the snapshots, from the first column of DT (spec
 * file-formats.md 3.3): *t[k-1] is the time of PART_k, *n the number of
 * lines after the header.  DT has one line per PART, DETPART and EPART
 * snapshot, so this mapping holds for runs without DETPART output (the
 * validation decks); the caller frees *t. */
int rf_read_times(const char *dir, double **t, int *n, msph_error *e);

/* row i (1-based particle index) of a table */
static inline const double *rf_row(const lf_file *t, long i)
{
    return t->v + (i - 1) * t->ncols;
}

#endif /* MSPH_RUN_FOLDER_H */
