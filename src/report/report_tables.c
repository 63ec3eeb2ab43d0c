/* report_tables.c — the report's tables (stages, inputs, sweep choice, tuning, metrics,
 * members, matching, FE mass balance) as text cells with units in the headers. Fixed
 * number formats, so the same run gives the same report. */
#include "report_internal.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static void head(rpt_table *t, const char *id, const char *title, size_t n, ...)
{
    snprintf(t->id, sizeof t->id, "%s", id);
    snprintf(t->title, sizeof t->title, "%s", title);
    t->n_cols = n;
    va_list ap;
    va_start(ap, n);
    for (size_t i = 0; i < n; i++)
        snprintf(t->head[i], RPT_CELL, "%s", va_arg(ap, const char *));
    va_end(ap);
}

/* Append a row of n_cols strings. */
static void row(rpt_table *t, int cls, ...)
{
    if (t->n_rows >= RPT_MAX_ROWS)
        return;
    va_list ap;
    va_start(ap, cls);
    for (size_t i = 0; i < t->n_cols; i++)
        snprintf(t->cell[t->n_rows][i], RPT_CELL, "%s", va_arg(ap, const char *));
    va_end(ap);
    t->row_class[t->n_rows++] = cls;
}

/* A number in a fixed format; "—" when it never happens (NAN). */
static const char *fmt(char *buf, const char *f, double v)
{
    if (!isfinite(v))
        snprintf(buf, 32, "—");
    else
        snprintf(buf, 32, f, v);
    return buf;
}

static void qty(rpt_table *t, const char *name, const char *f, double v, const char *unit)
{
    char b[32];
    row(t, 0, name, fmt(b, f, v), unit);
}

static void stages(const aems_pipeline_result *r, rpt_table *t)
{
    head(t, "table-stages", "Pipeline stages", 3, "stage", "state", "note");
    for (int s = 0; s < AEMS_STAGE_COUNT; s++) {
        int st = r->stage[s].state;
        int cls = st == AEMS_STAGE_DONE ? 1 : (st == AEMS_STAGE_SKIPPED ? 0 : 2);
        const char *state = aems_stage_state_name(st);
        /* a matching that ran but failed its tolerance is a failed verdict, not a green row */
        if (s == AEMS_STAGE_MATCHING && st == AEMS_STAGE_DONE && !r->columns.matching.pass) {
            cls = 2;
            state = "done: FAIL";
        }
        char note[RPT_CELL];
        snprintf(note, sizeof note, "%.*s", RPT_CELL - 1, r->stage[s].note);
        row(t, cls, aems_stage_name(s), state, note);
    }
}

/* The sheet-gauge rule as one row: none, a step, or the list, with the rounding. */
static void gauge_row(rpt_table *t, const aems_design_gauge *g)
{
    char b[RPT_CELL];
    const char *round = aems_gauge_round_name(g->rounding);
    if (g->mode == AEMS_GAUGE_STEP) {
        snprintf(b, sizeof b, "step %.6g, rounding %s", g->step_m * 1e3, round);
    } else if (g->mode == AEMS_GAUGE_LIST) {
        size_t len = (size_t)snprintf(b, sizeof b, "list");
        for (size_t i = 0; i < g->n_list && len + 16 < sizeof b; i++)
            len += (size_t)snprintf(b + len, sizeof b - len, "%s %.6g", i ? "," : "",
                                    g->list_m[i] * 1e3);
        snprintf(b + len, sizeof b - len, "; rounding %s", round);
    } else {
        snprintf(b, sizeof b, "none (exact thickness)");
    }
    row(t, 0, "sheet gauge", b, "mm");
}

