/* doe_collect.c — `aems doe collect`: every point of a study in one table (factors, LMS
 * predictions, FE results where present, status), written as collect.csv and collect.json,
 * and a report page doe_report.html with the response of each output to each factor, the
 * FE-against-LMS scatter and the points that failed (docs/doe.md). */
#include "aems/doe.h"
#include "aems/io.h"
#include "doe_internal.h"

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/xmlwriter.h>

void aems_doe_table_free(aems_doe_table *t)
{
    if (!t)
        return;
    free(t->rows);
    t->rows = NULL;
    t->n_rows = 0;
    aems_doe_plan_free(&t->plan);
}

/* The plan's factor labels and quantities back from the manifest's "study". */
static void read_study(const cJSON *study, aems_doe_plan *p)
{
    aems_doe_plan_init(p);
    const char *s = cJSON_GetStringValue(cJSON_GetObjectItem(study, "design"));
    snprintf(p->design_path, sizeof p->design_path, "%s", s ? s : "");
    s = cJSON_GetStringValue(cJSON_GetObjectItem(study, "solver"));
    for (int i = 0; i < 3; i++)
        if (s && !strcmp(s, aems_doe_solver_name(i)))
            p->solver = i;
    const cJSON *f;
    cJSON_ArrayForEach(f, cJSON_GetObjectItem(study, "factors")) {
        if (p->n_factors == AEMS_DOE_MAX_FACTORS)
            break;
        aems_doe_factor *fc = &p->factor[p->n_factors++];
        s = cJSON_GetStringValue(cJSON_GetObjectItem(f, "label"));
        snprintf(fc->label, sizeof fc->label, "%s", s ? s : "?");
        s = cJSON_GetStringValue(cJSON_GetObjectItem(f, "quantity"));
        for (int q = 0; q < AEMS_DOE_QUANTITY_COUNT; q++)
            if (s && !strcmp(s, aems_doe_quantity_name(q)))
                fc->quantity = q;
    }
}

/* One row from the manifest's point and its status file. */
static void read_row(const char *dir, const aems_doe_plan *p, const cJSON *pt, aems_doe_row *r)
{
    memset(r, 0, sizeof *r);
    r->id = (long)doe_json_get(pt, "id");
    const char *folder = cJSON_GetStringValue(cJSON_GetObjectItem(pt, "folder"));
    snprintf(r->folder, sizeof r->folder, "%s", folder ? folder : "");
    const cJSON *fv = cJSON_GetObjectItem(pt, "factors");
    for (size_t f = 0; f < p->n_factors; f++)
        r->factor[f] = doe_json_get(fv, p->factor[f].label);
    const cJSON *lms = cJSON_GetObjectItem(pt, "lms");
    r->x1_max_m = doe_json_get(lms, "x1_max_m");
    r->crush_m[0] = doe_json_get(lms, "crush_k1_max_m");
    r->crush_m[1] = doe_json_get(lms, "crush_k2_max_m");
    r->peak_decel_g = doe_json_get(lms, "peak_decel_g");
    r->cfc60_peak_g = doe_json_get(lms, "cfc60_peak_g");
    r->absorbed_J[0] = doe_json_get(lms, "absorbed_k1_J");
    r->absorbed_J[1] = doe_json_get(lms, "absorbed_k2_J");
    r->crash_mode = lms ? (int)doe_json_get(lms, "crash_mode") : 0;
    r->verdict_pass = cJSON_IsTrue(cJSON_GetObjectItem(pt, "verdict_pass"));
    r->fe_mass_kg = r->fe_mass_dev = r->fe_stiffness_dev_max = NAN;
    r->fe_crush_m[0] = r->fe_crush_m[1] = NAN;
    r->slurm_array_job_id = r->slurm_array_task_id = -1;
    char spath[4300];
    snprintf(spath, sizeof spath, "%s/%s/%s", dir, r->folder, DOE_STATUS);
    aems_error e;
    cJSON *st = doe_read_json(spath, &e);
    const char *state = st ? cJSON_GetStringValue(cJSON_GetObjectItem(st, "state")) : NULL;
    if (!state) {
        snprintf(r->state, sizeof r->state, "missing");
        snprintf(r->reason, sizeof r->reason, "no task has run (no %s)", DOE_STATUS);
    } else {
        /* a task that never wrote its end (killed, node lost) is a failure to rerun */
        int running = !strcmp(state, "running");
        snprintf(r->state, sizeof r->state, "%s", running ? "failed" : state);
        const char *why = cJSON_GetStringValue(cJSON_GetObjectItem(st, "reason"));
        snprintf(r->reason, sizeof r->reason, "%s",
                 running ? "the task did not finish (killed or lost)" : why ? why : "");
        r->slurm_array_job_id = (long)doe_json_get(st, "slurm_array_job_id");
        r->slurm_array_task_id = (long)doe_json_get(st, "slurm_array_task_id");
        const cJSON *fe = cJSON_GetObjectItem(st, "fe");
        r->fe_mass_kg = doe_json_get(fe, "total_mass_kg");
        r->fe_mass_dev = doe_json_get(fe, "mass_dev");
        r->fe_stiffness_dev_max = doe_json_get(fe, "stiffness_dev_max");
        r->fe_crush_m[0] = doe_json_get(fe, "crush_max_region1_m");
        r->fe_crush_m[1] = doe_json_get(fe, "crush_max_region2_m");
    }
    cJSON_Delete(st);
}

