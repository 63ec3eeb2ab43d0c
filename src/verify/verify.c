/* verify.c — `aems verify`: run ccx on the CalculiX verification decks named by
 * ccx_verify.json and compare the solver's axial stiffness and masses with the design
 * (include/aems/verify.h, docs/calculix-verification.md). */
#include "aems/verify.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "file_read.h"
#include "grow.h"

/* The manifest is small: a bigger file is not one (and /dev/zero is not read forever). */
#define MANIFEST_MAX (1u << 20)

/* Read a whole text file (aems_file_read: regular files only, at most MANIFEST_MAX bytes,
 * never blocking on a FIFO); AEMS_ENOTFOUND when it does not exist. */
static int slurp(const char *path, char **out, aems_error *err)
{
    size_t len;
    aems_read_info info;
    aems_read_status st = aems_file_read(path, MANIFEST_MAX, out, &len, &info);
    if (st == AEMS_READ_OK)
        return AEMS_OK;
    if (st == AEMS_READ_CANNOT_OPEN && info.errnum == ENOENT)
        return aems_error_set(err, AEMS_ENOTFOUND, "%s: %s", path, strerror(ENOENT));
    char why[160];
    aems_read_reason(st, &info, MANIFEST_MAX, why, sizeof why);
    /* a FIFO, a device or a huge file is a bad argument (exit 2), not a fault of aems */
    int code = st == AEMS_READ_NO_MEMORY                                    ? AEMS_ENOMEM
               : st == AEMS_READ_NOT_REGULAR || st == AEMS_READ_TOO_LARGE ? AEMS_EINVAL
                                                                            : AEMS_EIO;
    return aems_error_set(err, code, "%s: %s", path, why);
}

/* A positive finite number field of a manifest object. */
static int get_pos(const cJSON *o, const char *key, const char *where, const char *path,
                   double *out, aems_error *err)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble) || v->valuedouble <= 0.0)
        return aems_error_set(err, AEMS_EPARSE, "%s: %s: '%s' must be a positive number", path,
                              where, key);
    *out = v->valuedouble;
    return AEMS_OK;
}

/* A job or set name: letters, digits, '_', '-', '.', not starting with '-' or '.', so that it
 * can go on ccx's command line and into a file name safely. */
static int get_name(const cJSON *o, const char *key, const char *where, const char *path,
                    char *out, size_t size, aems_error *err)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, key);
    const char *s = cJSON_IsString(v) ? v->valuestring : NULL;
    int ok = s && *s && *s != '-' && *s != '.' && strlen(s) < size;
    for (const char *c = s; ok && *c; c++)
        ok = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') ||
             *c == '_' || *c == '-' || *c == '.';
    if (!ok)
        return aems_error_set(err, AEMS_EPARSE,
                              "%s: %s: '%s' must be a plain name (letters, digits, _ - .)", path,
                              where, key);
    memcpy(out, s, strlen(s) + 1);
    return AEMS_OK;
}

/* Run one job (or reuse the run already made in this call) and return its totals. */
typedef struct job_cache {
    char job[AEMS_VERIFY_NAME_MAX];
    int rc;
    aems_ccx_dat dat;
    char msg[AEMS_ERROR_MSG_MAX];
} job_cache;

typedef struct verify_ctx {
    const char *ccx;
    const char *dir;
    job_cache *jobs;
    size_t n_jobs, cap_jobs;
    size_t total_jobs;            /* distinct jobs the manifest names (for the progress) */
    const aems_verify_options *opt;
} verify_ctx;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Remove the files ccx wrote for job that aems does not read (unless the caller keeps
 * them); a file that is not there is fine. */
static void remove_scratch(const verify_ctx *c, const char *job)
{
    if (c->opt && c->opt->keep)
        return;
    static const char *const ext[] = AEMS_VERIFY_SCRATCH_EXT;
    char p[4200];
    for (size_t i = 0; i < sizeof ext / sizeof ext[0]; i++) {
        snprintf(p, sizeof p, "%s/%s%s", c->dir, job, ext[i]);
        (void)unlink(p);
    }
    snprintf(p, sizeof p, "%s/%s", c->dir, AEMS_VERIFY_SCRATCH_FILE);
    (void)unlink(p);
}