static void inputs(const aems_pipeline_result *r, rpt_table *t)
{
    const aems_design *d = &r->design;
    head(t, "table-inputs", "Inputs (as run)", 3, "quantity", "value", "unit");
    qty(t, "payload mass m1", "%.6g", d->lms.m1_kg, "kg");
    qty(t, "engine-to-payload mass ratio ρ", "%.6g", d->lms.rho, "—");
    qty(t, "impact speed V0", "%.6g", d->lms.v0_m_per_s, "m/s");
    qty(t, "impact speed V0", "%.6g", d->lms.v0_m_per_s * 3.6, "km/h");
    for (int j = 0; j < 2; j++) {
        char n[64];
        snprintf(n, sizeof n, "crushable length Lc%d", j + 1);
        qty(t, n, "%.6g", d->lms.spring[j].lc_m, "m");
        snprintf(n, sizeof n, "p%d = δp%d/Lc%d", j + 1, j + 1, j + 1);
        qty(t, n, "%.6g", d->lms.spring[j].p, "—");
        snprintf(n, sizeof n, "q%d = δs%d/Lc%d", j + 1, j + 1, j + 1);
        qty(t, n, "%.6g", d->lms.spring[j].q, "—");
        snprintf(n, sizeof n, "s%d = Fp%d/Fs%d", j + 1, j + 1, j + 1);
        qty(t, n, "%.6g", d->lms.spring[j].s, "—");
    }
    qty(t, "absorbable-energy ratio r", "%.6g", d->lms.r, "—");
    qty(t, "adjustment factor γ", "%.6g", d->lms.gamma, "—");
    qty(t, "restitution e", "%.6g", d->lms.e_restitution, "—");
    qty(t, "lock speed v_lock", "%.6g", d->lms.v_lock_m_per_s, "m/s");
    qty(t, "simulated time t_end", "%.6g", d->lms.t_end_s * 1e3, "ms");
    qty(t, "relative tolerance rtol", "%.3g", d->lms_options.rtol, "—");
    row(t, 0, "integration method", aems_lms_method_name(d->lms_options.method), "—");
    qty(t, "yield strength Sy", "%.6g", d->columns.material.sy_Pa / 1e6, "MPa");
    qty(t, "ultimate strength Su", "%.6g", d->columns.material.su_Pa / 1e6, "MPa");
    qty(t, "elastic modulus E", "%.6g", d->columns.material.e_Pa / 1e9, "GPa");
    qty(t, "Poisson ratio ν", "%.6g", d->columns.material.nu, "—");
    qty(t, "density", "%.6g", d->columns.material.density_kg_per_m3, "kg/m³");
    row(t, 0, "section model", aems_section_model_name(d->columns.section), "—");
    row(t, 0, "bending axis", aems_axis_name(d->columns.axis), "—");
    qty(t, "end-condition factor C", "%.6g", d->columns.end_condition_c, "—");
    qty(t, "strain-hardening factor η", "%.6g", d->columns.eta, "—");
    qty(t, "matching tolerance", "%.6g", 100.0 * d->columns.matching_tolerance, "%");
    gauge_row(t, &d->columns.gauge);
    row(t, 0, "layout", d->export_.layout, "—");
    /* the decks' own values (defaults resolved: the element size from the folds when the
     * design gives none, mild steel's rate constants) once the FE input was built */
    const aems_fe_input *fe = &r->fe_in;
    int have_fe = fe->element_size_m > 0;
    qty(t, "element size", "%.6g", (have_fe ? fe->element_size_m : d->export_.element_size_m) * 1e3,
        "mm");
    qty(t, "wall gap", "%.6g", d->export_.wall_gap_m * 1e3, "mm");
    row(t, 0, "deck units", aems_units_name(d->export_.units), "—");
    row(t, 0, "rigid-body motion (decks)", d->export_.motion ? "free" : "axial", "—");
    row(t, 0, "crush trigger (decks)", d->export_.trigger ? "dents" : "none", "—");
    if (have_fe) {
        char b[64];
        snprintf(b, sizeof b, "%zu points, %.6g to %.6g", fe->material.n_curve,
                 fe->material.n_curve ? fe->material.curve_sig_Pa[0] / 1e6 : NAN,
                 fe->material.n_curve ? fe->material.curve_sig_Pa[fe->material.n_curve - 1] / 1e6
                                      : NAN);
        row(t, 0, "flow curve (decks)", b, "MPa");
        qty(t, "Cowper–Symonds D (decks)", "%.6g", fe->material.rate_d_per_s, "1/s");
        qty(t, "Cowper–Symonds q (decks)", "%.6g", fe->material.rate_q, "—");
    }
}

