/* validate.c -- msph-validate, the measurements of make validate (issues 5
 * and 6, docs/validation.md): the command table, the summary rows and the
 * exit status (0 all rows PASS, 1 a row FAILs, 2 an input cannot be used
 * or the command line is wrong).  The measurements return a status and
 * fill an msph_error; main alone prints it.  The measurements are in
 * microsph_cases.c (issue 5) and thesis_<case>.c (issue 6, the thesis test
 * cases of spec microsph.md 6). */
#include <errno.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "validate.h"

static int nfail;

void vrow(const char *cas, const char *metric, double value, double reference,
          double tolerance)
{
    int pass = fabs(value - reference) <= tolerance; /* NaN fails */
    if (!pass)
        nfail++;
    printf("%s\t%s\t%.6g\t%.6g\t%.6g\t%s\n", cas, metric, value, reference,
           tolerance, pass ? "PASS" : "FAIL");
}

int vfailures(void) { return nfail; }

FILE *vopen_data(const char *outdir, const char *name, msph_error *e)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", outdir, name);
    FILE *f = fopen(path, "w");
    if (!f)
        msph_error_set(e, MSPH_EIO, path, 0, NULL, "cannot write (%s)",
                       strerror(errno));
    return f;
}

struct command {
    const char *name;
    int nmin, nmax; /* number of arguments */
    const char *args;
    int (*fn)(int n, char **arg, msph_error *e);
};

static const struct command commands[] = {
    {"kernels", 1, 1, "OUTDIR", cmd_kernels},
    {"disc", 2, 2, "RUN OUTDIR", cmd_disc},
    {"laplace", 2, 2, "RUN OUTDIR", cmd_laplace},
    {"poiseuille", 2, 3, "RUN OUTDIR [RUN_40x80]", cmd_poiseuille},
    {"couette", 2, 2, "RUN OUTDIR", cmd_couette},
    {"cavity", 3, 3, "RUN OUTDIR GHIA_TSV", cmd_cavity},
    {"dambreak", 3, 3, "RUN OUTDIR MARTIN_MOYCE_TSV", cmd_dambreak},
    {"cylinder", 2, 2, "RUN OUTDIR", cmd_cylinder},
    {"droplet", 2, 4, "OUTDIR RUN [RUN RUN] (coarse to fine)", cmd_droplet},
    {"profiles", 2, 2, "RUN OUTDIR", cmd_profiles},
    {"drop_on_surface", 5, 5, "OUTDIR RUN1 RUN2 RUN3 RUN4 (sigma rising)",
     cmd_drop_on_surface},
    {"parallel_plates", 2, 16, "OUTDIR RUN... (see thesis_parallel_plates.c)",
     cmd_parallel_plates},
};
#define NCOMMANDS (int)(sizeof commands / sizeof commands[0])

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    for (int c = 0; c < NCOMMANDS && argc >= 2; c++) {
        const struct command *k = &commands[c];
        if (strcmp(argv[1], k->name))
            continue;
        int n = argc - 2;
        if (n < k->nmin || n > k->nmax)
            break;
        msph_error e = {0};
        if (k->fn(n, argv + 2, &e) != MSPH_OK) {
            char line[1200];
            if (e.status == MSPH_OK) /* a measurement that filled no record */
                msph_error_set(&e, MSPH_EINPUT, NULL, 0, k->name,
                               "cannot measure");
            msph_error_format(&e, "msph-validate", line, sizeof line);
            fprintf(stderr, "%s\n", line);
            return 2; /* an input cannot be used, whatever the status */
        }
        return nfail ? 1 : 0;
    }
    fprintf(stderr, "usage:\n");
    for (int c = 0; c < NCOMMANDS; c++)
        fprintf(stderr, "  msph-validate %s %s\n", commands[c].name,
                commands[c].args);
    return 2;
}
