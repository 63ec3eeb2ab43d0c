/* fe_th.c — OpenRadioss time histories (include/aems/feresults.h): the binary T01 file and
 * the CSV that th_to_csv writes from it.
 *
 * T01 layout, as in the files of ../shared/fe-results/validation-h20 (docs/fe-results.md):
 * Fortran unformatted sequential records (a 4-byte length before and after each record;
 * big-endian as OpenRadioss writes them, little-endian accepted), ints and 32-bit floats:
 *   [THICODE, title 80 chars] [date and version, 80 chars]
 *   (THICODE > 3050: three more records)
 *   [NPART, NUMMAT, NUMGEO, NSUBS, NTHGRP, NGLOB]  [NGLOB global variable codes]
 *   per part: [id, title L, 4 ints (the last: NVAR)] [NVAR variable codes]
 *   per material and per property: [id, title L]
 *   per subset: [id, parent, NBSUBS, NBPART, NVAR, title L] then its lists
 *   per TH group: [id, type, 0, NBELEM, NVAR, title L] NBELEM x [item id, title L] [NVAR codes]
 *   then per time: [time] [globals] [parts] ([subsets]) one record per TH group
 * with L = 40 (THICODE < 3041), 80 (< 4021) or 100. Contact and rigid-wall forces are stored
 * as impulses; th_to_csv writes their central difference in time, and so does this reader. */
#include "aems/feresults.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "fe_results_internal.h"
#include "grow.h"

/* The global variables by code (1-based), the names th_to_csv writes. */
static const char *const global_names[] = {
    "INTERNAL ENERGY", "KINETIC ENERGY", "X-MOMENTUM", "Y-MOMENTUM", "Z-MOMENTUM", "MASS",
    "TIME STEP", "ROTATION ENERGY", "EXTERNAL WORK", "SPRING ENERGY", "CONTACT ENERGY",
    "HOURGLASS ENERGY", "ELASTIC CONTACT ENERGY", "FRICTIONAL CONTACT ENERGY",
    "DAMPING CONTACT ENERGY", "PLASTIC WORK", "ADDED MASS", "PERCENTAGE ADDED MASS",
    "INLET MASS", "OUTLET MASS", "INLET ENERGY", "OUTLET ENERGY"};
#define N_GLOBAL_NAMES (sizeof global_names / sizeof global_names[0])

/* Part variables by code (1-based), as in the shared CSV (25 ERODED, 28 HEAT). */
static const char *const part_names[] = {
    "IE",    "KE",    "XMOM",  "YMOM", "ZMOM", "MASS", "HE",   "TURBKE", "XCG",    "YCG",
    "ZCG",   "XXMOM", "YYMOM", "ZZMOM", "IXX", "IYY",  "IZZ",  "IXY",    "IYZ",    "IZX",
    "RIE",   "KERB",  "RKERB", "RKE",  "ERODED", "ZZMOM", "ZZMOM", "HEAT"};
#define N_PART_NAMES (sizeof part_names / sizeof part_names[0])

/* Node (group type 0) and interface / rigid-wall (101, 102) variables, used when no
 * _TITLES file is given. */
static const char *const node_names[] = {"DX", "DY", "DZ", "VX", "VY", "VZ", "AX", "AY",
                                         "AZ", "VRX", "VRY", "VRZ", "ARX", "ARY", "ARZ"};
static const char *const force_names[] = {"FNX", "FNY", "FNZ", "FTX", "FTY", "FTZ"};

/* The name of a 1-based variable code in table[0..n), else PREFIX<code>. */
static void code_name(char *dst, size_t size, const char *const *table, size_t n, int code,
                      const char *prefix)
{
    if (code >= 1 && (size_t)code <= n)
        snprintf(dst, size, "%s", table[code - 1]);
    else
        snprintf(dst, size, "%s%d", prefix, code);
}

/* th_to_csv's impulse variables: written as their time derivative. */
static int is_impulse(const char *var, int type)
{
    static const char *const always[] = {
        "FNX", "FNY", "FNZ", "FTX", "FTY", "FTZ", "MX", "MY", "MZ", "REACX", "REACY",
        "REACZ", "REACXX", "REACYY", "REACZZ", "|FNX|", "|FNY|", "|FNZ|", "|FX|", "|FY|",
        "|FZ|", "||FN||", "||F||", "FXI", "FYI", "FZI", "MXI", "MYI", "MZI"};
    for (size_t i = 0; i < sizeof always / sizeof always[0]; i++)
        if (!strcmp(var, always[i]))
            return 1;
    if ((!strcmp(var, "FX") || !strcmp(var, "FY") || !strcmp(var, "FZ")) && type != 6)
        return 1;
    if (type == 102 && strlen(var) == 2 && (var[0] == 'F' || var[0] == 'M') &&
        var[1] >= '1' && var[1] <= '3')
        return 1;
    return 0;
}

