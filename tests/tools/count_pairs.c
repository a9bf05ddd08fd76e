/* count_pairs.c -- the pair evaluations of one force evaluation, estimated
 * from a particle configuration, for make bench (tests/tools/bench.sh;
 * issue 15 item 4).  The solvers do not count their pairs; this tool counts
 * the pairs that the pair loop of spec algorithm.md 5.2 visits and that
 * pass the interaction test of 5.4 (1e-18 < r^2 < 4h^2): fluid-fluid and
 * boundary-fluid pairs, each once, boundary-boundary pairs never (the
 * floating-body variants of 13.4 are not counted).  Boundary particles are
 * 1..nb (spec file-formats.md 3.1), h, np, nb are INDAT lines 25-27
 * (file-formats.md 2.1); the particle file (IPART, PART_*, EPART) has np
 * lines of 7E16.8 fields x z u w rho p m, of which x and z are used.
 *
 * The distances are computed in double from the printed positions, not in
 * the solvers' single precision: an estimate, exact up to pairs at r = 2h
 * within the rounding.  A cell list of side 2h and a half stencil (self, E,
 * N, NE, NW) finds the pairs; --all counts over all pairs, O(np^2), as a
 * check of the cell list (tests/test_count_pairs.sh).
 *
 * usage: count_pairs [--all] INDAT PARTICLE_FILE
 * prints: pairs=N fluid_fluid=N boundary_fluid=N np=N nb=N h=H
 * exit status 0, or 1 with a message on stderr. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define R2_MIN 1e-18 /* the lower bound of the interaction test (5.4) */

struct config {
    long np, nb;
    double h;
    double *x, *z;
};

/* INDAT lines 25 (h), 26 (np), 27 (nb) */
static int read_indat(const char *path, struct config *c)
{
    FILE *f = fopen(path, "r");
    if (f == NULL)
        return 0;
    char line[256];
    int n = 0, got = 0;
    while (fgets(line, sizeof line, f) != NULL && ++n <= 27) {
        if (n == 25)
            got += sscanf(line, "%lf", &c->h) == 1;
        else if (n == 26)
            got += sscanf(line, "%ld", &c->np) == 1;
        else if (n == 27)
            got += sscanf(line, "%ld", &c->nb) == 1;
    }
    fclose(f);
    return got == 3 && c->h > 0 && c->np > 0 && c->nb >= 0 && c->nb <= c->np;
}

static int read_particles(const char *path, struct config *c)
{
    FILE *f = fopen(path, "r");
    if (f == NULL)
        return 0;
    c->x = malloc(sizeof *c->x * (size_t)c->np);
    c->z = malloc(sizeof *c->z * (size_t)c->np);
    if (c->x == NULL || c->z == NULL) {
        fclose(f);
        return 0;
    }
    char line[512];
    long k = 0;
    while (k < c->np && fgets(line, sizeof line, f) != NULL)
        if (sscanf(line, "%lf %lf", &c->x[k], &c->z[k]) == 2)
            k++;
    fclose(f);
    return k == c->np;
}

/* the interaction test of one pair (5.4) */
static inline int interacts(const struct config *c, long i, long j, double r2max)
{
    double dx = c->x[i] - c->x[j], dz = c->z[i] - c->z[j];
    double r2 = dx * dx + dz * dz;
    return r2 > R2_MIN && r2 < r2max;
}

/* a visited pair: not boundary-boundary (5.2) */
static inline void tally(const struct config *c, long i, long j, long long *ff,
                         long long *bf)
{
    int bi = i < c->nb, bj = j < c->nb;
    if (bi && bj)
        return;
    if (bi || bj)
        (*bf)++;
    else
        (*ff)++;
}

static void count_all(const struct config *c, long long *ff, long long *bf)
{
    double r2max = 4 * c->h * c->h;
    for (long i = 0; i < c->np; i++)
        for (long j = i + 1; j < c->np; j++)
            if (interacts(c, i, j, r2max))
                tally(c, i, j, ff, bf);
}

/* cells of side 2h over the bounding box; start[c]..start[c+1] indexes the
 * particles of cell c in idx */