static const job_cache *run_job(verify_ctx *c, const char *job)
{
    for (size_t i = 0; i < c->n_jobs; i++)
        if (!strcmp(c->jobs[i].job, job))
            return &c->jobs[i];
    job_cache *g = grow_array(c->jobs, &c->cap_jobs, c->n_jobs, sizeof *g, 8);
    if (!g)
        return NULL;
    c->jobs = g;
    job_cache *j = &c->jobs[c->n_jobs++];
    memset(j, 0, sizeof *j);
    snprintf(j->job, sizeof j->job, "%s", job);
    aems_error e;
    aems_error_clear(&e);
    const aems_verify_options *o = c->opt;
    size_t total = c->total_jobs > c->n_jobs ? c->total_jobs : c->n_jobs;
    if (o && o->progress)
        o->progress(job, c->n_jobs, total, -1.0, 0, o->progress_user);
    double t0 = now_s();
    j->rc = aems_ccx_run(c->ccx, c->dir, job, &j->dat, &e);
    snprintf(j->msg, sizeof j->msg, "%s", e.message);
    if (j->rc != AEMS_ENOTFOUND)
        remove_scratch(c, job);
    if (o && o->progress)
        o->progress(job, c->n_jobs, total, now_s() - t0, j->rc == AEMS_OK, o->progress_user);
    return j;
}

/* Whether a failed job is a ccx run that cannot be trusted (rejected by the acceptance rule,
 * or a .dat that does not parse): the row fails. Anything else (a deck missing, a log that
 * cannot be written, no memory) says nothing about the model and is returned as an error. */
static int run_untrusted(int rc)
{
    return rc == AEMS_ESOLVER || rc == AEMS_EPARSE;
}

/* Write a row's note (truncated to its field when long). */
__attribute__((format(printf, 3, 4))) static void note_set(char *buf, size_t size,
                                                            const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, size, fmt, ap);
    va_end(ap);
}

/* |a/b - 1|, NAN when b is 0 */
static double rel_dev(double fe, double design)
{
    return design != 0.0 ? fe / design - 1.0 : NAN;
}

static int within(double dev, double tol)
{
    return isfinite(dev) && fabs(dev) <= tol;
}

/* One member row: every instance's axial run, summed (paper eq. 17's A*: the exact section
 * area b h - (b - 2t)(h - 2t), the area of the mid-surface mesh). */
