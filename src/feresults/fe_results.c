/* fe_results.c — `aems fe DIR`: what OpenRadioss wrote for aems's decks in DIR, laid over
 * the LMS of the same design (include/aems/feresults.h, docs/fe-results.md).
 *
 * The mapping (docs/fe-results.md, measured on ../shared/fe-results/validation-h20):
 *   - the deck's *DATABASE_HISTORY_NODE lists the engine CG node, the body CG node and, in
 *     decks that have it, the bumper reference node, in that order (export_lsdyna.c);
 *     x_engine = -DX(engine), x_body = -DX(body): travel towards the wall, the LMS's x2, x1;
 *   - region 1 crush = x_body - x_engine (both rigid bodies hold their rings);
 *   - region 2 crush = x_engine - x_bumper, with x_bumper the bumper node's travel, or, when
 *     the deck has no bumper history node, min(x_engine, gap): the bumper stops at the wall;
 *   - region energies: the IE of the parts whose *PART title says "region N";
 *   - wall force: -FNX of the TH-RWALL group (force on the vehicle, +x, positive pressing);
 *   - payload deceleration: -(d v_body / dt) by central differences of the body node's
 *     velocity (raw), its CFC 60 (aems_cfc_filter on a uniform resampling), and the node's
 *     own AX sample. */
#include "aems/feresults.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include <cjson/cJSON.h>

#include "aems/filter.h"
#include "aems/lms.h"
#include "fe_results_internal.h"

#define DECK_NAME "aems_crash.k"
#define RUN_NAME "aems_crash"

char *fe_read_text(const char *path, size_t *len, aems_error *err)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        aems_error_set(err, errno == ENOENT ? AEMS_ENOTFOUND : AEMS_EIO, "%s: %s", path,
                       strerror(errno));
        return NULL;
    }
    char *buf = NULL;
    size_t n = 0, cap = 0;
    for (;;) {
        if (cap - n < 65536) {
            cap = cap ? 2 * cap : 262144;
            char *nb = realloc(buf, cap + 1);
            if (!nb) {
                free(buf);
                fclose(fp);
                aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
                return NULL;
            }
            buf = nb;
        }
        size_t k = fread(buf + n, 1, cap - n, fp);
        n += k;
        if (k == 0)
            break;
    }
    int bad = ferror(fp);
    fclose(fp);
    if (bad) {
        free(buf);
        aems_error_set(err, AEMS_EIO, "%s: read error", path);
        return NULL;
    }
    buf[n] = '\0';
    *len = n;
    return buf;
}

int fe_join(char *path, size_t size, const char *dir, const char *name)
{
    int k = snprintf(path, size, "%s/%s", dir, name);
    return k < 0 || (size_t)k >= size ? -1 : 0;
}

int fe_is_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* Whether `hay` contains `needle`, ignoring case. */
static int has_ci(const char *hay, const char *needle)
{
    size_t k = strlen(needle);
    for (; *hay; hay++)
        if (!strncasecmp(hay, needle, k))
            return 1;
    return 0;
}

/* ---- the deck --------------------------------------------------------------------------- */

#define DECK_PARTS_MAX 256

typedef struct deck_info {
    double len_m, time_s, mass_kg;   /* one deck unit in SI */
    char units[32];
    long hist[3];
    size_t n_hist;
    double hist_x[3];                /* initial x of the history nodes (deck units) */
    double x_min;                    /* smallest node x: the bumper plane */
    size_t n_parts;
    long part_id[DECK_PARTS_MAX];
    int part_region[DECK_PARTS_MAX]; /* 0: rigid / not a member */
    char part_title[DECK_PARTS_MAX][AEMS_TH_NAME_MAX];
} deck_info;

static int unit_scale(const char *w, double *len, double *time, double *mass)
{
    if (!strcasecmp(w, "mm")) *len = 1e-3;
    else if (!strcasecmp(w, "m")) *len = 1.0;
    else if (!strcasecmp(w, "ms")) *time = 1e-3;
    else if (!strcasecmp(w, "s") || !strcasecmp(w, "sec")) *time = 1.0;
    else if (!strcasecmp(w, "kg")) *mass = 1.0;
    else if (!strcasecmp(w, "ton") || !strcasecmp(w, "tonne") || !strcasecmp(w, "mton")) *mass = 1e3;
    else if (!strcasecmp(w, "g")) *mass = 1e-3;
    else return -1;
    return 0;
}

/* The region in a part title "... region N ...", 0 when none. */
static int title_region(const char *t)
{
    const char *r = strstr(t, "region ");
    if (!r)
        return 0;
    int k = atoi(r + 7);
    return k == 1 || k == 2 ? k : 0;
}

