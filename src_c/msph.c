/* msph.c -- the msph program: `msph gen DECK`, `msph solve`,
 * `msph run DECK [-o FOLDER]`.  The C counterpart of SPHYSICSgen_2D and
 * SPHYSICS_2D: same input files, same output files. */
#define _XOPEN_SOURCE 700 /* realpath, chdir, mkdir */

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "atomic_file.h"
#include "list_directed.h"
#include "msph_error.h"
#include "msph_gen.h"
#include "msph_solve.h"

#define MSPH_VERSION "0.1"

static void usage(FILE *f)
{
    fprintf(f,
            "usage: msph gen DECK            generate INDAT, IPART, ... here "
            "(like SPHYSICSgen_2D < DECK)\n"
            "       msph solve               run the solver here (like "
            "SPHYSICS_2D)\n"
            "       msph run DECK [-o DIR]   both, in DIR (default "
            "out/<deck name>)\n"
            "options: --quiet (no progress line), --help, --version\n"
            "solve and run: --threads N   N threads, the same bytes as one "
            "(default 1)\n"
            "               --fast        fast mode: FMA and vector code, "
            "not byte-identical\n"
            "                             (judged against the rounding "
            "envelope: docs/performance.md)\n"
            "               --checkpoint  write CHECKPOINT.h5, the whole "
            "binary state, with each\n"
            "                             PART file (docs/checkpoint.md)\n"
            "solve:         --resume      continue from CHECKPOINT.h5 "
            "byte-identically to the\n"
            "                             uninterrupted run (keeps "
            "checkpointing); not with --fast\n");
}

static int report(const msph_error *e)
{
    char line[1024];
    msph_error_format(e, "msph", line, sizeof line);
    fprintf(stderr, "%s\n", line);
    return msph_error_exit_code(e);
}

/* the XZ kind of the run folder: precision_kind.2D (first item 4 or 8),
 * single precision without the file (a folder of the legacy generator) */
static int folder_xz_kind(int *kind, msph_error *e)
{
    char *text;
    long size;
    *kind = 4;
    if (access("precision_kind.2D", F_OK) != 0)
        return MSPH_OK;
    if (ld_load_file("precision_kind.2D", &text, &size, e) != MSPH_OK)
        return MSPH_EIO;
    ld_reader rd;
    ld_init(&rd, text, size, "precision_kind.2D");
    int st = ld_read_int(&rd, "XZ kind", kind, e);
    int line = rd.ln[0];
    free(text);
    if (st == MSPH_OK && *kind != 4 && *kind != 8)
        st = msph_error_set(e, MSPH_EINPUT, "precision_kind.2D", line,
                            "XZ kind", "must be 4 (single) or 8 (double)");
    return st;
}

/* what the command line asks of a solver run */
struct run_options {
    int quiet;   /* no progress line, no summary */
    int threads; /* --threads N */
    int fast;    /* --fast */
    int checkpoint; /* --checkpoint */
    int resume;     /* --resume */
};

/* the solver build of the run: XZ kind x exact or fast (Makefile) */
static int solve_here(const struct run_options *ro, msph_error *e)
{
    int kind;
    int st = folder_xz_kind(&kind, e);
    if (st != MSPH_OK)
        return st;
    struct msph_solve_options opt = {.progress = !ro->quiet && isatty(2),
                                     .summary = !ro->quiet,
                                     .threads = ro->threads,
                                     .fast = ro->fast,
                                     .checkpoint = ro->checkpoint,
                                     .resume = ro->resume};
    if (ro->fast)
        return kind == 8 ? msph_solve_fast8(&opt, e)
                         : msph_solve_fast4(&opt, e);
    return kind == 8 ? msph_solve_xz8(&opt, e) : msph_solve(&opt, e);
}

/* --threads N: an integer 1..SOLVE_THREADS_MAX */
static int parse_threads(const char *text, int *n)
{
    char *end;
    long v = strtol(text, &end, 10);
    if (end == text || *end != '\0' || v < 1 || v > SOLVE_THREADS_MAX)
        return 0;
    *n = (int)v;
    return 1;
}

