/* fe_lsascii.c — LS-DYNA's ASCII output files read into an aems_th table (issue 16, item 3):
 * glstat, matsum, rwforc, nodout, secforc, rbdout.
 *
 * The layouts are those LS-DYNA writes (and LSTC's LSDA-to-ASCII translator l2a writes from
 * a binout, with the same printf formats: `translate_glstat`, `translate_matsum`, ... of its
 * public l2a.c; docs/fe-results.md). Every file starts with the title line and the
 * "ls-dyna (version ...)  date ..." line, may hold a {BEGIN LEGEND ... {END LEGEND} block, and
 * then repeats one block per output time ("state"):
 *   glstat   " dt of cycle N is controlled by ..." then "label.......value" lines, the first
 *            " time..............." (global columns, named by the label);
 *   matsum   " time = T", then per part " mat.#=ID  inten=..  kinen=..", " x-mom=.. y-mom=..
 *            z-mom=..", " x-rbv=.. ..", optional " hgeng=.. +mass=.." (part columns IE, KE,
 *            XMOM.., XRBV.., HE, MASS);
 *   rwforc   one line per wall and time: time, wall#, normal, x, y, z force (group RWFORC:
 *            FN FX FY FZ); segment lines of walls with segments are skipped;
 *   nodout   " n o d a l   p r i n t   o u t   f o r   t i m e  s t e p N ( at time T )",
 *            the column line (x-disp ... or x-rot ...), then one line per node (group NODOUT:
 *            DX DY DZ VX VY VZ AX AY AZ X Y Z, rotations RX RY RZ VRX VRY VRZ ARX ARY ARZ);
 *   secforc  three lines per section and time: id, time, x/y/z force, magnitude; the system
 *            ("global system", "rb ID =", "ac ID =") and x/y/z moment, magnitude; centroid
 *            x/y/z and area (group SECFORC: FX FY FZ FMAG MX MY MZ MMAG CX CY CZ AREA);
 *   rbdout   "r i g i d   b o d y   m o t i o n   a t  cycle= N time= T", then per body
 *            " rigid body ID" (or " nodal rigid body ID") with global coordinates,
 *            displacements, velocities, accelerations (6 each but coordinates) and the same
 *            in local directions (group RBDOUT: X Y Z, DX..RDZ, VX..RVZ, AX..RAZ, then LDX..).
 * Each state must list the same items in the same order as the first (else FILE:LINE). */
#include "aems/feresults.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fe_results_internal.h"
#include "grow.h"

static const char *const kind_names[AEMS_LSASCII_N] = {"glstat", "matsum", "rwforc",
                                                       "nodout", "secforc", "rbdout"};

const char *aems_lsascii_name(int kind)
{
    return kind >= 0 && kind < AEMS_LSASCII_N ? kind_names[kind] : "";
}

/* The table under construction: the columns of the first state, then one row per state. */
typedef struct builder {
    const char *path;
    int kind;
    aems_th_column *col;   /* col[0] is time */
    size_t n_cols, cap_cols;
    double *v;             /* rows */
    size_t n_rows, cap_rows;
    double *row;           /* the current state's values (n_cols of the first state) */
    size_t n_row;          /* values of the current state so far */
    int in_state;
    double time;
    aems_error *err;
    int rc;
} builder;

static int fail(builder *b, long line, const char *fmt, const char *what)
{
    char msg[256];
    snprintf(msg, sizeof msg, fmt, what);
    b->rc = aems_error_set(b->err, AEMS_EPARSE, "%s:%ld: error: %s: %s", b->path, line,
                           aems_lsascii_name(b->kind), msg);
    return b->rc;
}

static int nomem(builder *b)
{
    b->rc = aems_error_set(b->err, AEMS_ENOMEM, "%s: out of memory", b->path);
    return b->rc;
}