static int read_deck(const char *path, deck_info *d, aems_error *err)
{
    memset(d, 0, sizeof *d);
    d->len_m = 1e-3; /* aems's LS-DYNA default, mm-ms-kg */
    d->time_s = 1e-3;
    d->mass_kg = 1.0;
    snprintf(d->units, sizeof d->units, "mm ms kg");
    d->x_min = INFINITY;
    size_t len;
    char *text = fe_read_text(path, &len, err);
    if (!text)
        return err ? err->code : AEMS_EIO;
    enum { NONE, UNITS, HIST, NODE, PART_TITLE, PART_DATA } mode = NONE;
    long lineno = 0;
    char *save = NULL;
    for (char *line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        lineno++;
        size_t n = strlen(line);
        if (n && line[n - 1] == '\r')
            line[--n] = '\0';
        if (line[0] == '$')
            continue;
        if (line[0] == '*') {
            mode = !strncasecmp(line, "*CONTROL_UNITS", 14)            ? UNITS
                   : !strncasecmp(line, "*DATABASE_HISTORY_NODE", 22) ? HIST
                   : !strcasecmp(line, "*NODE")                        ? NODE
                   : !strncasecmp(line, "*PART", 5) && !line[5]        ? PART_TITLE
                                                                       : NONE;
            continue;
        }
        if (mode == UNITS) {
            char a[16], b[16], c[16];
            double L = d->len_m, T = d->time_s, M = d->mass_kg;
            if (sscanf(line, "%15s %15s %15s", a, b, c) == 3 && !unit_scale(a, &L, &T, &M) &&
                !unit_scale(b, &L, &T, &M) && !unit_scale(c, &L, &T, &M)) {
                d->len_m = L;
                d->time_s = T;
                d->mass_kg = M;
                snprintf(d->units, sizeof d->units, "%.9s %.9s %.9s", a, b, c);
            }
            mode = NONE;
        } else if (mode == HIST) {
            for (size_t k = 0; k + 1 <= n && k < 80; k += 10) {
                char f[11];
                snprintf(f, sizeof f, "%.10s", line + k);
                long id = strtol(f, NULL, 10);
                if (id > 0 && d->n_hist < 3)
                    d->hist[d->n_hist++] = id;
            }
        } else if (mode == NODE) {
            char idf[9];
            snprintf(idf, sizeof idf, "%.8s", line);
            long id = strtol(idf, NULL, 10);
            if (n < 24 || id <= 0)
                continue;
            char xf[17];
            snprintf(xf, sizeof xf, "%.16s", line + 8);
            double x = strtod(xf, NULL);
            if (x < d->x_min)
                d->x_min = x;
            for (size_t k = 0; k < d->n_hist; k++)
                if (d->hist[k] == id)
                    d->hist_x[k] = x;
        } else if (mode == PART_TITLE) {
            if (d->n_parts < DECK_PARTS_MAX) {
                char *t = d->part_title[d->n_parts];
                snprintf(t, AEMS_TH_NAME_MAX, "%s", line);
                size_t k = strlen(t);
                while (k && t[k - 1] == ' ')
                    t[--k] = '\0';
            }
            mode = PART_DATA;
        } else if (mode == PART_DATA) {
            char f[11];
            snprintf(f, sizeof f, "%.10s", line);
            long pid = strtol(f, NULL, 10);
            if (d->n_parts < DECK_PARTS_MAX && pid > 0) {
                d->part_id[d->n_parts] = pid;
                d->part_region[d->n_parts] = title_region(d->part_title[d->n_parts]);
                d->n_parts++;
            }
            mode = NONE;
        }
    }
    free(text);
    if (d->n_hist < 2)
        return aems_error_set(err, AEMS_EPARSE, "%s: error: *DATABASE_HISTORY_NODE does not "
                              "list the engine and body nodes (an aems deck lists both)", path);
    if (!isfinite(d->x_min))
        return aems_error_set(err, AEMS_EPARSE, "%s: error: no *NODE block", path);
    (void)lineno;
    return AEMS_OK;
}

/* The region of a time-history part column: by part id in the deck (T01), else by title
 * (the CSV gives titles only, cut to the T01's title width), else the title's "region N". */
static int part_region(const deck_info *d, const aems_th_column *c, char *name, size_t size)
{
    for (size_t k = 0; k < d->n_parts; k++) {
        size_t tl = strlen(c->title);
        if ((c->id >= 0 && d->part_id[k] == c->id) ||
            (c->id < 0 && tl && !strncmp(d->part_title[k], c->title, tl))) {
            sscanf(d->part_title[k], "%63s", name);
            (void)size;
            return d->part_region[k];
        }
    }
    sscanf(c->title, "%63s", name);
    return title_region(c->title);
}

/* ---- the LMS files ---------------------------------------------------------------------- */

typedef struct lms_info {
    int present;
    double d1_max, d2_max, e1, e2, x1_max, t_yield1, t_full2, peak_g, peak_cfc_g, fs1, fs2,
        dp1;
    char mode[8];
} lms_info;

