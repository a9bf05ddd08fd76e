/* msph_compare.c -- the msph-compare command line (issue 3; usage, modes,
 * exit status and archive layout in docs/compare.md):
 *   msph-compare [options] REF TEST      compare two runs, files or archives
 *   msph-compare --pack FOLDER ARCHIVE   store a folder in an HDF5 archive
 *   msph-compare --unpack ARCHIVE FOLDER give its files back, byte for byte
 *   msph-compare --list ARCHIVE          what an archive holds
 * Exit status: 0 agree, 1 differ, 2 an input cannot be used (CMP_AGREE,
 * CMP_DIFFER, CMP_UNUSABLE of report.h).  The modules return an msph_error
 * status and fill the record (compat/io/msph_error.h); this file alone
 * prints the records and turns statuses into exit statuses. */
#define _POSIX_C_SOURCE 200809L

#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "archive.h"
#include "diff.h"
#include "envelope.h"
#include "report.h"
#include "source.h"
#include "util.h"

typedef struct {
    const char *action;   /* "compare", "pack", "unpack", "list" */
    const char *arg1, *arg2;
    diff_opts d;
    const char *envelope;
    int have_factor;
    int xz;
    int json, verbose;
    strlist only, skip;
    char mode[2048];
} options;

static void usage(FILE *out)
{
    fputs(
        "usage: msph-compare [options] REF TEST\n"
        "       msph-compare --pack FOLDER ARCHIVE.h5 [--xz 4|8] [--only P] "
        "[--skip P]\n"
        "       msph-compare --unpack ARCHIVE.h5 FOLDER\n"
        "       msph-compare --list ARCHIVE.h5\n"
        "REF, TEST: a run folder, a single legacy file or an archive made by "
        "--pack.\n"
        "Modes (default exact: the bytes of every file must be equal):\n"
        "  --ulp N             every number within N ULPs at its production "
        "precision\n"
        "  --envelope FILE     per frame and column max |diff| <= K x the "
        "envelope value\n"
        "  --factor K          the envelope factor (default 1)\n"
        "  --abs COL=V         |diff| <= V in column COL\n"
        "  --rel COL=V         |diff| <= V |ref| in column COL\n"
        "  --periodic-x L      x differences taken modulo L\n"
        "Other options:\n"
        "  --xz 4|8            XZ kind when the input does not tell "
        "(precision_kind.2D, deck.txt)\n"
        "  --only PATTERN      compare only files matching PATTERN "
        "(repeatable)\n"
        "  --skip PATTERN      do not compare files matching PATTERN "
        "(repeatable)\n"
        "  --json              the report as one JSON object\n"
        "  -v, --verbose       column table for every numeric file\n"
        "Exit status: 0 agree, 1 differ, 2 an input cannot be used.\n"
        "See docs/compare.md.\n",
        out);
}

static int bad_usage(const char *fmt, const char *arg)
{
    fprintf(stderr, "msph-compare: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n");
    usage(stderr);
    return CMP_UNUSABLE;
}

/* the exit status of --pack, --unpack and --list for a module's status:
 * every error, whatever its kind, is "an input cannot be used" */
static int exit_status(int st)
{
    switch (st) {
    case MSPH_OK:
        return CMP_AGREE;
    case MSPH_EINPUT:
    case MSPH_ESCOPE:
    case MSPH_ELIMIT:
    case MSPH_EIO:
    case MSPH_ENOMEM:
    case MSPH_ERUN:
    case MSPH_ENOENT:
    default:
        return CMP_UNUSABLE;
    }
}

/* "msph-compare: FILE line N: MSG" on standard error */
static void print_error(const msph_error *e)
{
    char line[1200];
    msph_error_format(e, "msph-compare", line, sizeof line);
    fprintf(stderr, "%s\n", line);
}

static int parse_double(const char *s, double *v)
{
    char *end;
    if (!*s)
        return -1;
    *v = strtod(s, &end);
    return (*end || !isfinite(*v)) ? -1 : 0;
}

static void add_mode(options *o, const char *a, const char *b)
{
    int k = (int)strlen(o->mode);
    snprintf(o->mode + k, sizeof o->mode - k, "%s%s%s%s", k ? " " : "", a,
             b ? " " : "", b ? b : "");
}

