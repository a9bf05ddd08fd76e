/* line_reader.c -- text lines read in blocks (line_reader.h). */
#include "line_reader.h"

#include <stdlib.h>
#include <string.h>

/* 256 KiB: the block and its lines stay in the L2 cache while parsed */
#define LR_BLOCK (256 * 1024)

void lr_close(line_reader *r)
{
    if (r->fp != NULL)
        fclose(r->fp);
    free(r->buf);
    memset(r, 0, sizeof *r);
}

/* the first newline or NUL in p[0..n), or NULL */
static const char *terminator(const char *p, size_t n)
{
    const char *nl = memchr(p, '\n', n);
    const char *nul = memchr(p, '\0', nl != NULL ? (size_t)(nl - p) : n);
    return nul != NULL ? nul : nl;
}

/* reads more after buf[end]; 0 = got some, 1 = end of file, -1 = error */
static int fill(line_reader *r)
{
    size_t got = fread(r->buf + r->end, 1, r->cap - r->end, r->fp);
    r->end += got;
    if (got > 0)
        return 0;
    if (ferror(r->fp))
        return -1;
    r->eof = 1;
    return 1;
}

int lr_open(line_reader *r, const char *path)
{
    memset(r, 0, sizeof *r);
    r->fp = fopen(path, "rb");
    if (r->fp == NULL)
        return 1;
    r->cap = LR_BLOCK;
    r->buf = malloc(r->cap);
    if (r->buf == NULL) {
        fclose(r->fp);
        r->fp = NULL;
        return 1;
    }
    /* the first block now, so that an unreadable file (a folder) is
     * refused here, as a whole-file read refuses it */
    if (fill(r) < 0) {
        lr_close(r);
        return 1;
    }
    return 0;
}

int lr_next(line_reader *r, const char **line, size_t *n)
{
    for (;;) {
        const char *p = r->buf + r->beg;
        size_t avail = r->end - r->beg;
        const char *t = terminator(p, avail);
        if (t != NULL) {
            *line = p;
            *n = (size_t)(t - p);
            r->beg += *n + 1;
            return 1;
        }
        if (r->eof) {
            if (avail == 0)
                return 0;
            *line = p;
            *n = avail;
            r->beg = r->end;
            return 1;
        }
        /* the partial line to the front, then more text */
        memmove(r->buf, p, avail);
        r->beg = 0;
        r->end = avail;
        if (r->end == r->cap) {
            /* a line longer than the block: keep its first LR_KEEP bytes
             * and drop the rest up to its terminator, which is put back
             * right after them */
            for (;;) {
                r->end = LR_KEEP;
                int f = fill(r);
                if (f < 0)
                    return -1;
                if (f > 0)
                    break; /* the cut line is the last one */
                const char *u = terminator(r->buf + LR_KEEP, r->end - LR_KEEP);
                if (u != NULL) {
                    size_t rest = (size_t)(r->buf + r->end - u);
                    memmove(r->buf + LR_KEEP, u, rest);
                    r->end = LR_KEEP + rest;
                    break;
                }
            }
            continue;
        }
        if (fill(r) < 0)
            return -1;
    }
}