static double jnum(const cJSON *o, const char *k)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static int read_summary(const char *path, lms_info *l, aems_error *err)
{
    size_t len;
    char *text = fe_read_text(path, &len, err);
    if (!text)
        return err ? err->code : AEMS_EIO;
    cJSON *root = cJSON_Parse(text);
    free(text);
    const cJSON *m = cJSON_GetObjectItemCaseSensitive(root, "metrics");
    const cJSON *t = cJSON_GetObjectItemCaseSensitive(root, "tuning");
    if (!cJSON_IsObject(m) || !cJSON_IsObject(t)) {
        cJSON_Delete(root);
        return aems_error_set(err, AEMS_EPARSE, "%s: error: not an aems summary.json (no "
                              "\"metrics\" and \"tuning\")", path);
    }
    l->d1_max = jnum(m, "d1_max_m");
    l->d2_max = jnum(m, "d2_max_m");
    l->e1 = jnum(m, "absorbed1_J");
    l->e2 = jnum(m, "absorbed2_J");
    l->x1_max = jnum(m, "x1_max_m");
    l->t_yield1 = jnum(m, "t_yield1_s");
    l->t_full2 = jnum(m, "t_full2_s");
    l->peak_g = jnum(m, "peak_decel_g");
    l->peak_cfc_g = jnum(m, "peak_decel_cfc_g");
    l->fs1 = jnum(t, "fs1_N");
    l->fs2 = jnum(t, "fs2_N");
    l->dp1 = jnum(t, "dp1_m");
    const cJSON *mode = cJSON_GetObjectItemCaseSensitive(m, "crash_mode");
    snprintf(l->mode, sizeof l->mode, "%s", cJSON_IsString(mode) ? mode->valuestring : "");
    l->present = 1;
    cJSON_Delete(root);
    return AEMS_OK;
}

/* lms_history.csv: a header of names, then numbers (the mode columns are text). */
static int read_lms_history(const char *path, aems_lms_hist *h, aems_error *err)
{
    size_t len;
    char *text = fe_read_text(path, &len, err);
    if (!text)
        return err ? err->code : AEMS_EIO;
    static const char *const want[] = {"t_s", "d1_m", "d2_m", "x1_m", "x2_m",
                                       "work1_J", "work2_J", "f2_N", "decel1_g"};
    enum { NW = sizeof want / sizeof want[0] };
    int colof[NW];
    for (int k = 0; k < NW; k++)
        colof[k] = -1;
    char *save = NULL;
    char *line = strtok_r(text, "\n", &save);
    int ncol = 0;
    if (line) {
        char *s2 = NULL;
        for (char *f = strtok_r(line, ",\r", &s2); f; f = strtok_r(NULL, ",\r", &s2), ncol++)
            for (int k = 0; k < NW; k++)
                if (!strcmp(f, want[k]))
                    colof[k] = ncol;
    }
    for (int k = 0; k < NW; k++)
        if (colof[k] < 0) {
            free(text);
            return aems_error_set(err, AEMS_EPARSE, "%s:1: error: no column %s", path, want[k]);
        }
    size_t cap = 0, n = 0;
    double *cols[NW] = {0};
    long lineno = 1;
    int rc = AEMS_OK;
    while ((line = strtok_r(NULL, "\n", &save)) != NULL) {
        lineno++;
        if (n == cap) {
            cap = cap ? 2 * cap : 4096;
            for (int k = 0; k < NW; k++) {
                double *nc = realloc(cols[k], cap * sizeof *nc);
                if (!nc) {
                    rc = aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
                    goto done;
                }
                cols[k] = nc;
            }
        }
        char *p = line;
        int c = 0, got = 0;
        while (p && *p) {
            for (int k = 0; k < NW; k++)
                if (colof[k] == c) {
                    char *stop;
                    cols[k][n] = strtod(p, &stop);
                    if (stop == p) {
                        rc = aems_error_set(err, AEMS_EPARSE, "%s:%ld: error: %s is not a number",
                                            path, lineno, want[k]);
                        goto done;
                    }
                    got++;
                }
            p = strchr(p, ',');
            if (p)
                p++;
            c++;
        }
        if (got != NW) {
            rc = aems_error_set(err, AEMS_EPARSE, "%s:%ld: error: %d columns, the header has %d",
                                path, lineno, c, ncol);
            goto done;
        }
        n++;
    }
    h->n = n;
    h->t = cols[0];
    h->d1 = cols[1];
    h->d2 = cols[2];
    h->x1 = cols[3];
    h->x2 = cols[4];
    h->work1 = cols[5];
    h->work2 = cols[6];
    h->f2 = cols[7];
    h->decel = cols[8];
    free(text);
    return AEMS_OK;
done:
    for (int k = 0; k < NW; k++)
        free(cols[k]);
    free(text);
    return rc;
}