/* A CSV number, empty when not finite. */
static size_t csv_num(char *s, size_t cap, double v)
{
    return isfinite(v) ? (size_t)snprintf(s, cap, ",%.10g", v) : (size_t)snprintf(s, cap, ",");
}

static int write_csv(const char *dir, const aems_doe_table *t, aems_error *err)
{
    size_t cap = 4096 + t->n_rows * (640 + 24 * t->plan.n_factors);
    char *s = malloc(cap);
    if (!s)
        return aems_error_set(err, AEMS_ENOMEM, "out of memory writing collect.csv");
    size_t len = (size_t)snprintf(s, cap, "id,folder,state");
    for (size_t f = 0; f < t->plan.n_factors; f++)
        len += (size_t)snprintf(s + len, cap - len, ",%s", t->plan.factor[f].label);
    len += (size_t)snprintf(s + len, cap - len,
                            ",x1_max_m,crush_k1_max_m,crush_k2_max_m,peak_decel_g,cfc60_peak_g,"
                            "crash_mode,verdict_pass,fe_total_mass_kg,fe_mass_dev,"
                            "fe_stiffness_dev_max,fe_crush_region1_m,fe_crush_region2_m,"
                            "slurm_array_job_id,slurm_array_task_id,"
                            "reason\n");
    for (size_t i = 0; i < t->n_rows; i++) {
        const aems_doe_row *r = &t->rows[i];
        len += (size_t)snprintf(s + len, cap - len, "%ld,%s,%s", r->id, r->folder, r->state);
        for (size_t f = 0; f < t->plan.n_factors; f++)
            len += csv_num(s + len, cap - len, r->factor[f]);
        double v[] = {r->x1_max_m, r->crush_m[0], r->crush_m[1], r->peak_decel_g,
                      r->cfc60_peak_g};
        for (size_t k = 0; k < sizeof v / sizeof v[0]; k++)
            len += csv_num(s + len, cap - len, v[k]);
        len += (size_t)snprintf(s + len, cap - len, ",%d,%d", r->crash_mode, r->verdict_pass);
        len += csv_num(s + len, cap - len, r->fe_mass_kg);
        len += csv_num(s + len, cap - len, r->fe_mass_dev);
        len += csv_num(s + len, cap - len, r->fe_stiffness_dev_max);
        len += csv_num(s + len, cap - len, r->fe_crush_m[0]);
        len += csv_num(s + len, cap - len, r->fe_crush_m[1]);
        len += (size_t)snprintf(s + len, cap - len, ",%ld,%ld,\"", r->slurm_array_job_id,
                                r->slurm_array_task_id);
        for (const char *c = r->reason; *c && len + 4 < cap; c++) {
            if (*c == '"')
                s[len++] = '"';
            s[len++] = (*c == '\n' || *c == '\r') ? ' ' : *c;
        }
        len += (size_t)snprintf(s + len, cap - len, "\"\n");
    }
    char path[4200];
    snprintf(path, sizeof path, "%s/collect.csv", dir);
    int rc = aems_atomic_write_owned(path, s, len, err);
    free(s);
    return rc;
}