/* COL=V of --abs / --rel */
static int parse_tol(const char *arg, diff_tol *t, int *n)
{
    const char *eq = strchr(arg, '=');
    double v;
    if (!eq || eq == arg || eq - arg >= (long)sizeof t->col)
        return -1;
    if (*n >= DIFF_MAXTOL || parse_double(eq + 1, &v) != 0 || v < 0)
        return -1;
    snprintf(t[*n].col, sizeof t->col, "%.*s", (int)(eq - arg), arg);
    if (!lf_is_column_name(t[*n].col))
        return -1;
    t[*n].v = v;
    (*n)++;
    return 0;
}

static int parse_args(int argc, char **argv, options *o)
{
    const char *pos[2];
    int npos = 0;
    o->action = "compare";
    o->d.factor = 1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            exit(0);
        } else if (!strcmp(a, "--json")) {
            o->json = 1;
        } else if (!strcmp(a, "-v") || !strcmp(a, "--verbose")) {
            o->verbose = 1;
        } else if (!strcmp(a, "--pack") || !strcmp(a, "--unpack") ||
                   !strcmp(a, "--list")) {
            int need = strcmp(a, "--list") ? 2 : 1;
            if (i + need >= argc)
                return bad_usage("%s needs its arguments", a);
            if (strcmp(o->action, "compare"))
                return bad_usage("only one of --pack, --unpack, --list (%s)",
                                 a);
            o->action = a + 2;
            o->arg1 = argv[++i];
            if (need == 2)
                o->arg2 = argv[++i];
        } else if (!strncmp(a, "-", 1) && strlen(a) > 1 && !v) {
            return bad_usage("option %s needs a value (or is unknown)", a);
        } else if (!strcmp(a, "--ulp")) {
            char *end;
            long n = strtol(v, &end, 10);
            if (!*v || *end || n < 0)
                return bad_usage("--ulp needs a whole number >= 0, not '%s'",
                                 v);
            o->d.ulp = n;
            o->d.numeric = 1;
            add_mode(o, a, v);
            i++;
        } else if (!strcmp(a, "--envelope")) {
            o->envelope = v;
            o->d.numeric = 1;
            add_mode(o, a, v);
            i++;
        } else if (!strcmp(a, "--factor")) {
            if (parse_double(v, &o->d.factor) != 0 || o->d.factor < 0)
                return bad_usage("--factor needs a number >= 0, not '%s'", v);
            o->have_factor = 1;
            add_mode(o, a, v);
            i++;
        } else if (!strcmp(a, "--abs")) {
            if (parse_tol(v, o->d.abs, &o->d.nabs) != 0)
                return bad_usage("--abs needs COL=V with a column name and a "
                                 "number >= 0, not '%s'", v);
            o->d.numeric = 1;
            add_mode(o, a, v);
            i++;
        } else if (!strcmp(a, "--rel")) {
            if (parse_tol(v, o->d.rel, &o->d.nrel) != 0)
                return bad_usage("--rel needs COL=V with a column name and a "
                                 "number >= 0, not '%s'", v);
            o->d.numeric = 1;
            add_mode(o, a, v);
            i++;
        } else if (!strcmp(a, "--periodic-x")) {
            if (parse_double(v, &o->d.period) != 0 || !(o->d.period > 0))
                return bad_usage("--periodic-x needs a length > 0, not '%s'",
                                 v);
            o->d.periodic = 1;
            o->d.numeric = 1;
            add_mode(o, a, v);
            i++;
        } else if (!strcmp(a, "--xz")) {
            if (strcmp(v, "4") && strcmp(v, "8"))
                return bad_usage("--xz is 4 or 8, not '%s'", v);
            o->xz = v[0] - '0';
            i++;
        } else if (!strcmp(a, "--only") || !strcmp(a, "--skip")) {
            if (sl_push(a[2] == 'o' ? &o->only : &o->skip, v) != MSPH_OK)
                return bad_usage("out of memory (%s)", a);
            i++;
        } else if (a[0] == '-' && a[1]) {
            return bad_usage("unknown option %s", a);
        } else if (npos < 2) {
            pos[npos++] = a;
        } else {
            return bad_usage("too many arguments (%s)", a);
        }
    }
    if (o->have_factor && !o->envelope)
        return bad_usage("%s needs --envelope", "--factor");
    if (!strcmp(o->action, "compare")) {
        if (npos != 2)
            return bad_usage("%s", "give REF and TEST");
        o->arg1 = pos[0];
        o->arg2 = pos[1];
    } else if (npos) {
        return bad_usage("unexpected argument %s", pos[0]);
    }
    if (!o->d.numeric)
        snprintf(o->mode, sizeof o->mode, "exact");
    return 0;
}