/* ---- the histories ---------------------------------------------------------------------- */

static double *col_si(const aems_th *th, long c, double scale, double sign)
{
    double *v = malloc((th->n_rows ? th->n_rows : 1) * sizeof *v);
    if (!v)
        return NULL;
    for (size_t j = 0; j < th->n_rows; j++)
        v[j] = c >= 0 ? sign * scale * th->v[j * th->n_cols + (size_t)c] : NAN;
    return v;
}

/* Linear interpolation of (x, y) at xi (x ascending, repeats allowed). */
static double interp(const double *x, const double *y, size_t n, double xi)
{
    if (!n)
        return NAN;
    if (xi <= x[0])
        return y[0];
    if (xi >= x[n - 1])
        return y[n - 1];
    size_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (x[mid] <= xi)
            lo = mid;
        else
            hi = mid;
    }
    double dx = x[hi] - x[lo];
    return dx > 0 ? y[lo] + (y[hi] - y[lo]) * (xi - x[lo]) / dx : y[hi];
}

/* CFC `cls` of y(t) (samples not quite uniform): resampled at the mean interval, filtered,
 * interpolated back at t. NAN everywhere if the sampling is too coarse for the class. */
static void cfc_nonuniform(const double *t, const double *y, size_t n, double cls, double *out)
{
    for (size_t j = 0; j < n; j++)
        out[j] = NAN;
    if (n < 3)
        return;
    double dt = (t[n - 1] - t[0]) / (double)(n - 1);
    double *u = malloc(n * sizeof *u), *tu = malloc(n * sizeof *tu);
    if (u && tu) {
        for (size_t j = 0; j < n; j++) {
            tu[j] = t[0] + dt * (double)j;
            u[j] = interp(t, y, n, tu[j]);
        }
        if (aems_cfc_filter(cls, dt, u, u, n, NULL) == AEMS_OK)
            for (size_t j = 0; j < n; j++)
                out[j] = interp(tu, u, n, t[j]);
    }
    free(u);
    free(tu);
}

static double peak(const double *v, size_t n, size_t *at)
{
    double m = -INFINITY;
    for (size_t j = 0; j < n; j++)
        if (v[j] > m) {
            m = v[j];
            if (at)
                *at = j;
        }
    return n ? m : NAN;
}

/* The first time crush reaches level (linear between samples), NAN if never. */
static double first_reach(const double *t, const double *c, size_t n, double level,
                          size_t *at)
{
    for (size_t j = 0; j < n; j++)
        if (c[j] >= level) {
            if (at)
                *at = j;
            if (j == 0)
                return t[0];
            double f = (level - c[j - 1]) / (c[j] - c[j - 1]);
            return t[j - 1] + f * (t[j] - t[j - 1]);
        }
    return NAN;
}

static void region_metrics(const aems_fe_hist *h, int k, aems_fe_region *r)
{
    const double *c = k == 0 ? h->crush1 : h->crush2, *e = k == 0 ? h->e1 : h->e2;
    size_t at = 0;
    r->crush_max_m_fe = peak(c, h->n, &at);
    r->t_crush_max_s_fe = h->t[at];
    r->energy_J_fe = h->n ? e[h->n - 1] : NAN;
    r->mean_force_N_fe = r->crush_max_m_fe > 0 ? r->energy_J_fe / r->crush_max_m_fe : NAN;
    size_t a25, a75;
    double m = r->crush_max_m_fe;
    r->mean_force_steady_N_fe = NAN;
    if (m > 0 && isfinite(first_reach(h->t, c, h->n, 0.25 * m, &a25)) &&
        isfinite(first_reach(h->t, c, h->n, 0.75 * m, &a75)) && c[a75] > c[a25])
        r->mean_force_steady_N_fe = (e[a75] - e[a25]) / (c[a75] - c[a25]);
}

static void add_diff(aems_fe_results *r, const char *q, const char *unit, double scale,
                     double fe, double lms)
{
    if (r->n_diffs == AEMS_FE_DIFFS_MAX)
        return;
    aems_fe_diff *d = &r->diff[r->n_diffs++];
    d->quantity = q;
    d->unit = unit;
    d->scale = scale;
    d->fe = fe;
    d->lms = lms;
}

void aems_fe_results_free(aems_fe_results *r)
{
    if (!r)
        return;
    aems_fe_hist *h = &r->fe;
    double **fe[] = {&h->t, &h->crush1, &h->crush2, &h->x_engine, &h->x_body, &h->v_engine,
                     &h->v_body, &h->e1, &h->e2, &h->wall_force, &h->decel_raw,
                     &h->decel_cfc, &h->decel_node};
    for (size_t k = 0; k < sizeof fe / sizeof fe[0]; k++) {
        free(*fe[k]);
        *fe[k] = NULL;
    }
    aems_lms_hist *l = &r->lms;
    double **lm[] = {&l->t, &l->d1, &l->d2, &l->x1, &l->x2, &l->work1, &l->work2, &l->f2,
                     &l->decel};
    for (size_t k = 0; k < sizeof lm / sizeof lm[0]; k++) {
        free(*lm[k]);
        *lm[k] = NULL;
    }
    h->n = l->n = 0;
}

