/* validate.h -- the interface between msph-validate's main (validate.c)
 * and its measurements (issues 5 and 6, docs/validation.md).
 *
 * Every subcommand reads what a run (or a solver routine) produced, prints
 * one summary row per metric with vrow(), tab-separated
 *     case  metric  value  reference  tolerance  status
 * (status PASS when |value - reference| <= tolerance), writes the data of
 * the case's plot into its output folder, and returns MSPH_OK, or an
 * msph_error status (compat/io/msph_error.h) with the record e filled when
 * an input cannot be used; main prints the record.  Informative numbers
 * that have no pass/fail go to stderr (make validate keeps them in the
 * case's log). */
#ifndef MSPH_VALIDATE_H
#define MSPH_VALIDATE_H

#include <stdio.h>

#include "util.h"

/* one summary row; a NaN value FAILs */
void vrow(const char *cas, const char *metric, double value, double reference,
          double tolerance);

/* the number of rows that FAILed so far */
int vfailures(void);

/* OUTDIR/NAME opened for writing; NULL with e set (MSPH_EIO) when it
 * cannot be */
FILE *vopen_data(const char *outdir, const char *name, msph_error *e);

/* the subcommands: arg[0..n-1] are the arguments after the command name,
 * n within the limits of the command's line in validate.c */
int cmd_kernels(int n, char **arg, msph_error *e);
int cmd_disc(int n, char **arg, msph_error *e);
int cmd_laplace(int n, char **arg, msph_error *e);
int cmd_poiseuille(int n, char **arg, msph_error *e);
int cmd_couette(int n, char **arg, msph_error *e);
int cmd_cavity(int n, char **arg, msph_error *e);
int cmd_dambreak(int n, char **arg, msph_error *e);
int cmd_cylinder(int n, char **arg, msph_error *e);
int cmd_droplet(int n, char **arg, msph_error *e);
int cmd_profiles(int n, char **arg, msph_error *e);
int cmd_drop_on_surface(int n, char **arg, msph_error *e);
int cmd_parallel_plates(int n, char **arg, msph_error *e);

#endif /* MSPH_VALIDATE_H */
