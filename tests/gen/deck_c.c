/* deck_c.c -- driver for tests/test_c_deck_reader.sh: the same five reads
 * as deck_native.f90 and deck_mine.f, done by the C reader
 * (compat/io/list_directed.c) on the file argv[1].  Results as deck_mine
 * prints them; an error is printed as legacy_f's generator prints it
 * ("SPHYSICSgen_2D: <stdin> line N: item: what"), exit status 1.
 * With -t: one value per input line is converted as I, R and D
 * (ld_conv_*), for the comparison with gfortran's internal READ. */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "list_directed.h"

static uint32_t bits4(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

static uint64_t bits8(double d)
{
    uint64_t b;
    memcpy(&b, &d, sizeof b);
    return b;
}

static int fail(const msph_error *e)
{
    char line[1024];
    msph_error_format(e, "SPHYSICSgen_2D", line, sizeof line);
    fprintf(stderr, "%s\n", line);
    return 1;
}

static int tokens(void)
{
    char line[1024];
    while (fgets(line, sizeof line, stdin)) {
        int n = (int)strlen(line), iv;
        float r;
        double d;
        if (n > 0 && line[n - 1] == '\n')
            line[--n] = '\0';
        if (ld_conv_int(line, n, &iv) == 0)
            printf("I %d", iv);
        else
            printf("I x");
        if (ld_conv_real4(line, n, &r) == 0)
            printf(" R %08" PRIX32, bits4(r));
        else
            printf(" R x");
        if (ld_conv_real8(line, n, &d) == 0)
            printf(" D %016" PRIX64 "\n", bits8(d));
        else
            printf(" D x\n");
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 2 && strcmp(argv[1], "-t") == 0)
        return tokens();
    if (argc != 2) {
        fprintf(stderr, "usage: deck_c FILE | deck_c -t < TOKENS\n");
        return 2;
    }
    char *text;
    long size;
    msph_error e = {0};
    if (ld_load_file(argv[1], &text, &size, &e) != MSPH_OK)
        return fail(&e);
    ld_reader rd;
    ld_init(&rd, text, size, "<stdin>");
    int rc = 1;
    if (ld_read(&rd, "I", "q1", &e) != MSPH_OK)
        goto out;
    printf("R1 %d\n", rd.vi[0]);
    if (ld_read(&rd, "RI", "q2", &e) != MSPH_OK)
        goto out;
    printf("R2 %08" PRIX32 " %d\n", bits4(rd.vr[0]), rd.vi[1]);
    if (ld_read(&rd, "DD", "q3", &e) != MSPH_OK)
        goto out;
    printf("R3 %016" PRIX64 " %016" PRIX64 "\n", bits8(rd.vd[0]),
           bits8(rd.vd[1]));
    if (ld_read(&rd, "RRR", "q4", &e) != MSPH_OK)
        goto out;
    printf("R4 %08" PRIX32 " %08" PRIX32 " %08" PRIX32 "\n", bits4(rd.vr[0]),
           bits4(rd.vr[1]), bits4(rd.vr[2]));
    if (ld_read(&rd, "III", "q5", &e) != MSPH_OK)
        goto out;
    printf("R5 %d %d %d\n", rd.vi[0], rd.vi[1], rd.vi[2]);
    rc = 0;
out:
    free(text);
    return rc == 0 ? 0 : fail(&e);
}
