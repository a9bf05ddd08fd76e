/* line_reader.h -- the lines of a text file read in blocks that stay in
 * the cache (the particle files IPART / PART_*, spec file-formats.md 2.2,
 * 3.1: 113 bytes a line, up to 10^8 bytes), with the line rules the
 * whole-file reading of read_particles_2d used: a line ends at a newline,
 * at a NUL or at the end of the file; a file that ends with a terminator
 * has no empty line after it.  Lines longer than LR_KEEP bytes are cut to
 * their first LR_KEEP (the rest is never looked at). */
#ifndef MSPH_LINE_READER_H
#define MSPH_LINE_READER_H

#include <stddef.h>
#include <stdio.h>

#define LR_KEEP 256

typedef struct {
    FILE *fp;
    char *buf;
    size_t cap, beg, end;
    int eof;
} line_reader;

/* 0 = open, 1 = cannot open the file or no memory */
int lr_open(line_reader *r, const char *path);

/* the next line (not NUL-terminated, n bytes, n <= the line's length):
 * 1 = a line, 0 = no more text, -1 = a read error (or a folder) */
int lr_next(line_reader *r, const char **line, size_t *n);

void lr_close(line_reader *r);

#endif /* MSPH_LINE_READER_H */
