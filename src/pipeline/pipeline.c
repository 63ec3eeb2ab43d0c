/* pipeline.c — `aems run` in memory: design → sweep → tune → simulate → columns → matching
 * → mesh. Each stage is one library call on plain structs mapped from the design; a stage
 * that is not in this build is marked missing (never faked). Writing is pipeline_write.c. */
#include "aems/pipeline.h"
#include "pipeline_internal.h"

#include "aems/crush.h"
#include "aems/filter.h"
#include "aems/layout.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const stage_names[AEMS_STAGE_COUNT] = {
    "sweep", "tune", "simulate", "columns", "matching", "mesh", "decks", "verify"};
static const char *const state_names[] = {"done", "skipped", "missing", "failed", "blocked"};

const char *aems_stage_name(int stage)
{
    return stage >= 0 && stage < AEMS_STAGE_COUNT ? stage_names[stage] : "?";
}

const char *aems_stage_state_name(int state)
{
    return state >= 0 && state <= AEMS_STAGE_BLOCKED ? state_names[state] : "?";
}

/* Stages not in this build own nothing yet: their results stay zeroed. When a stage lands,
 * its init/free calls join these two functions. */
void aems_pipeline_result_init(aems_pipeline_result *r)
{
    memset(r, 0, sizeof *r);
    aems_sweep_result_init(&r->sweep);
    aems_lms_result_init(&r->lms);
    r->olc.olc_g = r->olc.t1_s = r->olc.t2_s = r->olc.v_t2_m_per_s = NAN;
}

void aems_pipeline_result_free(aems_pipeline_result *r)
{
    aems_sweep_result_free(&r->sweep);
    aems_lms_result_free(&r->lms);
    free(r->decel_cfc_g);
    r->decel_cfc_g = NULL;
    if (r->mesh)
        aems_mesh_free(r->mesh);
    r->mesh = NULL;
}

static void stage_set(aems_pipeline_result *r, int stage, int state, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void stage_set(aems_pipeline_result *r, int stage, int state, const char *fmt, ...)
{
    r->stage[stage].state = state;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->stage[stage].note, sizeof r->stage[stage].note, fmt, ap);
    va_end(ap);
}

/* The column-design input of eqs. 16–24 from the design and the tuned peak forces. */
void aems_pipeline_column_input(const aems_design *d, const aems_lms_tuning *t,
                                aems_column_input *in)
{
    const aems_design_columns *c = &d->columns;
    memset(in, 0, sizeof *in);
    in->material.sy_Pa = c->material.sy_Pa;
    in->material.su_Pa = c->material.su_Pa > 0.0 ? c->material.su_Pa : c->material.sy_Pa;
    in->material.e_Pa = c->material.e_Pa;
    in->material.nu = c->material.nu;
    in->material.density_kg_per_m3 = c->material.density_kg_per_m3;
    /* one vocabulary (section.h): the design's values are the column design's */
    in->section = (aems_section_model)c->section;
    in->gauge.kind = (aems_gauge_kind)c->gauge.mode;
    in->gauge.round = (aems_gauge_round)c->gauge.rounding;
    in->gauge.step_m = c->gauge.step_m;
    in->gauge.n_list =
        c->gauge.n_list < AEMS_GAUGE_LIST_MAX ? c->gauge.n_list : AEMS_GAUGE_LIST_MAX;
    for (size_t i = 0; i < c->gauge.n_list && i < AEMS_GAUGE_LIST_MAX; i++)
        in->gauge.list_m[i] = c->gauge.list_m[i];
    in->tolerance = c->matching_tolerance;
    in->fp_N[0] = t ? t->spring[0].fp_N : 0.0;
    in->fp_N[1] = t ? t->spring[1].fp_N : 0.0;
    in->n_members = c->n_members;
    for (size_t i = 0; i < c->n_members && i < AEMS_COLUMN_MAX_MEMBERS; i++) {
        const aems_design_member *m = &c->members[i];
        aems_member_input *o = &in->members[i];
        snprintf(o->name, sizeof o->name, "%s", m->name);
        o->region = m->region;
        o->b_m = m->b_m;
        o->h_m = m->h_m;
        o->l_m = m->l_m;
        o->c_end = c->end_condition_c;
        o->eta = c->eta;
        o->axis = (aems_axis)m->axis;
        o->share = m->share;
        o->count = m->count;
        o->t_given_m = m->t_m;
    }
}