static int verify_member(verify_ctx *c, const cJSON *jm, const char *path, size_t index,
                         double tol, aems_verify_member *row, aems_error *err)
{
    char where[128];
    memset(row, 0, sizeof *row);
    snprintf(where, sizeof where, "members[%zu]", index);
    int rc = get_name(jm, "name", where, path, row->name, sizeof row->name, err);
    if (rc != AEMS_OK)
        return rc;
    snprintf(where, sizeof where, "member %s", row->name);
    double e, rho, b, h, t, l;
    if ((rc = get_pos(jm, "E_Pa", where, path, &e, err)) != AEMS_OK ||
        (rc = get_pos(jm, "density_kg_m3", where, path, &rho, err)) != AEMS_OK ||
        (rc = get_pos(jm, "b_m", where, path, &b, err)) != AEMS_OK ||
        (rc = get_pos(jm, "h_m", where, path, &h, err)) != AEMS_OK ||
        (rc = get_pos(jm, "t_m", where, path, &t, err)) != AEMS_OK ||
        (rc = get_pos(jm, "l_m", where, path, &l, err)) != AEMS_OK)
        return rc;
    if (2.0 * t >= b || 2.0 * t >= h)
        return aems_error_set(err, AEMS_EPARSE, "%s: %s: wall t = %g m does not fit b = %g, "
                              "h = %g m", path, where, t, b, h);
    const cJSON *runs = cJSON_GetObjectItemCaseSensitive(jm, "runs");
    int nruns = cJSON_IsArray(runs) ? cJSON_GetArraySize(runs) : 0;
    if (nruns <= 0)
        return aems_error_set(err, AEMS_EPARSE, "%s: %s: 'runs' must list one axial deck per "
                              "instance", path, where);
    double area = b * h - (b - 2.0 * t) * (h - 2.0 * t);
    row->count = nruns;
    row->k_design_N_per_m = nruns * e * area / l;
    row->m_design_kg = nruns * rho * area * l;
    row->pass = 1;
    double k_sum = 0.0, m_sum = 0.0, v_sum = 0.0;
    char hint[200] = "";
    for (int i = 0; i < nruns; i++) {
        const cJSON *jr = cJSON_GetArrayItem(runs, i);
        char w2[160], job[AEMS_VERIFY_NAME_MAX], held[AEMS_VERIFY_NAME_MAX],
            moved[AEMS_VERIFY_NAME_MAX], elset[AEMS_VERIFY_NAME_MAX];
        double u;
        snprintf(w2, sizeof w2, "member %s runs[%d]", row->name, i);
        if ((rc = get_name(jr, "job", w2, path, job, sizeof job, err)) != AEMS_OK ||
            (rc = get_name(jr, "held_nset", w2, path, held, sizeof held, err)) != AEMS_OK ||
            (rc = get_name(jr, "moved_nset", w2, path, moved, sizeof moved, err)) != AEMS_OK ||
            (rc = get_name(jr, "elset", w2, path, elset, sizeof elset, err)) != AEMS_OK ||
            (rc = get_pos(jr, "u_m", w2, path, &u, err)) != AEMS_OK)
            return rc;
        const job_cache *j = run_job(c, job);
        if (!j)
            return aems_error_set(err, AEMS_ENOMEM, "verify: out of memory");
        if (j->rc != AEMS_OK && !run_untrusted(j->rc))
            return aems_error_set(err, j->rc, "%s", j->msg);
        if (j->rc != AEMS_OK) {
            row->pass = 0;
            note_set(row->note, sizeof row->note, "%s", j->msg);
            k_sum = m_sum = v_sum = NAN;
            continue;
        }
        const aems_ccx_total *f_held = aems_ccx_dat_find(&j->dat, "force", held);
        const aems_ccx_total *f_moved = aems_ccx_dat_find(&j->dat, "force", moved);
        const aems_ccx_total *vol = aems_ccx_dat_find(&j->dat, "volume", elset);
        const aems_ccx_total *mas = aems_ccx_dat_find(&j->dat, "mass", elset);
        if (!f_held || !f_moved || !vol || !mas) {
            row->pass = 0;
            note_set(row->note, sizeof row->note, "%s.dat lacks the %s of set %s", job,
                     !f_held ? "reaction" : !f_moved ? "reaction" : !vol ? "volume" : "mass",
                     !f_held ? held : !f_moved ? moved : elset);
            k_sum = m_sum = v_sum = NAN;
            continue;
        }
        /* the held ring pulls back what the moved ring pulls: equilibrium in x */
        double fx = f_held->v[0], fx2 = f_moved->v[0];
        if (!(fabs(fx + fx2) <= 1e-6 * fabs(fx)) && row->pass) {
            row->pass = 0;
            note_set(row->note, sizeof row->note, "%s: reactions not in equilibrium: %g N at %s,"
                     " %g N at %s", job, fx, held, fx2, moved);
        }
        /* the front ring lies on another member's mid-surface (see the exporter) */
        const cJSON *of = cJSON_GetObjectItemCaseSensitive(jr, "front_ring_of");
        const cJSON *oft = cJSON_GetObjectItemCaseSensitive(jr, "front_ring_t_m");
        if (cJSON_IsString(of) && cJSON_IsNumber(oft) && fabs(oft->valuedouble - t) > 1e-12 * t)
            note_set(hint, sizeof hint, "; its front ring is %.40s's last ring, on the mid-surface "
                     "of a %.3g mm wall (this one %.3g mm): the first row of elements tapers",
                     of->valuestring, oft->valuedouble * 1e3, t * 1e3);
        k_sum += fabs(fx) / u;
        v_sum += vol->v[0];
        m_sum += mas->v[0];
    }
    row->k_fe_N_per_m = k_sum;
    row->m_fe_kg = m_sum;
    row->v_fe_m3 = v_sum;
    row->k_dev = rel_dev(k_sum, row->k_design_N_per_m);
    row->m_dev = rel_dev(m_sum, row->m_design_kg);
    if (row->pass && !within(row->k_dev, tol)) {
        row->pass = 0;
        note_set(row->note, sizeof row->note, "axial stiffness off by %+.3f %% (tolerance "
                 "%.3g %%)%s", 100.0 * row->k_dev, 100.0 * tol, hint);
    }
    if (row->pass && !within(row->m_dev, tol)) {
        row->pass = 0;
        note_set(row->note, sizeof row->note, "shell mass off by %+.3f %% (tolerance %.3g %%)",
                 100.0 * row->m_dev, 100.0 * tol);
    }
    return AEMS_OK;
}