static void sweep(const aems_pipeline_result *r, rpt_table *t)
{
    const aems_design *d = &r->design;
    if (!d->swept)
        return;
    head(t, "table-sweep", "Sweep of r and γ (paper §3.1)", 3, "quantity", "value", "unit");
    char b[64];
    snprintf(b, sizeof b, "%zu × %zu × %zu × %zu", d->sweep.r.n, d->sweep.gamma.n,
             d->sweep.rho.n, d->sweep.v0_m_per_s.n);
    row(t, 0, "grid r × γ × ρ × V0", b, "points");
    if (r->stage[AEMS_STAGE_SWEEP].state != AEMS_STAGE_DONE) {
        row(t, 2, "sweep", "missing", "—");
        return;
    }
    const aems_sweep_result *s = &r->sweep;
    snprintf(b, sizeof b, "%zu of %zu", s->n_feasible, s->n_points);
    row(t, 0, "feasible points", b, "—");
    if (s->chosen >= 0) {
        const aems_sweep_point *p = &s->points[s->chosen];
        qty(t, "chosen r", "%.6g", p->r, "—");
        qty(t, "chosen γ", "%.6g", p->gamma, "—");
        qty(t, "chosen peak deceleration (raw)", "%.4f", p->metrics.peak_decel_g, "g");
        qty(t, "chosen peak deceleration (CFC 60)", "%.4f", p->cfc_peak_g, "g");
    } else {
        row(t, 2, "chosen point", "none feasible", "—");
    }
    if (s->runner_up >= 0) {
        const aems_sweep_point *p = &s->points[s->runner_up];
        snprintf(b, sizeof b, "r %.6g, γ %.6g (%.4f g)", p->r, p->gamma, p->metrics.peak_decel_g);
        row(t, 0, "runner-up", b, "—");
    }
    char reason[RPT_CELL];
    snprintf(reason, sizeof reason, "%.*s", RPT_CELL - 1, s->reason);
    row(t, 0, "reason", reason, "—");
    /* every rule with its threshold and how many points fail it (each rule on its own) */
    for (int k = 1; k <= AEMS_SWEEP_N_RULES; k++) {
        char d[160], n[48];
        aems_sweep_rule_describe(&r->sweep_rules, k, d, sizeof d);
        snprintf(n, sizeof n, "fails %zu of %zu", s->rule_fail_count[k - 1], s->n_points);
        row(t, 0, d, n, "points");
    }
    /* the crash-mode change of each (γ, ρ, V0) row, as many as the table holds */
    for (size_t i = 0; i < s->n_mode_change; i++) {
        const aems_sweep_mode_change *m = &s->mode_change[i];
        char lab[96], v[48];
        if (t->n_rows + 1 >= RPT_MAX_ROWS) {
            snprintf(v, sizeof v, "%zu more rows", s->n_mode_change - i);
            row(t, 0, "mode change (see sweep.csv)", v, "—");
            break;
        }
        snprintf(lab, sizeof lab, "mode change, γ %.6g, ρ %.6g, V0 %.6g m/s", m->gamma, m->rho,
                 m->v0_m_per_s);
        if (isfinite(m->r_first_cm2))
            snprintf(v, sizeof v, "first CM2 at r = %.6g", m->r_first_cm2);
        else
            snprintf(v, sizeof v, "no CM2 on the grid");
        row(t, 0, lab, v, "—");
    }
}

static void tuning(const aems_pipeline_result *r, rpt_table *t)
{
    if (r->stage[AEMS_STAGE_TUNE].state != AEMS_STAGE_DONE)
        return;
    const aems_lms_tuning *u = &r->tuning;
    head(t, "table-tuning", "LMS spring tuning (eqs. 5–10)", 4, "quantity", "k1 (interior)",
         "k2 (foremost)", "unit");
    char a[32], b[32];
    row(t, 0, "absorbable energy E_j", fmt(a, "%.4f", u->spring[0].e_J / 1e3),
        fmt(b, "%.4f", u->spring[1].e_J / 1e3), "kJ");
    row(t, 0, "mean force Fs_j (eq. 9)", fmt(a, "%.3f", u->spring[0].fs_N / 1e3),
        fmt(b, "%.3f", u->spring[1].fs_N / 1e3), "kN");
    row(t, 0, "peak force Fp_j = s_j Fs_j", fmt(a, "%.3f", u->spring[0].fp_N / 1e3),
        fmt(b, "%.3f", u->spring[1].fp_N / 1e3), "kN");
    row(t, 0, "stiffness k_j (eq. 10)", fmt(a, "%.3f", u->spring[0].kp_N_per_m / 1e6),
        fmt(b, "%.3f", u->spring[1].kp_N_per_m / 1e6), "MN/m");
    row(t, 0, "end of elastic zone δp_j", fmt(a, "%.3f", u->spring[0].dp_m * 1e3),
        fmt(b, "%.3f", u->spring[1].dp_m * 1e3), "mm");
    row(t, 0, "end of softening zone δs_j", fmt(a, "%.3f", u->spring[0].ds_m * 1e3),
        fmt(b, "%.3f", u->spring[1].ds_m * 1e3), "mm");
    row(t, 0, "Fp2/Fp1 (eq. 24, LMS side)", fmt(a, "%.6f", u->fp2_over_fp1), "", "—");
    row(t, 0, "E = ½ γ m V0² (eq. 5)", fmt(a, "%.4f", u->e_total_J / 1e3), "", "kJ");
}