/* The time history in dir: RUN T01 (with its _TITLES), else its th_to_csv CSV. */
static int read_history(const char *dir, aems_fe_results *r, aems_th *th, aems_error *err)
{
    char t01[1100], titles[1100], csv[1100];
    if (fe_join(t01, sizeof t01, dir, RUN_NAME "T01") ||
        fe_join(titles, sizeof titles, dir, RUN_NAME "T01_TITLES") ||
        fe_join(csv, sizeof csv, dir, RUN_NAME "T01.csv"))
        return aems_error_set(err, AEMS_EINVAL, "%s: path too long", dir);
    if (fe_is_file(t01)) {
        snprintf(r->th_file, sizeof r->th_file, "%.1000s", t01);
        return aems_th_read_t01(t01, fe_is_file(titles) ? titles : NULL, th, err);
    }
    if (fe_is_file(csv)) {
        snprintf(r->th_file, sizeof r->th_file, "%.1000s", csv);
        return aems_th_read_csv(csv, th, err);
    }
    int rc = fe_lsdyna_history(dir, th, r->th_file, sizeof r->th_file, r->lsascii_rows, err);
    if (rc != AEMS_ENOTFOUND)
        return rc;
    return aems_error_set(err, AEMS_ENOTFOUND, "%s: no time history (OpenRadioss' %sT01 or "
                          "%sT01.csv, or LS-DYNA's nodout): run the solver on %s first (aems "
                          "fe %s --run)", dir, RUN_NAME, RUN_NAME, DECK_NAME, dir);
}

static void read_listings(const char *dir, aems_fe_results *r)
{
    aems_fe_listing_init(&r->listing);
    char path[1100];
    size_t len;
    char *text;
    if (!fe_join(path, sizeof path, dir, RUN_NAME "_0000.out") &&
        (text = fe_read_text(path, &len, NULL)) != NULL) {
        aems_fe_listing_parse_starter(text, len, &r->listing);
        free(text);
    }
    if (!fe_join(path, sizeof path, dir, RUN_NAME "_0001.out") &&
        (text = fe_read_text(path, &len, NULL)) != NULL) {
        aems_fe_listing_parse_engine(text, len, &r->listing);
        free(text);
    }
}

static long find_global(const aems_th *th, const char *name)
{
    for (size_t c = 0; c < th->n_cols; c++)
        if (th->col[c].kind == AEMS_TH_GLOBAL && !strcmp(th->col[c].title, name))
            return (long)c;
    return -1;
}

/* The column of a history node's variable, whatever the TH group's title. */
static long find_node(const aems_th *th, long id, const char *var)
{
    for (size_t c = 0; c < th->n_cols; c++)
        if (th->col[c].kind == AEMS_TH_GROUP && th->col[c].id == id &&
            !strcmp(th->col[c].var, var) && !has_ci(th->col[c].group, "RWALL") &&
            !has_ci(th->col[c].group, "INTER"))
            return (long)c;
    return -1;
}

/* The solver's cost (issue 16 item 5): Engine wall time per simulated ms. The simulated time
 * is the Engine listing's last cycle line ("162600   200.0 ..." in the shared run), else the
 * time history's last row (its last sample may fall short of t_end: 199.8 of 200 ms there). */
static void solver_cost(aems_fe_results *r, const aems_th *th, double T)
{
    const aems_fe_listing *l = &r->listing;
    r->engine_t_end_s = isfinite(l->t_last) ? l->t_last * T : NAN;
    double t_s = r->engine_t_end_s;
    if (!(t_s > 0) && th->n_rows)
        t_s = th->v[(th->n_rows - 1) * th->n_cols] * T;
    r->wall_s_per_ms = isfinite(l->engine_wall_s) && t_s > 0 ? l->engine_wall_s / (t_s * 1e3)
                                                             : NAN;
}

