/* sweep_output.c — the sweep's outputs (include/aems/sweep.h): the per-point CSV (units in
 * the header), the JSON summary (cJSON) and the text crash-mode map. */
#include "aems/sweep.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <string.h>

#include "aems/io.h"
#include "aems/lms_json.h"

/* Column names carry their unit (_m, _s, _J, _N, _g, _m_per_s; _rel = fraction of
 * 1/2 m V0^2; no suffix = dimensionless or a code). Keep in step with write_row. */
static const char CSV_HEADER[] =
    "index,r,gamma,rho,v0_m_per_s,status,crash_mode,crash_mode_r_plus_dr,failed_rule,"
    "fail_mask,peak_decel_g,t_peak_decel_s,cfc60_peak_g,clip3ms_g,olc_g,x1_max_m,d1_max_m,d2_max_m,"
    "k1_crush_frac,t_yield1_s,t_yield2_s,t_full1_s,t_full2_s,t_v1_zero_s,ke0_J,ke_end_J,"
    "ke_end_rel,work1_J,work2_J,stored1_J,stored2_J,absorbed1_J,absorbed2_J,impact_loss_J,"
    "impact_loss_rel,impact_dv1_m_per_s,n_impacts,energy_balance_rel,engine_rebound_m,fp1_N,"
    "fp2_N,steps,rhs_evals,events\n";

/* A number, or an empty field for a time that never happens (NAN). */
static void num(FILE *fp, double v)
{
    if (isfinite(v))
        fprintf(fp, ",%.10g", v);
    else
        fputc(',', fp);
}

static void write_row(FILE *fp, size_t i, const aems_sweep_point *p)
{
    const aems_lms_metrics *m = &p->metrics;
    fprintf(fp, "%zu", i);
    num(fp, p->r);
    num(fp, p->gamma);
    num(fp, p->rho);
    num(fp, p->v0_m_per_s);
    fprintf(fp, ",%d,%d,%d,%d,%u", p->status, m->crash_mode, p->crash_mode_dr, p->failed_rule,
            p->fail_mask);
    if (p->status != AEMS_OK) { /* a failed run has no metrics: empty fields */
        for (int k = 0; k < 34; k++)
            fputc(',', fp);
        fputc('\n', fp);
        return;
    }
    num(fp, m->peak_decel_g);
    num(fp, m->t_peak_decel_s);
    num(fp, p->cfc_peak_g);
    num(fp, p->clip3ms_g);
    num(fp, m->olc_g);
    num(fp, m->x1_max_m);
    num(fp, m->d_max_m[0]);
    num(fp, m->d_max_m[1]);
    num(fp, p->k1_crush_frac);
    num(fp, m->t_yield_s[0]);
    num(fp, m->t_yield_s[1]);
    num(fp, m->t_full_s[0]);
    num(fp, m->t_full_s[1]);
    num(fp, m->t_v1_zero_s);
    num(fp, p->ke0_J);
    num(fp, m->ke_end_J);
    num(fp, p->ke_end_rel);
    num(fp, m->work_J[0]);
    num(fp, m->work_J[1]);
    num(fp, m->stored_J[0]);
    num(fp, m->stored_J[1]);
    num(fp, m->absorbed_J[0]);
    num(fp, m->absorbed_J[1]);
    num(fp, m->impact_loss_J);
    num(fp, p->impact_loss_rel);
    num(fp, m->impact_dv1_m_per_s);
    fprintf(fp, ",%d", m->n_impacts);
    num(fp, m->energy_balance_rel);
    num(fp, m->engine_rebound_m);
    num(fp, p->fp_N[0]);
    num(fp, p->fp_N[1]);
    fprintf(fp, ",%ld,%ld,%ld\n", p->stats.steps, p->stats.rhs_evals, p->stats.events);
}

int aems_sweep_write_csv_stream(const aems_sweep_result *res, FILE *fp, aems_error *err)
{
    if (fputs(CSV_HEADER, fp) < 0)
        return aems_error_set(err, AEMS_EIO, "sweep CSV: write failed");
    for (size_t i = 0; i < res->n_points; i++)
        write_row(fp, i, &res->points[i]);
    if (ferror(fp))
        return aems_error_set(err, AEMS_EIO, "sweep CSV: write failed");
    return AEMS_OK;
}

int aems_sweep_write_csv(const aems_sweep_result *res, const char *path, aems_error *err)
{
    aems_atomic_file *f;
    FILE *fp;
    int rc = aems_atomic_open(path, &f, &fp, err);
    if (rc != AEMS_OK)
        return rc;
    rc = aems_sweep_write_csv_stream(res, fp, err);
    if (rc != AEMS_OK) {
        aems_atomic_abort(f);
        return aems_error_set(err, rc, "%s: write failed", path);
    }
    return aems_atomic_commit(f, err);
}

/* A number, or JSON null for NAN/inf (times that never happen). */
static int add_num(cJSON *o, const char *k, double v)
{
    cJSON *n = isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
    if (!n)
        return 0;
    if (!cJSON_AddItemToObject(o, k, n)) {
        cJSON_Delete(n);
        return 0;
    }
    return 1;
}

/* The headline numbers of one point (null when there is no such point): the point's own
 * values and its LMS metrics as the one metrics object (aems_lms_metrics_json, the same as in
 * `aems lms --json` and summary.json). */