/* mkdir -p: PATH and its missing parents; an error names the first
 * folder that cannot be made, or PATH when it exists but is no folder */
static int make_folder(const char *path, msph_error *e)
{
    char buf[4096];
    if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
        return msph_error_set(e, MSPH_EIO, path, 0, NULL,
                              "the folder name is too long");
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/' || p[-1] == '/')
            continue;
        *p = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST)
            return msph_error_set(e, MSPH_EIO, buf, 0, NULL,
                                  "cannot create the folder: %s",
                                  strerror(errno));
        *p = '/';
    }
    if (mkdir(buf, 0777) != 0 && errno != EEXIST)
        return msph_error_set(e, MSPH_EIO, buf, 0, NULL,
                              "cannot create the folder: %s", strerror(errno));
    struct stat sb;
    if (stat(buf, &sb) != 0 || !S_ISDIR(sb.st_mode))
        return msph_error_set(e, MSPH_EIO, buf, 0, NULL,
                              "cannot create the folder: %s",
                              "a file of that name is in the way");
    return MSPH_OK;
}

/* copies deckdir/name into the run folder (the current folder) unless
 * the two are the same folder or the run folder has it already; a name
 * the deck's folder does not hold is left for the solver to report */
static int copy_input(const char *deckdir, const char *name, msph_error *e)
{
    char src[4096], cwd[4096];
    if (getcwd(cwd, sizeof cwd) != NULL && strcmp(cwd, deckdir) == 0)
        return MSPH_OK;
    if (access(name, F_OK) == 0)
        return MSPH_OK;
    snprintf(src, sizeof src, "%s/%s", deckdir, name);
    FILE *in = fopen(src, "rb");
    if (in == NULL)
        return MSPH_OK;
    atomic_file out;
    if (atomic_open(&out, name, e) != MSPH_OK) {
        fclose(in);
        return e->status;
    }
    char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, in)) > 0)
        fwrite(buf, 1, n, out.fp);
    int bad = ferror(in);
    fclose(in);
    if (bad) {
        atomic_close(&out, e);
        remove(name);
        return msph_error_set(e, MSPH_EIO, src, 0, NULL, "cannot read it");
    }
    return atomic_close(&out, e);
}

/* the i-th non-blank line's first word of a generated file, or "" */
static void file_word(const char *file, int i, char *word, size_t n)
{
    char line[1024];
    word[0] = '\0';
    FILE *f = fopen(file, "r");
    if (f == NULL)
        return;
    int k = 0;
    while (fgets(line, sizeof line, f) != NULL) {
        char w[1024];
        if (sscanf(line, "%1023s", w) != 1)
            continue;
        if (++k == i) {
            snprintf(word, n, "%s", w);
            break;
        }
    }
    fclose(f);
}

/* the solver's input files that the generator does not write and that a
 * user keeps beside the deck: the sliding wedge's motion table (fixed
 * name, spec floating-bodies.md 9) and a prescribed paddle motion (the
 * file the deck names, wavemaker line 11; moving-boundaries.md 2); copied
 * from the deck's folder into the run folder (the current folder) */
static int copy_run_inputs(const char *absdeck, msph_error *e)
{
    char deckdir[4096], word[1024];
    snprintf(deckdir, sizeof deckdir, "%s", absdeck);
    char *slash = strrchr(deckdir, '/');
    if (slash == NULL)
        return MSPH_OK;
    *slash = '\0';
    file_word("Tsunami_Landslide.txt", 1, word, sizeof word);
    if (strcmp(word, "1") == 0 &&
        copy_input(deckdir, "Benchmark_4_run30.txt", e) != MSPH_OK)
        return e->status;
    file_word("wavemaker", 1, word, sizeof word);
    if (strcmp(word, "1") == 0) {
        file_word("wavemaker", 2, word, sizeof word);
        if (strcmp(word, "3") == 0) {
            file_word("wavemaker", 11, word, sizeof word);
            if (word[0] != '\0' && strchr(word, '/') == NULL &&
                copy_input(deckdir, word, e) != MSPH_OK)
                return e->status;
        }
    }
    return MSPH_OK;
}