int aems_fe_read_dir(const char *dir, aems_fe_results *r, aems_error *err)
{
    memset(r, 0, sizeof *r);
    snprintf(r->dir, sizeof r->dir, "%s", dir);
    aems_th th;
    memset(&th, 0, sizeof th);
    deck_info *d = calloc(1, sizeof *d);
    if (!d)
        return aems_error_set(err, AEMS_ENOMEM, "out of memory");
    char path[1100];
    int rc;
    if (fe_join(path, sizeof path, dir, DECK_NAME)) {
        free(d);
        return aems_error_set(err, AEMS_EINVAL, "%s: path too long", dir);
    }
    if (!fe_is_file(path)) {
        free(d);
        return aems_error_set(err, AEMS_ENOTFOUND, "%s: no deck %s (aems export --format "
                              "lsdyna -o %s, or aems run -o %s)", dir, DECK_NAME, dir, dir);
    }
    if ((rc = read_deck(path, d, err)) != AEMS_OK || (rc = read_history(dir, r, &th, err)) != AEMS_OK) {
        free(d);
        return rc;
    }
    read_listings(dir, r);
    /* T01 and th_to_csv are OpenRadioss' formats (the T01 banner says so too) */
    snprintf(r->solver_name, sizeof r->solver_name, "%s",
             strcmp(th.source, "LS-DYNA ASCII") ? "OpenRadioss" : "LS-DYNA");
    snprintf(r->units, sizeof r->units, "%s", d->units);
    const double L = d->len_m, T = d->time_s, M = d->mass_kg;
    const double F = M * L / (T * T), E = M * L * L / (T * T), V = L / T, A = L / (T * T);
    solver_cost(r, &th, T);
    r->node_engine = d->hist[0];
    r->node_body = d->hist[1];
    r->node_bumper = d->n_hist > 2 ? d->hist[2] : -1;
    r->gap_m = d->x_min * L;
    r->x0_engine_m = d->hist_x[0] * L;
    r->x0_body_m = d->hist_x[1] * L;

    long c_dxe = find_node(&th, r->node_engine, "DX"), c_dxb = find_node(&th, r->node_body, "DX");
    long c_vxe = find_node(&th, r->node_engine, "VX"), c_vxb = find_node(&th, r->node_body, "VX");
    long c_axb = find_node(&th, r->node_body, "AX");
    long c_dxu = r->node_bumper > 0 ? find_node(&th, r->node_bumper, "DX") : -1;
    if (c_dxe < 0 || c_dxb < 0 || c_vxb < 0) {
        aems_th_free(&th);
        free(d);
        return aems_error_set(err, AEMS_EPARSE, "%s: error: no DX/VX history of the engine node "
                              "%ld and the body node %ld (*DATABASE_HISTORY_NODE of %s)",
                              r->th_file, r->node_engine, r->node_body, DECK_NAME);
    }
    aems_fe_hist *h = &r->fe;
    size_t n = th.n_rows;
    h->n = n;
    h->t = col_si(&th, 0, T, 1.0);
    h->x_engine = col_si(&th, c_dxe, L, -1.0);
    h->x_body = col_si(&th, c_dxb, L, -1.0);
    h->v_engine = col_si(&th, c_vxe, V, -1.0);
    h->v_body = col_si(&th, c_vxb, V, -1.0);
    h->decel_node = col_si(&th, c_axb, A / AEMS_G_M_PER_S2, 1.0);
    double *x_bump = c_dxu >= 0 ? col_si(&th, c_dxu, L, -1.0) : NULL;
    h->crush1 = malloc((n ? n : 1) * sizeof(double));
    h->crush2 = malloc((n ? n : 1) * sizeof(double));
    h->e1 = calloc(n ? n : 1, sizeof(double));
    h->e2 = calloc(n ? n : 1, sizeof(double));
    h->wall_force = calloc(n ? n : 1, sizeof(double));
    h->decel_raw = malloc((n ? n : 1) * sizeof(double));
    h->decel_cfc = malloc((n ? n : 1) * sizeof(double));
    if (!h->t || !h->x_engine || !h->x_body || !h->v_engine || !h->v_body || !h->decel_node ||
        !h->crush1 || !h->crush2 || !h->e1 || !h->e2 || !h->wall_force || !h->decel_raw ||
        !h->decel_cfc || (c_dxu >= 0 && !x_bump)) {
        free(x_bump);
        aems_th_free(&th);
        free(d);
        aems_fe_results_free(r);
        return aems_error_set(err, AEMS_ENOMEM, "out of memory");
    }
    for (size_t j = 0; j < n; j++) {
        double xb = x_bump ? x_bump[j] : fmin(h->x_engine[j], r->gap_m);
        h->crush2[j] = h->x_engine[j] - xb;
        if (!x_bump && h->crush2[j] < 0)
            h->crush2[j] = 0;
        h->crush1[j] = h->x_body[j] - h->x_engine[j];
    }
    free(x_bump);
    if (c_dxu < 0)
        snprintf(r->note, sizeof r->note, "the deck has no bumper history node: region 2 crush "
                 "= engine travel - gap (%.4g mm), assuming the bumper stays at the wall once "
                 "there", r->gap_m * 1e3);
    /* part energies by region */
    for (size_t c = 0; c < th.n_cols; c++) {
        const aems_th_column *k = &th.col[c];
        if (k->kind != AEMS_TH_PART || strcmp(k->var, "IE"))
            continue;
        char name[64] = "";
        int reg = part_region(d, k, name, sizeof name);
        if (reg < 1)
            continue;
        double *e = reg == 1 ? h->e1 : h->e2;
        for (size_t j = 0; j < n; j++)
            e[j] += E * th.v[j * th.n_cols + c];
        if (r->n_members < AEMS_FE_MEMBERS_MAX) {
            aems_fe_result_member *m = &r->member[r->n_members++];
            snprintf(m->name, sizeof m->name, "%s", name);
            m->part_id = k->id;
            m->region = reg;
            m->energy_J_fe = n ? E * th.v[(n - 1) * th.n_cols + c] : NAN;
        }
    }
    /* the wall: every rigid wall's FNX, on the vehicle */
    for (size_t c = 0; c < th.n_cols; c++)
        if (th.col[c].kind == AEMS_TH_GROUP && has_ci(th.col[c].group, "RWALL") &&
            !strcmp(th.col[c].var, "FNX"))
            for (size_t j = 0; j < n; j++)
                h->wall_force[j] -= F * th.v[j * th.n_cols + c];
    /* payload deceleration: central differences of the body velocity */
    for (size_t j = 0; j < n; j++) {
        size_t a = j ? j - 1 : 0, b = j + 1 < n ? j + 1 : n - 1;
        double dt = h->t[b] - h->t[a];
        h->decel_raw[j] = dt > 0 ? -(h->v_body[b] - h->v_body[a]) / dt / AEMS_G_M_PER_S2 : 0.0;
    }
    cfc_nonuniform(h->t, h->decel_raw, n, 60.0, h->decel_cfc);

    /* global energies */
    long c_ie = find_global(&th, "INTERNAL ENERGY"), c_ke = find_global(&th, "KINETIC ENERGY");
    long c_hg = find_global(&th, "HOURGLASS ENERGY"), c_ce = find_global(&th, "CONTACT ENERGY");
    r->energy_ratio_end_fe = r->hourglass_J_fe = r->contact_J_fe = NAN;
    if (n && c_ie >= 0 && c_ke >= 0 && th.v[c_ke] > 0)
        r->energy_ratio_end_fe = (th.v[(n - 1) * th.n_cols + c_ie] +
                                  th.v[(n - 1) * th.n_cols + c_ke]) / th.v[c_ke];
    if (n && c_hg >= 0)
        r->hourglass_J_fe = E * th.v[(n - 1) * th.n_cols + c_hg];
    if (n && c_ce >= 0)
        r->contact_J_fe = E * th.v[(n - 1) * th.n_cols + c_ce];
    aems_th_free(&th);
    free(d);

    /* the LMS */
    lms_info lm;
    memset(&lm, 0, sizeof lm);
    char sum[1100], hist[1100];
    if (!fe_join(sum, sizeof sum, dir, "summary.json") && fe_is_file(sum)) {
        if ((rc = read_summary(sum, &lm, err)) != AEMS_OK) {
            aems_fe_results_free(r);
            return rc;
        }
        if (!fe_join(hist, sizeof hist, dir, "lms_history.csv") && fe_is_file(hist) &&
            (rc = read_lms_history(hist, &r->lms, err)) != AEMS_OK) {
            aems_fe_results_free(r);
            return rc;
        }
    }
    r->has_lms = lm.present;
    if (!lm.present) {
        lm.d1_max = lm.d2_max = lm.e1 = lm.e2 = lm.x1_max = lm.t_yield1 = lm.t_full2 =
            lm.peak_g = lm.peak_cfc_g = lm.fs1 = lm.fs2 = lm.dp1 = NAN;
    }

    /* metrics */
    for (int k = 0; k < 2; k++) {
        aems_fe_region *g = &r->region[k];
        g->region = k + 1;
        region_metrics(h, k, g);
        g->crush_max_m_lms = k == 0 ? lm.d1_max : lm.d2_max;
        g->energy_J_lms = k == 0 ? lm.e1 : lm.e2;
        g->mean_force_N_lms = g->crush_max_m_lms > 0 ? g->energy_J_lms / g->crush_max_m_lms : NAN;
        g->fs_N_lms = k == 0 ? lm.fs1 : lm.fs2;
    }
    for (size_t i = 0; i < r->n_members; i++) {
        aems_fe_result_member *m = &r->member[i];
        double c = r->region[m->region - 1].crush_max_m_fe;
        m->mean_force_N_fe = c > 0 ? m->energy_J_fe / c : NAN;
    }
    if ((rc = fe_secforc_members(dir, r, L, T, F, r->lsascii_rows, err)) != AEMS_OK) {
        aems_fe_results_free(r);
        return rc;
    }
    double esum = r->region[0].energy_J_fe + r->region[1].energy_J_fe;
    r->energy_share2_fe = esum > 0 ? r->region[1].energy_J_fe / esum : NAN;
    double lsum = lm.e1 + lm.e2;
    r->energy_share2_lms = lsum > 0 ? lm.e2 / lsum : NAN;
    /* crash mode: CM2 if region 1 leaves its elastic range (crush > the LMS's dp1) before
     * region 2 is fully crushed (the engine's velocity first reaches zero), else CM1 */
    r->dp1_m_lms = lm.dp1;
    double dp1 = isfinite(lm.dp1) ? lm.dp1 : 0.01 * (r->x0_body_m - r->x0_engine_m);
    r->t_yield1_fe = first_reach(h->t, h->crush1, n, dp1, NULL);
    r->t_full2_fe = NAN;
    for (size_t j = 1; j < n; j++)
        if (h->crush2[j] > 0 && h->v_engine[j] <= 0) {
            double f = h->v_engine[j - 1] / (h->v_engine[j - 1] - h->v_engine[j]);
            r->t_full2_fe = h->t[j - 1] + f * (h->t[j] - h->t[j - 1]);
            break;
        }
    int cm2 = isfinite(r->t_yield1_fe) && (!isfinite(r->t_full2_fe) || r->t_yield1_fe < r->t_full2_fe);
    snprintf(r->crash_mode_fe, sizeof r->crash_mode_fe, "%s", cm2 ? "CM2" : "CM1");
    snprintf(r->crash_mode_lms, sizeof r->crash_mode_lms, "%s", lm.mode);
    r->t_yield1_lms = lm.t_yield1;
    r->t_full2_lms = lm.t_full2;
    size_t at = 0;
    r->body_x_max_fe = peak(h->x_body, n, &at);
    r->body_x_max_lms = lm.x1_max;
    r->body_reached_wall_fe = r->x0_body_m - r->body_x_max_fe <= 1e-3;
    r->t_body_wall_s_fe = r->body_reached_wall_fe ? first_reach(h->t, h->x_body, n,
                                                                r->x0_body_m - 1e-3, NULL)
                                                  : NAN;
    r->wall_force_peak_N_fe = peak(h->wall_force, n, &at);
    r->t_wall_force_peak_s_fe = n ? h->t[at] : NAN;
    r->wall_force_peak_N_lms = r->lms.n ? peak(r->lms.f2, r->lms.n, NULL) : NAN;
    r->decel_peak_g_fe = peak(h->decel_raw, n, NULL);
    r->decel_peak_cfc_g_fe = peak(h->decel_cfc, n, NULL);
    r->decel_peak_g_lms = lm.peak_g;
    r->decel_peak_cfc_g_lms = lm.peak_cfc_g;

    add_diff(r, "region 1 crush max", "mm", 1e3, r->region[0].crush_max_m_fe, lm.d1_max);
    add_diff(r, "region 2 crush max", "mm", 1e3, r->region[1].crush_max_m_fe, lm.d2_max);
    add_diff(r, "region 1 energy", "kJ", 1e-3, r->region[0].energy_J_fe, lm.e1);
    add_diff(r, "region 2 energy", "kJ", 1e-3, r->region[1].energy_J_fe, lm.e2);
    add_diff(r, "energy share of region 2", "%", 100.0, r->energy_share2_fe, r->energy_share2_lms);
    add_diff(r, "region 1 mean force (energy / crush)", "kN", 1e-3,
             r->region[0].mean_force_N_fe, r->region[0].mean_force_N_lms);
    add_diff(r, "region 2 mean force (energy / crush)", "kN", 1e-3,
             r->region[1].mean_force_N_fe, r->region[1].mean_force_N_lms);
    add_diff(r, "region 1 steady force (FE) vs LMS Fs1", "kN", 1e-3,
             r->region[0].mean_force_steady_N_fe, lm.fs1);
    add_diff(r, "region 2 steady force (FE) vs LMS Fs2", "kN", 1e-3,
             r->region[1].mean_force_steady_N_fe, lm.fs2);
    add_diff(r, "body travel max (x1 max)", "mm", 1e3, r->body_x_max_fe, lm.x1_max);
    add_diff(r, "region 1 leaves elastic range", "ms", 1e3, r->t_yield1_fe, lm.t_yield1);
    add_diff(r, "region 2 full crush (engine stops)", "ms", 1e3, r->t_full2_fe, lm.t_full2);
    add_diff(r, "peak wall force", "kN", 1e-3, r->wall_force_peak_N_fe, r->wall_force_peak_N_lms);
    add_diff(r, "peak payload deceleration (raw)", "g", 1.0, r->decel_peak_g_fe, lm.peak_g);
    add_diff(r, "peak payload deceleration (CFC 60)", "g", 1.0, r->decel_peak_cfc_g_fe,
             lm.peak_cfc_g);
    return AEMS_OK;
}
