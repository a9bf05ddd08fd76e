/* unit.h -- tiny assertion helpers of the C unit tests: each check prints
 * "PASS name" or "FAIL name: detail" (the lines tests/run_tests.sh counts)
 * and the program exits with the number of failures. */
#ifndef MSPH_UNIT_H
#define MSPH_UNIT_H

#include <math.h>
#include <stdio.h>

static int unit_failures = 0;

/* |got - want| <= tol */
static inline void check_close(const char *name, double got, double want,
                               double tol)
{
    if (fabs(got - want) <= tol) {
        printf("PASS %s (%.9g vs %.9g)\n", name, got, want);
    } else {
        printf("FAIL %s: got %.9g, want %.9g (tolerance %g)\n", name, got,
               want, tol);
        unit_failures++;
    }
}

static inline void check_true(const char *name, int ok, const char *detail)
{
    if (ok) {
        printf("PASS %s\n", name);
    } else {
        printf("FAIL %s: %s\n", name, detail);
        unit_failures++;
    }
}

#endif /* MSPH_UNIT_H */
