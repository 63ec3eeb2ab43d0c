/* pipeline_json.c — summary.json (every input echoed and every headline number, with units
 * in the key names) and design.json (the column design and its matching), built with cJSON.
 * The LMS tuning, metrics and solver objects are lms_json.h's, the same as in `aems lms
 * --json` and the sweep JSON.
 * cJSON prints numbers with the shortest of %.15g/%.17g that round-trips: fixed, so that
 * re-running gives byte-identical files. */
#include "aems/lms_json.h"
#include "aems/version.h"
#include "pipeline_internal.h"

#include <math.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "json_util.h"

#define num json_num
#define add_num json_add_num

static cJSON *axis_json(const aems_design_axis *a)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddBoolToObject(o, "swept", a->swept);
    if (a->swept && a->is_range) {
        add_num(o, "from", a->from);
        add_num(o, "to", a->to);
        add_num(o, "step", a->step);
    }
    cJSON *v = cJSON_AddArrayToObject(o, "values");
    for (size_t i = 0; i < a->n; i++)
        cJSON_AddItemToArray(v, num(a->values[i]));
    return o;
}

static cJSON *spring_json(const aems_spring_params *s)
{
    cJSON *o = cJSON_CreateObject();
    add_num(o, "lc_m", s->lc_m);
    add_num(o, "p", s->p);
    add_num(o, "q", s->q);
    add_num(o, "s", s->s);
    return o;
}

