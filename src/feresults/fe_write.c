/* fe_write.c — DIR/fe.json, DIR/fe_history.csv and DIR/fe_report.html of `aems fe DIR`
 * (docs/fe-results.md), each written atomically (aems/io.h). */
#include "aems/feresults.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "aems/io.h"
#include "fe_results_internal.h"

#include "json_util.h"

#define add_num json_add_num

static cJSON *results_json(const aems_fe_results *r)
{
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "format", "aems-fe 1");
    cJSON_AddStringToObject(root, "dir", r->dir);
    cJSON_AddStringToObject(root, "time_history", r->th_file);
    const aems_fe_listing *l = &r->listing;
    cJSON *s = cJSON_AddObjectToObject(root, "solver");
    cJSON_AddStringToObject(s, "name", r->solver_name);
    cJSON_AddBoolToObject(s, "completed", l->completed);
    if (l->starter_errors >= 0)
        cJSON_AddNumberToObject(s, "starter_errors", l->starter_errors);
    else
        cJSON_AddNullToObject(s, "starter_errors");
    if (l->starter_warnings >= 0)
        cJSON_AddNumberToObject(s, "starter_warnings", l->starter_warnings);
    else
        cJSON_AddNullToObject(s, "starter_warnings");
    double wall = (isfinite(l->starter_wall_s) ? l->starter_wall_s : 0.0) +
                  (isfinite(l->engine_wall_s) ? l->engine_wall_s : 0.0);
    add_num(s, "wall_s", isfinite(l->starter_wall_s) || isfinite(l->engine_wall_s) ? wall : NAN);
    add_num(s, "starter_wall_s", l->starter_wall_s);
    add_num(s, "engine_wall_s", l->engine_wall_s);
    add_num(s, "cycles", l->cycles >= 0 ? (double)l->cycles : NAN);
    double t_end_s = r->fe.n ? r->fe.t[r->fe.n - 1] : NAN;
    add_num(s, "t_end_s", t_end_s);
    add_num(s, "wall_s_per_simulated_ms",
            isfinite(l->engine_wall_s) && t_end_s > 0 ? l->engine_wall_s / (t_end_s * 1e3) : NAN);
    add_num(s, "engine_t_end_s", r->engine_t_end_s);
    add_num(s, "wall_s_per_ms", r->wall_s_per_ms);
    add_num(s, "energy_error_last", l->energy_error_last);
    cJSON *w = cJSON_AddArrayToObject(s, "starter_messages");
    for (int pass = 0; pass < 2; pass++) {
        const aems_fe_message *m = pass ? l->warnings : l->errors;
        size_t nm = pass ? l->n_warnings : l->n_errors;
        for (size_t i = 0; i < nm; i++) {
            cJSON *o = cJSON_CreateObject();
            cJSON_AddStringToObject(o, "kind", pass ? "warning" : "error");
            cJSON_AddNumberToObject(o, "id", m[i].id);
            cJSON_AddNumberToObject(o, "count", m[i].count);
            cJSON_AddStringToObject(o, "text", m[i].text);
            cJSON_AddItemToArray(w, o);
        }
    }
    cJSON *dk = cJSON_AddObjectToObject(root, "deck");
    cJSON_AddStringToObject(dk, "units", r->units);
    cJSON_AddNumberToObject(dk, "node_engine", (double)r->node_engine);
    cJSON_AddNumberToObject(dk, "node_body", (double)r->node_body);
    add_num(dk, "node_bumper", r->node_bumper > 0 ? (double)r->node_bumper : NAN);
    add_num(dk, "gap_m", r->gap_m);
    add_num(dk, "x0_engine_m", r->x0_engine_m);
    add_num(dk, "x0_body_m", r->x0_body_m);
    cJSON_AddBoolToObject(root, "lms", r->has_lms);
    cJSON *regs = cJSON_AddArrayToObject(root, "regions");
    for (int k = 0; k < 2; k++) {
        const aems_fe_region *g = &r->region[k];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddNumberToObject(o, "region", g->region);
        add_num(o, "crush_max_m_fe", g->crush_max_m_fe);
        add_num(o, "crush_max_m_lms", g->crush_max_m_lms);
        add_num(o, "t_crush_max_s_fe", g->t_crush_max_s_fe);
        add_num(o, "energy_J_fe", g->energy_J_fe);
        add_num(o, "energy_J_lms", g->energy_J_lms);
        add_num(o, "mean_force_N_fe", g->mean_force_N_fe);
        add_num(o, "mean_force_N_lms", g->mean_force_N_lms);
        add_num(o, "mean_force_steady_N_fe", g->mean_force_steady_N_fe);
        add_num(o, "fs_N_lms", g->fs_N_lms);
        cJSON_AddItemToArray(regs, o);
    }
    cJSON *mem = cJSON_AddArrayToObject(root, "members");
    for (size_t i = 0; i < r->n_members; i++) {
        const aems_fe_result_member *m = &r->member[i];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "name", m->name);
        add_num(o, "part_id", m->part_id >= 0 ? (double)m->part_id : NAN);
        cJSON_AddNumberToObject(o, "region", m->region);
        add_num(o, "energy_J_fe", m->energy_J_fe);
        add_num(o, "mean_force_N_fe", m->mean_force_N_fe);
        add_num(o, "section_force_mean_N_fe", m->section_force_mean_N_fe);
        add_num(o, "pm_dynamic_N_crush", m->pm_dynamic_N_crush);
        add_num(o, "section_force_over_pm_dynamic",
                m->section_force_mean_N_fe / m->pm_dynamic_N_crush);
        cJSON_AddItemToArray(mem, o);
    }
    cJSON *ls = cJSON_AddObjectToObject(root, "lsdyna_ascii_rows");
    for (int k = 0; k < AEMS_LSASCII_N; k++)
        if (r->lsascii_rows[k])
            cJSON_AddNumberToObject(ls, aems_lsascii_name(k), (double)r->lsascii_rows[k]);
    add_num(root, "energy_share_region2_fe", r->energy_share2_fe);
    add_num(root, "energy_share_region2_lms", r->energy_share2_lms);
    cJSON_AddStringToObject(root, "crash_mode_fe", r->crash_mode_fe);
    if (r->crash_mode_lms[0])
        cJSON_AddStringToObject(root, "crash_mode_lms", r->crash_mode_lms);
    else
        cJSON_AddNullToObject(root, "crash_mode_lms");
    add_num(root, "t_yield1_s_fe", r->t_yield1_fe);
    add_num(root, "t_yield1_s_lms", r->t_yield1_lms);
    add_num(root, "t_full2_s_fe", r->t_full2_fe);
    add_num(root, "t_full2_s_lms", r->t_full2_lms);
    add_num(root, "dp1_m_lms", r->dp1_m_lms);
    add_num(root, "body_travel_max_m_fe", r->body_x_max_fe);
    add_num(root, "body_travel_max_m_lms", r->body_x_max_lms);
    cJSON_AddBoolToObject(root, "body_reached_wall_fe", r->body_reached_wall_fe);
    add_num(root, "t_body_wall_s_fe", r->t_body_wall_s_fe);
    add_num(root, "wall_force_peak_N_fe", r->wall_force_peak_N_fe);
    add_num(root, "t_wall_force_peak_s_fe", r->t_wall_force_peak_s_fe);
    add_num(root, "wall_force_peak_N_lms", r->wall_force_peak_N_lms);
    add_num(root, "decel_peak_g_fe", r->decel_peak_g_fe);
    add_num(root, "decel_peak_cfc60_g_fe", r->decel_peak_cfc_g_fe);
    add_num(root, "decel_peak_g_lms", r->decel_peak_g_lms);
    add_num(root, "decel_peak_cfc60_g_lms", r->decel_peak_cfc_g_lms);
    add_num(root, "energy_ratio_end_fe", r->energy_ratio_end_fe);
    add_num(root, "hourglass_energy_J_fe", r->hourglass_J_fe);
    add_num(root, "contact_energy_J_fe", r->contact_J_fe);
    cJSON *df = cJSON_AddArrayToObject(root, "differences");
    for (size_t i = 0; i < r->n_diffs; i++) {
        const aems_fe_diff *d = &r->diff[i];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "quantity", d->quantity);
        cJSON_AddStringToObject(o, "unit", d->unit);
        add_num(o, "fe", d->fe * d->scale);
        add_num(o, "lms", d->lms * d->scale);
        add_num(o, "fe_minus_lms", (d->fe - d->lms) * d->scale);
        add_num(o, "relative", d->lms != 0 ? (d->fe - d->lms) / fabs(d->lms) : NAN);
        cJSON_AddItemToArray(df, o);
    }
    if (r->note[0])
        cJSON_AddStringToObject(root, "note", r->note);
    return root;
}

