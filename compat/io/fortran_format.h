/* fortran_format.h -- the text layouts of gfortran's formatted and
 * list-directed output that the legacy files use, byte for byte
 * (spec file-formats.md 1.1, 1.2).
 *
 * Each writer fills a field of fixed width followed by a NUL; fields are
 * concatenated to form a record.  Values are correctly rounded from their
 * exact binary value (as gfortran does, through the C library). */
#ifndef MSPH_FORTRAN_FORMAT_H
#define MSPH_FORTRAN_FORMAT_H

/* E16.8: "  0.10021974E+04", " -0.15000000E-01", "  0.00000000E+00",
 * "-0.00000000E+00" (negative zero), "  0.10000000+101" (3-digit
 * exponent).  A REAL*4 value is passed widened (exactly) to double. */
void fort_e16_8(double v, char out[17]);

/* the same bytes through the C library's %e alone: the slow, obvious
 * reference of fort_e16_8 (which falls back on it for doubtful values) */
void fort_e16_8_ref(double v, char out[17]);

/* one record of n E16.8 fields and its newline, no NUL: out needs
 * 16 n + 1 bytes; returns 16 n + 1 */
int fort_e16_8_record(const double *v, int n, char *out);

/* ES13.7: "3.0000000E-02" */
void fort_es13_7(double v, char out[14]);

/* G15.7 of a REAL(4) (values in the generator's messages): for about
 * 0.1 <= |x| < 1e7 the F form with 7 significant digits in 11 columns plus
 * 4 blanks ("   1.000000    ", "  0.1000000    ", "   9999999.    "), zero
 * "   0.000000    ", otherwise E15.7 ("  0.9999999E-01").  The bounds are
 * gfortran's, evaluated in REAL(4): 0.99999994 prints as "   1.000000    ",
 * 0.099999994 as "  0.1000000    ". */
void fort_g15_7(float v, char out[16]);

/* I8: right-justified in 8 */
void fort_i8(long v, char out[9]);

/* Iw, 1 <= w <= 40: right-justified in w, w asterisks when the number
 * does not fit (I6 of NORMALS.init, I12 of precision_kind.2D); out has
 * w+1 bytes */
void fort_iw(long v, int w, char *out);

/* list-directed default INTEGER: one blank + right-justified in 11 */
void fort_list_int(long v, char out[13]);

/* list-directed REAL(4): 17 characters, 9 significant digits, fixed form
 * "   2.00000000    " for 0.1 <= |x| < 1e9 and 0, else exponent form
 * "   3.90322953E-02" */
void fort_list_real4(float v, char out[18]);

/* list-directed REAL(8): 26 characters, 17 significant digits, fixed form
 * "   1.0000000000000000     " for 0.1 <= |x| < 1e17 and 0, else
 * "   9.9999999999999992E-002" */
void fort_list_real8(double v, char out[27]);

/* list-directed character item: one blank, then the text */
void fort_list_char(const char *s, char *out, int outsz);

#endif /* MSPH_FORTRAN_FORMAT_H */
