/* report.c -- text and JSON reports of msph-compare (see report.h;
 * docs/compare.md "Report" and "Exit status"). */
#define _POSIX_C_SOURCE 200809L

#include "report.h"

#include <limits.h>
#include <math.h>
#include <string.h>

static int first_difference(const report *rp)
{
    for (int i = 0; i < rp->nres; i++)
        if (rp->res[i].status == FD_DIFFER || rp->res[i].status == FD_MISSING)
            return i;
    return -1;
}

int report_verdict(const report *rp, char *line, int linesz)
{
    int nerr = 0, ndiff = 0, firsterr = -1;
    for (int i = 0; i < rp->nres; i++) {
        if (rp->res[i].status == FD_ERROR) {
            if (nerr++ == 0)
                firsterr = i;
        } else if (rp->res[i].status != FD_AGREE) {
            ndiff++;
        }
    }
    int fd = first_difference(rp);
    if (rp->fatal) {
        snprintf(line, linesz, "ERROR (%s): %s", rp->mode, rp->fatal);
        return CMP_UNUSABLE;
    }
    if (nerr) {
        int k = snprintf(line, linesz, "ERROR (%s): %d of %d files cannot be "
                         "used, first %s", rp->mode, nerr, rp->nres,
                         rp->res[firsterr].name);
        if (ndiff && k < linesz)
            snprintf(line + k, linesz - k, "; %d differ, first %s", ndiff,
                     rp->res[fd].name);
        return CMP_UNUSABLE;
    }
    if (ndiff) {
        snprintf(line, linesz, "DIFFER (%s): %d of %d files differ, first %s",
                 rp->mode, ndiff, rp->nres, rp->res[fd].name);
        return CMP_DIFFER;
    }
    snprintf(line, linesz, "AGREE (%s): %d file%s compared", rp->mode,
             rp->nres, rp->nres == 1 ? "" : "s");
    return CMP_AGREE;
}

static const char *status_word(diff_status s)
{
    switch (s) {
    case FD_AGREE: return "agree";
    case FD_DIFFER: return "DIFFER";
    case FD_MISSING: return "MISSING";
    default: return "ERROR";
    }
}

static void fmt_ulp(long u, char *buf, int sz)
{
    if (u == LONG_MAX)
        snprintf(buf, sz, "huge");
    else
        snprintf(buf, sz, "%ld", u);
}

static void where(const diff_result *r, char *buf, int sz)
{
    if (r->status == FD_MISSING)
        snprintf(buf, sz, " (missing in TEST)");
    else if (r->has_stats && r->first_bad_row)
        snprintf(buf, sz, " (row %ld, column %s)", r->first_bad_row,
                 r->col[r->first_bad_col].name);
    else if (r->has_stats && r->rows_ref != r->rows_test)
        snprintf(buf, sz, " (REF %ld rows, TEST %ld)", r->rows_ref,
                 r->rows_test);
    else if (r->first_line)
        snprintf(buf, sz, " (line %ld)", r->first_line);
    else
        buf[0] = '\0';
}

static void column_table(FILE *out, const diff_result *r)
{
    fprintf(out, "         %-7s %13s %10s %13s %13s %9s %16s %16s\n", "column",
            "max|diff|", "max ulp", "rms", "mean", "worst row", "ref", "test");
    for (int c = 0; c < r->ncols; c++) {
        const diff_col *k = &r->col[c];
        char u[32], w[32], a[32], b[32];
        fmt_ulp(k->max_ulp, u, sizeof u);
        if (k->worst_row) {
            snprintf(w, sizeof w, "%ld", k->worst_row);
            snprintf(a, sizeof a, "%.9g", k->worst_ref);
            snprintf(b, sizeof b, "%.9g", k->worst_test);
        } else {
            snprintf(w, sizeof w, "-");
            snprintf(a, sizeof a, "-");
            snprintf(b, sizeof b, "-");
        }
        fprintf(out, "         %-7s %13.6e %10s %13.6e %13.6e %9s %16s %16s%s\n",
                k->name, k->max_abs, u, k->rms, k->mean, w, a, b,
                k->ulp_double ? "  (double ULPs)"
                : k->integer  ? "  (integer)"
                              : "");
    }
}

static void side_text(FILE *out, const char *label, const source *s)
{
    if (!s)
        return;
    fprintf(out, "%-4s %s (%s, %d file%s, xz %d from %s)\n", label, s->path,
            src_type_label(s->type), s->names.n, s->names.n == 1 ? "" : "s",
            s->xz, s->xz_source);
}