static int write_json(const char *dir, const aems_doe_table *t, aems_error *err)
{
    cJSON *root = cJSON_CreateObject();
    cJSON_AddNumberToObject(root, "points", (double)t->n_rows);
    cJSON_AddNumberToObject(root, "ok", (double)t->n_ok);
    cJSON_AddNumberToObject(root, "failed", (double)t->n_failed);
    cJSON_AddNumberToObject(root, "missing", (double)t->n_missing);
    cJSON_AddNumberToObject(root, "invalid", (double)t->n_invalid);
    cJSON *rows = cJSON_AddArrayToObject(root, "rows");
    for (size_t i = 0; i < t->n_rows; i++) {
        const aems_doe_row *r = &t->rows[i];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddNumberToObject(o, "id", (double)r->id);
        cJSON_AddStringToObject(o, "folder", r->folder);
        cJSON_AddStringToObject(o, "state", r->state);
        if (r->reason[0])
            cJSON_AddStringToObject(o, "reason", r->reason);
        cJSON *fv = cJSON_AddObjectToObject(o, "factors");
        for (size_t f = 0; f < t->plan.n_factors; f++)
            cJSON_AddItemToObject(fv, t->plan.factor[f].label, doe_json_number(r->factor[f]));
        cJSON_AddItemToObject(o, "lms", doe_lms_json(r));
        cJSON *fe = cJSON_AddObjectToObject(o, "fe");
        cJSON_AddItemToObject(fe, "total_mass_kg", doe_json_number(r->fe_mass_kg));
        cJSON_AddItemToObject(fe, "mass_dev", doe_json_number(r->fe_mass_dev));
        cJSON_AddItemToObject(fe, "stiffness_dev_max", doe_json_number(r->fe_stiffness_dev_max));
        cJSON_AddItemToObject(fe, "crush_max_region1_m", doe_json_number(r->fe_crush_m[0]));
        cJSON_AddItemToObject(fe, "crush_max_region2_m", doe_json_number(r->fe_crush_m[1]));
        cJSON_AddNumberToObject(o, "slurm_array_job_id", (double)r->slurm_array_job_id);
        cJSON_AddNumberToObject(o, "slurm_array_task_id", (double)r->slurm_array_task_id);
        cJSON_AddItemToArray(rows, o);
    }
    char path[4200];
    snprintf(path, sizeof path, "%s/collect.json", dir);
    int rc = doe_write_json(path, root, err);
    cJSON_Delete(root);
    return rc;
}

/* ---- doe_report.html: scatter plots as inline SVG, written with libxml2's writer ---- */

#define PLOT_W 260
#define PLOT_H 190
#define PAD 40