/* The whole model's mass: EMAS of every shell plus each lumped mass's ground reaction / g,
 * against the LMS total m = m1 + m2 (eq. 6). */
static int verify_mass(verify_ctx *c, const cJSON *jm, const char *path, double tol,
                       aems_verify_mass *row, aems_error *err)
{
    memset(row, 0, sizeof *row);
    row->present = 1;
    char job[AEMS_VERIFY_NAME_MAX], elset[AEMS_VERIFY_NAME_MAX];
    double g;
    int rc;
    if ((rc = get_name(jm, "job", "mass", path, job, sizeof job, err)) != AEMS_OK ||
        (rc = get_name(jm, "elset", "mass", path, elset, sizeof elset, err)) != AEMS_OK ||
        (rc = get_pos(jm, "g_m_per_s2", "mass", path, &g, err)) != AEMS_OK ||
        (rc = get_pos(jm, "total_design_kg", "mass", path, &row->total_design_kg, err)) !=
            AEMS_OK ||
        (rc = get_pos(jm, "shells_design_kg", "mass", path, &row->shells_design_kg, err)) !=
            AEMS_OK)
        return rc;
    const cJSON *lumped = cJSON_GetObjectItemCaseSensitive(jm, "lumped");
    if (!cJSON_IsArray(lumped))
        return aems_error_set(err, AEMS_EPARSE, "%s: mass: 'lumped' must be an array", path);
    const job_cache *j = run_job(c, job);
    if (!j)
        return aems_error_set(err, AEMS_ENOMEM, "verify: out of memory");
    if (j->rc != AEMS_OK && !run_untrusted(j->rc))
        return aems_error_set(err, j->rc, "%s", j->msg);
    row->pass = 1;
    if (j->rc != AEMS_OK) {
        row->pass = 0;
        note_set(row->note, sizeof row->note, "%s", j->msg);
    }
    const aems_ccx_total *mas = j->rc == AEMS_OK ? aems_ccx_dat_find(&j->dat, "mass", elset)
                                                 : NULL;
    if (row->pass && !mas) {
        row->pass = 0;
        note_set(row->note, sizeof row->note, "%s.dat lacks the mass of set %s", job, elset);
    }
    row->shells_fe_kg = mas ? mas->v[0] : NAN;
    double lumped_fe = 0.0, lumped_design = 0.0;
    int i = 0;
    const cJSON *jl;
    cJSON_ArrayForEach(jl, lumped) {
        char where[64], name[AEMS_VERIFY_NAME_MAX], nset[AEMS_VERIFY_NAME_MAX];
        double kg;
        snprintf(where, sizeof where, "mass lumped[%d]", i++);
        if ((rc = get_name(jl, "name", where, path, name, sizeof name, err)) != AEMS_OK ||
            (rc = get_name(jl, "ground_nset", where, path, nset, sizeof nset, err)) !=
                AEMS_OK ||
            (rc = get_pos(jl, "design_kg", where, path, &kg, err)) != AEMS_OK)
            return rc;
        lumped_design += kg;
        const aems_ccx_total *f = j->rc == AEMS_OK ? aems_ccx_dat_find(&j->dat, "force", nset)
                                                   : NULL;
        if (!f) {
            if (row->pass) {
                row->pass = 0;
                note_set(row->note, sizeof row->note, "%s.dat lacks the ground reaction of "
                         "the %s mass (set %s)", job, name, nset);
            }
            lumped_fe = NAN;
            continue;
        }
        /* gravity along -z: the ground holds the mass up with +z */
        double m_fe = f->v[2] / g;
        lumped_fe += m_fe;
        double dev = rel_dev(m_fe, kg);
        if (row->pass && !within(dev, tol)) {
            row->pass = 0;
            note_set(row->note, sizeof row->note, "lumped %s mass: ccx %.6g kg, deck %.6g kg",
                     name, m_fe, kg);
        }
    }
    row->lumped_fe_kg = lumped_fe;
    row->lumped_design_kg = lumped_design;
    row->total_fe_kg = row->shells_fe_kg + lumped_fe;
    row->dev = rel_dev(row->total_fe_kg, row->total_design_kg);
    if (row->pass && !within(row->dev, tol)) {
        row->pass = 0;
        note_set(row->note, sizeof row->note, "total FE mass %.6g kg differs from the LMS "
                 "mass %.6g kg by %+.3f %%", row->total_fe_kg, row->total_design_kg,
                 100.0 * row->dev);
    }
    return AEMS_OK;
}