void report_text(FILE *out, const report *rp)
{
    char line[2048];
    int status = report_verdict(rp, line, sizeof line);
    side_text(out, "REF", rp->ref);
    side_text(out, "TEST", rp->test);
    if (rp->ref)
        fprintf(out, "mode %s, xz %d\n", rp->mode, rp->xz);
    if (rp->notes && rp->notes[0])
        fprintf(out, "%s", rp->notes);
    for (int i = 0; i < rp->nres; i++) {
        const diff_result *r = &rp->res[i];
        fprintf(out, "%-8s %s", status_word(r->status), r->name);
        if (r->status == FD_ERROR) {
            fprintf(out, ": %s\n", r->error);
            continue;
        }
        if (r->status == FD_MISSING) {
            fprintf(out, ": in REF, not in TEST\n");
            continue;
        }
        if (r->status == FD_AGREE && r->has_stats) {
            int cu = 0, ca = 0;
            for (int c = 1; c < r->ncols; c++) {
                if (r->col[c].max_ulp > r->col[cu].max_ulp)
                    cu = c;
                if (r->col[c].max_abs > r->col[ca].max_abs)
                    ca = c;
            }
            if (r->col[cu].max_ulp > 0 || r->col[ca].max_abs > 0) {
                char u[32];
                fmt_ulp(r->col[cu].max_ulp, u, sizeof u);
                fprintf(out, "  (max ulp %s in %s, max |diff| %.3e in %s)", u,
                        r->col[cu].name, r->col[ca].max_abs, r->col[ca].name);
            }
        }
        if (r->note[0])
            fprintf(out, "  [%s]", r->note);
        fputc('\n', out);
        int nonzero = 0;
        for (int c = 0; c < r->ncols; c++)
            nonzero |= r->col[c].max_abs > 0 || r->col[c].max_ulp > 0;
        if (r->has_stats && ((r->status == FD_DIFFER && nonzero) ||
                             rp->verbose))
            column_table(out, r);
    }
    int fd = first_difference(rp);
    if (fd >= 0) {
        char w[128];
        where(&rp->res[fd], w, sizeof w);
        fprintf(out, "first difference: %s%s\n", rp->res[fd].name, w);
    }
    (void)status;
    fprintf(out, "%s\n", line);
}

/* ------------------------------------------------------------ JSON */

static void json_str(FILE *out, const char *s)
{
    fputc('"', out);
    for (; *s; s++) {
        char c = *s;
        if (c == '"' || c == '\\')
            fprintf(out, "\\%c", c);
        else if (c == '\n')
            fputs("\\n", out);
        else if (c == '\t')
            fputs("\\t", out);
        else if ((c >= 0 && c < 32) || c == 127)
            fprintf(out, "\\u%04x", (int)c);
        else if (c < 0) /* a byte of a non-ASCII name: keep it printable */
            fprintf(out, "\\u%04x", (int)(c & 0xff));
        else
            fputc(c, out);
    }
    fputc('"', out);
}

static void json_num(FILE *out, double v)
{
    if (isfinite(v))
        fprintf(out, "%.17g", v);
    else
        fputs("null", out);
}

static void json_long(FILE *out, long v)
{
    if (v == LONG_MAX)
        fputs("null", out);
    else
        fprintf(out, "%ld", v);
}

static void side_json(FILE *out, const char *key, const source *s)
{
    fprintf(out, "  \"%s\": ", key);
    if (!s) {
        fputs("null,\n", out);
        return;
    }
    fputs("{\"path\": ", out);
    json_str(out, s->path);
    fprintf(out, ", \"type\": \"%s\", \"files\": %d, \"xz_kind\": %d, "
            "\"xz_source\": ", src_type_label(s->type), s->names.n, s->xz);
    json_str(out, s->xz_source);
    fputs("},\n", out);
}

static const char *status_json(diff_status s)
{
    switch (s) {
    case FD_AGREE: return "agree";
    case FD_DIFFER: return "differ";
    case FD_MISSING: return "missing";
    default: return "error";
    }
}