static long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

static int do_pack(const options *o)
{
    ar_pack_info info;
    msph_error e = {0};
    int st = ar_pack(o->arg1, o->arg2, o->xz, &o->only, &o->skip, &info, &e);
    for (int i = 0; i < info.notes.n; i++)
        fprintf(stderr, "msph-compare: note: %s\n", info.notes.v[i]);
    sl_free(&info.notes);
    if (st != MSPH_OK) {
        char text[1200];
        msph_error_text(&e, text, sizeof text);
        print_error(&e);
        printf("ERROR (--pack): %s\n", text);
        return exit_status(st);
    }
    printf("packed %s: %d files (%d as tables), %ld bytes of text -> %s: "
           "%ld bytes, xz %d from %s\n",
           o->arg1, info.nfiles, info.ntables, info.text_bytes, o->arg2,
           file_size(o->arg2), info.xz, info.xz_source);
    return exit_status(MSPH_OK);
}

static int do_unpack(const options *o)
{
    msph_error e = {0};
    int n;
    int st = ar_unpack(o->arg1, o->arg2, &n, &e);
    if (st != MSPH_OK) {
        char text[1200];
        msph_error_text(&e, text, sizeof text);
        print_error(&e);
        printf("ERROR (--unpack): %s\n", text);
        return exit_status(st);
    }
    printf("unpacked %s: %d files -> %s\n", o->arg1, n, o->arg2);
    return exit_status(MSPH_OK);
}

static int do_list(const options *o)
{
    msph_error e = {0};
    ar_reader *r;
    int st = ar_open(o->arg1, &r, &e);
    if (st != MSPH_OK) {
        char text[1200];
        msph_error_text(&e, text, sizeof text);
        print_error(&e);
        printf("ERROR (--list): %s\n", text);
        return exit_status(st);
    }
    char src[64];
    int xz = ar_xz(r, src, sizeof src);
    printf("%s: %d files, xz_kind %d (from %s)\n", o->arg1, ar_names(r)->n, xz,
           src);
    for (int i = 0; i < ar_names(r)->n && st == MSPH_OK; i++) {
        char line[8400];
        st = ar_describe(r, i, line, sizeof line, &e);
        if (st != MSPH_OK)
            print_error(&e);
        else
            printf("%s\n", line);
    }
    ar_close(r);
    return exit_status(st);
}

static void emit(const options *o, const report *rp)
{
    if (o->json)
        report_json(stdout, rp);
    else
        report_text(stdout, rp);
}

/* nothing is compared: msg (the text of an error record, or a message of
 * this file) on standard error and in the report */
static int fatal(const options *o, report *rp, const char *msg)
{
    char line[2048];
    fprintf(stderr, "msph-compare: %s\n", msg);
    rp->fatal = msg;
    emit(o, rp);
    return report_verdict(rp, line, sizeof line);
}

static int fatal_error(const options *o, report *rp, const msph_error *e)
{
    char text[1200];
    msph_error_text(e, text, sizeof text);
    return fatal(o, rp, text);
}

/* a status of src_load that ends the comparison (the other errors make
 * one file unusable and the others are still compared) */
static int stops_comparing(int st) { return st == MSPH_ENOMEM; }