static int grid_of(const aems_design_axis *a, aems_sweep_grid *g, aems_error *err)
{
    return a->swept ? aems_sweep_grid_list(g, a->values, a->n, err) : AEMS_OK;
}

/* The sweep of a design (spec "Choosing r and gamma"): rule 2 off means k1 may crush fully
 * (a crush fraction above 1 cannot happen). */
int aems_pipeline_sweep_config(const aems_design *d, aems_sweep_config *cfg, aems_error *err)
{
    memset(cfg, 0, sizeof *cfg);
    cfg->base = d->lms;
    cfg->lms = d->lms_options;
    cfg->lms.method = AEMS_SWEEP_METHOD; /* the single runs keep the design's (CVODE) */
    cfg->lms.record_history = 1;
    const aems_design_criteria *c = &d->sweep.criteria;
    cfg->rules.dr = c->robust_dr;
    cfg->rules.k1_crush_max_frac = c->allow_k1_full ? 2.0 : 1.0;
    cfg->rules.impact_loss_max_rel = c->max_impact_loss_frac;
    cfg->rules.ke_end_max_rel = c->max_ke_end_frac;
    cfg->rules.cfc_peak_max_g = c->max_decel_filtered_g;
    cfg->cfc_class = c->cfc_hz;
    cfg->cfc_dt_s = AEMS_DECEL_DT_S;
    cfg->clip_duration_s = AEMS_CLIP_DURATION_S;
    cfg->threads = d->sweep.threads;
    aems_pipeline_crush_options(d, &cfg->crush); /* used with crush_columns set */
    int rc = grid_of(&d->sweep.r, &cfg->r, err);
    if (!rc)
        rc = grid_of(&d->sweep.gamma, &cfg->gamma, err);
    if (!rc)
        rc = grid_of(&d->sweep.rho, &cfg->rho, err);
    if (!rc)
        rc = grid_of(&d->sweep.v0_m_per_s, &cfg->v0, err);
    if (rc) {
        aems_sweep_grid_free(&cfg->r);
        aems_sweep_grid_free(&cfg->gamma);
        aems_sweep_grid_free(&cfg->rho);
        aems_sweep_grid_free(&cfg->v0);
    }
    return rc;
}

/* The element size that gives 5 elements per fold half-wavelength H = 0.99 t^(1/3) C^(2/3)
 * (C = (b + h)/2, the crush model's formula) of the member with the shortest H, floored to a
 * multiple of 0.1 mm (the smallest size a design may give); `name` (nullable) receives that
 * member's name. Built-in case at t = 1 mm: H = 24.09 mm, 4.8 mm. */
double aems_pipeline_fold_element_size(const aems_fe_input *in, const char **name)
{
    double h_min = INFINITY;
    for (size_t i = 0; i < in->n_members; i++) {
        const aems_fe_member *fm = &in->member[i];
        double h = aems_crush_fold_half_wavelength_m(fm->t_m, 0.5 * (fm->b_m + fm->h_m));
        if (h < h_min) {
            h_min = h;
            if (name)
                *name = fm->name;
        }
    }
    if (!isfinite(h_min))
        return 0.01;
    double s = floor(h_min / 5.0 / 1e-4 + 1e-9) * 1e-4;
    return s < 1e-4 ? 1e-4 : s;
}

/* The FE model input: LMS masses and speed, the members at their gauge thickness, the
 * design's material with a bilinear plastic curve (Sy at 0, Su at 0.2 and 1.0 plastic
 * strain; flat at Sy when Su is not given). */