/* Every input of the design, SI, keys with units. */
cJSON *aems_pipeline_inputs_json(const aems_design *d)
{
    cJSON *in = cJSON_CreateObject();
    cJSON_AddStringToObject(in, "title", d->title);
    cJSON *v = cJSON_AddObjectToObject(in, "vehicle");
    add_num(v, "m1_kg", d->lms.m1_kg);
    add_num(v, "rho", d->lms.rho);
    add_num(v, "v0_m_per_s", d->lms.v0_m_per_s);
    cJSON *sp = cJSON_AddObjectToObject(in, "springs");
    cJSON_AddItemToObject(sp, "k1", spring_json(&d->lms.spring[0]));
    cJSON_AddItemToObject(sp, "k2", spring_json(&d->lms.spring[1]));
    cJSON *e = cJSON_AddObjectToObject(in, "energy");
    add_num(e, "r", d->lms.r);
    add_num(e, "gamma", d->lms.gamma);
    cJSON *sim = cJSON_AddObjectToObject(in, "simulation");
    add_num(sim, "restitution", d->lms.e_restitution);
    add_num(sim, "v_lock_m_per_s", d->lms.v_lock_m_per_s);
    add_num(sim, "t_end_s", d->lms.t_end_s);
    add_num(sim, "rtol", d->lms_options.rtol);
    add_num(sim, "history_dt_s", d->output.history_dt_s);
    cJSON *sw = cJSON_AddObjectToObject(in, "sweep");
    cJSON_AddBoolToObject(sw, "swept", d->swept);
    cJSON_AddItemToObject(sw, "r", axis_json(&d->sweep.r));
    cJSON_AddItemToObject(sw, "gamma", axis_json(&d->sweep.gamma));
    cJSON_AddItemToObject(sw, "rho", axis_json(&d->sweep.rho));
    cJSON_AddItemToObject(sw, "v0_m_per_s", axis_json(&d->sweep.v0_m_per_s));
    cJSON *cr = cJSON_AddObjectToObject(sw, "criteria");
    add_num(cr, "robust_dr", d->sweep.criteria.robust_dr);
    cJSON_AddBoolToObject(cr, "allow_k1_full", d->sweep.criteria.allow_k1_full);
    add_num(cr, "max_impact_loss_frac", d->sweep.criteria.max_impact_loss_frac);
    add_num(cr, "max_ke_end_frac", d->sweep.criteria.max_ke_end_frac);
    add_num(cr, "max_decel_filtered_g", d->sweep.criteria.max_decel_filtered_g);
    add_num(cr, "cfc_class", d->sweep.criteria.cfc_hz);
    const aems_design_columns *c = &d->columns;
    cJSON *co = cJSON_AddObjectToObject(in, "columns");
    cJSON *m = cJSON_AddObjectToObject(co, "material");
    cJSON_AddStringToObject(m, "name", c->material.name);
    add_num(m, "sy_Pa", c->material.sy_Pa);
    add_num(m, "su_Pa", c->material.su_Pa > 0 ? c->material.su_Pa : NAN);
    add_num(m, "e_Pa", c->material.e_Pa);
    add_num(m, "nu", c->material.nu);
    add_num(m, "density_kg_per_m3", c->material.density_kg_per_m3);
    cJSON_AddStringToObject(co, "section", aems_section_model_name(c->section));
    cJSON_AddStringToObject(co, "axis", aems_axis_name(c->axis));
    add_num(co, "end_condition_c", c->end_condition_c);
    add_num(co, "eta", c->eta);
    add_num(co, "matching_tolerance", c->matching_tolerance);
    cJSON *g = cJSON_AddObjectToObject(co, "gauge");
    cJSON_AddStringToObject(g, "mode", aems_gauge_kind_name(c->gauge.mode));
    cJSON_AddStringToObject(g, "rounding", aems_gauge_round_name(c->gauge.rounding));
    if (c->gauge.mode == AEMS_GAUGE_STEP)
        add_num(g, "step_m", c->gauge.step_m);
    if (c->gauge.mode == AEMS_GAUGE_LIST) {
        cJSON *l = cJSON_AddArrayToObject(g, "list_m");
        for (size_t i = 0; i < c->gauge.n_list; i++)
            cJSON_AddItemToArray(l, num(c->gauge.list_m[i]));
    }
    cJSON *ms = cJSON_AddArrayToObject(co, "members");
    for (size_t i = 0; i < c->n_members; i++) {
        const aems_design_member *mb = &c->members[i];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "name", mb->name);
        cJSON_AddNumberToObject(o, "region", mb->region);
        cJSON_AddNumberToObject(o, "count", mb->count);
        add_num(o, "b_m", mb->b_m);
        add_num(o, "h_m", mb->h_m);
        add_num(o, "l_m", mb->l_m);
        add_num(o, "share", mb->share);
        cJSON_AddStringToObject(o, "axis", aems_axis_name(mb->axis));
        add_num(o, "t_given_m", mb->t_m > 0 ? mb->t_m : NAN);
        cJSON_AddItemToArray(ms, o);
    }
    cJSON *cu = cJSON_AddObjectToObject(in, "crush"); /* <crush> (docs/crush-model.md) */
    cJSON_AddStringToObject(cu, "verdict", aems_crush_verdict_name(d->crush.verdict));
    add_num(cu, "tolerance", d->crush.tolerance);
    add_num(cu, "rate_d_per_s", d->crush.rate_d_per_s);
    add_num(cu, "rate_q", d->crush.rate_q);
    const aems_design_export *x = &d->export_;
    cJSON *ex = cJSON_AddObjectToObject(in, "export");
    cJSON_AddStringToObject(ex, "layout", x->layout);
    cJSON *f = cJSON_AddArrayToObject(ex, "formats");
    const char *fn[4] = {"lsdyna", "abaqus", "calculix", "vtu"};
    for (int i = 0; i < 4; i++)
        if (x->formats & (1u << i))
            cJSON_AddItemToArray(f, cJSON_CreateString(fn[i]));
    add_num(ex, "element_size_m", x->element_size_m);
    cJSON_AddStringToObject(ex, "units", aems_units_name(x->units));
    add_num(ex, "wall_gap_m", x->wall_gap_m);
    return in;
}

/* summary.json "fe_model": what the decks were written with, defaults resolved (issue 16's
 * design-file fields echoed for issue 14 item 6): the element size (the design's, or H/5 of
 * the shortest fold when it gives none), the rigid bodies' motion, the trigger, and the
 * material's flow curve and Cowper–Symonds constants as the decks carry them. */
static cJSON *fe_model_json(const aems_fe_input *in)
{
    cJSON *o = cJSON_CreateObject();
    if (!o)
        return NULL;
    add_num(o, "element_size_m", in->element_size_m);
    cJSON_AddStringToObject(o, "motion", in->motion == AEMS_FE_MOTION_FREE ? "free" : "axial");
    cJSON_AddStringToObject(o, "trigger", in->trigger ? "dents" : "none");
    const aems_fe_material *m = &in->material;
    cJSON *mat = cJSON_AddObjectToObject(o, "material");
    cJSON *fc = cJSON_AddArrayToObject(mat, "flow_curve"); /* [plastic strain, stress Pa] */
    for (size_t k = 0; fc && k < m->n_curve && k < AEMS_FE_MAX_CURVE; k++) {
        const double pt[2] = {m->curve_eps[k], m->curve_sig_Pa[k]};
        cJSON_AddItemToArray(fc, cJSON_CreateDoubleArray(pt, 2));
    }
    add_num(mat, "rate_d_per_s", m->rate_d_per_s);
    add_num(mat, "rate_q", m->rate_q);
    return o;
}

