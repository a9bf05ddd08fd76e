/* state_table.c -- prints the table of the solver state
 * (src_c/state/sph_fields.h) as the compiler expands its X-macro lists,
 * for tests/test_state_table.sh, which compares it with legacy_f/common.2D.
 * One line per item, tab-separated:
 *   param  NAME VALUE
 *   block  NAME scalar|array SIZE      (sizeof of the C struct of the block)
 *   field  NAME TYPE RANGE OFFSET SIZE ELEMENT_SIZE MEANING UNIT
 * a field belonging to the block line above it; OFFSET and SIZE are those
 * of the member in the struct laid over the COMMON block (sph_blocks.h,
 * compat/bind/common_2d.h).  Kind-dependent: xz_t is 4 or 8 bytes. */
#include <stddef.h>
#include <stdio.h>

#include "common_2d.h"

#define PRINT_PARAM(f, c, v, meaning) printf("param\t%s\t%d\n", #f, (int)(c));

#define PRINT_FIELD(type, name, range, meaning, unit)                          \
    printf("field\t%s\t%s\t%s\t%zu\t%zu\t%zu\t%s\t%s\n", #name, #type,         \
           SPH_RANGE_##range, offsetof(blk_t, name),                           \
           sizeof(((blk_t *)0)->name), sizeof(type), meaning, unit);

#define PRINT_SCALAR_BLOCK(block, member, LIST)                                \
    {                                                                          \
        typedef struct sph_##block blk_t;                                      \
        printf("block\t%s\tscalar\t%zu\n", #block, sizeof(blk_t));             \
        LIST(PRINT_FIELD)                                                      \
    }

#define PRINT_ARRAY_BLOCK(block, LIST)                                         \
    {                                                                          \
        typedef struct common_##block blk_t;                                   \
        printf("block\t%s\tarray\t%zu\n", #block, sizeof(blk_t));              \
        LIST(PRINT_FIELD)                                                      \
    }

int main(void)
{
    SPH_PARAMS(PRINT_PARAM)
    SPH_BLOCKS(PRINT_SCALAR_BLOCK, PRINT_ARRAY_BLOCK)
    return 0;
}