/* Close the current state: the first fixes the columns, later ones must fill them all. */
static int state_end(builder *b, long line)
{
    if (!b->in_state)
        return 0;
    b->in_state = 0;
    if (b->n_rows == 0) {
        b->row[0] = b->time;
    } else if (b->n_row != b->n_cols) {
        return fail(b, line, "%s", "the state before this line has fewer items than the first "
                                   "state (a file cut short?)");
    }
    double *nv = grow_array(b->v, &b->cap_rows, b->n_rows, b->n_cols * sizeof *nv, 256);
    if (!nv)
        return nomem(b);
    b->v = nv;
    b->row[0] = b->time;
    memcpy(b->v + b->n_rows * b->n_cols, b->row, b->n_cols * sizeof *b->row);
    b->n_rows++;
    return 0;
}

static int state_begin(builder *b, double time, long line)
{
    if (state_end(b, line))
        return b->rc;
    if (!isfinite(time))
        return fail(b, line, "%s", "the time is not a finite number");
    if (b->n_rows && time < b->v[(b->n_rows - 1) * b->n_cols])
        return fail(b, line, "%s", "the time goes backwards");
    b->in_state = 1;
    b->time = time;
    b->n_row = 1;
    return 0;
}

/* Add one value of the current state: item (kind, group, id, var). */
static int put(builder *b, int kind, const char *group, long id, const char *var,
               const char *title, double value, long line)
{
    if (!b->in_state)
        return fail(b, line, "%s", "a value before the first output time");
    if (b->n_rows == 0) {
        if (b->n_cols == b->cap_cols) {
            size_t cap = b->cap_cols ? 2 * b->cap_cols : 64;
            aems_th_column *nc = realloc(b->col, cap * sizeof *nc);
            double *nr = realloc(b->row, cap * sizeof *nr);
            if (nc)
                b->col = nc;
            if (nr)
                b->row = nr;
            if (!nc || !nr)
                return nomem(b);
            b->cap_cols = cap;
        }
        aems_th_column *c = &b->col[b->n_cols];
        memset(c, 0, sizeof *c);
        c->kind = (aems_th_kind)kind;
        snprintf(c->group, sizeof c->group, "%s", group);
        c->id = id;
        snprintf(c->var, sizeof c->var, "%s", var);
        snprintf(c->title, sizeof c->title, "%s", title);
        b->row[b->n_cols++] = value;
        b->n_row = b->n_cols;
        return 0;
    }
    if (b->n_row >= b->n_cols)
        return fail(b, line, "%s", "this state has more items than the first state");
    const aems_th_column *c = &b->col[b->n_row];
    if (c->id != id || strcmp(c->var, var) || strcmp(c->title, title))
        return fail(b, line, "%s", "this state lists other items than the first state");
    b->row[b->n_row++] = value;
    return 0;
}

/* ---- line helpers ---------------------------------------------------------------------- */

/* Up to max numbers from s; how many were read (stops at the first non-number). */
static int numbers(const char *s, double *v, int max)
{
    int n = 0;
    while (n < max) {
        while (*s == ' ' || *s == '\t')
            s++;
        if (!*s || *s == '\r')
            break;
        char *stop;
        errno = 0;
        double x = strtod(s, &stop);
        if (stop == s)
            break;
        v[n++] = x;
        s = stop;
    }
    return n;
}

static int blank(const char *s)
{
    while (*s == ' ' || *s == '\t' || *s == '\r')
        s++;
    return *s == '\0';
}

/* ---- per format ------------------------------------------------------------------------ */

