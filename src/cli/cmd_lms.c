/* cli_lms.c — `aems lms`: simulate one LMS crash case (issue #2 item 4). Parses the case
 * options (defaults: the paper's validation case, Table 4 with e = 0.5, t_end 0.2 s), runs
 * aems_lms_simulate and prints a readable summary, or one JSON object (--json), and writes
 * the time history as CSV (--csv FILE, atomically). Keys and units: docs/lms-model.md. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aems/io.h"
#include "aems/lms.h"
#include "aems/crush.h"
#include "aems/crush_report.h"
#include "aems/design.h"
#include "aems/filter.h"
#include "aems/lms_json.h"
#include "aems/pipeline.h"
#include "cli.h"

enum {
    OPT_R = 1, OPT_GAMMA, OPT_V0, OPT_RHO, OPT_M1, OPT_LC1, OPT_LC2, OPT_E, OPT_T_END,
    OPT_RTOL, OPT_METHOD, OPT_DT, OPT_TUNING, OPT_JSON, OPT_CSV, OPT_MAX_MEMORY, OPT_MAX_TIME
};

static const cli_option options[] = {
    {"r", OPT_R, 0, "R", "absorbable-energy ratio E2/E1 (eq. 8)"},
    {"gamma", OPT_GAMMA, 0, "G", "adjustment factor, E = 1/2 G m V0^2 (eq. 5)"},
    {"v0", OPT_V0, 0, "V", "impact speed (m/s)"},
    {"rho", OPT_RHO, 0, "RHO", "engine-to-payload mass ratio m2/m1"},
    {"m1", OPT_M1, 0, "M", "payload mass (kg)"},
    {"lc1", OPT_LC1, 0, "L", "crushable length of the interior structure k1 (m)"},
    {"lc2", OPT_LC2, 0, "L", "crushable length of the foremost structure k2 (m)"},
    {"e", OPT_E, 0, "E", "restitution at full crush, 0..1"},
    {"t-end", OPT_T_END, 0, "T", "simulated time (s)"},
    {"rtol", OPT_RTOL, 0, "TOL", "CVODE relative tolerance (default 1e-10)"},
    {"method", OPT_METHOD, 0, "M",
     "adams (CVODE Adams, default), bdf (CVODE BDF) or taylor (aems's\n"
     "exact-flow Taylor series, no CVODE; rtol sets its truncation)"},
    {"dt", OPT_DT, 0, "DT", "CSV output interval (s, default 1e-4; events are always rows)"},
    {"tuning", OPT_TUNING, 0, "T",
     "paper (F̄s = F̄p/s, default) or crush: each spring the envelope of\n"
     "the design's tubes (built-in: Table 5 geometry), docs/crush-model.md"},
    {"json", OPT_JSON, 0, NULL, "print one JSON object instead of the summary"},
    {"csv", OPT_CSV, 0, "FILE", "write the time history (t, x, v, a, F, energies, modes) as CSV"},
    CLI_BUDGET_OPTIONS(OPT_MAX_MEMORY, OPT_MAX_TIME),
    {0},
};

static const cli_command command = {
    "lms", "[DESIGN] [OPTIONS]",
    "Simulate one LMS crash case (2DOF model, CVODE). Defaults: the paper's validation\n"
    "case (Table 4: V0 10 m/s, m1 820 kg, rho 0.25, Lc 0.35/0.75 m, gamma 1.2, r 1.6)\n"
    "with e = 0.5 and t_end = 0.2 s (the built-in design); DESIGN: a design file's case\n"
    "(the options below override it).\n",
    options,
    "exit status: 0 ok, 2 unusable input (bad option value, bad case, unwritable CSV),\n"
    "             3 solver failure\n",
};

static cJSON *result_json(const aems_lms_case *c, const aems_lms_options *opt,
                          const aems_lms_result *r)
{
    cJSON *root = cJSON_CreateObject();
    if (!root || !cJSON_AddItemToObject(root, "case", aems_lms_case_json(c)) ||
        !cJSON_AddItemToObject(root, "tuning", aems_lms_tuning_json(&r->tuning)) ||
        !cJSON_AddItemToObject(root, "metrics", aems_lms_metrics_json(&r->metrics)) ||
        !cJSON_AddItemToObject(root, "solver", aems_lms_solver_json(&r->stats, opt)) ||
        !cJSON_AddItemToObject(root, "events", aems_lms_events_json(r->events, r->n_events))) {
        cJSON_Delete(root);
        return NULL;
    }
    return root;
}

/* a time in ms, or "never" */
static const char *ms(double t_s, char *buf, size_t n)
{
    if (isnan(t_s))
        snprintf(buf, n, "never");
    else
        snprintf(buf, n, "%.6f ms", t_s * 1e3);
    return buf;
}

