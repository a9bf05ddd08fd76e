/* fortran_read_test.c -- the C side of the formatted-input test: reads
 * the lines of fortran_read_ref and prints them again from
 * compat/io/fortran_read (E16.8 into REAL*4 and REAL*8). */
#include <inttypes.h>
#include <stdio.h>
#include <string.h>

#include "fortran_read.h"

int main(void)
{
    char line[128];
    while (fgets(line, sizeof line, stdin)) {
        if (strlen(line) < 17)
            continue;
        char field[17];
        memcpy(field, line, 16);
        field[16] = '\0';
        float f;
        double d;
        char h4[16] = "ERR", h8[24] = "ERR";
        if (fort_read_real4(field, 16, 8, &f) == 0) {
            uint32_t b;
            memcpy(&b, &f, 4);
            snprintf(h4, sizeof h4, "%08" PRIX32, b);
        }
        if (fort_read_real8(field, 16, 8, &d) == 0) {
            uint64_t b;
            memcpy(&b, &d, 8);
            snprintf(h8, sizeof h8, "%016" PRIX64, b);
        }
        printf("%s|%s|%s|\n", field, h4, h8);
    }
    return 0;
}
