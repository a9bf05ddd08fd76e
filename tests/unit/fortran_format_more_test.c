/* fortran_format_more_test.c -- the C side of
 * tests/test_c_fortran_format_more.sh: reads the lines of
 * fortran_format_more_ref (kind, value) and prints the same line from
 * compat/io/fortran_format (fort_g15_7, fort_iw). */
#include "fortran_format.h"

#include <inttypes.h>
#include <stdio.h>
#include <string.h>

int main(void)
{
    char line[256];
    while (fgets(line, sizeof line, stdin)) {
        if (line[0] == 'f') {
            uint32_t b;
            float f;
            char g[16];
            sscanf(line + 2, "%" SCNx32, &b);
            memcpy(&f, &b, sizeof f);
            fort_g15_7(f, g);
            printf("f %08" PRIX32 "|%s|\n", b, g);
        } else if (line[0] == 'i') {
            long v;
            char i6[7], i12[13];
            sscanf(line + 2, "%ld", &v);
            fort_iw(v, 6, i6);
            fort_iw(v, 12, i12);
            printf("i %ld|%s|%s|\n", v, i6, i12);
        }
    }
    return 0;
}