static void metrics(const aems_pipeline_result *r, rpt_table *t)
{
    head(t, "table-metrics", "LMS crash metrics", 3, "quantity", "value", "unit");
    if (r->stage[AEMS_STAGE_SIMULATE].state != AEMS_STAGE_DONE) {
        row(t, 2, "LMS simulation", "missing", "—");
        return;
    }
    const aems_lms_metrics *m = &r->lms.metrics;
    row(t, m->crash_mode == 1 ? 1 : 2, "crash mode", m->crash_mode == 2 ? "CM2" : "CM1", "—");
    qty(t, "peak payload deceleration (raw)", "%.4f", m->peak_decel_g, "g");
    char lab[64];
    snprintf(lab, sizeof lab, "peak payload deceleration (CFC %g)",
             r->design.sweep.criteria.cfc_hz);
    qty(t, lab, "%.4f", r->decel_cfc_peak_g, "g");
    snprintf(lab, sizeof lab, "3 ms clip (CFC %g)", r->design.sweep.criteria.cfc_hz);
    qty(t, lab, "%.4f", r->decel_clip3ms_g, "g");
    snprintf(lab, sizeof lab, "occupant load criterion OLC (TB 027, CFC %g)", r->olc.cfc_hz);
    if (r->olc.found) {
        qty(t, lab, "%.3f", r->olc.olc_g, "g");
        char b[80];
        snprintf(b, sizeof b, "%.2f / %.2f", r->olc.t1_s * 1e3, r->olc.t2_s * 1e3);
        row(t, 0, "OLC free flight ends t1 / restraint ends t2", b, "ms");
    } else {
        row(t, 0, lab, "not reached (< 300 mm occupant travel within t_end)", "—");
    }
    qty(t, "time of the peak", "%.4f", m->t_peak_decel_s * 1e3, "ms");
    qty(t, "largest payload displacement x1", "%.5f", m->x1_max_m, "m");
    qty(t, "largest crush of k1 δ1", "%.5f", m->d_max_m[0], "m");
    qty(t, "largest crush of k2 δ2", "%.5f", m->d_max_m[1], "m");
    qty(t, "k1 yields at", "%.4f", m->t_yield_s[0] * 1e3, "ms");
    qty(t, "k2 fully crushed at", "%.4f", m->t_full_s[1] * 1e3, "ms");
    qty(t, "k1 fully crushed at", "%.4f", m->t_full_s[0] * 1e3, "ms");
    qty(t, "payload at rest (v1 = 0) at", "%.4f", m->t_v1_zero_s * 1e3, "ms");
    qty(t, "energy absorbed by k1", "%.2f", m->absorbed_J[0], "J");
    qty(t, "energy absorbed by k2", "%.2f", m->absorbed_J[1], "J");
    qty(t, "kinetic energy at t_end", "%.2f", m->ke_end_J, "J");
    qty(t, "lost in rigid-stop impacts", "%.2f", m->impact_loss_J, "J");
    qty(t, "engine rebound", "%.5f", m->engine_rebound_m, "m");
    qty(t, "energy balance error", "%.3g", m->energy_balance_rel, "relative");
}

