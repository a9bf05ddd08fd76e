/* util.h -- status codes, the error-message carrier, a growable list of
 * strings and file-system helpers shared by the compare/ modules
 * (msph-compare, docs/compare.md).  Library functions return a status and
 * fill an mc_error; only the command line (msph_compare.c) prints. */
#ifndef MSPH_COMPARE_UTIL_H
#define MSPH_COMPARE_UTIL_H

#include <stdio.h>

enum {
    MC_OK = 0,
    MC_EINPUT = 2,  /* an input cannot be used (exit status 2) */
    MC_ENOENT = 3,  /* the named file is not there */
    MC_ESYS = 4     /* out of memory, cannot write, library failure */
};

typedef struct {
    char msg[1200];
} mc_error;

void mc_seterr(mc_error *e, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* a growable list of strings (each owned by the list) */
typedef struct {
    char **v;
    int n, cap;
} strlist;

int sl_push(strlist *l, const char *s);
int sl_find(const strlist *l, const char *s); /* index or -1 */
void sl_free(strlist *l);

/* reads a whole file; *bytes is malloc'ed (NUL-terminated, not counted in
 * *n).  MC_ENOENT if it does not exist, MC_EINPUT if it cannot be read. */
int util_read_file(const char *path, char **bytes, long *n, mc_error *e);
int util_write_file(const char *path, const char *bytes, long n, mc_error *e);

/* 1 folder, 2 regular file, 0 does not exist, -1 something else */
int util_path_type(const char *path);

/* creates a folder and its parents (mkdir -p) */
int util_mkdirs(const char *path, mc_error *e);

/* every entry below dir, relative to it, in pre-order, names sorted with
 * strcmp in each folder; folders end with '/'.  Anything that is neither a
 * regular file nor a folder is an input error. */
int util_list_tree(const char *dir, strlist *out, mc_error *e);

/* 1 if name is selected: it matches one of the fnmatch patterns of only
 * (or only is empty or NULL) and none of those of skip */
int util_selected(const char *name, const strlist *only, const strlist *skip);

/* last path component (after the last '/') */
const char *util_basename(const char *path);

/* printable, quoted copy of at most 40 characters of s[0..n) */
void util_quote(const char *s, long n, char *out, int outsz);

#endif