static void print_summary(const aems_lms_case *c, const aems_lms_result *r)
{
    const aems_lms_tuning *t = &r->tuning;
    const aems_lms_metrics *m = &r->metrics;
    char b1[48], b2[48];
    printf("LMS case: V0 %g m/s, m1 %g kg, m2 %g kg (rho %g), gamma %g, r %g, e %g, "
           "Lc1 %g m, Lc2 %g m, t_end %g s\n",
           c->v0_m_per_s, c->m1_kg, t->m2_kg, c->rho, c->gamma, c->r, c->e_restitution,
           c->spring[0].lc_m, c->spring[1].lc_m, c->t_end_s);
    printf("tuning (eqs. 5-10): E %.1f J = E1 %.1f J + E2 %.1f J\n", t->e_total_J,
           t->spring[0].e_J, t->spring[1].e_J);
    for (int j = 0; j < 2; j++) {
        const aems_spring_tuning *s = &t->spring[j];
        printf("  k%d: Fs %.3f kN, Fp %.3f kN, k %.3f MN/m, deltap %.4f m, deltas %.4f m, Lc %g m\n",
               j + 1, s->fs_N / 1e3, s->fp_N / 1e3, s->kp_N_per_m / 1e6, s->dp_m, s->ds_m,
               s->lc_m);
    }
    printf("  Fp2/Fp1 = %.6f\n", t->fp2_over_fp1);
    printf("crash mode: %s\n", m->crash_mode == 2 ? "CM2 (k1 yields before k2 is fully crushed)"
                                                  : "CM1 (k2 collapses first and fully)");
    printf("metrics over [0, %g s]:\n", c->t_end_s);
    printf("  x1_max %.7f m, delta1_max %.7f m, delta2_max %.7f m\n", m->x1_max_m, m->d_max_m[0],
           m->d_max_m[1]);
    printf("  peak payload deceleration %.5f g at %.6f ms\n", m->peak_decel_g,
           m->t_peak_decel_s * 1e3);
    if (isfinite(m->olc_g))
        printf("  occupant load criterion (OLC, TB 027, CFC 180 pulse) %.4f g\n", m->olc_g);
    else
        printf("  occupant load criterion (OLC): not reached (the occupant travels less than "
               "300 mm within t_end)\n");
    printf("  t_yield,1 %s, t_yield,2 %s\n", ms(m->t_yield_s[0], b1, sizeof b1),
           ms(m->t_yield_s[1], b2, sizeof b2));
    printf("  t_full,1 %s, t_full,2 %s\n", ms(m->t_full_s[0], b1, sizeof b1),
           ms(m->t_full_s[1], b2, sizeof b2));
    printf("  t(v1 = 0) %s\n", ms(m->t_v1_zero_s, b1, sizeof b1));
    printf("  absorbed k1 %.3f J, k2 %.3f J; impact losses %.3f J (%d impacts); KE at t_end %.3f J\n",
           m->absorbed_J[0], m->absorbed_J[1], m->impact_loss_J, m->n_impacts, m->ke_end_J);
    if (!isnan(m->engine_rebound_m))
        printf("  engine rebound %.4f m\n", m->engine_rebound_m);
    printf("  energy balance %.2e (relative to 1/2 m V0^2 = %.1f J)\n", m->energy_balance_rel,
           m->ke0_J);
    printf("solver: %ld steps, %ld RHS evaluations, %ld root evaluations, %ld events\n",
           r->stats.steps, r->stats.rhs_evals, r->stats.root_evals, r->stats.events);
    printf("events:\n");
    for (size_t i = 0; i < r->n_events; i++) {
        const aems_lms_event *e = &r->events[i];
        printf("  %10.6f ms  k%d %-4s -> %-4s", e->t_s * 1e3, e->spring,
               aems_spring_mode_name(e->from_mode), aems_spring_mode_name(e->to_mode));
        if (e->impact_loss_J > 0.0)
            printf("  impact, %.3f J lost", e->impact_loss_J);
        printf("\n");
    }
}