static void members(const aems_pipeline_result *r, rpt_table *t)
{
    head(t, "table-members", "Members (eqs. 16–23)", 15, "member", "region", "n", "b (mm)",
         "h (mm)", "l (mm)", "t (mm)", "t gauge (mm)", "A* (mm²)", "l/ε", "l/ε1",
         "intermediate", "P̄cr (kN)", "share of F̄p", "mass (kg)");
    if (r->stage[AEMS_STAGE_COLUMNS].state != AEMS_STAGE_DONE)
        return;
    for (size_t i = 0; i < r->columns.n_members; i++) {
        const aems_member_result *m = &r->columns.members[i];
        char c[15][32];
        snprintf(c[1], 32, "%d", m->region);
        snprintf(c[2], 32, "%ld", m->count);
        row(t, m->intermediate ? 0 : 2, m->name, c[1], c[2], fmt(c[3], "%.2f", m->b_m * 1e3),
            fmt(c[4], "%.2f", m->h_m * 1e3), fmt(c[5], "%.1f", m->l_m * 1e3),
            fmt(c[6], "%.4f", m->t_m * 1e3), fmt(c[7], "%.2f", m->t_snapped_m * 1e3),
            fmt(c[8], "%.2f", m->area_snapped_m2 * 1e6), fmt(c[9], "%.3f", m->slenderness_snapped),
            fmt(c[10], "%.3f", m->slenderness_limit), m->intermediate ? "yes" : "NO",
            fmt(c[12], "%.3f", m->pcr_snapped_N / 1e3), fmt(c[13], "%.4f", m->fp_share_snapped),
            fmt(c[14], "%.3f", m->mass_kg));
    }
}

static void matching(const aems_pipeline_result *r, rpt_table *t)
{
    head(t, "table-matching", "Critical-load matching (eq. 24)", 3, "quantity", "value", "unit");
    if (r->stage[AEMS_STAGE_COLUMNS].state != AEMS_STAGE_DONE) {
        char note[RPT_CELL];
        snprintf(note, sizeof note, "%.*s", RPT_CELL - 1, r->stage[AEMS_STAGE_COLUMNS].note);
        row(t, 2, "column design", aems_stage_state_name(r->stage[AEMS_STAGE_COLUMNS].state), note);
        return;
    }
    const aems_matching_result *m = &r->columns.matching;
    qty(t, "P̄cr2/P̄cr1 (gauges)", "%.5f", m->snapped.pcr2_over_pcr1, "—");
    qty(t, "P̄cr2/P̄cr1 (exact t)", "%.5f", m->exact.pcr2_over_pcr1, "—");
    qty(t, "F̄p2/F̄p1 (LMS)", "%.5f", m->fp2_over_fp1, "—");
    qty(t, "deviation", "%+.3f", 100.0 * m->snapped.deviation, "%");
    qty(t, "tolerance", "%.3g", 100.0 * m->tolerance, "%");
    qty(t, "Ā*2/Ā*1", "%.5f", m->snapped.a2_over_a1, "—");
    qty(t, "t̄2/t̄1", "%.5f", m->snapped.t2_over_t1, "—");
    qty(t, "mean P̄cr1", "%.3f", m->snapped.pcr_mean_N[0] / 1e3, "kN");
    qty(t, "mean P̄cr2", "%.3f", m->snapped.pcr_mean_N[1] / 1e3, "kN");
    /* what the members of each region carry against the peak force they were sized for */
    for (int j = 0; j < 2; j++) {
        double sum = 0;
        for (size_t i = 0; i < r->columns.n_members; i++)
            if (r->columns.members[i].region == j + 1)
                sum += (double)r->columns.members[i].count * r->columns.members[i].pcr_snapped_N;
        double fp = r->tuning.spring[j].fp_N;
        char n[64], b[64];
        snprintf(n, sizeof n, "Σ n P̄cr region %d (gauges) / F̄p%d", j + 1, j + 1);
        snprintf(b, sizeof b, "%.3f / %.3f = %.1f", sum / 1e3, fp / 1e3, 100.0 * sum / fp);
        row(t, 0, n, b, "kN / kN = %");
    }
    row(t, m->pass ? 1 : 2, "matching verdict", m->pass ? "PASS" : "FAIL", "—");
    row(t, r->columns.all_intermediate ? 1 : 2, "all members intermediate (eq. 23)",
        r->columns.all_intermediate ? "yes" : "NO", "—");
}

