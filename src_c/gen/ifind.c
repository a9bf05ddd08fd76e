/* ifind.c -- first position of the value k in the ascending array
 * key[1..n], n+1 if k is larger than every key; the caller checks
 * equality (legacy_f/gen/ifind.f, for the position check of spec
 * particle-generation.md 7). */
#include "gen_checks.h"

int ifind(int n, const int64_t *key, int64_t k)
{
    int lo = 1, hi = n + 1, mid;

    while (lo < hi) {
        mid = (int)(((long)lo + hi) / 2);
        if (key[mid] < k)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}
