/* fortran_math.h -- Fortran intrinsics whose C spelling is not obvious,
 * with gfortran's arithmetic (spec algorithm.md 1.2, 17.0). */
#ifndef MSPH_FORTRAN_MATH_H
#define MSPH_FORTRAN_MATH_H

#include <math.h>

/* x**n for an integer n: binary exponentiation in the order of gfortran's
 * integer power (for n = 7: (x*x^2)*x^4) */
static inline float fort_powi(float x, int n)
{
    int m = n < 0 ? -n : n;
    float y = (m % 2) ? x : 1.0f;
    while (m >>= 1) {
        x = x * x;
        if (m % 2)
            y = y * x;
    }
    return n < 0 ? 1.0f / y : y;
}

/* NINT: nearest integer, halves away from zero */
static inline int fort_nint(float x)
{
    return (int)lroundf(x);
}

#endif /* MSPH_FORTRAN_MATH_H */
