/* msph_eq.c -- Micro-SPH block: s[0..n-1] is the word, ignoring the case
 * of ASCII letters on both sides (legacy_f/gen/msph_eq.f). */
#include <string.h>

#include "gen_msph.h"

static int upper(unsigned char c)
{
    return (c >= 'a' && c <= 'z') ? c - 32 : c;
}

int msph_eq(const char *s, int n, const char *word)
{
    if ((size_t)n != strlen(word))
        return 0;
    for (int j = 0; j < n; j++)
        if (upper((unsigned char)s[j]) != upper((unsigned char)word[j]))
            return 0;
    return 1;
}
