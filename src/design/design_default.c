/* design_default.c — the design's defaults, the built-in paper validation case (Tables 4
 * and 5), and the cross-field checks of a whole design. */
#include "aems/design.h"
#include "aems/crush.h"
#include "design_internal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Spec defaults (lms-model.md "Inputs" and "Choosing r and gamma", column-design.md,
 * fe-model.md); every quantity a file may leave out. */
void aems_design_init(aems_design *d)
{
    memset(d, 0, sizeof *d);
    snprintf(d->title, sizeof d->title, "%s", "aems design");
    snprintf(d->source, sizeof d->source, "%s", "built-in");
    d->lms.e_restitution = 0.5;
    d->lms.v_lock_m_per_s = 1e-5;
    d->lms.t_end_s = 0.1;
    /* the LMS stage's own defaults (aems_lms_options_default: rtol 1e-10, atol_scale 1,
     * history on, 100000 steps, Adams), so that a design file without <rtol> runs the
     * tolerance the LMS stage documents and tests its accuracy at */
    aems_lms_options_default(&d->lms_options);
    d->sweep.criteria.robust_dr = 0.1;
    d->sweep.criteria.allow_k1_full = 0;
    d->sweep.criteria.max_impact_loss_frac = 0.05;
    d->sweep.criteria.max_ke_end_frac = 0.01;
    d->sweep.criteria.max_decel_filtered_g = 30.0;
    d->sweep.criteria.cfc_hz = 60.0;
    d->sweep.threads = 0;
    snprintf(d->columns.material.name, sizeof d->columns.material.name, "%s", "steel");
    d->columns.material.nu = 0.3;
    d->columns.material.density_kg_per_m3 = 7850.0;
    d->columns.section = AEMS_SECTION_EXACT;
    d->columns.axis = AEMS_AXIS_WEAK;
    d->columns.end_condition_c = 1.0;
    d->columns.eta = 1.0;
    d->columns.matching_tolerance = 0.01;
    d->columns.gauge.mode = AEMS_GAUGE_NONE;
    d->columns.gauge.rounding = AEMS_ROUND_NEAREST;
    snprintf(d->export_.layout, sizeof d->export_.layout, "%s", "front-half");
    d->export_.formats = AEMS_FORMAT_ALL;
    d->export_.element_size_m = 0; /* not given: from the fold half-wavelength (issue 16) */
    d->export_.units = AEMS_UNITS_DEFAULT;
    d->export_.wall_gap_m = 1e-3;
    d->output.history_dt_s = 1e-4;
    d->lms_options.output_dt_s = d->output.history_dt_s;
    d->crush.verdict = AEMS_CRUSH_VERDICT_WARN;
    d->crush.tolerance = 0.10;
    d->crush.rate_d_per_s = AEMS_CRUSH_RATE_D_PER_S;
    d->crush.rate_q = AEMS_CRUSH_RATE_Q;
}

/* Every axis that is not swept holds one point: the case's value. */
void aems_design_fixed_axes(aems_design *d)
{
    aems_design_axis *axes[4] = {&d->sweep.r, &d->sweep.gamma, &d->sweep.rho,
                                 &d->sweep.v0_m_per_s};
    double values[4] = {d->lms.r, d->lms.gamma, d->lms.rho, d->lms.v0_m_per_s};
    for (int i = 0; i < 4; i++)
        if (!axes[i]->swept) {
            axes[i]->n = 1;
            axes[i]->values[0] = values[i];
        }
    d->swept = d->sweep.r.swept || d->sweep.gamma.swept || d->sweep.rho.swept ||
               d->sweep.v0_m_per_s.swept;
}

static void add_member(aems_design *d, const char *name, int region, double t_m)
{
    aems_design_member *m = &d->columns.members[d->columns.n_members++];
    memset(m, 0, sizeof *m);
    snprintf(m->name, sizeof m->name, "%s", name);
    m->region = region;
    m->count = 1;
    m->b_m = 0.09;
    m->h_m = 0.15;
    m->l_m = d->lms.spring[region - 1].lc_m;
    m->share = 0.5;
    m->axis = d->columns.axis;
    m->t_m = t_m;
}

/* The paper's validation case, the only definition of aems's built-in case: every stage's
 * default derives from it (aems/pipeline.h) and examples/paper-validation.xml must load to
 * the same design (tests/test_pipeline.c). */
void aems_design_default(aems_design *d)
{
    aems_design_init(d);
    snprintf(d->title, sizeof d->title, "%s", "Paper validation case (Tables 4 and 5)");
    /* Table 4 (t_end 0.2 s: that impact lasts about 160 ms) */
    d->lms.v0_m_per_s = 10.0;
    d->lms.m1_kg = 820.0;
    d->lms.rho = 0.25;
    d->lms.gamma = 1.2;
    d->lms.r = 1.6;
    d->lms.e_restitution = 0.5;
    d->lms.v_lock_m_per_s = 1e-5;
    d->lms.t_end_s = 0.2;
    d->export_.element_size_m = 0.01; /* Table 5's 10 mm (2.41 elements per H: warned) */
    d->lms.spring[0] = (aems_spring_params){.lc_m = 0.35, .p = 0.01, .q = 0.015, .s = 3.0};
    d->lms.spring[1] = (aems_spring_params){.lc_m = 0.75, .p = 0.02, .q = 0.025, .s = 3.0};
    d->columns.material.sy_Pa = 180e6;
    d->columns.material.su_Pa = 300e6;
    d->columns.material.e_Pa = 210e9;
    d->columns.material.nu = 0.3;
    d->columns.material.density_kg_per_m3 = 7850.0;
    d->columns.section = AEMS_SECTION_THIN;
    d->columns.axis = AEMS_AXIS_STRONG;
    d->columns.gauge.mode = AEMS_GAUGE_STEP;
    d->columns.gauge.step_m = 0.05e-3;
    aems_design_fixed_axes(d);
    add_member(d, "k1p", 1, 1.5e-3);
    add_member(d, "k1ppp", 1, 1.2e-3);
    add_member(d, "k2p", 2, 1.0e-3);
    add_member(d, "k2pp", 2, 1.0e-3);
}