static int count_cells(const struct config *c, long long *ff, long long *bf)
{
    double r2max = 4 * c->h * c->h, side = 2 * c->h;
    double x0 = c->x[0], x1 = c->x[0], z0 = c->z[0], z1 = c->z[0];
    for (long k = 1; k < c->np; k++) {
        x0 = fmin(x0, c->x[k]);
        x1 = fmax(x1, c->x[k]);
        z0 = fmin(z0, c->z[k]);
        z1 = fmax(z1, c->z[k]);
    }
    long ncx = (long)((x1 - x0) / side) + 1, ncz = (long)((z1 - z0) / side) + 1;
    long nc = ncx * ncz;
    long *cell = malloc(sizeof *cell * (size_t)c->np);
    long *start = calloc((size_t)nc + 1, sizeof *start);
    long *idx = malloc(sizeof *idx * (size_t)c->np);
    if (cell == NULL || start == NULL || idx == NULL) {
        free(cell), free(start), free(idx);
        return 0;
    }
    for (long k = 0; k < c->np; k++) {
        long ic = (long)((c->x[k] - x0) / side), kc = (long)((c->z[k] - z0) / side);
        if (ic >= ncx)
            ic = ncx - 1;
        if (kc >= ncz)
            kc = ncz - 1;
        cell[k] = ic + kc * ncx;
        start[cell[k] + 1]++;
    }
    for (long q = 0; q < nc; q++)
        start[q + 1] += start[q];
    long *fill = malloc(sizeof *fill * (size_t)nc);
    if (fill == NULL) {
        free(cell), free(start), free(idx);
        return 0;
    }
    memcpy(fill, start, sizeof *fill * (size_t)nc);
    for (long k = 0; k < c->np; k++)
        idx[fill[cell[k]]++] = k;
    free(fill);
    /* the half stencil: E, N, NE, NW (self visits separately) */
    static const int sx[4] = {1, 0, 1, -1}, sz[4] = {0, 1, 1, 1};
    for (long kc = 0; kc < ncz; kc++)
        for (long ic = 0; ic < ncx; ic++) {
            long q = ic + kc * ncx;
            for (long a = start[q]; a < start[q + 1]; a++)
                for (long b = a + 1; b < start[q + 1]; b++)
                    if (interacts(c, idx[a], idx[b], r2max))
                        tally(c, idx[a], idx[b], ff, bf);
            for (int s = 0; s < 4; s++) {
                long in = ic + sx[s], kn = kc + sz[s];
                if (in < 0 || in >= ncx || kn >= ncz)
                    continue;
                long qn = in + kn * ncx;
                for (long a = start[q]; a < start[q + 1]; a++)
                    for (long b = start[qn]; b < start[qn + 1]; b++)
                        if (interacts(c, idx[a], idx[b], r2max))
                            tally(c, idx[a], idx[b], ff, bf);
            }
        }
    free(cell), free(start), free(idx);
    return 1;
}

int main(int argc, char **argv)
{
    int all = argc == 4 && strcmp(argv[1], "--all") == 0;
    if (argc != 3 + all) {
        fprintf(stderr, "usage: count_pairs [--all] INDAT PARTICLE_FILE\n");
        return 1;
    }
    struct config c = {0};
    if (!read_indat(argv[1 + all], &c)) {
        fprintf(stderr, "count_pairs: %s: no h, np, nb in lines 25-27\n", argv[1 + all]);
        return 1;
    }
    if (!read_particles(argv[2 + all], &c)) {
        fprintf(stderr, "count_pairs: %s: cannot read %ld particles\n", argv[2 + all], c.np);
        return 1;
    }
    long long ff = 0, bf = 0;
    if (all)
        count_all(&c, &ff, &bf);
    else if (!count_cells(&c, &ff, &bf)) {
        fprintf(stderr, "count_pairs: out of memory\n");
        return 1;
    }
    printf("pairs=%lld fluid_fluid=%lld boundary_fluid=%lld np=%ld nb=%ld h=%.9g\n",
           ff + bf, ff, bf, c.np, c.nb, c.h);
    free(c.x), free(c.z);
    return 0;
}