/* glstat: "label....value[ rest]"; the label " time" starts a state. */
static int glstat_line(builder *b, const char *s, long line)
{
    const char *dots = strstr(s, "..");
    if (!dots)
        return 0;                      /* "dt of cycle ...", "number of shell elements that" */
    char label[AEMS_TH_NAME_MAX];
    const char *a = s;
    while (*a == ' ')
        a++;
    size_t n = (size_t)(dots - a);
    while (n && a[n - 1] == ' ')
        n--;
    if (n >= sizeof label)
        n = sizeof label - 1;
    memcpy(label, a, n);
    label[n] = '\0';
    const char *p = dots;
    while (*p == '.')
        p++;
    char *stop;
    double v = strtod(p, &stop);
    if (stop == p)
        return fail(b, line, "%s", "no number after the dots");
    /* "stonewall energy ... wall# 1": the wall is part of the name */
    const char *rest = stop;
    while (*rest == ' ')
        rest++;
    if (*rest && *rest != '\r') {
        size_t k = strlen(label);
        snprintf(label + k, sizeof label - k, " %.*s", (int)strcspn(rest, "\r"), rest);
    }
    if (!strcmp(label, "time"))
        return state_begin(b, v, line);
    return put(b, AEMS_TH_GLOBAL, "GLSTAT", -1, "", label, v, line);
}

/* matsum: "name=value" pairs; "mat.#" (or any name ending in '#') names the part. */
static int matsum_line(builder *b, const char *s, long line, long *part)
{
    const char *t = s;
    while (*t == ' ')
        t++;
    if (!strncmp(t, "time =", 6) || !strncmp(t, "time=", 5)) {
        char *stop;
        const char *p = strchr(t, '=') + 1;
        double v = strtod(p, &stop);
        if (stop == p)
            return fail(b, line, "%s", "no number after 'time ='");
        return state_begin(b, v, line);
    }
    if (strstr(s, "Maximum mass increase"))
        return 0;
    static const struct { const char *name, *var; } map[] = {
        {"inten", "IE"},   {"kinen", "KE"},   {"x-mom", "XMOM"}, {"y-mom", "YMOM"},
        {"z-mom", "ZMOM"}, {"x-rbv", "XRBV"}, {"y-rbv", "YRBV"}, {"z-rbv", "ZRBV"},
        {"hgeng", "HE"},   {"+mass", "MASS"}, {"mass", "MASS"},
    };
    const char *p = s;
    while ((p = strchr(p, '=')) != NULL) {
        const char *e = p;
        while (e > s && e[-1] == ' ')
            e--;
        const char *a = e;
        while (a > s && a[-1] != ' ')
            a--;
        char name[24];
        size_t n = (size_t)(e - a) < sizeof name - 1 ? (size_t)(e - a) : sizeof name - 1;
        memcpy(name, a, n);
        name[n] = '\0';
        char *stop;
        double v = strtod(p + 1, &stop);
        if (stop == p + 1)
            return fail(b, line, "%s", "no number after '='");
        if (n && name[n - 1] == '#') {
            if (v != floor(v) || v < 0 || v > 1e12)
                return fail(b, line, "%s", "the part number is not a whole number");
            *part = (long)v;
        } else {
            if (*part < 0)
                return fail(b, line, "%s", "a value before the first 'mat.#='");
            const char *var = name;
            for (size_t k = 0; k < sizeof map / sizeof map[0]; k++)
                if (!strcmp(name, map[k].name))
                    var = map[k].var;
            if (put(b, AEMS_TH_PART, "", *part, var, "", v, line))
                return b->rc;
        }
        p = stop;
    }
    return 0;
}

/* The number after `key` in the state line s (the output time); b->rc when either is
 * missing. */
static int number_after(builder *b, const char *s, const char *key, long line, double *t)
{
    const char *p = strstr(s, key);
    if (!p)
        return fail(b, line, "no '%s' in the state line", key);
    char *stop;
    size_t k = strlen(key);
    *t = strtod(p + k, &stop);
    if (stop == p + k)
        return fail(b, line, "no number after '%s'", key);
    return 0;
}

/* Be in the state at time t: a new one unless the current state is at t already. */
static int state_at(builder *b, double t, long line)
{
    return b->in_state && t == b->time ? 0 : state_begin(b, t, line);
}

/* The n values v of one item (group, id) of a group file, named var[0..n). */
static int put_group(builder *b, const char *group, long id, const char *const *var,
                     const double *v, int n, long line)
{
    for (int k = 0; k < n; k++)
        if (put(b, AEMS_TH_GROUP, group, id, var[k], "", v[k], line))
            return b->rc;
    return 0;
}