static void wattr(xmlTextWriterPtr w, const char *name, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void wattr(xmlTextWriterPtr w, const char *name, const char *fmt, ...)
{
    char buf[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    xmlTextWriterWriteAttribute(w, (const xmlChar *)name, (const xmlChar *)buf);
}

static void welem(xmlTextWriterPtr w, const char *name, const char *text)
{
    xmlTextWriterWriteElement(w, (const xmlChar *)name, (const xmlChar *)text);
}

/* The range of the finite values, widened when degenerate. */
static void range_of(const double *v, size_t n, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    for (size_t i = 0; i < n; i++)
        if (isfinite(v[i])) {
            *lo = fmin(*lo, v[i]);
            *hi = fmax(*hi, v[i]);
        }
    if (!(*hi >= *lo)) {
        *lo = 0;
        *hi = 1;
    }
    if (*hi - *lo <= 1e-12 * fmax(1.0, fabs(*hi))) {
        double d = fabs(*hi) > 0 ? 0.05 * fabs(*hi) : 1;
        *lo -= d;
        *hi += d;
    }
}

/* One scatter plot of y against x (n points; failed points are left out: NAN). With
 * diagonal, the line y = x is drawn (FE against LMS). */
static void scatter(xmlTextWriterPtr w, const char *title, const char *xl, const char *yl,
                    const double *x, const double *y, size_t n, int diagonal)
{
    double x0, x1, y0, y1;
    range_of(x, n, &x0, &x1);
    range_of(y, n, &y0, &y1);
    if (diagonal) {
        x0 = y0 = fmin(x0, y0);
        x1 = y1 = fmax(x1, y1);
    }
    xmlTextWriterStartElement(w, (const xmlChar *)"figure");
    xmlTextWriterStartElement(w, (const xmlChar *)"svg");
    wattr(w, "xmlns", "http://www.w3.org/2000/svg");
    wattr(w, "width", "%d", PLOT_W + 2 * PAD);
    wattr(w, "height", "%d", PLOT_H + 2 * PAD);
    xmlTextWriterStartElement(w, (const xmlChar *)"rect");
    wattr(w, "x", "%d", PAD);
    wattr(w, "y", "%d", PAD / 2);
    wattr(w, "width", "%d", PLOT_W);
    wattr(w, "height", "%d", PLOT_H);
    wattr(w, "fill", "none");
    wattr(w, "stroke", "#444");
    xmlTextWriterEndElement(w);
    if (diagonal) {
        xmlTextWriterStartElement(w, (const xmlChar *)"line");
        wattr(w, "x1", "%d", PAD);
        wattr(w, "y1", "%d", PAD / 2 + PLOT_H);
        wattr(w, "x2", "%d", PAD + PLOT_W);
        wattr(w, "y2", "%d", PAD / 2);
        wattr(w, "stroke", "#aaa");
        wattr(w, "stroke-dasharray", "4 3");
        xmlTextWriterEndElement(w);
    }
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i]))
            continue;
        xmlTextWriterStartElement(w, (const xmlChar *)"circle");
        wattr(w, "cx", "%.1f", PAD + PLOT_W * (x[i] - x0) / (x1 - x0));
        wattr(w, "cy", "%.1f", PAD / 2 + PLOT_H * (1 - (y[i] - y0) / (y1 - y0)));
        wattr(w, "r", "3.5");
        wattr(w, "fill", "#1f6fb4");
        xmlTextWriterEndElement(w);
    }
    struct { double v; int x, y; const char *anchor; } ticks[] = {
        {x0, PAD, PAD / 2 + PLOT_H + 14, "start"}, {x1, PAD + PLOT_W, PAD / 2 + PLOT_H + 14, "end"},
        {y0, PAD - 4, PAD / 2 + PLOT_H, "end"}, {y1, PAD - 4, PAD / 2 + 10, "end"}};
    for (size_t k = 0; k < 4; k++) {
        char buf[32];
        snprintf(buf, sizeof buf, "%.4g", ticks[k].v);
        xmlTextWriterStartElement(w, (const xmlChar *)"text");
        wattr(w, "x", "%d", ticks[k].x);
        wattr(w, "y", "%d", ticks[k].y);
        wattr(w, "font-size", "10");
        wattr(w, "text-anchor", "%s", ticks[k].anchor);
        xmlTextWriterWriteString(w, (const xmlChar *)buf);
        xmlTextWriterEndElement(w);
    }
    xmlTextWriterStartElement(w, (const xmlChar *)"text");
    wattr(w, "x", "%d", PAD + PLOT_W / 2);
    wattr(w, "y", "%d", PAD / 2 + PLOT_H + 30);
    wattr(w, "font-size", "11");
    wattr(w, "text-anchor", "middle");
    xmlTextWriterWriteString(w, (const xmlChar *)xl);
    xmlTextWriterEndElement(w);
    xmlTextWriterEndElement(w); /* svg */
    char cap[256];
    snprintf(cap, sizeof cap, "%s: %s against %s", title, yl, xl);
    welem(w, "figcaption", cap);
    xmlTextWriterEndElement(w); /* figure */
}