/* msph run DECK [-o FOLDER]: gen and solve in FOLDER (default out/<deck>) */
static int run_deck(const char *deck, const char *folder,
                    const struct run_options *ro, msph_error *e)
{
    char def[4096], absdeck[4096];
    if (folder == NULL) {
        const char *b = strrchr(deck, '/');
        b = b ? b + 1 : deck;
        snprintf(def, sizeof def, "out/%s", b);
        char *dot = strrchr(def + 4, '.');
        if (dot != NULL)
            *dot = '\0';
        folder = def;
    }
    if (realpath(deck, absdeck) == NULL)
        return msph_error_set(e, MSPH_EIO, deck, 0, NULL,
                              "cannot open the deck: %s", strerror(errno));
    int st = make_folder(folder, e);
    if (st != MSPH_OK)
        return st;
    if (msph_gen_run(absdeck, folder, ro->quiet ? NULL : stdout, e) !=
        MSPH_OK) {
        snprintf(e->file, sizeof e->file, "%s", deck);
        return e->status;
    }
    if (chdir(folder) != 0)
        return msph_error_set(e, MSPH_EIO, folder, 0, NULL,
                              "cannot enter the folder: %s", strerror(errno));
    if (copy_run_inputs(absdeck, e) != MSPH_OK)
        return e->status;
    st = solve_here(ro, e);
    if (st == MSPH_OK && !ro->quiet)
        printf("msph: outputs of %s are in %s\n", deck, folder);
    return st;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(stdout);
        return 0;
    }
    if (strcmp(argv[1], "--version") == 0) {
        printf("msph %s\n", MSPH_VERSION);
        return 0;
    }
    msph_error e = {0};
    const char *cmd = argv[1], *deck = NULL, *folder = NULL;
    struct run_options ro = {.threads = 1};
    int solver_opts = 0;
    for (int k = 2; k < argc; k++) {
        if (strcmp(argv[k], "--quiet") == 0 || strcmp(argv[k], "-q") == 0) {
            ro.quiet = 1;
        } else if (strcmp(argv[k], "--fast") == 0) {
            ro.fast = 1;
            solver_opts = 1;
        } else if (strcmp(argv[k], "--checkpoint") == 0) {
            ro.checkpoint = 1;
            solver_opts = 1;
        } else if (strcmp(argv[k], "--resume") == 0) {
            ro.resume = 1;
            solver_opts = 1;
        } else if (strcmp(argv[k], "--threads") == 0) {
            if (k + 1 >= argc || !parse_threads(argv[k + 1], &ro.threads)) {
                fprintf(stderr,
                        "msph: --threads: give a number of threads from 1 "
                        "to %d\n",
                        SOLVE_THREADS_MAX);
                return 2;
            }
            k++;
            solver_opts = 1;
        } else if (strcmp(argv[k], "-o") == 0 && k + 1 < argc) {
            folder = argv[++k];
        } else if (argv[k][0] != '-' && deck == NULL) {
            deck = argv[k];
        } else {
            usage(stderr);
            return 2;
        }
    }
    if (ro.fast && (ro.checkpoint || ro.resume)) {
        fprintf(stderr, "msph: --checkpoint and --resume are exact-mode "
                        "options: not with --fast\n");
        return 2;
    }
    if (ro.resume && strcmp(cmd, "solve") != 0) {
        fprintf(stderr, "msph: --resume continues a run in its folder: "
                        "`msph solve --resume` there\n");
        return 2;
    }
    int st;
    if (strcmp(cmd, "gen") == 0 && deck != NULL && folder == NULL &&
        !solver_opts) {
        st = msph_gen_run(deck, ".", ro.quiet ? NULL : stdout, &e);
    } else if (strcmp(cmd, "solve") == 0 && deck == NULL && folder == NULL) {
        st = solve_here(&ro, &e);
    } else if (strcmp(cmd, "run") == 0 && deck != NULL) {
        st = run_deck(deck, folder, &ro, &e);
    } else {
        usage(stderr);
        return 2;
    }
    return st == MSPH_OK ? 0 : report(&e);
}