/* rwforc: "time wall# normal x y z" lines; the others (header, "seg#", segments, "total
 * force") are not read. */
static int rwforc_line(builder *b, const char *s, long line)
{
    const char *t = s;
    while (*t == ' ')
        t++;
    if (!isdigit((unsigned char)*t) && *t != '-' && *t != '+' && *t != '.')
        return 0;
    if (strstr(s, "total force"))
        return 0;
    double v[8];
    int n = numbers(s, v, 8);
    if (n == 4)
        return 0;                      /* a segment line: seg#, x, y, z */
    if (n != 6)
        return fail(b, line, "%s", "expected time, wall#, normal, x, y and z force");
    if (v[1] != floor(v[1]) || v[1] < 0)
        return fail(b, line, "%s", "the wall number is not a whole number");
    if (state_at(b, v[0], line))
        return b->rc;
    static const char *const var[4] = {"FN", "FX", "FY", "FZ"};
    return put_group(b, "RWFORC", (long)v[1], var, v + 2, 4, line);
}

/* nodout: the state line, the column line (translations or rotations), the node lines. */
static int nodout_line(builder *b, const char *s, long line, int *rot)
{
    if (strstr(s, "n o d a l   p r i n t   o u t")) {
        double t;
        if (number_after(b, s, "at time", line, &t))
            return b->rc;
        return state_at(b, t, line);
    }
    if (strstr(s, "nodal point")) {
        *rot = strstr(s, "x-rot") != NULL;
        return 0;
    }
    if (blank(s) || !b->in_state)
        return 0;
    static const char *const tvar[12] = {"DX", "DY", "DZ", "VX", "VY", "VZ",
                                         "AX", "AY", "AZ", "X",  "Y",  "Z"};
    static const char *const rvar[9] = {"RX", "RY", "RZ", "VRX", "VRY", "VRZ",
                                        "ARX", "ARY", "ARZ"};
    int want = *rot ? 10 : 13;
    double v[14];
    int n = numbers(s, v, 14);
    if (n != want)
        return fail(b, line, "%s", *rot ? "expected node and 9 rotation values"
                                        : "expected node and 12 values");
    if (v[0] != floor(v[0]) || v[0] < 0)
        return fail(b, line, "%s", "the node number is not a whole number");
    return put_group(b, "NODOUT", (long)v[0], *rot ? rvar : tvar, v + 1, want - 1, line);
}

/* secforc: line 1 (id, time, forces), line 2 (system, moments), line 3 (centroid, area). */
static int secforc_line(builder *b, const char *s, long line, int *expect, long *id)
{
    if (blank(s))
        return 0;
    if (strstr(s, "line#"))
        return 0;
    double v[8];
    if (*expect == 0) {
        int n = numbers(s, v, 8);
        if (n != 6)
            return fail(b, line, "%s", "expected section#, time, x, y, z force and magnitude");
        if (v[0] != floor(v[0]) || v[0] < 0)
            return fail(b, line, "%s", "the section number is not a whole number");
        *id = (long)v[0];
        static const char *const var[4] = {"FX", "FY", "FZ", "FMAG"};
        if (state_at(b, v[1], line) || put_group(b, "SECFORC", *id, var, v + 2, 4, line))
            return b->rc;
        *expect = 1;
        return 0;
    }
    const char *p = s;
    if (*expect == 1) {
        /* "global system", "rb ID =      N", "ac ID =      N": 27 characters */
        if (strlen(s) < 27)
            return fail(b, line, "%s", "expected the system and the moments");
        p = s + 27;
    }
    int n = numbers(p, v, 8);
    if (n != 4)
        return fail(b, line, "%s", *expect == 1 ? "expected x, y, z moment and magnitude"
                                                : "expected centroid x, y, z and area");
    static const char *const mvar[4] = {"MX", "MY", "MZ", "MMAG"};
    static const char *const cvar[4] = {"CX", "CY", "CZ", "AREA"};
    if (put_group(b, "SECFORC", *id, *expect == 1 ? mvar : cvar, v, 4, line))
        return b->rc;
    *expect = *expect == 1 ? 2 : 0;
    return 0;
}