static int write_report(const char *dir, const aems_doe_table *t, aems_error *err)
{
    xmlBufferPtr buf = xmlBufferCreate();
    xmlTextWriterPtr w = buf ? xmlNewTextWriterMemory(buf, 0) : NULL;
    if (!w) {
        xmlBufferFree(buf);
        return aems_error_set(err, AEMS_ENOMEM, "out of memory writing doe_report.html");
    }
    size_t n = t->n_rows;
    double *x = malloc((n + 1) * sizeof *x), *y = malloc((n + 1) * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        xmlFreeTextWriter(w);
        xmlBufferFree(buf);
        return aems_error_set(err, AEMS_ENOMEM, "out of memory writing doe_report.html");
    }
    xmlTextWriterStartDocument(w, NULL, "UTF-8", NULL);
    xmlTextWriterStartElement(w, (const xmlChar *)"html");
    wattr(w, "xmlns", "http://www.w3.org/1999/xhtml");
    xmlTextWriterStartElement(w, (const xmlChar *)"head");
    welem(w, "title", "aems doe: study report");
    welem(w, "style", "body{font-family:sans-serif;margin:2em}figure{display:inline-block;"
                      "margin:0.5em}table{border-collapse:collapse}td,th{border:1px solid #ccc;"
                      "padding:2px 6px;font-size:12px}.failed{background:#fdd}");
    xmlTextWriterEndElement(w);
    xmlTextWriterStartElement(w, (const xmlChar *)"body");
    welem(w, "h1", "Design of experiments");
    char line[4400];
    snprintf(line, sizeof line, "Study of %s: %zu points, %zu ok, %zu failed, %zu not run, "
             "%zu invalid (solver: %s).", t->plan.design_path, n, t->n_ok, t->n_failed,
             t->n_missing, t->n_invalid, aems_doe_solver_name(t->plan.solver));
    welem(w, "p", line);

    static const struct { const char *name; size_t off; } outputs[] = {
        {"x1_max (m)", offsetof(aems_doe_row, x1_max_m)},
        {"peak deceleration (g)", offsetof(aems_doe_row, peak_decel_g)},
        {"CFC 60 peak (g)", offsetof(aems_doe_row, cfc60_peak_g)},
        {"crush k2 max (m)", offsetof(aems_doe_row, crush_m) + sizeof(double)},
    };
    welem(w, "h2", "Response of each output to each factor (LMS)");
    for (size_t o = 0; o < sizeof outputs / sizeof outputs[0]; o++)
        for (size_t f = 0; f < t->plan.n_factors; f++) {
            for (size_t i = 0; i < n; i++) {
                x[i] = t->rows[i].factor[f];
                y[i] = *(const double *)((const char *)&t->rows[i] + outputs[o].off);
            }
            scatter(w, "LMS", t->plan.factor[f].label, outputs[o].name, x, y, n, 0);
        }
    welem(w, "h2", "FE against LMS");
    size_t n_fe = 0;
    for (size_t i = 0; i < n; i++) {
        const aems_doe_row *r = &t->rows[i];
        x[i] = isfinite(r->fe_mass_kg) && isfinite(r->fe_mass_dev)
                   ? r->fe_mass_kg / (1 + r->fe_mass_dev) : NAN;
        y[i] = r->fe_mass_kg;
        n_fe += isfinite(y[i]);
    }
    if (n_fe)
        scatter(w, "FE (CalculiX) against LMS", "LMS mass m1 + m2 (kg)", "FE total mass (kg)",
                x, y, n, 1);
    /* the crash run (OpenRadioss): each region's largest crush, FE against LMS */
    for (int j = 0; j < 2; j++) {
        size_t n_crush = 0;
        for (size_t i = 0; i < n; i++) {
            x[i] = t->rows[i].crush_m[j];
            y[i] = t->rows[i].fe_crush_m[j];
            n_crush += isfinite(y[i]);
        }
        if (!n_crush)
            continue;
        n_fe += n_crush;
        scatter(w, "FE (OpenRadioss) against LMS", j ? "LMS crush of k2 (m)" : "LMS crush of k1 (m)",
                j ? "FE crush of region 2 (m)" : "FE crush of region 1 (m)", x, y, n, 1);
    }
    if (!n_fe)
        welem(w, "p", "No point has FE results yet.");

    welem(w, "h2", "Points");
    xmlTextWriterStartElement(w, (const xmlChar *)"table");
    xmlTextWriterStartElement(w, (const xmlChar *)"tr");
    welem(w, "th", "id");
    welem(w, "th", "state");
    for (size_t f = 0; f < t->plan.n_factors; f++)
        welem(w, "th", t->plan.factor[f].label);
    welem(w, "th", "x1_max (m)");
    welem(w, "th", "CFC 60 peak (g)");
    welem(w, "th", "mode");
    welem(w, "th", "FE mass (kg)");
    welem(w, "th", "Slurm job_task");
    welem(w, "th", "reason");
    xmlTextWriterEndElement(w);
    for (size_t i = 0; i < n; i++) {
        const aems_doe_row *r = &t->rows[i];
        char cell[64];
        xmlTextWriterStartElement(w, (const xmlChar *)"tr");
        if (strcmp(r->state, "ok"))
            wattr(w, "class", "failed");
        snprintf(cell, sizeof cell, "%ld", r->id);
        welem(w, "td", cell);
        welem(w, "td", r->state);
        for (size_t f = 0; f < t->plan.n_factors; f++) {
            snprintf(cell, sizeof cell, "%.6g", r->factor[f]);
            welem(w, "td", cell);
        }
        snprintf(cell, sizeof cell, "%.4f", r->x1_max_m);
        welem(w, "td", cell);
        snprintf(cell, sizeof cell, "%.2f", r->cfc60_peak_g);
        welem(w, "td", cell);
        snprintf(cell, sizeof cell, "CM%d", r->crash_mode);
        welem(w, "td", r->crash_mode ? cell : "");
        snprintf(cell, sizeof cell, "%.3f", r->fe_mass_kg);
        welem(w, "td", isfinite(r->fe_mass_kg) ? cell : "");
        snprintf(cell, sizeof cell, "%ld_%ld", r->slurm_array_job_id, r->slurm_array_task_id);
        welem(w, "td", r->slurm_array_job_id >= 0 ? cell : "");
        welem(w, "td", r->reason);
        xmlTextWriterEndElement(w);
    }
    xmlTextWriterEndElement(w); /* table */
    xmlTextWriterEndElement(w); /* body */
    xmlTextWriterEndElement(w); /* html */
    xmlTextWriterEndDocument(w);
    xmlFreeTextWriter(w);
    free(x);
    free(y);
    char path[4200];
    snprintf(path, sizeof path, "%s/doe_report.html", dir);
    int rc = aems_atomic_write_owned(path, xmlBufferContent(buf), (size_t)xmlBufferLength(buf), err);
    xmlBufferFree(buf);
    return rc;
}