static double lms_at(const aems_lms_hist *l, const double *y, double t)
{
    if (!l->n)
        return NAN;
    if (t <= l->t[0])
        return y[0];
    if (t >= l->t[l->n - 1])
        return y[l->n - 1];
    size_t lo = 0, hi = l->n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (l->t[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    double dt = l->t[hi] - l->t[lo];
    return dt > 0 ? y[lo] + (y[hi] - y[lo]) * (t - l->t[lo]) / dt : y[hi];
}

static void put(FILE *fp, double v, int last)
{
    if (isfinite(v))
        fprintf(fp, "%.10g", v);
    fputc(last ? '\n' : ',', fp);
}

static int write_history(const aems_fe_results *r, const char *path, aems_error *err)
{
    aems_atomic_file *af;
    FILE *fp;
    int rc = aems_atomic_open(path, &af, &fp, err);
    if (rc != AEMS_OK)
        return rc;
    fputs("t_s,crush1_m,crush2_m,x_engine_m,x_body_m,v_engine_m_per_s,v_body_m_per_s,e1_J,"
          "e2_J,wall_force_N,decel_body_g,decel_body_cfc60_g,decel_body_node_g,crush1_lms_m,"
          "crush2_lms_m,e1_lms_J,e2_lms_J,wall_force_lms_N,decel_lms_g\n", fp);
    const aems_fe_hist *h = &r->fe;
    const aems_lms_hist *l = &r->lms;
    for (size_t j = 0; j < h->n; j++) {
        double t = h->t[j];
        double v[] = {t, h->crush1[j], h->crush2[j], h->x_engine[j], h->x_body[j],
                      h->v_engine[j], h->v_body[j], h->e1[j], h->e2[j], h->wall_force[j],
                      h->decel_raw[j], h->decel_cfc[j], h->decel_node[j],
                      lms_at(l, l->d1, t), lms_at(l, l->d2, t), lms_at(l, l->work1, t),
                      lms_at(l, l->work2, t), lms_at(l, l->f2, t), lms_at(l, l->decel, t)};
        size_t nv = sizeof v / sizeof v[0];
        for (size_t k = 0; k < nv; k++)
            put(fp, v[k], k + 1 == nv);
    }
    if (ferror(fp)) {
        aems_atomic_abort(af);
        return aems_error_set(err, AEMS_EIO, "%s: write failed", path);
    }
    return aems_atomic_commit(af, err);
}

/* The three files into `dir` (the staging folder). */
static int write_all(const aems_fe_results *r, const char *dir, aems_error *err)
{
    char path[1100];
    cJSON *root = results_json(r);
    char *text = root ? cJSON_Print(root) : NULL;
    cJSON_Delete(root);
    if (!text)
        return aems_error_set(err, AEMS_ENOMEM, "fe.json: out of memory");
    size_t n = strlen(text);
    int rc = fe_join(path, sizeof path, dir, "fe.json")
                 ? aems_error_set(err, AEMS_EINVAL, "%s: path too long", r->dir)
                 : AEMS_OK;
    if (rc == AEMS_OK) {
        text[n] = '\n'; /* cJSON_Print's NUL replaced by a final newline */
        rc = aems_atomic_write(path, text, n + 1, err);
    }
    cJSON_free(text);
    if (rc != AEMS_OK)
        return rc;
    if (fe_join(path, sizeof path, dir, "fe_history.csv"))
        return aems_error_set(err, AEMS_EINVAL, "%s: path too long", r->dir);
    if ((rc = write_history(r, path, err)) != AEMS_OK)
        return rc;
    char *html = NULL;
    size_t len = 0;
    if ((rc = aems_report_fe_html(r, &html, &len, err)) != AEMS_OK)
        return rc;
    if (fe_join(path, sizeof path, dir, "fe_report.html"))
        rc = aems_error_set(err, AEMS_EINVAL, "%s: path too long", r->dir);
    else
        rc = aems_atomic_write(path, html, len, err);
    free(html);
    return rc;
}

/* The files are written into a staging folder of DIR and committed as a set (aems/io.h):
 * all new or all old, and a final name that is a symlink is replaced itself, never written
 * through (DIR holds the solver's files, which may be anybody's; a symlink fe_report.html
 * -> /etc/passwd had the report written over /etc/passwd). */
int aems_fe_write(const aems_fe_results *r, aems_error *err)
{
    aems_outset *set = NULL;
    int rc = aems_outset_begin(r->dir, &set, err);
    if (rc != AEMS_OK)
        return rc;
    rc = write_all(r, aems_outset_dir(set), err);
    if (rc != AEMS_OK) {
        aems_outset_abort_named(set, err);
        return rc;
    }
    return aems_outset_commit(set, NULL, err);
}