/* rbdout: state line, body line, then labelled lines (global, then local displacements..). */
static int rbdout_line(builder *b, const char *s, long line, long *id, int *local)
{
    const char *m = strstr(s, "r i g i d   b o d y   m o t i o n");
    if (m) {
        double t;
        if (number_after(b, m, "time=", line, &t))
            return b->rc;
        *id = -1;
        return state_begin(b, t, line);
    }
    const char *rb = strstr(s, "rigid body");
    if (rb && !strchr(s, ':')) {
        char *stop;
        long k = strtol(rb + 10, &stop, 10);
        if (stop == rb + 10 || k < 0)
            return fail(b, line, "%s", "no number after 'rigid body'");
        *id = k;
        *local = 0;
        return 0;
    }
    if (strstr(s, "output in principal or user defined local")) {
        *local = 1;
        return 0;
    }
    const char *colon = strchr(s, ':');
    if (!colon)
        return 0;                      /* headers, "row 1..3" of the direction cosines */
    static const struct { const char *label; int n; const char *var[6]; } rows[] = {
        {"coordinates", 3, {"X", "Y", "Z"}},
        {"displacements", 6, {"DX", "DY", "DZ", "RDX", "RDY", "RDZ"}},
        {"velocities", 6, {"VX", "VY", "VZ", "RVX", "RVY", "RVZ"}},
        {"accelerations", 6, {"AX", "AY", "AZ", "RAX", "RAY", "RAZ"}},
    };
    const char *a = s;
    while (*a == ' ')
        a++;
    for (size_t r = 0; r < sizeof rows / sizeof rows[0]; r++) {
        size_t k = strlen(rows[r].label);
        if (strncmp(a, rows[r].label, k) || a + k != colon)
            continue;
        if (*id < 0)
            return fail(b, line, "%s", "values before the first 'rigid body' line");
        double v[8];
        if (numbers(colon + 1, v, 8) != rows[r].n)
            return fail(b, line, "%s", "wrong number of values in this line");
        for (int j = 0; j < rows[r].n; j++) {
            char var[16];
            snprintf(var, sizeof var, "%s%s", *local ? "L" : "", rows[r].var[j]);
            if (put(b, AEMS_TH_GROUP, "RBDOUT", *id, var, "", v[j], line))
                return b->rc;
        }
        return 0;
    }
    return 0;
}