/* The distinct job names of the manifest's member runs and mass deck. */
static size_t count_jobs(const cJSON *members, const cJSON *mass)
{
    const char *seen[256];
    size_t n = 0, extra = 0;
    const cJSON *m, *r;
    cJSON_ArrayForEach(m, members) {
        cJSON_ArrayForEach(r, cJSON_GetObjectItemCaseSensitive(m, "runs")) {
            const cJSON *j = cJSON_GetObjectItemCaseSensitive(r, "job");
            if (!cJSON_IsString(j))
                continue;
            size_t k = 0;
            while (k < n && strcmp(seen[k], j->valuestring))
                k++;
            if (k == n && n < sizeof seen / sizeof seen[0])
                seen[n++] = j->valuestring;
            else if (k == n)
                extra++;
        }
    }
    const cJSON *j = mass ? cJSON_GetObjectItemCaseSensitive(mass, "job") : NULL;
    if (cJSON_IsString(j)) {
        size_t k = 0;
        while (k < n && strcmp(seen[k], j->valuestring))
            k++;
        extra += k == n;
    }
    return n + extra;
}

/* Where the manifest is: DIR/ccx_verify.json, else DIR/calculix/ccx_verify.json. */
static int locate(const char *dir, char *sub, size_t size, char **text, aems_error *err)
{
    struct stat st;
    if (stat(dir, &st) != 0 && errno == ENOENT)
        return aems_error_set(err, AEMS_ENOTFOUND,
                              "%s: no such folder (write the decks with 'aems run -o %s' or "
                              "'aems export --format calculix -o %s')", dir, dir, dir);
    if (stat(dir, &st) != 0)
        return aems_error_set(err, AEMS_ENOTFOUND, "%s: %s", dir, strerror(errno));
    if (!S_ISDIR(st.st_mode))
        return aems_error_set(err, AEMS_ENOTFOUND, "%s: not a folder (aems verify takes the "
                              "folder the decks were written to)", dir);
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, AEMS_VERIFY_MANIFEST);
    int rc = slurp(path, text, err);
    if (rc == AEMS_OK) {
        snprintf(sub, size, "%s", dir);
        return rc;
    }
    if (rc != AEMS_ENOTFOUND)
        return rc;
    char alt[4096];
    snprintf(alt, sizeof alt, "%s/calculix/%s", dir, AEMS_VERIFY_MANIFEST);
    rc = slurp(alt, text, err);
    if (rc == AEMS_OK) {
        snprintf(sub, size, "%s/calculix", dir);
        return rc;
    }
    if (rc != AEMS_ENOTFOUND)
        return rc;
    return aems_error_set(err, AEMS_ENOTFOUND,
                          "%s: no CalculiX verification decks (no %s); write them with "
                          "'aems export --format calculix -o %s'", dir, AEMS_VERIFY_MANIFEST,
                          dir);
}

