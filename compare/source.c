/* source.c -- run folders, single files and archives as comparison inputs
 * (see source.h; docs/compare.md "Inputs" and "Step order"). */
#define _POSIX_C_SOURCE 200809L

#include "source.h"

#include <stdlib.h>
#include <string.h>

static int cmp_step_order(const void *pa, const void *pb)
{
    const char *a = *(char *const *)pa, *b = *(char *const *)pb;
    int ga, gb;
    long na, nb;
    lf_order_key(a, &ga, &na);
    lf_order_key(b, &gb, &nb);
    if (ga != gb)
        return ga < gb ? -1 : 1;
    if (na != nb)
        return na < nb ? -1 : 1;
    return strcmp(a, b);
}

void src_sort(strlist *names)
{
    if (names->n > 1)
        qsort(names->v, names->n, sizeof names->v[0], cmp_step_order);
}

const char *src_type_label(src_type t)
{
    switch (t) {
    case SRC_FOLDER: return "folder";
    case SRC_FILE: return "file";
    default: return "archive";
    }
}

int src_open(const char *path, int xz_option, source *s, msph_error *e)
{
    memset(s, 0, sizeof *s);
    snprintf(s->path, sizeof s->path, "%s", path);
    int t = util_path_type(path);
    int st = MSPH_OK;
    if (t == 0)
        return msph_error_set(e, MSPH_EINPUT, path, 0, NULL,
                              "no such file or folder");
    if (t < 0)
        return msph_error_set(e, MSPH_EINPUT, path, 0, NULL,
                              "neither a regular file nor a folder");
    if (t == 1) {
        s->type = SRC_FOLDER;
        snprintf(s->dir, sizeof s->dir, "%s", path);
        strlist tree = {0};
        st = util_list_tree(path, &tree, e);
        for (int i = 0; i < tree.n && st == MSPH_OK; i++) {
            long n = (long)strlen(tree.v[i]);
            if (tree.v[i][n - 1] != '/')
                st = sl_push(&s->names, tree.v[i]);
        }
        sl_free(&tree);
    } else if (ar_is_archive(path)) {
        s->type = SRC_ARCHIVE;
        st = ar_open(path, &s->ar, e);
        if (st == MSPH_OK) {
            const strlist *nm = ar_names(s->ar);
            for (int i = 0; i < nm->n && st == MSPH_OK; i++)
                st = sl_push(&s->names, nm->v[i]);
            s->xz = ar_xz(s->ar, s->xz_source, sizeof s->xz_source);
        }
    } else {
        s->type = SRC_FILE;
        const char *slash = strrchr(path, '/');
        if (slash)
            snprintf(s->dir, sizeof s->dir, "%.*s", (int)(slash - path),
                     path);
        else
            snprintf(s->dir, sizeof s->dir, ".");
        if (!s->dir[0])
            snprintf(s->dir, sizeof s->dir, "/");
        st = sl_push(&s->names, util_basename(path));
    }
    if (st == MSPH_ENOMEM && e->status == MSPH_OK)
        msph_error_set(e, st, path, 0, NULL, "out of memory");
    if (st != MSPH_OK) {
        src_close(s);
        return st;
    }
    if (s->type != SRC_ARCHIVE &&
        !lf_folder_xz(s->dir, &s->xz, s->xz_source, sizeof s->xz_source)) {
        s->xz = xz_option ? xz_option : 4;
        snprintf(s->xz_source, sizeof s->xz_source, "%s",
                 xz_option ? "--xz" : "default");
    }
    src_sort(&s->names);
    return MSPH_OK;
}

int src_load(source *s, const char *name, lf_file *f, msph_error *e)
{
    char path[8300];
    memset(f, 0, sizeof *f);
    if (s->type == SRC_ARCHIVE)
        return ar_load(s->ar, name, 1, f, e);
    if (s->type == SRC_FILE)
        snprintf(path, sizeof path, "%s", s->path);
    else
        snprintf(path, sizeof path, "%s/%s", s->path, name);
    f->kind = lf_kind_of_name(name);
    int st = util_read_file(path, &f->bytes, &f->nbytes, e);
    if (st == MSPH_OK && lf_is_numeric(f->kind))
        st = lf_parse(f, path, e);
    return st;
}

void src_close(source *s)
{
    ar_close(s->ar);
    s->ar = NULL;
    sl_free(&s->names);
}
