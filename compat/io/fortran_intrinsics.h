/* fortran_intrinsics.h -- the Fortran intrinsics the legacy code uses on
 * reals, with gfortran's results on x86-64 (spec particle-generation.md 1:
 * nint rounds half away from zero, int truncates), defined for every
 * argument so that C code stays free of undefined behaviour where the
 * Fortran gets a machine result (out-of-range conversions).
 *
 *   fort_nint_r8     NINT of a REAL*8: lround, then the low 32 bits
 *   fort_int_r8      INT (-> INTEGER): truncation; NaN or out of range
 *                    give -2^31
 *   fort_int8_r8     INT(x, 8): truncation; NaN or out of range: -2^63
 *   fort_ceiling_r8  CEILING (-> INTEGER): INT(x), plus 1 when below x
 *   fort_min/max_r8, fort_min/max_r4   MIN, MAX of two reals (the SSE
 *                    minsd/maxss result a < b ? a : b; the legacy uses do
 *                    not depend on which of two equal values is returned)
 *   fort_i8_add, fort_i8_mul   INTEGER*8 arithmetic, wrapping
 * The out-of-range results are those of the cvttsd2si instruction that
 * gfortran emits.  (The REAL*4 NINT is fort_nint in fortran_math.h.) */
#ifndef MSPH_FORTRAN_INTRINSICS_H
#define MSPH_FORTRAN_INTRINSICS_H

#include <math.h>
#include <stdint.h>

/* INT(x) of a REAL*8 (a REAL*4 argument is widened exactly) */
static inline int fort_int_r8(double x)
{
    if (!(x > -2147483649.0 && x < 2147483648.0))
        return INT32_MIN;
    return (int)x;
}

/* INT(x, 8) */
static inline int64_t fort_int8_r8(double x)
{
    if (!(x >= -9223372036854775808.0 && x < 9223372036854775808.0))
        return INT64_MIN;
    return (int64_t)x;
}

/* NINT(x) of a REAL*8 */
static inline int fort_nint_r8(double x)
{
    long r = lround(x);
    return (int)(uint32_t)(unsigned long)r;
}

/* CEILING(x) of a REAL*8, default INTEGER result */
static inline int fort_ceiling_r8(double x)
{
    int i = fort_int_r8(x);
    if ((double)i < x)
        i = (int)((uint32_t)i + 1u);
    return i;
}

/* MIN / MAX of two reals */
static inline double fort_min_r8(double a, double b)
{
    return a < b ? a : b;
}
static inline double fort_max_r8(double a, double b)
{
    return a > b ? a : b;
}
static inline float fort_min_r4(float a, float b)
{
    return a < b ? a : b;
}
static inline float fort_max_r4(float a, float b)
{
    return a > b ? a : b;
}

/* wrapping INTEGER*8 arithmetic (gfortran's two's-complement result) */
static inline int64_t fort_i8_add(int64_t a, int64_t b)
{
    return (int64_t)((uint64_t)a + (uint64_t)b);
}
static inline int64_t fort_i8_mul(int64_t a, int64_t b)
{
    return (int64_t)((uint64_t)a * (uint64_t)b);
}

#endif /* MSPH_FORTRAN_INTRINSICS_H */