int aems_pipeline_fe_input(const aems_design *d, const aems_lms_tuning *t,
                           const aems_column_result *c, aems_fe_input *in, aems_error *err)
{
    memset(in, 0, sizeof *in);
    snprintf(in->title, sizeof in->title, "%.*s", AEMS_FE_TITLE_MAX - 1, d->title);
    in->m1_kg = t->m1_kg;
    in->m2_kg = t->m2_kg;
    in->v0_m_per_s = d->lms.v0_m_per_s;
    in->n_members = c->n_members;
    for (size_t i = 0; i < c->n_members && i < AEMS_FE_MAX_MEMBERS; i++) {
        const aems_member_result *m = &c->members[i];
        aems_fe_member *o = &in->member[i];
        snprintf(o->name, sizeof o->name, "%s", m->name);
        o->region = m->region;
        o->b_m = m->b_m;
        o->h_m = m->h_m;
        o->l_m = m->l_m;
        o->t_m = m->t_snapped_m;
        o->count = (int)m->count;
    }
    const aems_design_material *mat = &d->columns.material;
    aems_fe_material *fm = &in->material;
    snprintf(fm->name, sizeof fm->name, "%.*s", AEMS_NAME_MAX - 1, mat->name);
    fm->density_kg_m3 = mat->density_kg_per_m3;
    fm->e_Pa = mat->e_Pa;
    fm->nu = mat->nu;
    fm->sy_Pa = mat->sy_Pa;
    fm->su_Pa = mat->su_Pa > mat->sy_Pa ? mat->su_Pa : mat->sy_Pa;
    fm->n_curve = 3;
    fm->curve_eps[0] = 0.0, fm->curve_sig_Pa[0] = fm->sy_Pa;
    fm->curve_eps[1] = 0.2, fm->curve_sig_Pa[1] = fm->su_Pa;
    fm->curve_eps[2] = 1.0, fm->curve_sig_Pa[2] = fm->su_Pa;
    fm->etan_Pa = (fm->su_Pa - fm->sy_Pa) / 0.2;
    if (mat->n_flow >= 2 && mat->n_flow <= AEMS_DESIGN_MAX_FLOW) { /* <flow-curve> (issue 16) */
        fm->n_curve = mat->n_flow;
        for (size_t k = 0; k < mat->n_flow; k++)
            fm->curve_eps[k] = mat->flow_eps[k], fm->curve_sig_Pa[k] = mat->flow_sig_Pa[k];
    }
    fm->rate_d_per_s = mat->fe_rate_d_per_s > 0 ? mat->fe_rate_d_per_s
                                                : AEMS_FE_RATE_D_MILD_STEEL_PER_S;
    fm->rate_q = mat->fe_rate_q > 0 ? mat->fe_rate_q : AEMS_FE_RATE_Q_MILD_STEEL;
    in->element_size_m = d->export_.element_size_m;
    if (in->element_size_m == 0) /* not given (issue 16): >= 5 elements per fold */
        in->element_size_m = aems_pipeline_fold_element_size(in, NULL);
    in->gap_m = d->export_.wall_gap_m;
    in->motion = d->export_.motion ? AEMS_FE_MOTION_FREE : AEMS_FE_MOTION_AXIAL;
    in->trigger = d->export_.trigger != 0;
    in->t_end_s = d->lms.t_end_s;
    in->units = d->export_.units; /* parsed at load time */
    if (!aems_units_name(in->units)) /* a design built by hand */
        return aems_error_set(err, AEMS_EINVAL, "export units = %d is not a unit system",
                              (int)in->units);
    return AEMS_OK;
}

/* The options of stage 3's single run: the design's, its history interval, the history
 * kept and a1 sampled at 10 kHz for the CFC filter. Also what the estimate counts. */
static aems_lms_options single_run_options(const aems_design *d)
{
    aems_lms_options o = d->lms_options;
    o.output_dt_s = d->output.history_dt_s;
    o.record_history = 1;
    o.a1_dt_s = AEMS_DECEL_DT_S;
    return o;
}

int aems_pipeline_estimate(const aems_design *d, aems_budget_estimate *e, aems_error *err)
{
    aems_budget_estimate_init(e);
    int crush = d->spring_tuning == AEMS_DESIGN_TUNING_CRUSH;
    if (d->swept) {
        aems_sweep_config cfg;
        int rc = aems_pipeline_sweep_config(d, &cfg, err);
        if (rc != AEMS_OK)
            return rc;
        static const aems_column_input tubes; /* only its presence matters to the estimate */
        if (crush)
            cfg.crush_columns = &tubes;
        aems_budget_add_sweep(e, &cfg);
        aems_sweep_config_free(&cfg);
    }
    aems_lms_options o = single_run_options(d);
    aems_budget_add_run(e, &d->lms, &o, crush, 0);
    return AEMS_OK;
}