static int do_compare(options *o)
{
    source ref, test;
    envelope env;
    msph_error e = {0};
    report rp = {.mode = o->mode, .verbose = o->verbose, .notes = ""};
    char notes[512] = "";
    int status;

    if (o->envelope) {
        if (env_read(o->envelope, &env, &e) != MSPH_OK)
            return fatal_error(o, &rp, &e);
        o->d.env = &env;
    }
    if (src_open(o->arg1, o->xz, &ref, &e) != MSPH_OK) {
        status = fatal_error(o, &rp, &e);
        goto out_env;
    }
    rp.ref = &ref;
    rp.xz = ref.xz;
    if (src_open(o->arg2, o->xz, &test, &e) != MSPH_OK) {
        status = fatal_error(o, &rp, &e);
        goto out_ref;
    }
    rp.test = &test;
    if (test.xz != ref.xz) {
        snprintf(notes, sizeof notes, "note: REF is xz %d (from %s), TEST xz "
                 "%d (from %s); ULP distances use REF's\n", ref.xz,
                 ref.xz_source, test.xz, test.xz_source);
        rp.notes = notes;
    }

    /* the files to compare */
    strlist names = {0};
    if (ref.type == SRC_FILE) {
        const char *n = util_basename(ref.path);
        if (test.type == SRC_FILE && lf_kind_of_name(n) == LF_BYTES)
            n = util_basename(test.path); /* the kind from TEST's name */
        sl_push(&names, n);
    } else if (test.type == SRC_FILE) {
        const char *n = util_basename(test.path);
        if (sl_find(&ref.names, n) < 0) {
            char msg[4200];
            snprintf(msg, sizeof msg, "%s: REF has no file %s", ref.path, n);
            status = fatal(o, &rp, msg);
            goto out_test;
        }
        sl_push(&names, n);
    } else {
        for (int i = 0; i < ref.names.n; i++)
            if (util_selected(ref.names.v[i], &o->only, &o->skip))
                sl_push(&names, ref.names.v[i]);
    }
    if (names.n == 0) {
        char msg[4200];
        snprintf(msg, sizeof msg, "%s: no file to compare", ref.path);
        status = fatal(o, &rp, msg);
        goto out_names;
    }

    diff_result *res = calloc(names.n, sizeof *res);
    if (!res) {
        status = fatal(o, &rp, "out of memory");
        goto out_names;
    }
    for (int i = 0; i < names.n; i++) {
        const char *name = names.v[i];
        diff_result *r = &res[i];
        lf_file a, b;
        msph_error ea = {0}, eb = {0};
        int sa = src_load(&ref, name, &a, &ea);
        int sb = stops_comparing(sa) ? sa : src_load(&test, name, &b, &eb);
        if (stops_comparing(sa) || stops_comparing(sb)) {
            lf_free(&a);
            if (!stops_comparing(sa))
                lf_free(&b);
            free(res);
            status = fatal_error(o, &rp, stops_comparing(sa) ? &ea : &eb);
            goto out_names;
        }
        if (sa == MSPH_OK && sb == MSPH_OK) {
            if (diff_files(name, &a, &b, ref.xz, &o->d, r, &e) != MSPH_OK) {
                lf_free(&a);
                lf_free(&b);
                free(res);
                status = fatal_error(o, &rp, &e);
                goto out_names;
            }
        } else {
            snprintf(r->name, sizeof r->name, "%s", name);
            r->kind = lf_kind_of_name(name);
            if (sa == MSPH_OK && sb == MSPH_ENOENT) {
                r->status = FD_MISSING;
            } else {
                char ta[1200] = "", tb[1200] = "";
                if (sa != MSPH_OK)
                    msph_error_text(&ea, ta, sizeof ta);
                if (sb != MSPH_OK)
                    msph_error_text(&eb, tb, sizeof tb);
                r->status = FD_ERROR;
                if (sa != MSPH_OK)
                    print_error(&ea);
                if (sb != MSPH_OK && sb != MSPH_ENOENT &&
                    (sa == MSPH_OK || strcmp(ta, tb) != 0))
                    print_error(&eb);
                int both = sa != MSPH_OK && sb != MSPH_OK &&
                           strcmp(ta, tb) != 0;
                snprintf(r->error, sizeof r->error, "%.590s%s%.590s",
                         sa != MSPH_OK ? ta : "", both ? "; " : "",
                         sb == MSPH_ENOENT ? "missing in TEST"
                         : (sb != MSPH_OK && (sa == MSPH_OK || both)) ? tb
                                                                      : "");
            }
        }
        lf_free(&a);
        lf_free(&b);
    }
    rp.res = res;
    rp.nres = names.n;
    emit(o, &rp);
    char line[2048];
    status = report_verdict(&rp, line, sizeof line);
    free(res);
out_names:
    sl_free(&names);
out_test:
    src_close(&test);
out_ref:
    src_close(&ref);
out_env:
    if (o->envelope)
        env_free(&env);
    return status;
}

int main(int argc, char **argv)
{
    options o;
    memset(&o, 0, sizeof o);
    int st = parse_args(argc, argv, &o);
    if (st != 0)
        return st;
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* errors are reported here */
    if (!strcmp(o.action, "pack"))
        st = do_pack(&o);
    else if (!strcmp(o.action, "unpack"))
        st = do_unpack(&o);
    else if (!strcmp(o.action, "list"))
        st = do_list(&o);
    else
        st = do_compare(&o);
    sl_free(&o.only);
    sl_free(&o.skip);
    return st;
}