int aems_cli_lms(int argc, char **argv)
{
    aems_lms_case c;
    aems_lms_options opt;
    int json = 0, tuning = AEMS_TUNING_PAPER;
    const char *csv = NULL, *design_file = NULL;
    static aems_crush_tuned tuned;
    cli_args a;
    static aems_design d;
    int early = cli_begin_design(&command, argc, argv, &a, &d, &design_file);
    if (early >= 0)
        return early;
    /* the design's (or the built-in) case and options first, the options on top */
    aems_lms_options_default(&opt);
    aems_budget budget;
    aems_budget_default(&budget);
    c = d.lms;
    tuning = d.spring_tuning;
    opt.rtol = d.lms_options.rtol;
    opt.output_dt_s = d.output.history_dt_s;
    for (int i = 0; i < a.n_opts; i++) {
        const char *name = a.opt[i].name, *v = a.opt[i].value;
        double *dst = NULL;
        switch (a.opt[i].key) {
        case OPT_JSON: json = 1; continue;
        case OPT_CSV: csv = v; continue;
        case OPT_MAX_MEMORY:
        case OPT_MAX_TIME:
            if (cli_parse_budget(name, v, a.opt[i].key == OPT_MAX_TIME, &budget) != 0)
                return AEMS_EXIT_INPUT;
            continue;
        case OPT_TUNING:
            if (cli_parse_tuning(name, v, &tuning) != 0)
                return AEMS_EXIT_INPUT;
            continue;
        case OPT_METHOD:
            if (cli_parse_method(name, v, &opt.method) != 0)
                return AEMS_EXIT_INPUT;
            continue;
        case OPT_R: dst = &c.r; break;
        case OPT_GAMMA: dst = &c.gamma; break;
        case OPT_V0: dst = &c.v0_m_per_s; break;
        case OPT_RHO: dst = &c.rho; break;
        case OPT_M1: dst = &c.m1_kg; break;
        case OPT_LC1: dst = &c.spring[0].lc_m; break;
        case OPT_LC2: dst = &c.spring[1].lc_m; break;
        case OPT_E: dst = &c.e_restitution; break;
        case OPT_T_END: dst = &c.t_end_s; break;
        case OPT_RTOL: dst = &opt.rtol; break;
        case OPT_DT: dst = &opt.output_dt_s; break;
        default: continue;
        }
        if (cli_parse_double(name, v, dst) != 0)
            return AEMS_EXIT_INPUT;
    }
    aems_error err;
    if (tuning == AEMS_TUNING_CRUSH) {
        static aems_column_input ci;
        aems_pipeline_column_input(&d, NULL, &ci);
        if (cli_crush_tune("aems lms", &d, &c, &ci, &tuned) != 0)
            return AEMS_EXIT_INPUT;
        c = tuned.lms;
    }
    opt.record_history = csv != NULL;
    if (csv)
        opt.a1_dt_s = AEMS_DECEL_DT_S; /* as aems_pipeline_lms_csv runs it (the estimate) */
    /* estimated memory and time refused past the budget before the run (the CSV streams) */
    aems_budget_estimate need;
    aems_pipeline_estimate_lms(&c, &opt, tuning == AEMS_TUNING_CRUSH, csv != NULL, &need);
    if (cli_check_budget("lms", "the case", &need, &budget) != 0)
        return AEMS_EXIT_INPUT;
    /* the rows go to a spool file as the run makes them (the history is never held), and
     * after the run, with the CFC 60 column, into a temporary file renamed over FILE only
     * when the run and the writes succeeded (aems_pipeline_lms_csv) */
    aems_atomic_file *af = NULL;
    FILE *csv_fp = NULL;
    if (csv && aems_atomic_open(csv, &af, &csv_fp, &err) != AEMS_OK) {
        fprintf(stderr, "aems lms: %s\n", err.message);
        return AEMS_EXIT_INPUT;
    }
    aems_lms_result r;
    aems_lms_result_init(&r);
    int rc = csv ? aems_pipeline_lms_csv(&c, &opt, &r, csv_fp, &err)
                 : aems_pipeline_lms(&c, &opt, &r, &err);
    if (rc != AEMS_OK) {
        if (af)
            aems_atomic_abort(af);
        fprintf(stderr, "aems lms: %s%s%s\n", rc == AEMS_EIO && csv ? csv : "",
                rc == AEMS_EIO && csv ? ": cannot write: " : "", err.message);
        aems_lms_result_free(&r);
        return rc == AEMS_ENOMEM ? AEMS_EXIT_INTERNAL : AEMS_EXIT_INPUT;
    }
    int exit_code = AEMS_EXIT_OK;
    if (af && aems_atomic_commit(af, &err) != AEMS_OK) {
        fprintf(stderr, "aems lms: %s\n", err.message);
        exit_code = AEMS_EXIT_INPUT;
    }
    if (exit_code == AEMS_EXIT_OK) {
        if (json) {
            cJSON *root = result_json(&c, &opt, &r);
            if (root && (!cJSON_AddStringToObject(root, "spring_tuning",
                                                  tuning ? "crush" : "paper") ||
                         (tuning && !cJSON_AddItemToObject(root, "crush_tuning",
                                                           aems_crush_tuned_to_json(&tuned))))) {
                cJSON_Delete(root);
                root = NULL;
            }
            if (cli_print_json(root) != 0) {
                fprintf(stderr, "aems lms: cannot print the JSON result\n");
                exit_code = AEMS_EXIT_INTERNAL;
            }
        } else {
            if (tuning)
                aems_crush_print_tuned(stdout, &tuned);
            print_summary(&c, &r);
        }
    }
    aems_lms_result_free(&r);
    return exit_code;
}