/* design.json: the column design input and result, eq. 24 matching. */
cJSON *aems_pipeline_design_json(const aems_pipeline_result *r)
{
    cJSON *o = cJSON_CreateObject();
    const aems_column_result *c = &r->columns;
    const aems_column_input *in = &r->column_in;
    cJSON_AddStringToObject(o, "section", aems_section_model_name(in->section));
    add_num(o, "fp1_N", in->fp_N[0]);
    add_num(o, "fp2_N", in->fp_N[1]);
    cJSON *mat = cJSON_AddObjectToObject(o, "material");
    add_num(mat, "sy_Pa", in->material.sy_Pa);
    add_num(mat, "su_Pa", in->material.su_Pa);
    add_num(mat, "e_Pa", in->material.e_Pa);
    add_num(mat, "nu", in->material.nu);
    add_num(mat, "density_kg_per_m3", in->material.density_kg_per_m3);
    cJSON *ms = cJSON_AddArrayToObject(o, "members");
    for (size_t i = 0; i < c->n_members; i++) {
        const aems_member_result *m = &c->members[i];
        cJSON *x = cJSON_CreateObject();
        cJSON_AddStringToObject(x, "name", m->name);
        cJSON_AddNumberToObject(x, "region", m->region);
        cJSON_AddNumberToObject(x, "count", (double)m->count);
        cJSON_AddStringToObject(x, "axis", aems_axis_name(m->axis));
        cJSON_AddBoolToObject(x, "sized", m->sized);
        add_num(x, "b_m", m->b_m);
        add_num(x, "h_m", m->h_m);
        add_num(x, "l_m", m->l_m);
        add_num(x, "share", m->share);
        add_num(x, "target_pcr_N", m->target_pcr_N);
        add_num(x, "t_m", m->t_m);
        add_num(x, "t_snapped_m", m->t_snapped_m);
        add_num(x, "area_m2", m->area_m2);
        add_num(x, "radius_m", m->radius_m);
        add_num(x, "slenderness", m->slenderness);
        add_num(x, "slenderness_limit", m->slenderness_limit);
        cJSON_AddBoolToObject(x, "intermediate", m->intermediate);
        add_num(x, "pcr_N", m->pcr_N);
        add_num(x, "pcr_snapped_N", m->pcr_snapped_N);
        add_num(x, "fp_share", m->fp_share);
        add_num(x, "mass_kg", m->mass_kg);
        cJSON *w = cJSON_AddArrayToObject(x, "warnings");
        for (unsigned b = 0; b < 8; b++)
            if (m->warnings & (1u << b))
                cJSON_AddItemToArray(w, cJSON_CreateString(aems_column_warning_text(1u << b)));
        cJSON_AddItemToArray(ms, x);
    }
    const aems_matching_result *mr = &c->matching;
    cJSON *mt = cJSON_AddObjectToObject(o, "matching");
    add_num(mt, "pcr2_over_pcr1", mr->snapped.pcr2_over_pcr1);
    add_num(mt, "pcr2_over_pcr1_exact", mr->exact.pcr2_over_pcr1);
    add_num(mt, "fp2_over_fp1", mr->fp2_over_fp1);
    add_num(mt, "deviation", mr->snapped.deviation);
    add_num(mt, "deviation_exact", mr->exact.deviation);
    add_num(mt, "a2_over_a1", mr->snapped.a2_over_a1);
    add_num(mt, "t2_over_t1", mr->snapped.t2_over_t1);
    add_num(mt, "pcr1_mean_N", mr->snapped.pcr_mean_N[0]);
    add_num(mt, "pcr2_mean_N", mr->snapped.pcr_mean_N[1]);
    add_num(mt, "tolerance", mr->tolerance);
    cJSON_AddBoolToObject(mt, "pass", mr->pass);
    cJSON_AddBoolToObject(mt, "equal_counts", mr->equal_counts);
    cJSON_AddBoolToObject(o, "all_intermediate", c->all_intermediate);
    cJSON_AddBoolToObject(o, "pass", c->pass);
    cJSON *crush = aems_pipeline_crush_json(r);
    if (crush)
        cJSON_AddItemToObject(o, "crush", crush);
    return o;
}