void report_json(FILE *out, const report *rp)
{
    char line[2048];
    int status = report_verdict(rp, line, sizeof line);
    int ndiff = 0, nerr = 0;
    for (int i = 0; i < rp->nres; i++) {
        ndiff += rp->res[i].status == FD_DIFFER ||
                 rp->res[i].status == FD_MISSING;
        nerr += rp->res[i].status == FD_ERROR;
    }
    fputs("{\n  \"tool\": \"msph-compare\",\n  \"mode\": ", out);
    json_str(out, rp->mode);
    fprintf(out, ",\n  \"xz_kind\": %d,\n", rp->xz);
    side_json(out, "ref", rp->ref);
    side_json(out, "test", rp->test);
    fputs("  \"notes\": ", out);
    json_str(out, rp->notes ? rp->notes : "");
    fputs(",\n  \"files\": [", out);
    for (int i = 0; i < rp->nres; i++) {
        const diff_result *r = &rp->res[i];
        fputs(i ? ",\n    {" : "\n    {", out);
        fputs("\"name\": ", out);
        json_str(out, r->name);
        fprintf(out, ", \"kind\": \"%s\", \"status\": \"%s\"",
                lf_kind_label(r->kind), status_json(r->status));
        if (r->status == FD_ERROR) {
            fputs(", \"error\": ", out);
            json_str(out, r->error);
            fputc('}', out);
            continue;
        }
        if (r->status == FD_MISSING) {
            fputc('}', out);
            continue;
        }
        fprintf(out, ", \"bytes_equal\": %s, \"bytes_ref\": %ld, "
                "\"bytes_test\": %ld, \"first_differing_line\": ",
                r->bytes_equal ? "true" : "false", r->nbytes_ref,
                r->nbytes_test);
        if (r->first_line)
            fprintf(out, "%ld", r->first_line);
        else
            fputs("null", out);
        fputs(", \"note\": ", out);
        json_str(out, r->note);
        if (r->in_envelope >= 0)
            fprintf(out, ", \"in_envelope\": %s",
                    r->in_envelope ? "true" : "false");
        if (r->has_stats) {
            fprintf(out, ", \"rows_ref\": %ld, \"rows_test\": %ld, "
                    "\"first_bad_row\": ", r->rows_ref, r->rows_test);
            if (r->first_bad_row)
                fprintf(out, "%ld, \"first_bad_column\": \"%s\"",
                        r->first_bad_row, r->col[r->first_bad_col].name);
            else
                fputs("null, \"first_bad_column\": null", out);
            fputs(", \"columns\": [", out);
            for (int c = 0; c < r->ncols; c++) {
                const diff_col *k = &r->col[c];
                fprintf(out, "%s\n      {\"name\": \"%s\", \"n\": %ld, "
                        "\"max_abs\": ", c ? "," : "", k->name, k->n);
                json_num(out, k->max_abs);
                fputs(", \"max_ulp\": ", out);
                json_long(out, k->max_ulp);
                fprintf(out, ", \"ulp_precision\": \"%s\", \"rms\": ",
                        k->ulp_double ? "double"
                        : k->integer  ? "integer"
                                      : "single");
                json_num(out, k->rms);
                fputs(", \"mean\": ", out);
                json_num(out, k->mean);
                fputs(", \"worst_row\": ", out);
                if (k->worst_row) {
                    fprintf(out, "%ld, \"worst_ref\": ", k->worst_row);
                    json_num(out, k->worst_ref);
                    fputs(", \"worst_test\": ", out);
                    json_num(out, k->worst_test);
                } else {
                    fputs("null, \"worst_ref\": null, \"worst_test\": null",
                          out);
                }
                fprintf(out, ", \"n_bad\": %ld, \"first_bad_row\": ", k->nbad);
                if (k->first_bad_row)
                    fprintf(out, "%ld}", k->first_bad_row);
                else
                    fputs("null}", out);
            }
            fputs("]", out);
        }
        fputc('}', out);
    }
    fputs(rp->nres ? "\n  ],\n" : "],\n", out);
    int fd = first_difference(rp);
    fputs("  \"first_difference\": ", out);
    if (fd >= 0) {
        const diff_result *r = &rp->res[fd];
        fputs("{\"file\": ", out);
        json_str(out, r->name);
        if (r->has_stats && r->first_bad_row)
            fprintf(out, ", \"row\": %ld, \"column\": \"%s\"", r->first_bad_row,
                    r->col[r->first_bad_col].name);
        else if (r->first_line && r->status != FD_MISSING)
            fprintf(out, ", \"line\": %ld", r->first_line);
        if (r->status == FD_MISSING)
            fputs(", \"missing\": true", out);
        fputs("},\n", out);
    } else {
        fputs("null,\n", out);
    }
    fprintf(out, "  \"files_compared\": %d,\n  \"files_differ\": %d,\n"
            "  \"files_error\": %d,\n  \"exit_status\": %d,\n  \"verdict\": "
            "\"%s\",\n  \"summary\": ", rp->nres, ndiff, nerr, status,
            status == 0 ? "AGREE" : status == 1 ? "DIFFER" : "ERROR");
    json_str(out, line);
    fputs("\n}\n", out);
}
