/* fortran_read.h -- gfortran's formatted input of a real number with an
 * Ew.d / Fw.d edit descriptor (the fixed-field reads of IPART, PART_* and
 * RESTART, spec file-formats.md 2.2, 3.5): blanks are ignored (BLANK =
 * 'NULL'), an all-blank field is 0, exponent letters E, D, Q or a sign
 * right after the digits, and a field without a decimal point has d
 * implied decimals.  The value is rounded once, from the decimal text to
 * the target type. */
#ifndef MSPH_FORTRAN_READ_H
#define MSPH_FORTRAN_READ_H

/* field[0..w-1] with d implied decimals; 0 = converted, 1 = not a number */
int fort_read_real4(const char *field, int w, int d, float *v);
int fort_read_real8(const char *field, int w, int d, double *v);

/* the same through normalise + strtof/strtod alone: the slow, obvious
 * reference (fort_read_real4/8 use it for every field the fast path does
 * not take) */
int fort_read_real4_ref(const char *field, int w, int d, float *v);
int fort_read_real8_ref(const char *field, int w, int d, double *v);

/* the fast path alone: 0 = converted (the value fort_read_real4/8 give),
 * 1 = not taken (blank, unusual or doubtful fields; use fort_read_real4/8,
 * which decide).  Never converts a blank field and never gives a NaN. */
int fort_read_real4_quick(const char *field, int w, int d, float *v);
int fort_read_real8_quick(const char *field, int w, int d, double *v);

/* an Iw field: blanks ignored, all blank = 0; 0 = converted, 1 = not */
int fort_read_int(const char *field, int w, long *v);

#endif /* MSPH_FORTRAN_READ_H */