cJSON *aems_pipeline_summary_json(const aems_pipeline_result *r, const aems_pipeline_files *f)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "format", "aems-summary 1");
    cJSON_AddStringToObject(o, "aems_version", aems_version());
    cJSON_AddStringToObject(o, "design_source", r->design.source);
    cJSON *st = cJSON_AddArrayToObject(o, "stages");
    for (int s = 0; s < AEMS_STAGE_COUNT; s++) {
        cJSON *x = cJSON_CreateObject();
        cJSON_AddStringToObject(x, "stage", aems_stage_name(s));
        cJSON_AddStringToObject(x, "state", aems_stage_state_name(r->stage[s].state));
        cJSON_AddStringToObject(x, "note", r->stage[s].note);
        cJSON_AddItemToArray(st, x);
    }
    cJSON *v = cJSON_AddObjectToObject(o, "verdict");
    cJSON_AddBoolToObject(v, "pass", r->verdict_pass);
    cJSON_AddStringToObject(v, "text", r->verdict);
    cJSON_AddItemToObject(o, "inputs", aems_pipeline_inputs_json(&r->design));
    if (r->stage[AEMS_STAGE_SWEEP].state == AEMS_STAGE_DONE) {
        cJSON *sw = aems_sweep_summary_json(&r->sweep, &r->sweep_rules);
        if (sw)
            cJSON_AddItemToObject(o, "sweep", sw);
    }
    if (r->stage[AEMS_STAGE_TUNE].state == AEMS_STAGE_DONE)
        cJSON_AddItemToObject(o, "tuning", aems_lms_tuning_json(&r->tuning));
    if (r->stage[AEMS_STAGE_SIMULATE].state == AEMS_STAGE_DONE) {
        /* the one metrics object of aems lms --json and the sweep JSON, plus the CFC
         * measures of this run (aems_decel_measures) */
        cJSON *mj = aems_lms_metrics_json(&r->lms.metrics);
        if (mj) {
            add_num(mj, "peak_decel_cfc_g", r->decel_cfc_peak_g);
            add_num(mj, "clip3ms_cfc_g", r->decel_clip3ms_g);
            add_num(mj, "cfc_class", r->design.sweep.criteria.cfc_hz);
            cJSON_AddItemToObject(o, "metrics", mj);
        }
        cJSON *sj = aems_lms_solver_json(&r->lms.stats, &r->design.lms_options);
        if (sj)
            cJSON_AddItemToObject(o, "solver", sj);
    }
    if (r->stage[AEMS_STAGE_COLUMNS].state == AEMS_STAGE_DONE)
        cJSON_AddItemToObject(o, "columns", aems_pipeline_design_json(r));
    cJSON *tu = aems_pipeline_tunings_json(r);
    if (tu)
        cJSON_AddItemToObject(o, "spring_tunings", tu);
    if (r->stage[AEMS_STAGE_MESH].state == AEMS_STAGE_DONE) {
        const aems_fe_mass_balance *m = &r->mass;
        cJSON *mb = cJSON_AddObjectToObject(o, "fe_mass_balance");
        add_num(mb, "lms_m1_kg", m->lms_m1_kg);
        add_num(mb, "lms_m2_kg", m->lms_m2_kg);
        add_num(mb, "shells_region1_kg", m->shells_region1_kg);
        add_num(mb, "shells_region2_kg", m->shells_region2_kg);
        add_num(mb, "bumper_kg", m->bumper_kg);
        add_num(mb, "body_lumped_kg", m->body_lumped_kg);
        add_num(mb, "engine_lumped_kg", m->engine_lumped_kg);
        add_num(mb, "structure_kg", m->structure_kg);
        add_num(mb, "total_kg", m->total_kg);
        cJSON_AddNumberToObject(mb, "nodes", (double)r->mesh_nodes);
        cJSON_AddNumberToObject(mb, "elements", (double)r->mesh_elements);
        cJSON_AddItemToObject(o, "fe_model", fe_model_json(&r->fe_in));
    }
    cJSON *fl = cJSON_AddArrayToObject(o, "files");
    for (size_t i = 0; f && i < f->n; i++)
        cJSON_AddItemToArray(fl, cJSON_CreateString(f->name[i]));
    cJSON_AddItemToArray(fl, cJSON_CreateString("summary.json"));
    return o;
}
