/* pipeline_crush.c — the crush model in `aems run` (issue 13, docs/crush-model.md): the crush
 * tuning of the design as run, the crush check of its columns, the paper and crush tunings
 * side by side, and their JSON. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aems/crush_report.h"
#include "pipeline_internal.h"

/* One tuning of design d computed whole: (crush tuning,) tune, columns, LMS run. */
static void side_compute(const aems_design *d, int crush, aems_tuning_side *out)
{
    static _Thread_local aems_crush_tuned tuned;
    static _Thread_local aems_column_input ci;
    static _Thread_local aems_column_result cr;
    static _Thread_local aems_crush_design_check check;
    memset(out, 0, sizeof *out);
    aems_error err;
    aems_lms_case c = d->lms;
    aems_pipeline_column_input(d, NULL, &ci);
    aems_crush_design_options co;
    aems_pipeline_crush_options(d, &co);
    aems_lms_options lo = d->lms_options;
    lo.record_history = 1;
    lo.output_dt_s = 0.0; /* events and end points: enough for the closing speeds */
    lo.a1_dt_s = 0.0;
    if (crush) {
        if (aems_crush_tune(&c, &ci, &co, &lo, &tuned, &err) != AEMS_OK)
            goto fail;
        c = tuned.lms;
        ci = tuned.columns;
        out->iterations = tuned.iterations;
    }
    aems_lms_tuning t;
    if (aems_lms_tune(&c, &t, &err) != AEMS_OK)
        goto fail;
    ci.fp_N[0] = t.spring[0].fp_N;
    ci.fp_N[1] = t.spring[1].fp_N;
    if (aems_column_design(&ci, &cr, &err) != AEMS_OK)
        goto fail;
    aems_lms_result lr;
    aems_lms_result_init(&lr);
    int rc = aems_lms_simulate(&c, &lo, &lr, &err);
    double v[2] = {c.v0_m_per_s, c.v0_m_per_s};
    if (rc == AEMS_OK) {
        aems_crush_closing_speeds(&lr, v);
        out->crash_mode = lr.metrics.crash_mode;
        out->x1_max_m = lr.metrics.x1_max_m;
        out->peak_decel_g = lr.metrics.peak_decel_g;
    }
    aems_lms_result_free(&lr);
    if (rc != AEMS_OK ||
        aems_crush_check_design(&ci, &cr, &c, &t, v, &co, &check, &err) != AEMS_OK)
        goto fail;
    for (int j = 0; j < 2; j++) {
        out->fp_N[j] = t.spring[j].fp_N;
        out->fs_N[j] = t.spring[j].fs_N;
        out->s[j] = c.spring[j].s;
        out->fs_tubes_N[j] = check.region[j].sum_pm_dynamic_N;
    }
    out->n_members = cr.n_members;
    for (size_t i = 0; i < cr.n_members; i++) {
        out->t_m[i] = cr.members[i].t_m;
        out->t_snapped_m[i] = cr.members[i].t_snapped_m;
    }
    out->matching_pass = cr.matching.pass;
    out->available = 1;
    return;
fail:
    out->available = 0;
    snprintf(out->note, sizeof out->note, "%.250s", err.message);
}

int aems_pipeline_crush_tune(aems_pipeline_result *r, aems_error *err)
{
    aems_design *run = &r->design;
    side_compute(run, 0, &r->tunings[0]);
    side_compute(run, 1, &r->tunings[1]);
    if (run->spring_tuning != AEMS_DESIGN_TUNING_CRUSH)
        return AEMS_OK;
    static _Thread_local aems_column_input ci;
    aems_pipeline_column_input(run, NULL, &ci);
    aems_crush_design_options co;
    aems_pipeline_crush_options(run, &co);
    int rc = aems_crush_tune(&run->lms, &ci, &co, &run->lms_options, &r->crush_tuning, err);
    if (rc != AEMS_OK)
        return rc;
    r->crush_tuned = 1;
    run->lms = r->crush_tuning.lms; /* s_j from the tubes */
    for (size_t i = 0; i < run->columns.n_members; i++)
        run->columns.members[i].t_m = 0.0; /* sized from the tuned F̄p,j */
    return AEMS_OK;
}

void aems_pipeline_crush_report(aems_pipeline_result *r)
{
    double v[2] = {r->design.lms.v0_m_per_s, r->design.lms.v0_m_per_s};
    aems_crush_closing_speeds(&r->lms, v);
    aems_crush_design_options co;
    aems_pipeline_crush_options(&r->design, &co);
    r->crush_checked = aems_crush_check_design(&r->column_in, &r->columns, &r->design.lms,
                                               &r->tuning, v, &co, &r->crush, NULL) == AEMS_OK;
}

static cJSON *side_json(const aems_tuning_side *s, const aems_column_input *ci)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddBoolToObject(o, "available", s->available);
    if (!s->available) {
        cJSON_AddStringToObject(o, "note", s->note);
        return o;
    }
    cJSON_AddItemToObject(o, "fp_N", cJSON_CreateDoubleArray(s->fp_N, 2));
    cJSON_AddItemToObject(o, "fs_N", cJSON_CreateDoubleArray(s->fs_N, 2));
    cJSON_AddItemToObject(o, "s", cJSON_CreateDoubleArray(s->s, 2));
    cJSON_AddItemToObject(o, "sum_pm_dynamic_N", cJSON_CreateDoubleArray(s->fs_tubes_N, 2));
    cJSON *t = cJSON_AddObjectToObject(o, "t_m"), *g = cJSON_AddObjectToObject(o, "t_snapped_m");
    for (size_t i = 0; i < s->n_members && i < ci->n_members; i++) {
        cJSON_AddNumberToObject(t, ci->members[i].name, s->t_m[i]);
        cJSON_AddNumberToObject(g, ci->members[i].name, s->t_snapped_m[i]);
    }
    cJSON_AddStringToObject(o, "crash_mode", s->crash_mode == 2 ? "CM2" : "CM1");
    cJSON_AddNumberToObject(o, "x1_max_m", s->x1_max_m);
    cJSON_AddNumberToObject(o, "peak_decel_g", s->peak_decel_g);
    cJSON_AddBoolToObject(o, "matching_pass", s->matching_pass);
    cJSON_AddNumberToObject(o, "iterations", s->iterations);
    return o;
}

cJSON *aems_pipeline_tunings_json(const aems_pipeline_result *r)
{
    if (!r->tunings[0].available && !r->tunings[1].available && !r->tunings[0].note[0])
        return NULL; /* not computed */
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "used", r->crush_tuned ? "crush" : "paper");
    cJSON_AddItemToObject(o, "paper", side_json(&r->tunings[0], &r->column_in));
    cJSON_AddItemToObject(o, "crush", side_json(&r->tunings[1], &r->column_in));
    return o;
}

cJSON *aems_pipeline_crush_json(const aems_pipeline_result *r)
{
    if (!r->crush_checked)
        return NULL;
    cJSON *o = aems_crush_check_to_json(&r->crush);
    if (!o)
        return NULL;
    cJSON_AddStringToObject(o, "spring_tuning", r->crush_tuned ? "crush" : "paper");
    if (r->crush_tuned)
        cJSON_AddItemToObject(o, "crush_tuning", aems_crush_tuned_to_json(&r->crush_tuning));
    return o;
}