static cJSON *point_json(const aems_sweep_result *res, long i)
{
    if (i < 0)
        return cJSON_CreateNull();
    const aems_sweep_point *p = &res->points[i];
    cJSON *o = cJSON_CreateObject();
    if (!o)
        return NULL;
    int ok = add_num(o, "index", (double)i) && add_num(o, "r", p->r) &&
             add_num(o, "gamma", p->gamma) && add_num(o, "rho", p->rho) &&
             add_num(o, "v0_m_per_s", p->v0_m_per_s) &&
             add_num(o, "cfc60_peak_g", p->cfc_peak_g) && add_num(o, "clip3ms_g", p->clip3ms_g) &&
             add_num(o, "impact_loss_rel", p->impact_loss_rel) &&
             add_num(o, "ke_end_rel", p->ke_end_rel) && add_num(o, "fp1_N", p->fp_N[0]) &&
             add_num(o, "fp2_N", p->fp_N[1]) &&
             add_num(o, "crash_mode_r_plus_dr", p->crash_mode_dr);
    cJSON *m = ok ? aems_lms_metrics_json(&p->metrics) : NULL;
    if (!m || !cJSON_AddItemToObject(o, "metrics", m)) {
        cJSON_Delete(m);
        cJSON_Delete(o);
        return NULL;
    }
    return o;
}

/* Attach item under key, or delete it: 0 on any failure. */
static int attach(cJSON *o, const char *key, cJSON *item)
{
    if (!item)
        return 0;
    if (!cJSON_AddItemToObject(o, key, item)) {
        cJSON_Delete(item);
        return 0;
    }
    return 1;
}

cJSON *aems_sweep_summary_json(const aems_sweep_result *res, const aems_sweep_rules *rules)
{
    cJSON *root = cJSON_CreateObject();
    if (!root)
        return NULL;
    int ok = attach(root, "chosen", point_json(res, res->chosen)) &&
             attach(root, "runner_up", point_json(res, res->runner_up)) &&
             add_num(root, "points", (double)res->n_points) &&
             add_num(root, "feasible", (double)res->n_feasible) &&
             add_num(root, "run_failed", (double)res->n_run_failed) &&
             attach(root, "method", cJSON_CreateString(aems_lms_method_name(res->method))) &&
             add_num(root, "rtol", res->rtol) &&
             attach(root, "reason", cJSON_CreateString(res->reason));
    cJSON *mc = cJSON_CreateArray();
    ok = attach(root, "mode_change", mc) && ok;
    for (size_t k = 0; ok && k < res->n_mode_change; k++) {
        const aems_sweep_mode_change *c = &res->mode_change[k];
        cJSON *e = cJSON_CreateObject();
        ok = e && cJSON_AddItemToArray(mc, e) && add_num(e, "gamma", c->gamma) &&
             add_num(e, "r_first_cm2", c->r_first_cm2) && add_num(e, "rho", c->rho) &&
             add_num(e, "v0_m_per_s", c->v0_m_per_s);
    }
    cJSON *fails = cJSON_CreateObject();
    ok = attach(root, "rule_fail_count", fails) && ok;
    for (int k = 0; ok && k < AEMS_SWEEP_N_RULES; k++) {
        char key[16];
        snprintf(key, sizeof key, "rule%d", k + 1);
        ok = add_num(fails, key, (double)res->rule_fail_count[k]);
    }
    if (ok && rules) {
        cJSON *r = cJSON_CreateObject();
        ok = attach(root, "rules", r) && add_num(r, "dr", rules->dr) &&
             add_num(r, "k1_crush_max_frac", rules->k1_crush_max_frac) &&
             add_num(r, "impact_loss_max_rel", rules->impact_loss_max_rel) &&
             add_num(r, "ke_end_max_rel", rules->ke_end_max_rel) &&
             add_num(r, "cfc_peak_max_g", rules->cfc_peak_max_g) &&
             add_num(r, "olc_max_g", rules->olc_max_g);
    }
    if (!ok) {
        cJSON_Delete(root);
        return NULL;
    }
    return root;
}

/* One cell of the map. */
static char cell(const aems_sweep_result *res, size_t i)
{
    const aems_sweep_point *p = &res->points[i];
    if ((long)i == res->chosen)
        return 'C';
    if ((long)i == res->runner_up)
        return 'R';
    if (p->status != AEMS_OK)
        return 'x';
    if (p->failed_rule == AEMS_SWEEP_FEASIBLE)
        return '+';
    return p->metrics.crash_mode == 2 ? '2' : '1';
}

int aems_sweep_write_map(const aems_sweep_result *res, FILE *fp)
{
    for (size_t iv = 0; iv < res->n_v0; iv++)
        for (size_t ih = 0; ih < res->n_rho; ih++) {
            const aems_sweep_point *p0 = &res->points[aems_sweep_index(res, 0, 0, ih, iv)];
            fprintf(fp, "crash-mode map, rho %g, V0 %g m/s (rows gamma, columns r %g .. %g)\n",
                    p0->rho, p0->v0_m_per_s, p0->r, res->points[res->n_r - 1].r);
            for (size_t ig = res->n_gamma; ig-- > 0;) {
                size_t i0 = aems_sweep_index(res, 0, ig, ih, iv);
                fprintf(fp, "  gamma %6.3g | ", res->points[i0].gamma);
                for (size_t ir = 0; ir < res->n_r; ir++)
                    fputc(cell(res, i0 + ir), fp);
                fputc('\n', fp);
            }
            fprintf(fp, "                 ");
            for (size_t ir = 0; ir < res->n_r; ir++)
                fputc(ir % 10 == 0 ? '^' : ' ', fp);
            fprintf(fp, "\n  (^ marks r =");
            for (size_t ir = 0; ir < res->n_r; ir += 10)
                fprintf(fp, " %g", res->points[ir].r);
            fprintf(fp, ")\n");
        }
    fprintf(fp, "  legend: 2 = CM2, 1 = CM1 but infeasible, + = feasible, C = chosen, "
                "R = runner-up, x = run failed\n");
    return ferror(fp) ? AEMS_EIO : AEMS_OK;
}