int aems_lsascii_read(const char *path, int kind, aems_th *out, aems_error *err)
{
    memset(out, 0, sizeof *out);
    if (kind < 0 || kind >= AEMS_LSASCII_N)
        return aems_error_set(err, AEMS_EINVAL, "%s: unknown LS-DYNA ASCII file kind %d", path,
                              kind);
    size_t len;
    char *text = fe_read_text(path, &len, err);
    if (!text)
        return err ? err->code : AEMS_EIO;
    builder b = {.path = path, .kind = kind, .err = err};
    /* column 0: time */
    b.col = calloc(64, sizeof *b.col);
    b.row = calloc(64, sizeof *b.row);
    if (!b.col || !b.row) {
        nomem(&b);
        goto done;
    }
    b.cap_cols = 64;
    b.n_cols = 1;
    b.col[0].kind = AEMS_TH_TIME;
    b.col[0].id = -1;
    snprintf(b.col[0].title, sizeof b.col[0].title, "time");
    long line = 0, part = -1, sec = -1, rb = -1;
    int rot = 0, expect = 0, local = 0, legend = 0, seen_version = 0;
    char *p = text, *end = text + len;
    while (p < end && !b.rc) {
        char *nl = memchr(p, '\n', (size_t)(end - p));
        char *e = nl ? nl : end;
        if (e > p && e[-1] == '\r')
            e--;
        *e = '\0';
        line++;
        const char *s = p;
        p = nl ? nl + 1 : end;
        if (strlen(s) != (size_t)(e - s)) {
            fail(&b, line, "%s", "a NUL byte (not a text file)");
            break;
        }
        if (line == 1)
            continue;                  /* the title */
        if (!seen_version) {
            if (!strstr(s, "ls-dyna")) {
                fail(&b, line, "%s", "no 'ls-dyna (version ...)' line after the title: not an "
                                     "LS-DYNA ASCII output file");
                break;
            }
            seen_version = 1;
            continue;
        }
        if (strstr(s, "{BEGIN LEGEND")) {
            legend = 1;
            continue;
        }
        if (legend) {
            legend = !strstr(s, "{END LEGEND}");
            continue;
        }
        switch (kind) {
        case AEMS_LSASCII_GLSTAT: glstat_line(&b, s, line); break;
        case AEMS_LSASCII_MATSUM: matsum_line(&b, s, line, &part); break;
        case AEMS_LSASCII_RWFORC: rwforc_line(&b, s, line); break;
        case AEMS_LSASCII_NODOUT: nodout_line(&b, s, line, &rot); break;
        case AEMS_LSASCII_SECFORC: secforc_line(&b, s, line, &expect, &sec); break;
        default: rbdout_line(&b, s, line, &rb, &local); break;
        }
    }
    if (b.rc)
        goto done;
    if (kind == AEMS_LSASCII_SECFORC && expect != 0) {
        fail(&b, line, "%s", "the last section ends before its moment and centroid lines");
        goto done;
    }
    /* A last state cut short (a run still writing) is dropped, as for T01. */
    if (b.in_state && (b.n_rows == 0 || b.n_row == b.n_cols)) {
        if (state_end(&b, line))
            goto done;
    }
    if (b.n_rows == 0) {
        fail(&b, line, "%s", "no output time in the file");
        goto done;
    }
    out->n_rows = b.n_rows;
    out->n_cols = b.n_cols;
    out->col = b.col;
    out->v = b.v;
    b.col = NULL;
    b.v = NULL;
    snprintf(out->source, sizeof out->source, "%s", aems_lsascii_name(kind));
done:
    free(b.col);
    free(b.v);
    free(b.row);
    free(text);
    return b.rc;
}

/* ---- LS-DYNA runs in `aems fe DIR` ---------------------------------------------------- */

#include <cjson/cJSON.h>

/* Read DIR/NAME of kind into th when it exists: 1 read, 0 absent, < 0 error. */
static int read_opt(const char *dir, int kind, aems_th *th, char *path, size_t size,
                    aems_error *err)
{
    if (fe_join(path, size, dir, aems_lsascii_name(kind)))
        return aems_error_set(err, AEMS_EINVAL, "%s: path too long", dir);
    if (!fe_is_file(path))
        return 0;
    int rc = aems_lsascii_read(path, kind, th, err);
    return rc == AEMS_OK ? 1 : rc;
}

/* Whether th's times are base's (same count, each within 1e-6 of the largest time). */
static int same_times(const aems_th *base, const aems_th *th)
{
    if (th->n_rows != base->n_rows)
        return 0;
    double tmax = base->n_rows ? fabs(base->v[(base->n_rows - 1) * base->n_cols]) : 0.0;
    for (size_t j = 0; j < th->n_rows; j++)
        if (fabs(th->v[j * th->n_cols] - base->v[j * base->n_cols]) > 1e-6 * (tmax > 0 ? tmax : 1))
            return 0;
    return 1;
}

/* Append the columns of src (selected and renamed by `take`) to dst, same rows. */
typedef int (*take_fn)(aems_th_column *c);