static void crush_members(const aems_pipeline_result *r, rpt_table *t)
{
    if (!r->crush_checked)
        return;
    head(t, "table-crush", "Mean crushing force of the members (Abramowicz & Jones)", 11,
         "member", "region", "t gauge (mm)", "mode", "C/t", "Pm (kN)", "Pm,dyn (kN)",
         "H (mm)", "strain rate (1/s)", "usable stroke (mm)", "P̄cr/Pm,dyn");
    for (size_t i = 0; i < r->crush.n_members; i++) {
        const aems_crush_member_check *m = &r->crush.members[i];
        char c[11][32];
        snprintf(c[1], 32, "%d", m->region);
        snprintf(c[4], 32, "%.1f%s", m->crush.c_over_t, m->crush.extrapolated ? " (beyond tests)" : "");
        row(t, 0, m->name, c[1], fmt(c[2], "%.2f", m->t_m * 1e3),
            aems_crush_mode_name(m->crush.mode), c[4], fmt(c[5], "%.3f", m->crush.pm_static_N / 1e3),
            fmt(c[6], "%.3f", m->crush.pm_dynamic_N / 1e3),
            fmt(c[7], "%.2f", m->crush.fold_half_wavelength_m * 1e3),
            fmt(c[8], "%.2f", m->crush.strain_rate_per_s),
            fmt(c[9], "%.1f", m->crush.usable_stroke_m * 1e3), fmt(c[10], "%.3f", m->pcr_over_pm));
    }
}

static void crush_regions(const aems_pipeline_result *r, rpt_table *t)
{
    if (!r->crush_checked)
        return;
    head(t, "table-crush-regions", "Tubes against their LMS springs", 10, "region",
         "closing speed (m/s)", "Σ n Pm,dyn (kN)", "F̄s (kN)", "deviation (%)", "implied s",
         "usable stroke (mm)", "Lc (mm)", "tubes' energy (kJ)", "E_j (kJ)");
    for (int j = 0; j < 2; j++) {
        const aems_crush_region_check *g = &r->crush.region[j];
        char c[10][32];
        snprintf(c[0], 32, "%d", j + 1);
        row(t, g->force_ok && g->stroke_ok ? 1 : 2, c[0], fmt(c[1], "%.3f", g->closing_speed_m_per_s),
            fmt(c[2], "%.3f", g->sum_pm_dynamic_N / 1e3), fmt(c[3], "%.3f", g->fs_N / 1e3),
            fmt(c[4], "%+.1f", 100.0 * g->fs_deviation), fmt(c[5], "%.3f", g->implied_s),
            fmt(c[6], "%.1f", g->usable_stroke_m * 1e3), fmt(c[7], "%.1f", g->lc_m * 1e3),
            fmt(c[8], "%.3f", g->e_tubes_J / 1e3), fmt(c[9], "%.3f", g->e_J / 1e3));
    }
    for (int k = 0; k < r->crush.n_warnings; k++) {
        char w[RPT_CELL];
        snprintf(w, sizeof w, "%.*s", RPT_CELL - 1, r->crush.warnings[k]);
        row(t, 2, "warning", w, "", "", "", "", "", "", "", "");
    }
}