int aems_verify_dir(const char *dir, const aems_verify_options *opt, aems_verify_report *out,
                    aems_error *err)
{
    memset(out, 0, sizeof *out);
    char sub[4096], mpath[4200];
    char *text = NULL;
    int rc = locate(dir, sub, sizeof sub, &text, err);
    if (rc != AEMS_OK)
        return rc;
    snprintf(mpath, sizeof mpath, "%s/%s", sub, AEMS_VERIFY_MANIFEST);
    cJSON *root = cJSON_Parse(text);
    free(text);
    if (!root)
        return aems_error_set(err, AEMS_EPARSE, "%s: not valid JSON", mpath);
    const cJSON *fmt = cJSON_GetObjectItemCaseSensitive(root, "format");
    const cJSON *members = cJSON_GetObjectItemCaseSensitive(root, "members");
    const cJSON *mass = cJSON_GetObjectItemCaseSensitive(root, "mass");
    if (!cJSON_IsString(fmt) || strcmp(fmt->valuestring, "aems-calculix-verify") != 0) {
        cJSON_Delete(root);
        return aems_error_set(err, AEMS_EPARSE, "%s: 'format' must be \"aems-calculix-verify\"",
                              mpath);
    }
    int nm = cJSON_IsArray(members) ? cJSON_GetArraySize(members) : 0;
    if (nm <= 0) {
        cJSON_Delete(root);
        return aems_error_set(err, AEMS_EPARSE, "%s: 'members' lists no member deck", mpath);
    }
    double tol = AEMS_VERIFY_TOL_DEFAULT;
    const cJSON *jt = cJSON_GetObjectItemCaseSensitive(root, "tolerance");
    if (cJSON_IsNumber(jt) && jt->valuedouble > 0.0 && isfinite(jt->valuedouble))
        tol = jt->valuedouble;
    if (opt && opt->tol > 0.0)
        tol = opt->tol;
    out->tol = tol;

    char ccx[4096];
    if (opt && opt->ccx) {
        snprintf(ccx, sizeof ccx, "%s", opt->ccx);
    } else {
        aems_error e;
        aems_error_clear(&e);
        if ((rc = aems_ccx_find(ccx, sizeof ccx, &e)) != AEMS_OK) {
            cJSON_Delete(root);
            return aems_error_set(err, AEMS_ESOLVER, "%s", e.message);
        }
    }
    out->members = calloc((size_t)nm, sizeof *out->members);
    if (!out->members) {
        cJSON_Delete(root);
        return aems_error_set(err, AEMS_ENOMEM, "verify: out of memory");
    }
    verify_ctx c = {.ccx = ccx, .dir = sub, .opt = opt,
                    .total_jobs = count_jobs(members, mass)};
    out->pass = 1;
    for (int i = 0; i < nm && rc == AEMS_OK; i++) {
        rc = verify_member(&c, cJSON_GetArrayItem(members, i), mpath, (size_t)i, tol,
                           &out->members[i], err);
        if (rc == AEMS_OK) {
            out->n_members++;
            out->pass &= out->members[i].pass;
        }
    }
    if (rc == AEMS_OK && mass) {
        rc = verify_mass(&c, mass, mpath, tol, &out->mass, err);
        if (rc == AEMS_OK)
            out->pass &= out->mass.pass;
    }
    for (size_t i = 0; i < c.n_jobs; i++)
        aems_ccx_dat_free(&c.jobs[i].dat);
    free(c.jobs);
    cJSON_Delete(root);
    if (rc != AEMS_OK) {
        aems_verify_report_free(out);
        return rc;
    }
    return AEMS_OK;
}

void aems_verify_report_free(aems_verify_report *r)
{
    if (!r)
        return;
    free(r->members);
    r->members = NULL;
    r->n_members = 0;
}