static int append(aems_th *dst, const aems_th *src, take_fn take)
{
    size_t add = 0;
    aems_th_column tmp;
    for (size_t c = 1; c < src->n_cols; c++) {
        tmp = src->col[c];
        add += take(&tmp) != 0;
    }
    if (!add)
        return AEMS_OK;
    size_t m = dst->n_cols + add, n = dst->n_rows;
    aems_th_column *col = realloc(dst->col, m * sizeof *col);
    if (!col)
        return AEMS_ENOMEM;
    dst->col = col;
    double *v = malloc((n ? n : 1) * m * sizeof *v);
    if (!v)
        return AEMS_ENOMEM;
    size_t k = dst->n_cols;
    for (size_t c = 1; c < src->n_cols; c++) {
        tmp = src->col[c];
        if (take(&tmp))
            col[k++] = tmp;
    }
    for (size_t j = 0; j < n; j++) {
        memcpy(v + j * m, dst->v + j * dst->n_cols, dst->n_cols * sizeof *v);
        k = dst->n_cols;
        for (size_t c = 1; c < src->n_cols; c++) {
            tmp = src->col[c];
            if (!take(&tmp))
                continue;
            double x = src->v[j * src->n_cols + c];
            v[j * m + k++] = tmp.var[0] == '-' ? -fabs(x) : x;
        }
    }
    for (size_t c = dst->n_cols; c < m; c++)
        if (col[c].var[0] == '-')
            memmove(col[c].var, col[c].var + 1, strlen(col[c].var));
    free(dst->v);
    dst->v = v;
    dst->n_cols = m;
    return AEMS_OK;
}

static int take_ie(aems_th_column *c)
{
    return c->kind == AEMS_TH_PART && !strcmp(c->var, "IE");
}

static int take_glstat(aems_th_column *c)
{
    static const char *const map[][2] = {{"internal energy", "INTERNAL ENERGY"},
                                         {"kinetic energy", "KINETIC ENERGY"},
                                         {"hourglass energy", "HOURGLASS ENERGY"},
                                         {"sliding interface energy", "CONTACT ENERGY"}};
    for (size_t k = 0; k < sizeof map / sizeof map[0]; k++)
        if (!strcmp(c->title, map[k][0])) {
            snprintf(c->title, sizeof c->title, "%s", map[k][1]);
            return 1;
        }
    return 0;
}

/* rwforc's normal force as the wall group's FNX = -|FN| ("-" marks the sign rule). */
static int take_rwforc(aems_th_column *c)
{
    if (strcmp(c->var, "FN"))
        return 0;
    snprintf(c->group, sizeof c->group, "RWALL (rwforc)");
    snprintf(c->var, sizeof c->var, "-FNX");
    return 1;
}

int fe_lsdyna_history(const char *dir, aems_th *th, char *th_file, size_t size, size_t *rows,
                      aems_error *err)
{
    char path[1100];
    memset(th, 0, sizeof *th);
    int rc = read_opt(dir, AEMS_LSASCII_NODOUT, th, path, sizeof path, err);
    if (rc <= 0)
        return rc == 0 ? AEMS_ENOTFOUND : rc;
    snprintf(th_file, size, "%.1000s", path);
    rows[AEMS_LSASCII_NODOUT] = th->n_rows;
    static const int kinds[3] = {AEMS_LSASCII_MATSUM, AEMS_LSASCII_GLSTAT, AEMS_LSASCII_RWFORC};
    static const take_fn takes[3] = {take_ie, take_glstat, take_rwforc};
    for (int k = 0; k < 3; k++) {
        aems_th o;
        rc = read_opt(dir, kinds[k], &o, path, sizeof path, err);
        if (rc < 0) {
            aems_th_free(th);
            return rc;
        }
        if (rc == 0)
            continue;
        rows[kinds[k]] = o.n_rows;
        if (!same_times(th, &o)) {
            aems_th_free(&o);
            aems_th_free(th);
            return aems_error_set(err, AEMS_EPARSE, "%s: error: its %zu output times are not "
                                  "those of nodout (%zu): give every *DATABASE_ card the same "
                                  "DT", path, rows[kinds[k]], rows[AEMS_LSASCII_NODOUT]);
        }
        rc = append(th, &o, takes[k]);
        aems_th_free(&o);
        if (rc != AEMS_OK) {
            aems_th_free(th);
            return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
        }
    }
    snprintf(th->source, sizeof th->source, "LS-DYNA ASCII");
    return AEMS_OK;
}

