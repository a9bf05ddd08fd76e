/* open_out.c -- opens (creates or replaces) an output file of the run
 * folder (legacy_f/gen/open_out.f: open(status='replace'); an error is
 * gen_fail_io), and the matching close; plus the one-item list-directed
 * records of the small files (spec file-formats.md 1.2). */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "fortran_format.h"
#include "gen_msg.h"
#include "gen_write.h"

static void out_path(const struct gen_state *g, const char *fname, char *path,
                     size_t n)
{
    if (g->outdir == NULL || strcmp(g->outdir, ".") == 0)
        snprintf(path, n, "%s", fname);
    else
        snprintf(path, n, "%s/%s", g->outdir, fname);
}

int open_out(struct gen_state *g, const char *fname, FILE **f)
{
    char path[4096];
    out_path(g, fname, path, sizeof path);
    *f = fopen(path, "w");
    if (*f == NULL) {
        char what[300];
        snprintf(what, sizeof what, "open failed (%s)", strerror(errno));
        return gen_fail_io(g, path, what);
    }
    return MSPH_OK;
}

int close_out(struct gen_state *g, const char *fname, FILE *f)
{
    int bad = ferror(f);
    int err = errno;
    if (fclose(f) != 0 && !bad) {
        bad = 1;
        err = errno;
    }
    if (bad) {
        char path[4096], what[300];
        out_path(g, fname, path, sizeof path);
        snprintf(what, sizeof what, "write failed (%s)", strerror(err));
        return gen_fail_io(g, path, what);
    }
    return MSPH_OK;
}

void put_list_int(FILE *f, int v)
{
    char s[13];
    fort_list_int(v, s);
    fputs(s, f);
    fputc('\n', f);
}

void put_list_real4(FILE *f, float v)
{
    char s[18];
    fort_list_real4(v, s);
    fputs(s, f);
    fputc('\n', f);
}