/* Cross-field rules of a whole design, reported through `report` (one call per problem, with
 * the file line of the member where known). Returns the number of problems. */
/* 1 if every input of the LMS case is a number (NaN: unusable, reported already). */
static int lms_complete(const aems_lms_case *c)
{
    double v[] = {c->m1_kg, c->rho, c->v0_m_per_s, c->r, c->gamma, c->e_restitution,
                  c->v_lock_m_per_s, c->t_end_s};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (isnan(v[i]))
            return 0;
    for (int k = 0; k < 2; k++)
        if (isnan(c->spring[k].lc_m) || isnan(c->spring[k].p) || isnan(c->spring[k].q) ||
            isnan(c->spring[k].s))
            return 0;
    return 1;
}

int aems_design_check_all(const aems_design *d, int members_incomplete,
                          void (*report)(void *ctx, int line, const char *msg), void *ctx)
{
    int n = 0;
    char msg[512];
    aems_error e;
    if (lms_complete(&d->lms) && aems_lms_case_check(&d->lms, &e) != AEMS_OK) {
        report(ctx, 0, e.message);
        n++;
    }
    const aems_design_columns *c = &d->columns;
    for (int region = 1; region <= 2; region++) {
        double sum = 0.0;
        int count = 0, line = 0;
        for (size_t i = 0; i < c->n_members; i++) {
            const aems_design_member *m = &c->members[i];
            if (m->region != region)
                continue;
            count++;
            sum += m->share;
            if (!line)
                line = m->line;
        }
        if (members_incomplete || isnan(sum)) {
            /* a member or a share is unusable (reported): no count or sum to check */
        } else if (count == 0) {
            snprintf(msg, sizeof msg, "region %d (%s) has no member: give at least one "
                     "<member region=\"%d\">", region, region == 1 ? "interior, k1" :
                     "foremost, k2", region);
            report(ctx, 0, msg);
            n++;
        } else if (!(fabs(sum - 1.0) <= 1e-6)) {
            snprintf(msg, sizeof msg, "element 'member', element 'share': the shares of "
                     "region %d sum to %.6g, not 1", region, sum);
            report(ctx, line, msg);
            n++;
        }
    }
    int given = 0;
    for (size_t i = 0; i < c->n_members; i++) {
        const aems_design_member *m = &c->members[i];
        given += m->t_m > 0.0 || isnan(m->t_m); /* NaN: given, but unusable */
        /* each repeat once, against the first; not in a partial list (the schema refused
         * some members: their report says what to fix first) */
        for (size_t k = 0; k < i && !members_incomplete; k++)
            if (strcmp(c->members[k].name, m->name) == 0) {
                snprintf(msg, sizeof msg, "element 'member', attribute 'name': member '%s' "
                         "is defined twice (first on line %d)", m->name, c->members[k].line);
                report(ctx, m->line, msg);
                n++;
                break;
            }
        double lc = d->lms.spring[m->region - 1].lc_m;
        if (m->l_m > lc * (1.0 + 1e-9)) {
            snprintf(msg, sizeof msg, "element 'member', element 'l': member '%s' is %.6g m "
                     "long, longer than the crushable length Lc%d = %.6g m of its region",
                     m->name, m->l_m, m->region, lc);
            report(ctx, m->line, msg);
            n++;
        }
        if (m->t_m > 0.0 && m->t_m >= 0.5 * fmin(m->b_m, m->h_m)) {
            snprintf(msg, sizeof msg, "element 'member', element 't': member '%s': t = %.6g m "
                     "must be below min(b, h)/2 = %.6g m", m->name, m->t_m,
                     0.5 * fmin(m->b_m, m->h_m));
            report(ctx, m->line, msg);
            n++;
        }
    }
    if (given != 0 && (size_t)given != c->n_members) {
        snprintf(msg, sizeof msg, "element 'member', element 't': %d of %zu members give a "
                 "thickness: give it for every member (evaluate a design) or for none (size "
                 "it)", given, c->n_members);
        report(ctx, 0, msg);
        n++;
    }
    if (d->output.history_dt_s > d->lms.t_end_s) {
        snprintf(msg, sizeof msg, "element 'history-interval': %.6g s is longer than t-end = "
                 "%.6g s", d->output.history_dt_s, d->lms.t_end_s);
        report(ctx, 0, msg);
        n++;
    }
    return n;
}

typedef struct first_error {
    aems_error *err;
    int n;
} first_error;

static void keep_first(void *ctx, int line, const char *msg)
{
    first_error *f = ctx;
    (void)line;
    if (f->n++ == 0)
        aems_error_set(f->err, AEMS_EINVAL, "%s", msg);
}

int aems_design_check(const aems_design *d, aems_error *err)
{
    first_error f = {err, 0};
    aems_design_check_all(d, 0, keep_first, &f);
    return f.n ? AEMS_EINVAL : AEMS_OK;
}