/* -FX of column c at time t (s), linear between secforc's output times (deck units * tscale),
 * held at the ends. */
static double section_force(const aems_th *th, long c, double t, double tscale)
{
    size_t n = th->n_rows, m = th->n_cols;
    if (t <= th->v[0] * tscale)
        return -th->v[c];
    for (size_t q = 0; q + 1 < n; q++) {
        double t0 = th->v[q * m] * tscale, t1 = th->v[(q + 1) * m] * tscale;
        if (t <= t1) {
            double f = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
            return -((1 - f) * th->v[q * m + c] + f * th->v[(q + 1) * m + c]);
        }
    }
    return -th->v[(n - 1) * m + c];
}

/* Pm,dyn of member `name` from design.json's crush.members, NAN if absent. */
static double pm_dynamic(const cJSON *design, const char *name)
{
    const cJSON *mem = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(design, "crush"), "members");
    const cJSON *m;
    cJSON_ArrayForEach(m, mem)
    {
        const cJSON *n = cJSON_GetObjectItemCaseSensitive(m, "name");
        const cJSON *p = cJSON_GetObjectItemCaseSensitive(m, "pm_dynamic_N");
        if (cJSON_IsString(n) && !strcmp(n->valuestring, name) && cJSON_IsNumber(p))
            return p->valuedouble;
    }
    return NAN;
}

int fe_secforc_members(const char *dir, aems_fe_results *r, double len, double tscale,
                       double force, size_t *rows, aems_error *err)
{
    for (size_t i = 0; i < r->n_members; i++)
        r->member[i].section_force_mean_N_fe = r->member[i].pm_dynamic_N_crush = NAN;
    char path[1100];
    cJSON *design = NULL;
    if (!fe_join(path, sizeof path, dir, "design.json") && fe_is_file(path)) {
        size_t n;
        char *text = fe_read_text(path, &n, err);
        if (!text)
            return err ? err->code : AEMS_EIO;
        design = cJSON_Parse(text);
        free(text);
        if (!design)
            return aems_error_set(err, AEMS_EPARSE, "%s: error: not JSON", path);
    }
    for (size_t i = 0; i < r->n_members; i++)
        r->member[i].pm_dynamic_N_crush = design ? pm_dynamic(design, r->member[i].name) : NAN;
    cJSON_Delete(design);
    aems_th th;
    int rc = read_opt(dir, AEMS_LSASCII_SECFORC, &th, path, sizeof path, err);
    if (rc <= 0)
        return rc;
    rows[AEMS_LSASCII_SECFORC] = th.n_rows;
    const aems_fe_hist *h = &r->fe;
    for (size_t i = 0; i < r->n_members; i++) {
        aems_fe_result_member *m = &r->member[i];
        long c = aems_th_find_group(&th, "SECFORC", m->part_id, "FX");
        if (c < 0 || m->region < 1 || m->region > 2)
            continue;
        const double *crush = m->region == 1 ? h->crush1 : h->crush2;
        double dmax = r->region[m->region - 1].crush_max_m_fe;
        if (!crush || !(dmax > 0) || h->n < 2)
            continue;
        /* (1/dmax) * sum over loading steps of the mean compressive force * the crush step;
         * the section force (-FX: compression positive) taken at the history's times */
        double work = 0, fprev = section_force(&th, c, h->t[0], tscale) * force;
        for (size_t k = 1; k < h->n; k++) {
            double f = section_force(&th, c, h->t[k], tscale) * force;
            double dd = crush[k] - crush[k - 1];
            if (dd > 0)
                work += 0.5 * (f + fprev) * dd;
            fprev = f;
        }
        m->section_force_mean_N_fe = work / dmax;
    }
    aems_th_free(&th);
    (void)len;
    return AEMS_OK;
}
