/* util.c -- string lists and file-system helpers for the compare/ modules
 * and msph-validate (see util.h; docs/compare.md). */
#define _POSIX_C_SOURCE 200809L

#include "util.h"

#include <dirent.h>
#include <errno.h>
#include <fnmatch.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int sl_push(strlist *l, const char *s)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 32;
        char **v = realloc(l->v, (long)cap * (long)sizeof *v);
        if (!v)
            return MSPH_ENOMEM;
        l->v = v;
        l->cap = cap;
    }
    l->v[l->n] = strdup(s);
    if (!l->v[l->n])
        return MSPH_ENOMEM;
    l->n++;
    return MSPH_OK;
}

int sl_find(const strlist *l, const char *s)
{
    for (int i = 0; i < l->n; i++)
        if (strcmp(l->v[i], s) == 0)
            return i;
    return -1;
}

void sl_free(strlist *l)
{
    for (int i = 0; i < l->n; i++)
        free(l->v[i]);
    free(l->v);
    l->v = NULL;
    l->n = l->cap = 0;
}

int util_read_file(const char *path, char **bytes, long *n, msph_error *e)
{
    struct stat st;
    *bytes = NULL;
    *n = 0;
    if (stat(path, &st) != 0) {
        int err = errno;
        return msph_error_set(e,
                              (err == ENOENT || err == ENOTDIR) ? MSPH_ENOENT
                                                                : MSPH_EIO,
                              path, 0, NULL, "%s", strerror(err));
    }
    if (!S_ISREG(st.st_mode))
        return msph_error_set(e, MSPH_EINPUT, path, 0, NULL,
                              "not a regular file");
    FILE *f = fopen(path, "rb");
    if (!f)
        return msph_error_set(e, MSPH_EIO, path, 0, NULL, "%s",
                              strerror(errno));
    long cap = (long)st.st_size + 1, len = 0;
    char *b = malloc(cap);
    if (!b) {
        fclose(f);
        return msph_error_set(e, MSPH_ENOMEM, path, 0, NULL, "out of memory");
    }
    for (;;) {
        if (len + 1 >= cap) {
            char *nb = realloc(b, 2 * cap);
            if (!nb) {
                free(b);
                fclose(f);
                return msph_error_set(e, MSPH_ENOMEM, path, 0, NULL,
                                      "out of memory");
            }
            b = nb;
            cap *= 2;
        }
        long got = (long)fread(b + len, 1, cap - 1 - len, f);
        len += got;
        if (got == 0)
            break;
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        free(b);
        return msph_error_set(e, MSPH_EIO, path, 0, NULL, "read error");
    }
    b[len] = '\0';
    *bytes = b;
    *n = len;
    return MSPH_OK;
}

int util_write_file(const char *path, const char *bytes, long n,
                    msph_error *e)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return msph_error_set(e, MSPH_EIO, path, 0, NULL, "%s",
                              strerror(errno));
    long put = n > 0 ? (long)fwrite(bytes, 1, n, f) : 0;
    int bad = (put != n) | (fclose(f) != 0);
    if (bad)
        return msph_error_set(e, MSPH_EIO, path, 0, NULL, "write error");
    return MSPH_OK;
}

int util_path_type(const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return 0;
    if (S_ISDIR(st.st_mode))
        return 1;
    if (S_ISREG(st.st_mode))
        return 2;
    return -1;
}

int util_mkdirs(const char *path, msph_error *e)
{
    char buf[4096];
    int len = (int)strlen(path);
    if (len >= (int)sizeof buf)
        return msph_error_set(e, MSPH_EINPUT, path, 0, NULL, "path too long");
    memcpy(buf, path, len + 1);
    for (int i = 1; i <= len; i++) {
        if (buf[i] != '/' && buf[i] != '\0')
            continue;
        char c = buf[i];
        buf[i] = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST)
            return msph_error_set(e, MSPH_EIO, buf, 0, NULL, "%s",
                                  strerror(errno));
        buf[i] = c;
    }
    if (util_path_type(path) != 1)
        return msph_error_set(e, MSPH_EIO, path, 0, NULL, "not a folder");
    return MSPH_OK;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static int list_dir(const char *dir, const char *rel, strlist *out,
                    msph_error *e)
{
    DIR *d = opendir(dir);
    if (!d)
        return msph_error_set(e, MSPH_EIO, dir, 0, NULL, "%s",
                              strerror(errno));
    strlist names = {0};
    struct dirent *de;
    int st = MSPH_OK;
    while (st == MSPH_OK && (de = readdir(d)) != NULL) {
        if (strcmp(de->d_name, ".") == 0 || strcmp(de->d_name, "..") == 0)
            continue;
        st = sl_push(&names, de->d_name);
    }
    closedir(d);
    if (st != MSPH_OK) {
        sl_free(&names);
        return msph_error_set(e, st, dir, 0, NULL, "out of memory");
    }
    if (names.n > 1)
        qsort(names.v, names.n, sizeof names.v[0], cmp_str);
    for (int i = 0; i < names.n && st == MSPH_OK; i++) {
        char full[4096], r[4096];
        int n1 = snprintf(full, sizeof full, "%s/%s", dir, names.v[i]);
        int n2 = snprintf(r, sizeof r, "%s%s", rel, names.v[i]);
        if (n1 >= (int)sizeof full || n2 >= (int)sizeof r - 1) {
            st = msph_error_set(e, MSPH_EINPUT, NULL, 0, NULL,
                                "%s/%s: path too long", dir, names.v[i]);
            break;
        }
        int t = util_path_type(full);
        if (t == 2) {
            st = sl_push(out, r);
        } else if (t == 1) {
            strcat(r, "/");
            st = sl_push(out, r);
            if (st == MSPH_OK)
                st = list_dir(full, r, out, e);
        } else {
            st = msph_error_set(e, MSPH_EINPUT, full, 0, NULL,
                                "neither a regular file nor a folder");
        }
        if (st == MSPH_ENOMEM && e->status == MSPH_OK)
            msph_error_set(e, st, dir, 0, NULL, "out of memory");
    }
    sl_free(&names);
    return st;
}

int util_list_tree(const char *dir, strlist *out, msph_error *e)
{
    msph_error_set(e, MSPH_OK, NULL, 0, NULL, "%s", "");
    return list_dir(dir, "", out, e);
}

int util_selected(const char *name, const strlist *only, const strlist *skip)
{
    int sel = !only || only->n == 0;
    for (int i = 0; only && i < only->n && !sel; i++)
        sel = fnmatch(only->v[i], name, 0) == 0;
    for (int i = 0; skip && i < skip->n && sel; i++)
        sel = fnmatch(skip->v[i], name, 0) != 0;
    return sel;
}

const char *util_basename(const char *path)
{
    const char *s = strrchr(path, '/');
    return s ? s + 1 : path;
}

void util_quote(const char *s, long n, char *out, int outsz)
{
    int k = 0;
    if (outsz < 8) {
        if (outsz > 0)
            out[0] = '\0';
        return;
    }
    out[k++] = '\'';
    for (long i = 0; i < n && i < 40 && k < outsz - 6; i++) {
        char c = s[i];
        if (c >= 32 && c < 127) {
            out[k++] = c;
        } else {
            k += snprintf(out + k, outsz - k, "\\x%02x", (int)(c & 0xff));
        }
    }
    if (n > 40 && k < outsz - 5) {
        out[k++] = '.';
        out[k++] = '.';
        out[k++] = '.';
    }
    out[k++] = '\'';
    out[k] = '\0';
}
