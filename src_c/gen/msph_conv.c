/* msph_conv.c -- Micro-SPH block: value j of a keyword, the field
 * tok[0..n-1] (no separators, no repeat count), converted as the deck's
 * answers are (compat ld_conv_value, deck_conv): 'I' integer (no decimal
 * point or exponent), 'R' REAL*4, 'D' REAL*8; non-finite reals and fields with '*' or
 * longer than LD_TOKEN_MAX characters are refused (legacy_f/gen/msph_conv.f). */
#include "gen_msph.h"

int msph_conv(struct gen_state *g, char type, const char *tok, int n, int j,
              const char *item)
{
    return ld_conv_value(&g->rd, type, tok, n, j, 0, item, g->err);
}
