/* gen_size.c -- the particles a deck asks for, counted before they are
 * made (issue 17 item 8): each fill adds an upper bound of its particles
 * (columns x rows x 2 for BCC) before it places any; from a million on the
 * estimate is printed with the memory it takes while generating and the
 * size of IPART, and an estimate this machine cannot hold (MemAvailable of
 * /proc/meminfo, the free space of the output folder) is refused before
 * anything is made or written.  MSPH_GEN_LARGE=1 goes on all the same;
 * MSPH_GEN_MEM_MB sets the memory taken as available (tests). */
#include "gen_checks.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/statvfs.h>

#include "gen_msg.h"

/* the memory available to a new process, in bytes (0: not known) */
static double available_memory(void)
{
    const char *t = getenv("MSPH_GEN_MEM_MB");
    if (t != NULL && atof(t) > 0.0)
        return atof(t) * 1048576.0;
    FILE *f = fopen("/proc/meminfo", "r");
    if (f == NULL)
        return 0.0;
    char line[128];
    double kb = 0.0;
    while (fgets(line, sizeof line, f) != NULL)
        if (strncmp(line, "MemAvailable:", 13) == 0) {
            kb = atof(line + 13);
            break;
        }
    fclose(f);
    return kb * 1024.0;
}

/* the free space of folder dir, in bytes (0: not known) */
static double free_space(const char *dir)
{
    struct statvfs v;
    if (statvfs(dir != NULL ? dir : ".", &v) != 0)
        return 0.0;
    return (double)v.f_bavail * (double)v.f_frsize;
}

int gen_size_check(struct gen_state *g, double n, int line, const char *item)
{
    double np = g->np + n; /* made so far, and this answer's bound */
    double mem = np * GEN_BYTES_PER_PARTICLE;
    double ipart = np * GEN_IPART_BYTES_PER_PARTICLE;
    if (np < GEN_SIZE_ANNOUNCE)
        return MSPH_OK;
    gen_log_printf(g, "msph gen: %s: at most about %.3g particles up to "
                      "here: about %.0f MB of memory while generating, "
                      "%.0f MB of IPART",
                   item, np, mem / 1048576.0, ipart / 1048576.0);
    const char *large = getenv("MSPH_GEN_LARGE");
    if (large != NULL && strcmp(large, "1") == 0)
        return MSPH_OK;
    double avail = available_memory(), disk = free_space(g->outdir);
    if (avail > 0.0 && mem > avail)
        return gen_fail(g, MSPH_ELIMIT, line, item,
                        "about %.3g particles need about %.0f MB while "
                        "generating, more than the %.0f MB this machine has "
                        "available: use a coarser spacing or a smaller "
                        "region (MSPH_GEN_LARGE=1 tries all the same)",
                        np, mem / 1048576.0, avail / 1048576.0);
    if (disk > 0.0 && ipart > disk)
        return gen_fail(g, MSPH_ELIMIT, line, item,
                        "about %.3g particles make an IPART of about %.0f "
                        "MB, more than the %.0f MB free in the output "
                        "folder (MSPH_GEN_LARGE=1 tries all the same)",
                        np, ipart / 1048576.0, disk / 1048576.0);
    return MSPH_OK;
}