static void tunings(const aems_pipeline_result *r, rpt_table *t)
{
    const aems_tuning_side *p = &r->tunings[0], *c = &r->tunings[1];
    if (!p->available && !c->available)
        return;
    head(t, "table-tunings", "Paper tuning (s = F̄p/F̄s given) and crush tuning side by side", 3,
         "quantity", r->crush_tuned ? "paper" : "paper (used)",
         r->crush_tuned ? "crush (used)" : "crush");
    char a[32], b[32];
    if (!c->available || !p->available) {
        char note[RPT_CELL];
        snprintf(note, sizeof note, "%.*s", RPT_CELL - 1, !c->available ? c->note : p->note);
        row(t, 2, "not available", !p->available ? note : "—", !c->available ? note : "—");
        return;
    }
    for (int j = 0; j < 2; j++) {
        char n[48];
        snprintf(n, sizeof n, "F̄p,%d (kN)", j + 1);
        row(t, 0, n, fmt(a, "%.3f", p->fp_N[j] / 1e3), fmt(b, "%.3f", c->fp_N[j] / 1e3));
        snprintf(n, sizeof n, "F̄s,%d (kN)", j + 1);
        row(t, 0, n, fmt(a, "%.3f", p->fs_N[j] / 1e3), fmt(b, "%.3f", c->fs_N[j] / 1e3));
        snprintf(n, sizeof n, "Σ n Pm,dyn of region %d's tubes (kN)", j + 1);
        row(t, 0, n, fmt(a, "%.3f", p->fs_tubes_N[j] / 1e3), fmt(b, "%.3f", c->fs_tubes_N[j] / 1e3));
        snprintf(n, sizeof n, "s%d", j + 1);
        row(t, 0, n, fmt(a, "%.4f", p->s[j]), fmt(b, "%.4f", c->s[j]));
    }
    for (size_t i = 0; i < p->n_members && i < r->column_in.n_members; i++) {
        char n[64];
        snprintf(n, sizeof n, "t %.32s exact / gauge (mm)", r->column_in.members[i].name);
        snprintf(a, sizeof a, "%.4f / %.2f", p->t_m[i] * 1e3, p->t_snapped_m[i] * 1e3);
        snprintf(b, sizeof b, "%.4f / %.2f", c->t_m[i] * 1e3, c->t_snapped_m[i] * 1e3);
        row(t, 0, n, a, b);
    }
    row(t, 0, "matching (eq. 24, gauges)", p->matching_pass ? "PASS" : "FAIL",
        c->matching_pass ? "PASS" : "FAIL");
    row(t, 0, "crash mode", p->crash_mode == 2 ? "CM2" : "CM1", c->crash_mode == 2 ? "CM2" : "CM1");
    row(t, 0, "x1 max (m)", fmt(a, "%.4f", p->x1_max_m), fmt(b, "%.4f", c->x1_max_m));
    row(t, 0, "peak payload deceleration (g)", fmt(a, "%.3f", p->peak_decel_g),
        fmt(b, "%.3f", c->peak_decel_g));
    snprintf(b, sizeof b, "%d", c->iterations);
    row(t, 0, "crush-tuning iterations", "—", b);
}

static void mass(const aems_pipeline_result *r, rpt_table *t)
{
    head(t, "table-mass", "FE mass balance (paper Table 3)", 3, "mass", "value", "unit");
    if (r->stage[AEMS_STAGE_MESH].state != AEMS_STAGE_DONE) {
        row(t, 2, "FE mesh", aems_stage_state_name(r->stage[AEMS_STAGE_MESH].state), "—");
        return;
    }
    const aems_fe_mass_balance *m = &r->mass;
    qty(t, "LMS payload m1", "%.3f", m->lms_m1_kg, "kg");
    qty(t, "LMS engine m2", "%.3f", m->lms_m2_kg, "kg");
    qty(t, "shells of region 1", "%.3f", m->shells_region1_kg, "kg");
    qty(t, "shells of region 2", "%.3f", m->shells_region2_kg, "kg");
    qty(t, "bumper", "%.3f", m->bumper_kg, "kg");
    qty(t, "body lumped mass", "%.3f", m->body_lumped_kg, "kg");
    qty(t, "engine lumped mass", "%.3f", m->engine_lumped_kg, "kg");
    qty(t, "structure", "%.3f", m->structure_kg, "kg");
    qty(t, "FE total", "%.3f", m->total_kg, "kg");
    char b[32];
    snprintf(b, sizeof b, "%ld", r->mesh_nodes);
    row(t, 0, "nodes", b, "—");
    snprintf(b, sizeof b, "%ld", r->mesh_elements);
    row(t, 0, "shell elements", b, "—");
}

/* The mass of one instance of the column design's member `name`: its mass in the Members
 * table (eqs. 16–23, the wall as meshed) over its count, so that both tables show one
 * number; NAN when the column design has no such member. */
static double member_instance_mass_kg(const aems_pipeline_result *r, const char *name)
{
    for (size_t i = 0; i < r->columns.n_members; i++) {
        const aems_member_result *m = &r->columns.members[i];
        if (!strcmp(m->name, name) && m->count > 0)
            return m->mass_kg / (double)m->count;
    }
    return NAN;
}

/* The parts of the FE model (the picture's legend): part id, label, member, region, wall,
 * elements and mass, and their sum against the mass balance's structure. */
