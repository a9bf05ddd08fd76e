/* sort_keys.c -- heap sort of key[1..n] (INTEGER*8) in ascending order,
 * carrying idx along (legacy_f/gen/sort_keys.f, used by the position
 * check of spec particle-generation.md 7).  The same algorithm, so that
 * equal keys end in the same order as in the Fortran. */
#include "gen_checks.h"

void sort_keys(int n, int64_t *key, int *idx)
{
    int i, ir, j, l, it;
    int64_t kt;

    if (n < 2)
        return;
    l = n / 2 + 1;
    ir = n;
    for (;;) {
        if (l > 1) {
            l = l - 1;
            kt = key[l];
            it = idx[l];
        } else {
            kt = key[ir];
            it = idx[ir];
            key[ir] = key[1];
            idx[ir] = idx[1];
            ir = ir - 1;
            if (ir == 1) {
                key[1] = kt;
                idx[1] = it;
                return;
            }
        }
        i = l;
        j = l + l;
        while (j <= ir) {
            if (j < ir) {
                if (key[j] < key[j + 1])
                    j = j + 1;
            }
            if (kt < key[j]) {
                key[i] = key[j];
                idx[i] = idx[j];
                i = j;
                j = j + j;
            } else {
                j = ir + 1;
            }
        }
        key[i] = kt;
        idx[i] = it;
    }
}
