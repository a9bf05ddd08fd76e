/* report.h -- the report of msph-compare (docs/compare.md "Report"): one
 * line per file (a column table for files that differ), the first
 * difference in step order and, last, one verdict line; or the same as
 * one JSON object.  Also gives the exit status of the comparison. */
#ifndef MSPH_REPORT_H
#define MSPH_REPORT_H

#include <stdio.h>

#include "diff.h"
#include "source.h"

typedef struct {
    const char *mode;        /* "exact", "--ulp 1", ... */
    const source *ref;       /* NULL when it could not be opened */
    const source *test;
    int xz;                  /* XZ kind used for the ULPs */
    const char *notes;       /* general remarks, may be empty */
    const diff_result *res;
    int nres;
    const char *fatal;       /* why nothing was compared, or NULL */
    int verbose;             /* column tables for every numeric file */
} report;

/* msph-compare's exit statuses, a documented contract (docs/compare.md
 * "Exit status") */
enum {
    CMP_AGREE = 0,   /* everything compared agrees */
    CMP_DIFFER = 1,  /* something differs */
    CMP_UNUSABLE = 2 /* an input cannot be used, bad options, a failed
                      * --pack / --unpack / --list */
};

/* the verdict line; returns the exit status CMP_AGREE / CMP_DIFFER /
 * CMP_UNUSABLE */
int report_verdict(const report *rp, char *line, int linesz);
void report_text(FILE *out, const report *rp);
void report_json(FILE *out, const report *rp);

#endif /* MSPH_REPORT_H */