int aems_doe_collect(const char *dir, aems_doe_table *t, aems_error *err)
{
    memset(t, 0, sizeof *t);
    aems_doe_plan_init(&t->plan);
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", dir, DOE_MANIFEST);
    cJSON *manifest = doe_read_json(path, err);
    if (!manifest)
        return err ? err->code : AEMS_EIO;
    read_study(cJSON_GetObjectItem(manifest, "study"), &t->plan);
    const cJSON *points = cJSON_GetObjectItem(manifest, "points");
    size_t n = (size_t)cJSON_GetArraySize(points);
    t->rows = calloc(n + 1, sizeof *t->rows);
    if (!t->rows) {
        cJSON_Delete(manifest);
        return aems_error_set(err, AEMS_ENOMEM, "out of memory");
    }
    const cJSON *pt;
    cJSON_ArrayForEach(pt, points) {
        aems_doe_row *r = &t->rows[t->n_rows++];
        read_row(dir, &t->plan, pt, r);
        t->n_ok += !strcmp(r->state, "ok");
        t->n_failed += !strcmp(r->state, "failed");
        t->n_missing += !strcmp(r->state, "missing");
        t->n_invalid += !strcmp(r->state, "invalid");
    }
    cJSON_Delete(manifest);
    int rc = write_csv(dir, t, err);
    if (rc == AEMS_OK)
        rc = write_json(dir, t, err);
    if (rc == AEMS_OK)
        rc = write_report(dir, t, err);
    return rc;
}
