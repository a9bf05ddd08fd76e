/* fortran_format_test.c -- the C side of tests/test_c_fortran_format.sh:
 * reads the lines of fortran_format_ref (kind, bits in hex, ...) and
 * prints the same line from compat/io/fortran_format, so that the two
 * outputs can be compared byte for byte. */
#include "fortran_format.h"

#include <inttypes.h>
#include <stdio.h>
#include <string.h>

int main(void)
{
    char line[256];
    while (fgets(line, sizeof line, stdin)) {
        char e16[17], es13[14], ld[27];
        if (line[0] == 'f') {
            uint32_t b;
            float f;
            sscanf(line + 2, "%" SCNx32, &b);
            memcpy(&f, &b, sizeof f);
            fort_e16_8(f, e16);
            fort_es13_7(f, es13);
            char l4[18];
            fort_list_real4(f, l4);
            printf("f %08" PRIX32 "|%s|%s|%s|\n", b, e16, es13, l4);
        } else if (line[0] == 'd') {
            uint64_t b;
            double d;
            sscanf(line + 2, "%" SCNx64, &b);
            memcpy(&d, &b, sizeof d);
            fort_e16_8(d, e16);
            fort_es13_7(d, es13);
            fort_list_real8(d, ld);
            printf("d %016" PRIX64 "|%s|%s|%s|\n", b, e16, es13, ld);
        }
    }
    return 0;
}