/* Copy n bytes of a fixed-width title, trimmed, NUL-ended. */
static void copy_trim(char *dst, size_t size, const char *src, size_t n)
{
    while (n && (src[n - 1] == ' ' || src[n - 1] == '\0'))
        n--;
    size_t s = 0;
    while (s < n && src[s] == ' ')
        s++;
    size_t k = n - s < size - 1 ? n - s : size - 1;
    memcpy(dst, src + s, k);
    dst[k] = '\0';
}

void aems_th_free(aems_th *th)
{
    if (!th)
        return;
    free(th->col);
    free(th->v);
    th->col = NULL;
    th->v = NULL;
    th->n_rows = th->n_cols = 0;
}

long aems_th_find_group(const aems_th *th, const char *group, long id, const char *var)
{
    for (size_t c = 0; c < th->n_cols; c++) {
        const aems_th_column *k = &th->col[c];
        if (k->kind == AEMS_TH_GROUP && k->id == id && !strcasecmp(k->group, group) &&
            !strcmp(k->var, var))
            return (long)c;
    }
    return -1;
}

/* Replace every impulse column by its central difference in time (th_to_csv's rule). */
static void impulses_to_forces(aems_th *th, const int *impulse)
{
    size_t n = th->n_rows, m = th->n_cols;
    if (n < 2)
        return;
    double *d = malloc(n * sizeof *d);
    if (!d)
        return;
    const double *v = th->v;
    for (size_t c = 0; c < m; c++) {
        if (!impulse[c])
            continue;
        for (size_t j = 0; j < n; j++) {
            size_t a = j ? j - 1 : 0, b = j + 1 < n ? j + 1 : n - 1;
            double dt = v[b * m] - v[a * m];
            d[j] = dt != 0.0 ? (v[b * m + c] - v[a * m + c]) / dt : 0.0;
        }
        for (size_t j = 0; j < n; j++)
            th->v[j * m + c] = d[j];
    }
    free(d);
}

/* ---- T01 ------------------------------------------------------------------------------- */

typedef struct t01 {
    const unsigned char *b;
    size_t len, pos;
    int big;              /* byte order of the file */
    const char *path;
} t01;

