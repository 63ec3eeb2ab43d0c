/* lms_json.c — the JSON form of the LMS structs (include/aems/lms_json.h): the only
 * serializer of a case, a tuning, metrics, solver statistics and events. */
#include "aems/lms_json.h"

#include <math.h>
#include <stdio.h>

#include <cjson/cJSON.h>

/* a number, or null for NAN/inf (times that never happen); 0 when out of memory */
static int add_num(cJSON *o, const char *k, double v)
{
    cJSON *n = isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
    if (n && cJSON_AddItemToObject(o, k, n))
        return 1;
    cJSON_Delete(n);
    return 0;
}

/* "<a><j><b>": "fp1_N" */
static int add_num_j(cJSON *o, const char *a, int j, const char *b, double v)
{
    char k[40];
    snprintf(k, sizeof k, "%s%d%s", a, j, b);
    return add_num(o, k, v);
}

static cJSON *done(cJSON *o, int ok)
{
    if (ok)
        return o;
    cJSON_Delete(o);
    return NULL;
}

cJSON *aems_lms_case_json(const aems_lms_case *c)
{
    cJSON *o = cJSON_CreateObject();
    int ok = o && add_num(o, "v0_m_per_s", c->v0_m_per_s) && add_num(o, "m1_kg", c->m1_kg) &&
             add_num(o, "rho", c->rho) && add_num(o, "gamma", c->gamma) &&
             add_num(o, "r", c->r) && add_num(o, "e", c->e_restitution) &&
             add_num(o, "v_lock_m_per_s", c->v_lock_m_per_s) &&
             add_num(o, "t_end_s", c->t_end_s);
    for (int j = 0; ok && j < 2; j++) {
        const aems_spring_params *p = &c->spring[j];
        char k[8];
        snprintf(k, sizeof k, "k%d", j + 1);
        cJSON *sp = cJSON_AddObjectToObject(o, k);
        ok = sp && add_num(sp, "lc_m", p->lc_m) && add_num(sp, "p", p->p) &&
             add_num(sp, "q", p->q) && add_num(sp, "s", p->s);
    }
    return done(o, ok);
}

cJSON *aems_lms_tuning_json(const aems_lms_tuning *t)
{
    cJSON *o = cJSON_CreateObject();
    int ok = o && add_num(o, "m1_kg", t->m1_kg) && add_num(o, "m2_kg", t->m2_kg) &&
             add_num(o, "m_kg", t->m_kg) && add_num(o, "ke0_J", t->ke0_J) &&
             add_num(o, "e_total_J", t->e_total_J);
    for (int j = 1; ok && j <= 2; j++) {
        const aems_spring_tuning *s = &t->spring[j - 1];
        ok = add_num_j(o, "e", j, "_J", s->e_J) && add_num_j(o, "fs", j, "_N", s->fs_N) &&
             add_num_j(o, "fp", j, "_N", s->fp_N) &&
             add_num_j(o, "k", j, "_N_per_m", s->kp_N_per_m) &&
             add_num_j(o, "dp", j, "_m", s->dp_m) && add_num_j(o, "ds", j, "_m", s->ds_m) &&
             add_num_j(o, "b", j, "_N_per_m", s->b_N_per_m);
    }
    ok = ok && add_num(o, "fp2_over_fp1", t->fp2_over_fp1);
    return done(o, ok);
}

cJSON *aems_lms_metrics_json(const aems_lms_metrics *m)
{
    cJSON *o = cJSON_CreateObject();
    int ok = o && add_num(o, "x1_max_m", m->x1_max_m);
    for (int j = 1; ok && j <= 2; j++)
        ok = add_num_j(o, "d", j, "_max_m", m->d_max_m[j - 1]);
    ok = ok && add_num(o, "peak_decel_g", m->peak_decel_g) &&
         add_num(o, "t_peak_decel_s", m->t_peak_decel_s);
    for (int j = 1; ok && j <= 2; j++)
        ok = add_num_j(o, "t_yield", j, "_s", m->t_yield_s[j - 1]);
    for (int j = 1; ok && j <= 2; j++)
        ok = add_num_j(o, "t_full", j, "_s", m->t_full_s[j - 1]);
    ok = ok && add_num(o, "t_v1_zero_s", m->t_v1_zero_s) && add_num(o, "ke_end_J", m->ke_end_J);
    for (int j = 1; ok && j <= 2; j++)
        ok = add_num_j(o, "work", j, "_J", m->work_J[j - 1]);
    for (int j = 1; ok && j <= 2; j++)
        ok = add_num_j(o, "stored", j, "_J", m->stored_J[j - 1]);
    for (int j = 1; ok && j <= 2; j++)
        ok = add_num_j(o, "absorbed", j, "_J", m->absorbed_J[j - 1]);
    ok = ok && add_num(o, "impact_loss_J", m->impact_loss_J) &&
         add_num(o, "impact_dv1_m_per_s", m->impact_dv1_m_per_s) &&
         add_num(o, "n_impacts", m->n_impacts) &&
         add_num(o, "energy_balance_rel", m->energy_balance_rel) &&
         add_num(o, "engine_rebound_m", m->engine_rebound_m) && add_num(o, "olc_g", m->olc_g) &&
         cJSON_AddStringToObject(o, "crash_mode", m->crash_mode == 2 ? "CM2" : "CM1");
    return done(o, ok);
}

cJSON *aems_lms_solver_json(const aems_lms_stats *s, const aems_lms_options *opt)
{
    cJSON *o = cJSON_CreateObject();
    int ok = o && add_num(o, "steps", (double)s->steps) &&
             add_num(o, "rhs_evals", (double)s->rhs_evals) &&
             add_num(o, "root_evals", (double)s->root_evals) &&
             add_num(o, "events", (double)s->events) && add_num(o, "reinits", (double)s->reinits) &&
             add_num(o, "rtol", opt->rtol) &&
             cJSON_AddStringToObject(o, "method", opt->method == AEMS_LMS_BDF      ? "BDF"
                                                  : opt->method == AEMS_LMS_TAYLOR ? "Taylor"
                                                                                   : "Adams");
    return done(o, ok);
}

cJSON *aems_lms_events_json(const aems_lms_event *ev, size_t n)
{
    cJSON *a = cJSON_CreateArray();
    int ok = a != NULL;
    for (size_t i = 0; ok && i < n; i++) {
        const aems_lms_event *e = &ev[i];
        cJSON *o = cJSON_CreateObject();
        ok = o && cJSON_AddItemToArray(a, o) && add_num(o, "t_s", e->t_s) &&
             add_num(o, "spring", e->spring) &&
             cJSON_AddStringToObject(o, "from", aems_spring_mode_name(e->from_mode)) &&
             cJSON_AddStringToObject(o, "to", aems_spring_mode_name(e->to_mode)) &&
             add_num(o, "impact_loss_J", e->impact_loss_J);
    }
    return done(a, ok);
}