int aems_pipeline_budget_check_design(const aems_design *d, const aems_budget_estimate *e,
                                      const aems_budget *b, aems_error *err)
{
    int rc = aems_budget_check(e, b, err);
    if (rc == AEMS_OK || !err)
        return rc;
    const char *at = "t-end";
    if (e->history_bytes > 0.5 * e->memory_bytes &&
        aems_design_line_of(d, "history-interval") > 0)
        at = "history-interval";
    else if (d->swept)
        at = "sweep";
    aems_error_set_subject(err, AEMS_SUBJECT_ELEMENT, at, NULL);
    aems_pipeline_locate(d, err);
    return rc;
}

void aems_pipeline_estimate_lms(const aems_lms_case *c, const aems_lms_options *o, int crush,
                                int streamed, aems_budget_estimate *e)
{
    aems_budget_estimate_init(e);
    aems_budget_add_run(e, c, o, crush, streamed);
}

void aems_pipeline_estimate_sweep(const aems_sweep_config *cfg, aems_budget_estimate *e)
{
    aems_budget_estimate_init(e);
    aems_budget_add_sweep(e, cfg);
}

int aems_pipeline_budget_check(const aems_budget_estimate *e, const aems_budget *b,
                               aems_error *err)
{
    return aems_budget_check(e, b, err);
}

/* Point a stage's error about a member or a design element (its subject) at that member's
 * <member> line or that element's line of the design file; returns the line (0: no subject,
 * built in, or not in the design). */
int aems_pipeline_locate(const aems_design *d, aems_error *e)
{
    if (e->subject_kind == AEMS_SUBJECT_ELEMENT) {
        int line = aems_design_line_of(d, e->subject);
        if (line > 0)
            aems_error_locate(e, d->source, line);
        return line;
    }
    if (e->subject_kind != AEMS_SUBJECT_MEMBER)
        return 0;
    for (size_t i = 0; i < d->columns.n_members; i++) {
        const aems_design_member *m = &d->columns.members[i];
        if (m->line > 0 && strcmp(m->name, e->subject) == 0) {
            aems_error_locate(e, d->source, m->line);
            return m->line;
        }
    }
    return 0;
}

/* Stage 6: the implicit shell mesh on the design's layout and the mass balance (Table 3). */

static int build_mesh(aems_pipeline_result *r, aems_error *err)
{
    aems_error e;
    aems_layout layout;
    int rc = aems_pipeline_fe_input(&r->design, &r->tuning, &r->columns, &r->fe_in, &e);
    int size_from_h = r->design.export_.element_size_m == 0;
    if (rc == AEMS_OK && size_from_h) /* summary.json and the report show the size used */
        r->design.export_.element_size_m = r->fe_in.element_size_m;
    if (rc == AEMS_OK)
        rc = aems_layout_load(r->design.export_.layout, &layout, &e);
    if (rc == AEMS_OK)
        rc = aems_pipeline_mesh(&r->fe_in, &layout, &r->mesh, &r->mass, &e);
    if (rc != AEMS_OK) {
        r->error_line = aems_pipeline_locate(&r->design, &e); /* a member the layout cannot take */
        stage_set(r, AEMS_STAGE_MESH, AEMS_STAGE_FAILED, "%s", e.message);
        stage_set(r, AEMS_STAGE_DECKS, AEMS_STAGE_BLOCKED, "not written: the mesh failed");
        r->verdict_pass = 0;
        snprintf(r->verdict, sizeof r->verdict, "FAIL: FE model: %.900s", e.message);
        r->error_line = aems_pipeline_locate(&r->design, &e); /* a member too short to mesh */
        if (err)
            *err = e;
        return rc;
    }
    r->mesh_nodes = aems_mesh_node_count(r->mesh);
    r->mesh_elements = aems_mesh_element_count(r->mesh);
    /* crash practice: at least 5 elements per fold half-wavelength H = 0.99 t^(1/3) C^(2/3)
     * (C = (b + h)/2) of the member with the shortest H; a coarser element size is reported */
    double h_min = INFINITY, s = r->fe_in.element_size_m;
    const char *h_name = "";
    for (size_t i = 0; i < r->fe_in.n_members; i++) {
        const aems_fe_member *fm = &r->fe_in.member[i];
        double h = aems_crush_fold_half_wavelength_m(fm->t_m, 0.5 * (fm->b_m + fm->h_m));
        if (h < h_min)
            h_min = h, h_name = fm->name;
    }
    char mesh_warn[256] = "";
    if (size_from_h)
        snprintf(mesh_warn, sizeof mesh_warn, "; element size %.4g mm = H/5 of %s (H = %.4g "
                 "mm), floored to 0.1 mm: the design gives none", s * 1e3, h_name,
                 h_min * 1e3);
    else if (isfinite(h_min) && s > h_min / 5.0 * (1 + 1e-9))
        snprintf(mesh_warn, sizeof mesh_warn, "; warning: element size %.4g mm is %.2f elements "
                 "per fold half-wavelength H = %.4g mm of %s (crash practice: >= 5, <= %.3g mm)",
                 s * 1e3, h_min / s, h_min * 1e3, h_name, h_min / 5.0 * 1e3);
    stage_set(r, AEMS_STAGE_MESH, AEMS_STAGE_DONE,
              "layout %s: %ld nodes, %ld shells; FE mass %.6g kg = m1 + m2%s",
              r->design.export_.layout, r->mesh_nodes, r->mesh_elements, r->mass.total_kg,
              mesh_warn);
    stage_set(r, AEMS_STAGE_DECKS, AEMS_STAGE_DONE, "written with the other outputs");
    return AEMS_OK;
}

