/* util.h -- a growable list of strings and file-system helpers shared by
 * the compare/ modules (msph-compare, docs/compare.md) and msph-validate
 * (tests/validate/).
 *
 * Errors use the C code's record, msph_error (compat/io/msph_error.h):
 * library functions return an msph_status and fill the msph_error they are
 * given (the file, and the line where there is one, in its fields); only
 * the programs' top level (main of msph-compare and msph-validate) prints
 * and chooses the exit status.  The statuses used here:
 *   MSPH_EINPUT  an input cannot be used (malformed, wrong kind of file)
 *   MSPH_ENOENT  the named file is not there (msph-compare: "missing")
 *   MSPH_EIO     a file or folder cannot be opened, read or written, or
 *                HDF5 cannot store the archive
 *   MSPH_ENOMEM  out of memory (msph-compare stops comparing) */
#ifndef MSPH_UTIL_H
#define MSPH_UTIL_H

#include <stdio.h>

#include "msph_error.h"

/* a growable list of strings (each owned by the list) */
typedef struct {
    char **v;
    int n, cap;
} strlist;

int sl_push(strlist *l, const char *s); /* MSPH_OK or MSPH_ENOMEM */
int sl_find(const strlist *l, const char *s); /* index or -1 */
void sl_free(strlist *l);

/* reads a whole file; *bytes is malloc'ed (NUL-terminated, not counted in
 * *n).  MSPH_ENOENT if it does not exist, MSPH_EINPUT if it is not a
 * regular file, MSPH_EIO if it cannot be read. */
int util_read_file(const char *path, char **bytes, long *n, msph_error *e);
int util_write_file(const char *path, const char *bytes, long n,
                    msph_error *e);

/* 1 folder, 2 regular file, 0 does not exist, -1 something else */
int util_path_type(const char *path);

/* creates a folder and its parents (mkdir -p) */
int util_mkdirs(const char *path, msph_error *e);

/* every entry below dir, relative to it, in pre-order, names sorted with
 * strcmp in each folder; folders end with '/'.  Anything that is neither a
 * regular file nor a folder is an input error. */
int util_list_tree(const char *dir, strlist *out, msph_error *e);

/* 1 if name is selected: it matches one of the fnmatch patterns of only
 * (or only is empty or NULL) and none of those of skip */
int util_selected(const char *name, const strlist *only, const strlist *skip);

/* last path component (after the last '/') */
const char *util_basename(const char *path);

/* printable, quoted copy of at most 40 characters of s[0..n) */
void util_quote(const char *s, long n, char *out, int outsz);

#endif /* MSPH_UTIL_H */