static void layout(const aems_pipeline_result *r, rpt_table *t)
{
    if (!r->mesh)
        return;
    head(t, "table-layout", "FE parts (PID → member → t → mass; the picture in report.html)", 7,
         "PID", "part", "member", "region", "t (mm)", "shell elements", "mass (kg)");
    size_t np = aems_mesh_part_count(r->mesh), unlisted = 0;
    double sum = 0;
    for (size_t i = 0; i < np; i++) {
        const aems_mesh_part *p = aems_mesh_part_get(r->mesh, i);
        double mass = p->kind == AEMS_PART_BUMPER ? r->mass.bumper_kg
                                                  : member_instance_mass_kg(r, p->name);
        sum += mass;
        if (t->n_rows + 2 >= RPT_MAX_ROWS) { /* room for the sum row; the sum counts all */
            unlisted++;
            continue;
        }
        char c[7][48];
        snprintf(c[0], sizeof c[0], "%d", p->id);
        if (p->region)
            snprintf(c[3], sizeof c[3], "%d", p->region);
        else
            snprintf(c[3], sizeof c[3], "—");
        snprintf(c[5], sizeof c[5], "%ld", p->elem_count);
        row(t, 0, c[0], p->label, p->kind == AEMS_PART_BUMPER ? "bumper (rigid)" : p->name, c[3],
            fmt(c[4], "%.2f", p->thickness_m * 1e3), c[5], fmt(c[6], "%.3f", mass));
    }
    char a[80], b[80];
    if (unlisted)
        snprintf(a, sizeof a, "%zu parts (%zu not listed)", np, unlisted);
    else
        snprintf(a, sizeof a, "%zu parts", np);
    snprintf(b, sizeof b, "%.3f (structure %.3f)", sum, r->mass.structure_kg);
    row(t, 0, "all", a, "", "", "", "", b);
}

static void decks(const aems_pipeline_result *r, rpt_table *t)
{
    if (r->stage[AEMS_STAGE_DECKS].state != AEMS_STAGE_DONE)
        return;
    head(t, "table-decks", "FE decks written", 3, "file", "for", "content");
    unsigned f = r->design.export_.formats;
    if (f & AEMS_FORMAT_LSDYNA)
        row(t, 0, "aems_crash.k", "LS-DYNA, OpenRadioss", "crash deck (keyword format)");
    if (f & AEMS_FORMAT_ABAQUS) {
        row(t, 0, "aems_crash.inp", "Abaqus/Explicit", "crash deck, includes the mesh file");
        row(t, 0, "aems_crash_mesh.inp", "Abaqus, meshio", "nodes, S4R shells, sets");
    }
    if (f & AEMS_FORMAT_VTU)
        row(t, 0, "aems_model.vtu", "ParaView", "shells with part, member, region, thickness");
    if (f & AEMS_FORMAT_CALCULIX) {
        char name[RPT_CELL];
        for (size_t i = 0; i < r->fe_in.n_members; i++) {
            snprintf(name, sizeof name, "ccx_axial_%.60s.inp", r->fe_in.member[i].name);
            row(t, 0, name, "CalculiX ccx", "axial stiffness check (aems verify)");
        }
        row(t, 0, "ccx_mass.inp", "CalculiX ccx", "mass check (aems verify)");
        row(t, 0, "ccx_verify.json", "aems verify", "the design values to compare with");
    }
}

void aems_report_tables(const aems_pipeline_result *r, rpt_table *t)
{
    /* each table's builder, by its index */
    static void (*const build[RPT_COUNT])(const aems_pipeline_result *, rpt_table *) = {
        [RPT_STAGES] = stages,          [RPT_INPUTS] = inputs,   [RPT_SWEEP] = sweep,
        [RPT_TUNING] = tuning,          [RPT_METRICS] = metrics, [RPT_MEMBERS] = members,
        [RPT_MATCHING] = matching,      [RPT_CRUSH] = crush_members,
        [RPT_CRUSH_REGIONS] = crush_regions, [RPT_TUNINGS] = tunings, [RPT_MASS] = mass,
        [RPT_LAYOUT] = layout,          [RPT_DECKS] = decks,
    };
    memset(t, 0, sizeof *t * RPT_COUNT);
    for (int k = 0; k < RPT_COUNT; k++)
        build[k](r, &t[k]);
}