static uint32_t get_u32(const t01 *f, const unsigned char *p)
{
    return f->big ? (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3]
                  : (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 | (uint32_t)p[1] << 8 | p[0];
}

static int32_t get_i32(const t01 *f, const unsigned char *p)
{
    uint32_t u = get_u32(f, p);
    int32_t i;
    memcpy(&i, &u, sizeof i);
    return i;
}

static double get_f32(const t01 *f, const unsigned char *p)
{
    uint32_t u = get_u32(f, p);
    float x;
    memcpy(&x, &u, sizeof x);
    return x;
}

/* The next record: 1 and its payload, 0 at the end of the file, -1 if malformed. */
static int next_record(t01 *f, const unsigned char **rec, size_t *n)
{
    if (f->pos == f->len)
        return 0;
    if (f->len - f->pos < 8)
        return -1;
    uint32_t k = get_u32(f, f->b + f->pos);
    if (k > f->len - f->pos - 8 || get_u32(f, f->b + f->pos + 4 + k) != k)
        return -1;
    *rec = f->b + f->pos + 4;
    *n = k;
    f->pos += 8 + (size_t)k;
    return 1;
}

#define T01_FAIL(msg) \
    do { rc = aems_error_set(err, AEMS_EPARSE, "%s: byte %zu: %s", path, f.pos, msg); goto done; } while (0)

/* Expect a record of at least `min` bytes. */
#define T01_REC(min, what)                                                     \
    do {                                                                       \
        if (next_record(&f, &r, &rn) != 1 || rn < (size_t)(min))               \
            T01_FAIL("malformed or short record (" what ")");                  \
    } while (0)

typedef struct colbuf {
    aems_th_column *col;
    int *impulse;
    int *type;
    size_t n, cap;
} colbuf;

static aems_th_column *col_add(colbuf *c)
{
    if (c->n == c->cap) {
        size_t cap = c->cap ? 2 * c->cap : 64;
        aems_th_column *nc = realloc(c->col, cap * sizeof *nc);
        if (!nc)
            return NULL;
        c->col = nc;
        int *ni = realloc(c->impulse, cap * sizeof *ni);
        if (!ni)
            return NULL;
        c->impulse = ni;
        int *nt = realloc(c->type, cap * sizeof *nt);
        if (!nt)
            return NULL;
        c->type = nt;
        c->cap = cap;
    }
    aems_th_column *k = &c->col[c->n];
    memset(k, 0, sizeof *k);
    k->id = -1;
    c->impulse[c->n] = 0;
    c->type[c->n] = -1;
    c->n++;
    return k;
}

/* One column for each of the n variable codes at r, of `kind` with `id`: a global column is
 * named by its code (title NULL); a part's or subset's carries `title` and its code names
 * its variable. A code outside `table` reads PREFIX and the number. -1 when out of memory. */
static int code_columns(colbuf *cb, const t01 *f, const unsigned char *r, int n,
                        aems_th_kind kind, long id, const char *title, const char *const *table,
                        size_t n_table, const char *prefix)
{
    for (int k = 0; k < n; k++) {
        aems_th_column *c = col_add(cb);
        if (!c)
            return -1;
        c->kind = kind;
        c->id = id;
        int code = get_i32(f, r + 4 * k);
        if (title) {
            snprintf(c->title, sizeof c->title, "%s", title);
            code_name(c->var, sizeof c->var, table, n_table, code, prefix);
        } else {
            code_name(c->title, sizeof c->title, table, n_table, code, prefix);
        }
    }
    return 0;
}

static void th_take(aems_th *out, colbuf *cb, double **vals, size_t rows, const char *source)
{
    out->n_rows = rows;
    out->n_cols = cb->n;
    out->col = cb->col;
    out->v = *vals;
    cb->col = NULL;
    *vals = NULL;
    snprintf(out->source, sizeof out->source, "%s", source);
}

/* The variable names of the TH groups from a _TITLES file: per variable column, a line with
 * the group type and a line with the name (10 characters each). */
static char (*read_titles(const char *path, size_t *n))[16]
{
    *n = 0;
    if (!path)
        return NULL;
    size_t len;
    char *text = fe_read_text(path, &len, NULL);
    if (!text)
        return NULL;
    size_t cap = 0;
    char (*names)[16] = NULL;
    char *save = NULL;
    int want_name = 0;
    for (char *line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        if (!want_name) {
            want_name = 1;
            continue;
        }
        want_name = 0;
        char (*nn)[16] = grow_array(names, &cap, *n, sizeof *nn, 64);
        if (!nn)
            break;
        names = nn;
        copy_trim(names[*n], 16, line, strlen(line));
        (*n)++;
    }
    free(text);
    return names;
}

int aems_th_read_t01(const char *path, const char *titles_path, aems_th *out,
                     aems_error *err)
{
    memset(out, 0, sizeof *out);
    size_t len;
    unsigned char *buf = (unsigned char *)fe_read_text(path, &len, err);
    if (!buf)
        return err ? err->code : AEMS_EIO;
    int rc = AEMS_OK;
    t01 f = {buf, len, 0, 1, path};
    colbuf cb = {0};
    size_t n_titles = 0;
    char (*titles)[16] = read_titles(titles_path, &n_titles);
    int *part_nvar = NULL, *grp_nelem = NULL, *grp_nvar = NULL;
    double *vals = NULL;
    const unsigned char *r;
    size_t rn;

    if (len < 8)
        T01_FAIL("not an OpenRadioss T01 file (too short)");
    if (get_u32(&f, buf) != 84) {
        f.big = 0;
        if (get_u32(&f, buf) != 84)
            T01_FAIL("not an OpenRadioss T01 file (first record is not 84 bytes)");
    }
    T01_REC(84, "title");
    int thicode = get_i32(&f, r);
    size_t L = thicode >= 4021 ? 100 : thicode >= 3041 ? 80 : 40;
    T01_REC(80, "date");
    char banner[AEMS_TH_NAME_MAX];
    copy_trim(banner, sizeof banner, (const char *)r, 80);
    if (thicode > 3050)
        for (int k = 0; k < 3; k++)
            T01_REC(4, "additional");
    T01_REC(24, "hierarchy");
    int npart = get_i32(&f, r), nmat = get_i32(&f, r + 4), ngeo = get_i32(&f, r + 8),
        nsubs = get_i32(&f, r + 12), nthgrp = get_i32(&f, r + 16), nglob = get_i32(&f, r + 20);
    if (npart < 0 || nmat < 0 || ngeo < 0 || nsubs < 0 || nthgrp < 0 || nglob < 0 ||
        npart > 1000000 || nthgrp > 100000 || nglob > 1000)
        T01_FAIL("implausible hierarchy counts");
    if (!col_add(&cb))
        goto nomem;
    cb.col[0].kind = AEMS_TH_TIME;
    strcpy(cb.col[0].title, "time");
    if (nglob > 0) {
        T01_REC((size_t)nglob * 4, "global codes");
        if (code_columns(&cb, &f, r, nglob, AEMS_TH_GLOBAL, -1, NULL, global_names,
                         N_GLOBAL_NAMES, "GLOBAL"))
            goto nomem;
    }
    part_nvar = calloc((size_t)npart + 1, sizeof *part_nvar);
    grp_nelem = calloc((size_t)nthgrp + 1, sizeof *grp_nelem);
    grp_nvar = calloc((size_t)nthgrp + 1, sizeof *grp_nvar);
    if (!part_nvar || !grp_nelem || !grp_nvar)
        goto nomem;
    size_t nvar_parts = 0;
    for (int p = 0; p < npart; p++) {
        T01_REC(4 + L + 16, "part");
        long id = get_i32(&f, r);
        char title[AEMS_TH_NAME_MAX];
        copy_trim(title, sizeof title, (const char *)r + 4, L);
        int nvar = get_i32(&f, r + 4 + L + 12);
        if (nvar < 0 || nvar > 1000)
            T01_FAIL("implausible part variable count");
        part_nvar[p] = nvar;
        nvar_parts += (size_t)nvar;
        if (nvar > 0) {
            T01_REC((size_t)nvar * 4, "part codes");
            if (code_columns(&cb, &f, r, nvar, AEMS_TH_PART, id, title, part_names, N_PART_NAMES,
                             "VAR"))
                goto nomem;
        }
    }
    for (int k = 0; k < nmat + ngeo; k++)
        T01_REC(4 + L, "material or property");
    size_t nvar_subs = 0;
    for (int s = 0; s < nsubs; s++) {
        T01_REC(20 + L, "subset");
        int nsub = get_i32(&f, r + 8), npf = get_i32(&f, r + 12), nvar = get_i32(&f, r + 16);
        if (nsub < 0 || npf < 0 || nvar < 0)
            T01_FAIL("negative subset counts");
        if (nsub > 0)
            T01_REC((size_t)nsub * 4, "subset children");
        if (npf > 0)
            T01_REC((size_t)npf * 4, "subset parts");
        if (nvar > 0) {
            T01_REC((size_t)nvar * 4, "subset codes");
            if (code_columns(&cb, &f, r, nvar, AEMS_TH_PART, -1, "subset", NULL, 0, "VAR"))
                goto nomem;
            nvar_subs += (size_t)nvar;
        }
    }
    size_t title_k = 0;
    for (int g = 0; g < nthgrp; g++) {
        T01_REC(20 + L, "TH group");
        long gid = get_i32(&f, r);
        int type = get_i32(&f, r + 4), nelem = get_i32(&f, r + 12), nvar = get_i32(&f, r + 16);
        (void)gid;
        if (nelem < 0 || nvar < 0 || nelem > 10000000 || nvar > 1000)
            T01_FAIL("implausible TH group counts");
        char gtitle[AEMS_TH_NAME_MAX];
        copy_trim(gtitle, sizeof gtitle, (const char *)r + 20, L);
        grp_nelem[g] = nelem;
        grp_nvar[g] = nvar;
        size_t first = cb.n;
        for (int e = 0; e < nelem; e++) {
            T01_REC(4 + L, "TH group item");
            long id = get_i32(&f, r);
            char etitle[AEMS_TH_NAME_MAX];
            copy_trim(etitle, sizeof etitle, (const char *)r + 4, L);
            for (int k = 0; k < nvar; k++) {
                aems_th_column *c = col_add(&cb);
                if (!c)
                    goto nomem;
                c->kind = AEMS_TH_GROUP;
                c->id = id;
                snprintf(c->group, sizeof c->group, "%s", gtitle);
                snprintf(c->title, sizeof c->title, "%s", etitle);
                cb.type[cb.n - 1] = type;
            }
        }
        if (nvar > 0) {
            T01_REC((size_t)nvar * 4, "TH group codes");
            for (int e = 0; e < nelem; e++)
                for (int k = 0; k < nvar; k++) {
                    size_t ci = first + (size_t)e * (size_t)nvar + (size_t)k;
                    aems_th_column *c = &cb.col[ci];
                    int code = get_i32(&f, r + 4 * k);
                    if (title_k < n_titles)
                        snprintf(c->var, sizeof c->var, "%s", titles[title_k]);
                    else if (type == 0)
                        code_name(c->var, sizeof c->var, node_names, 15, code, "VAR");
                    else if (type == 101 || type == 102)
                        code_name(c->var, sizeof c->var, force_names, 6, code, "VAR");
                    else
                        code_name(c->var, sizeof c->var, NULL, 0, code, "VAR");
                    title_k++;
                    cb.impulse[ci] = is_impulse(c->var, type);
                }
        }
    }

    /* the samples */
    size_t m = cb.n, cap = 0, rows = 0;
    for (;;) {
        size_t start = f.pos;
        int k = next_record(&f, &r, &rn);
        if (k == 0)
            break;
        if (k < 0 || rn < 4)
            T01_FAIL("malformed time record");
        double *nv = grow_array(vals, &cap, rows, m * sizeof *nv, 1024);
        if (!nv)
            goto nomem;
        vals = nv;
        double *row = vals + rows * m;
        row[0] = get_f32(&f, r);
        size_t c = 1;
        int ok = 1;
        size_t want[4] = {(size_t)nglob, nvar_parts, nvar_subs, 0};
        for (int blk = 0; blk < 3 && ok; blk++) {
            if (!want[blk])
                continue;
            if (next_record(&f, &r, &rn) != 1 || rn < want[blk] * 4) {
                ok = 0;
                break;
            }
            for (size_t j = 0; j < want[blk]; j++)
                row[c++] = get_f32(&f, r + 4 * j);
        }
        for (int g = 0; g < nthgrp && ok; g++) {
            size_t nv = (size_t)grp_nelem[g] * (size_t)grp_nvar[g];
            if (next_record(&f, &r, &rn) != 1 || rn < nv * 4) {
                ok = 0;
                break;
            }
            for (size_t j = 0; j < nv; j++)
                row[c++] = get_f32(&f, r + 4 * j);
        }
        if (!ok) {
            /* a last sample cut short (a run still writing, or killed): drop it */
            if (f.pos >= f.len || next_record(&f, &r, &rn) <= 0) {
                f.pos = start;
                break;
            }
            f.pos = start;
            T01_FAIL("a time sample does not have the records its header announces");
        }
        rows++;
    }
    th_take(out, &cb, &vals, rows, "T01");
    snprintf(out->banner, sizeof out->banner, "%s", banner);
    impulses_to_forces(out, cb.impulse);
    goto done;
nomem:
    rc = aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
done:
    if (rc != AEMS_OK)
        aems_th_free(out);
    free(cb.col);
    free(cb.impulse);
    free(cb.type);
    free(titles);
    free(part_nvar);
    free(grp_nelem);
    free(grp_nvar);
    free(vals);
    free(buf);
    return rc;
}

/* ---- th_to_csv CSV --------------------------------------------------------------------- */

/* Split one header field into a column: the known global names, a TH-group variable (group
 * title padded to L, " ID ", item title padded to L, " VAR ") or a part variable (part title
 * padded to L, " VAR "). */
static void csv_column(const char *name, int before_items, aems_th_column *c)
{
    size_t n = strlen(name);
    char trimmed[256];
    copy_trim(trimmed, sizeof trimmed, name, n);
    c->id = -1;
    if (before_items)
        for (size_t k = 0; k < N_GLOBAL_NAMES; k++)
            if (!strcmp(trimmed, global_names[k])) {
                c->kind = AEMS_TH_GLOBAL;
                snprintf(c->title, sizeof c->title, "%.100s", trimmed);
                return;
            }
    /* the variable: the last word */
    size_t e = strlen(trimmed);
    size_t s = e;
    while (s && trimmed[s - 1] != ' ')
        s--;
    snprintf(c->var, sizeof c->var, "%.*s", (int)(e - s), trimmed + s);
    static const size_t widths[] = {40, 80, 100};
    for (size_t w = 0; w < 3; w++) {
        size_t L = widths[w];
        if (n > L + 2 && name[0] != ' ' && name[L] == ' ' && isdigit((unsigned char)name[L + 1])) {
            size_t j = L + 1;
            long id = 0;
            while (j < n && isdigit((unsigned char)name[j]))
                id = id * 10 + (name[j++] - '0');
            if (j < n && name[j] == ' ') {
                c->kind = AEMS_TH_GROUP;
                c->id = id;
                copy_trim(c->group, sizeof c->group, name, L);
                size_t tl = n - (j + 1) > L ? L : n - (j + 1);
                copy_trim(c->title, sizeof c->title, name + j + 1, tl);
                return;
            }
        }
    }
    c->kind = AEMS_TH_PART;
    copy_trim(c->title, sizeof c->title, trimmed, s);
}

int aems_th_read_csv(const char *path, aems_th *out, aems_error *err)
{
    memset(out, 0, sizeof *out);
    size_t len;
    char *text = fe_read_text(path, &len, err);
    if (!text)
        return err ? err->code : AEMS_EIO;
    int rc = AEMS_OK;
    colbuf cb = {0};
    double *vals = NULL;
    size_t cap = 0, rows = 0, m = 0;
    long line = 1;
    char *p = text, *end = text + len;
    /* header: quoted names separated by commas */
    int items = 0;
    while (p < end && *p != '\n') {
        if (*p != '"') {
            rc = aems_error_set(err, AEMS_EPARSE, "%s:1: error: expected a quoted column name",
                                path);
            goto done;
        }
        char *q = memchr(p + 1, '"', (size_t)(end - p - 1));
        if (!q) {
            rc = aems_error_set(err, AEMS_EPARSE, "%s:1: error: unterminated column name", path);
            goto done;
        }
        *q = '\0';
        aems_th_column *c = col_add(&cb);
        if (!c)
            goto nomem;
        if (cb.n == 1) {
            c->kind = AEMS_TH_TIME;
            snprintf(c->title, sizeof c->title, "%s", p + 1);
        } else {
            csv_column(p + 1, !items, c);
            items |= c->kind != AEMS_TH_GLOBAL;
        }
        p = q + 1;
        if (p < end && *p == ',')
            p++;
        else if (p < end && *p == '\r')
            p++;
    }
    m = cb.n;
    if (m < 2 || strcmp(cb.col[0].title, "time")) {
        rc = aems_error_set(err, AEMS_EPARSE, "%s:1: error: not a th_to_csv file (first column "
                            "is not \"time\")", path);
        goto done;
    }
    while (p < end) {
        if (*p == '\n')
            p++, line++;
        if (p >= end)
            break;
        if (*p == '\n' || *p == '\r')
            continue;
        double *nv = grow_array(vals, &cap, rows, m * sizeof *nv, 1024);
        if (!nv)
            goto nomem;
        vals = nv;
        for (size_t c = 0; c < m; c++) {
            char *stop;
            errno = 0;
            double v = strtod(p, &stop);
            if (stop == p) {
                rc = aems_error_set(err, AEMS_EPARSE, "%s:%ld: error: column %zu is not a number "
                                    "(%zu columns expected)", path, line, c + 1, m);
                goto done;
            }
            vals[rows * m + c] = v;
            p = stop;
            if (c + 1 < m) {
                if (p >= end || *p != ',') {
                    rc = aems_error_set(err, AEMS_EPARSE, "%s:%ld: error: %zu values, %zu "
                                        "columns in the header", path, line, c + 1, m);
                    goto done;
                }
                p++;
            }
        }
        while (p < end && (*p == ',' || *p == ' ' || *p == '\r'))
            p++;
        if (p < end && *p != '\n') {
            rc = aems_error_set(err, AEMS_EPARSE, "%s:%ld: error: more values than the %zu "
                                "columns of the header", path, line, m);
            goto done;
        }
        rows++;
    }
    th_take(out, &cb, &vals, rows, "CSV");
    goto done;
nomem:
    rc = aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
done:
    free(cb.col);
    free(cb.impulse);
    free(cb.type);
    free(vals);
    free(text);
    return rc;
}
