/* fast_io_gf.c -- the C side of tests/test_fast_io_gfortran.sh (issue 15):
 *   fast_io_gf gen [FIELDS]  prints the test lines (fast_io_gf_ref.f90 has
 *                            the layout): REAL(4) and REAL(8) values
 *                            (random over every exponent, log-uniform over
 *                            the fast range, ties and near ties of the 8th
 *                            digit, powers of ten, next-decade values) and
 *                            fields to read (random E16.8 text, float
 *                            rounding midpoints, the lines of FIELDS);
 *   fast_io_gf run           answers each line as fast_io_gf_ref does, with
 *                            compat/io's fort_e16_8 and fort_read_real4/8.
 * The two answers must be byte-identical. */
#include "fortran_format.h"
#include "fortran_read.h"

#include <inttypes.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint64_t rng_state = 0x2545F4914F6CDD1Du;

static uint64_t rnd(void) /* splitmix64 */
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}

static double rnd_unit(void) { return (double)(rnd() >> 11) * 0x1p-53; }

static void put_f(float x)
{
    uint32_t b;
    memcpy(&b, &x, sizeof b);
    if (isfinite(x))
        printf("f %08" PRIX32 "\n", b);
}

static void put_d(double x)
{
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    if (isfinite(x))
        printf("d %016" PRIX64 "\n", b);
}

static void put_field(const char *f) { printf("r %-16.16s\n", f); }

/* x and 2 neighbours either side, double and float */
static void put_around(double x)
{
    double lo = x, hi = x;
    float flo = (float)x, fhi = (float)x;
    put_d(x);
    put_f(flo);
    for (int k = 0; k < 2; k++) {
        put_d(lo = nextafter(lo, 0));
        put_d(hi = nextafter(hi, INFINITY));
        put_f(flo = nextafterf(flo, 0));
        put_f(fhi = nextafterf(fhi, INFINITY));
    }
}

static void gen(const char *fields)
{
    char f[40];
    for (long i = 0; i < 150000; i++) {
        uint32_t b = (uint32_t)rnd();
        float x;
        memcpy(&x, &b, sizeof x);
        put_f(x);
        double d = pow(10.0, -25.0 + 60.0 * rnd_unit());
        put_d(rnd() & 1 ? -d : d);
        put_f((float)d);
        uint64_t b8 = rnd();
        memcpy(&d, &b8, sizeof d);
        put_d(d);
    }
    for (long i = 0; i < 20000; i++) {
        double t = (double)(10000000 + rnd() % 90000000) * 10.0 + 5.0;
        put_around(t * pow(10.0, (int)(rnd() % 8)));
        put_around(t / pow(10.0, 1 + (int)(rnd() % 8)));
        put_f((float)(4000000 + rnd() % 12777216) / 4.0f);
        snprintf(f, sizeof f, "%.1fe%d", (double)(10000000 + rnd() % 90000000) + 0.5,
                 (int)(rnd() % 50) - 25);
        put_around(strtod(f, NULL));
    }
    for (int e = -45; e <= 45; e++) {
        snprintf(f, sizeof f, "1e%d", e);
        put_around(strtod(f, NULL));
        snprintf(f, sizeof f, "9.99999995e%d", e);
        put_around(strtod(f, NULL));
        snprintf(f, sizeof f, "9.9999999e%d", e);
        put_around(strtod(f, NULL));
    }
    put_d(0.0);
    put_d(-0.0);
    put_f(0.0f);
    put_f(-0.0f);
    for (long i = 0; i < 100000; i++) {
        snprintf(f, sizeof f, "%s0.%08" PRIu64 "E%c%02d", rnd() & 1 ? " -" : "  ",
                 rnd() % 100000000u, rnd() & 1 ? '-' : '+', (int)(rnd() % 100));
        put_field(f);
        fort_e16_8(pow(10.0, -25.0 + 60.0 * rnd_unit()), f);
        put_field(f);
    }
    for (long i = 0; i < 50000; i++) {
        int j = (int)(rnd() % 7);
        float y = (float)(pow(10.0, j) * (1.0 + 9.0 * rnd_unit()));
        double my = ((double)y + (double)nextafterf(y, INFINITY)) / 2;
        snprintf(f, sizeof f, "%16.*f", 14 - j, my);
        put_field(f);
        snprintf(f, sizeof f, "%16.9e", my);
        put_field(f);
    }
    if (fields != NULL) {
        FILE *fp = fopen(fields, "r");
        char line[256];
        while (fp != NULL && fgets(line, sizeof line, fp)) {
            line[strcspn(line, "\n")] = '\0';
            put_field(line);
        }
        if (fp != NULL)
            fclose(fp);
    }
}

static void run(void)
{
    char line[128], out[17];
    while (fgets(line, sizeof line, stdin)) {
        if (line[0] == 'f') {
            uint32_t b = (uint32_t)strtoul(line + 2, NULL, 16);
            float x;
            memcpy(&x, &b, sizeof x);
            fort_e16_8(x, out);
            puts(out);
        } else if (line[0] == 'd') {
            uint64_t b = strtoull(line + 2, NULL, 16);
            double x;
            memcpy(&x, &b, sizeof x);
            fort_e16_8(x, out);
            puts(out);
        } else if (line[0] == 'r') {
            char fld[17];
            memset(fld, ' ', 16);
            size_t n = strcspn(line + 2, "\n");
            memcpy(fld, line + 2, n < 16 ? n : 16);
            fld[16] = '\0';
            float x4;
            double x8;
            uint32_t b4;
            uint64_t b8;
            if (fort_read_real4(fld, 16, 8, &x4) == 0) {
                memcpy(&b4, &x4, sizeof b4);
                printf("%08" PRIX32, b4);
            } else {
                printf("ERR");
            }
            if (fort_read_real8(fld, 16, 8, &x8) == 0) {
                memcpy(&b8, &x8, sizeof b8);
                printf("|%016" PRIX64 "\n", b8);
            } else {
                printf("|ERR\n");
            }
        }
    }
}

int main(int argc, char **argv)
{
    if (argc >= 2 && strcmp(argv[1], "gen") == 0)
        gen(argc >= 3 ? argv[2] : NULL);
    else if (argc == 2 && strcmp(argv[1], "run") == 0)
        run();
    else {
        fprintf(stderr, "usage: fast_io_gf gen [FIELDS] | fast_io_gf run\n");
        return 2;
    }
    return 0;
}