int aems_pipeline_compute(const aems_design *d, aems_pipeline_result *r, aems_error *err)
{
    int rc = aems_design_check(d, err);
    if (rc != AEMS_OK)
        return rc;
    /* the CFC class is used on the 10 kHz record by the sweep and the single run: refuse a
     * class the record cannot carry at the <cfc> line, before any run */
    aems_cfc_coeffs cfc;
    rc = aems_cfc_coeffs_compute(d->sweep.criteria.cfc_hz, AEMS_DECEL_DT_S, &cfc, err);
    if (rc != AEMS_OK) {
        aems_error_set_subject(err, AEMS_SUBJECT_ELEMENT, "cfc", NULL);
        aems_pipeline_locate(d, err);
        return rc;
    }
    r->design = *d;
    aems_design *run = &r->design;
    for (int s = 0; s < AEMS_STAGE_COUNT; s++)
        stage_set(r, s, AEMS_STAGE_BLOCKED, "not run: a stage it needs did not run");

    /* 1. sweep: choose r and gamma (paper §3.1) */
    if (!run->swept) {
        stage_set(r, AEMS_STAGE_SWEEP, AEMS_STAGE_SKIPPED,
                  "the design gives r = %g and gamma = %g (no ranges)", run->lms.r,
                  run->lms.gamma);
    } else {
        aems_sweep_config cfg;
        rc = aems_pipeline_sweep_config(run, &cfg, err);
        if (rc != AEMS_OK)
            return rc;
        static _Thread_local aems_column_input crush_columns;
        if (run->spring_tuning == AEMS_DESIGN_TUNING_CRUSH) {
            /* the sweep chooses r and gamma with the tubes' springs */
            aems_pipeline_column_input(run, NULL, &crush_columns);
            cfg.crush_columns = &crush_columns;
        }
        aems_error werr;
        rc = aems_sweep_run(&cfg, &r->sweep, &werr);
        r->sweep_rules = cfg.rules;
        aems_sweep_config_free(&cfg);
        if (rc != AEMS_OK) {
            stage_set(r, AEMS_STAGE_SWEEP, AEMS_STAGE_FAILED, "%s", werr.message);
            if (err)
                *err = werr;
            return rc;
        }
        if (r->sweep.chosen < 0) {
            stage_set(r, AEMS_STAGE_SWEEP, AEMS_STAGE_DONE, "no feasible point of %zu: %.900s",
                      r->sweep.n_points, r->sweep.reason);
            stage_set(r, AEMS_STAGE_VERIFY, AEMS_STAGE_SKIPPED,
                      "CalculiX checks run with `aems verify OUTDIR` on the written decks");
            snprintf(r->verdict, sizeof r->verdict, "FAIL: the sweep found no feasible r, gamma");
            return AEMS_OK;
        }
        const aems_sweep_point *p = &r->sweep.points[r->sweep.chosen];
        run->lms.r = p->r;
        run->lms.gamma = p->gamma;
        run->lms.rho = p->rho;
        run->lms.v0_m_per_s = p->v0_m_per_s;
        stage_set(r, AEMS_STAGE_SWEEP, AEMS_STAGE_DONE,
                  "chose r = %g, gamma = %g (peak %.4f g raw, %.4f g CFC) among %zu feasible "
                  "of %zu points", p->r, p->gamma, p->metrics.peak_decel_g, p->cfc_peak_g,
                  r->sweep.n_feasible, r->sweep.n_points);
    }

    /* 2. tune (eqs. 5–10); crush tuning: the springs are the tubes' envelopes */
    rc = aems_pipeline_crush_tune(r, err);
    if (rc != AEMS_OK) {
        stage_set(r, AEMS_STAGE_TUNE, AEMS_STAGE_FAILED, "crush tuning: %s",
                  err ? err->message : "failed");
        return rc;
    }
    rc = aems_lms_tune(&run->lms, &r->tuning, err);
    if (rc != AEMS_OK) {
        stage_set(r, AEMS_STAGE_TUNE, AEMS_STAGE_FAILED, "%s", err ? err->message : "failed");
        return rc;
    }
    if (r->crush_tuned)
        stage_set(r, AEMS_STAGE_TUNE, AEMS_STAGE_DONE,
                  "Fp1 = %.6g N, Fp2 = %.6g N (crush tuning: s1 = %.4f, s2 = %.4f after %d "
                  "iterations)", r->tuning.spring[0].fp_N, r->tuning.spring[1].fp_N,
                  run->lms.spring[0].s, run->lms.spring[1].s, r->crush_tuning.iterations);
    else
        stage_set(r, AEMS_STAGE_TUNE, AEMS_STAGE_DONE, "Fp1 = %.6g N, Fp2 = %.6g N",
                  r->tuning.spring[0].fp_N, r->tuning.spring[1].fp_N);

    /* 3. simulate (eqs. 1–14): the history at the design's output interval */
    aems_lms_options o = single_run_options(run);
    aems_error serr;
    rc = aems_lms_simulate(&run->lms, &o, &r->lms, &serr);
    if (rc != AEMS_OK) {
        stage_set(r, AEMS_STAGE_SIMULATE, AEMS_STAGE_FAILED, "%s", serr.message);
        if (err)
            *err = serr;
        return rc;
    }
    /* the payload deceleration filtered as criterion 5 filters it (SAE J211, CFC 60) */
    r->decel_dt_s = r->lms.a1_dt_s;
    r->decel_cfc_peak_g = r->decel_clip3ms_g = NAN;
    if (r->lms.n_a1 > 0) {
        r->decel_cfc_g = malloc(r->lms.n_a1 * sizeof *r->decel_cfc_g);
        if (!r->decel_cfc_g)
            return aems_error_set(err, AEMS_ENOMEM, "CFC filter: out of memory");
        r->n_decel_cfc = r->lms.n_a1;
        aems_cfc_coeffs cfc;
        rc = aems_cfc_coeffs_compute(run->sweep.criteria.cfc_hz, r->decel_dt_s, &cfc, &serr);
        if (rc != AEMS_OK) {
            stage_set(r, AEMS_STAGE_SIMULATE, AEMS_STAGE_FAILED, "CFC filter: %s", serr.message);
            if (err)
                *err = serr;
            return rc;
        }
        aems_decel_from_a1(r->lms.a1_m_per_s2, r->n_decel_cfc, r->decel_cfc_g);
        aems_decel_measures(&cfc, r->decel_cfc_g, r->n_decel_cfc, r->decel_dt_s,
                            AEMS_CLIP_DURATION_S, &r->decel_cfc_peak_g, &r->decel_clip3ms_g);
    }
    /* the occupant load criterion of the pulse (Euro NCAP TB 027, CFC 180) */
    rc = aems_pipeline_olc_of(&r->lms, run->lms.v0_m_per_s, AEMS_OLC_CFC_DEFAULT, &r->olc, err);
    if (rc != AEMS_OK)
        return rc;
    r->lms.metrics.olc_g = r->olc.olc_g;
    {
        const aems_lms_metrics *m = &r->lms.metrics;
        stage_set(r, AEMS_STAGE_SIMULATE, AEMS_STAGE_DONE,
                  "%s, peak payload deceleration %.4f g (CFC %g: %.4f g), x1 max %.4f m, "
                  "%zu samples, %ld events", m->crash_mode == 2 ? "CM2" : "CM1",
                  m->peak_decel_g, run->sweep.criteria.cfc_hz, r->decel_cfc_peak_g,
                  m->x1_max_m, r->lms.n_history, r->lms.stats.events);
    }

    /* 4. columns (eqs. 16–23) and 5. matching (eq. 24) */
    aems_pipeline_column_input(run, &r->tuning, &r->column_in);
    aems_error cerr;
    rc = aems_column_design(&r->column_in, &r->columns, &cerr);
    if (rc == AEMS_EINVAL) {
        /* unusable (e.g. a section that cannot carry its load): at the member's line */
        stage_set(r, AEMS_STAGE_COLUMNS, AEMS_STAGE_FAILED, "%s", cerr.message);
        r->error_line = aems_pipeline_locate(run, &cerr);
        if (err)
            *err = cerr;
        return rc;
    }
    if (rc != AEMS_OK) {
        /* no thickness carries the load: the design cannot be realised */
        stage_set(r, AEMS_STAGE_COLUMNS, AEMS_STAGE_FAILED, "%s", cerr.message);
        r->verdict_pass = 0;
        snprintf(r->verdict, sizeof r->verdict, "FAIL: %.900s", cerr.message);
        r->error_line = aems_pipeline_locate(run, &cerr);
        if (err)
            *err = cerr;
        return rc;
    } else {
        stage_set(r, AEMS_STAGE_COLUMNS, AEMS_STAGE_DONE, "%zu members %s",
                  r->columns.n_members,
                  r->columns.all_intermediate ? "all intermediate columns (eq. 23)"
                                              : "NOT all intermediate columns (eq. 23)");
        const aems_matching_result *m = &r->columns.matching;
        stage_set(r, AEMS_STAGE_MATCHING, AEMS_STAGE_DONE,
                  "Pcr2/Pcr1 = %.4f vs Fp2/Fp1 = %.4f, deviation %+.2f %% (tolerance %.2g %%)",
                  m->snapped.pcr2_over_pcr1, m->fp2_over_fp1, 100.0 * m->snapped.deviation,
                  100.0 * m->tolerance);
        aems_error v;
        r->verdict_pass = aems_column_verdict(&r->columns, &v) == AEMS_OK;
        snprintf(r->verdict, sizeof r->verdict, "%s%.900s", r->verdict_pass ? "PASS" : "FAIL: ",
                 r->verdict_pass ? "" : v.message);
        aems_pipeline_crush_report(r);
        aems_error cv;
        if (r->crush_checked && aems_pipeline_crush_verdict(run, &r->crush, &cv) != AEMS_OK) {
            /* <crush><verdict> makes the crush check count (docs/crush-model.md) */
            size_t n = strlen(r->verdict);
            snprintf(r->verdict + n, sizeof r->verdict - n, "%s%.600s",
                     r->verdict_pass ? "" : "; ", cv.message);
            if (r->verdict_pass)
                snprintf(r->verdict, sizeof r->verdict, "FAIL: %.900s", cv.message);
            r->verdict_pass = 0;
        }
        if (!r->columns.all_intermediate) {
            /* a slender member would buckle globally (eq. 23): not a design to mesh */
            r->error_line = aems_pipeline_locate(run, &v);
            if (err)
                *err = v;
            return AEMS_EDESIGN;
        }
    }

    /* 6. mesh (the decks are streamed from it by aems_pipeline_write) */
    stage_set(r, AEMS_STAGE_VERIFY, AEMS_STAGE_SKIPPED,
              "CalculiX checks run with `aems verify OUTDIR` on the written decks");
    if (r->stage[AEMS_STAGE_COLUMNS].state != AEMS_STAGE_DONE)
        return AEMS_OK;
    return build_mesh(r, err);
}
