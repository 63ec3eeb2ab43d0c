/* cli_lms.c — `aems lms`: simulate one LMS crash case (issue #2 item 4). Parses the case
 * options (defaults: the paper's validation case, Table 4 with e = 0.5, t_end 0.2 s), runs
 * aems_lms_simulate and prints a readable summary, or one JSON object (--json), and writes
 * the time history as CSV (--csv FILE, atomically). Keys and units: docs/lms-model.md. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aems/io.h"
#include "aems/lms.h"
#include "aems/design.h"
#include "aems/crush.h"
#include "aems/crush_report.h"
#include "aems/pipeline.h"
#include "cli.h"

static void usage(FILE *out)
{
    fprintf(out,
            "usage: aems lms [--r R] [--gamma G] [--v0 V] [--rho RHO] [--m1 M] [--lc1 L]\n"
            "                [--lc2 L] [--e E] [--t-end T] [--rtol TOL] [--method M]\n"
            "                [--dt DT] [--tuning paper|crush] [--json] [--csv FILE]\n"
            "Simulate one LMS crash case (2DOF model, CVODE). Defaults: the paper's validation\n"
            "case (Table 4: V0 10 m/s, m1 820 kg, rho 0.25, Lc 0.35/0.75 m, gamma 1.2, r 1.6)\n"
            "with e = 0.5 and t_end = 0.2 s.\n"
            "  --r R        absorbable-energy ratio E2/E1 (eq. 8)\n"
            "  --gamma G    adjustment factor, E = 1/2 G m V0^2 (eq. 5)\n"
            "  --v0 V       impact speed (m/s)\n"
            "  --rho RHO    engine-to-payload mass ratio m2/m1\n"
            "  --m1 M       payload mass (kg)\n"
            "  --lc1 L      crushable length of the interior structure k1 (m)\n"
            "  --lc2 L      crushable length of the foremost structure k2 (m)\n"
            "  --e E        restitution at full crush, 0..1\n"
            "  --t-end T    simulated time (s)\n"
            "  --rtol TOL   CVODE relative tolerance (default 1e-10)\n"
            "  --method M   adams (CVODE Adams, default), bdf (CVODE BDF) or taylor (aems's\n"
            "               exact-flow Taylor series, no CVODE; rtol sets its truncation)\n"
            "  --dt DT      CSV output interval (s, default 1e-4; events are always rows)\n"
            "  --tuning T   paper (F̄s = F̄p/s, default) or crush: each spring the envelope of\n"
            "               the design's tubes (built-in: Table 5 geometry), docs/crush-model.md\n"
            "  --json       print one JSON object instead of the summary\n"
            "  --csv FILE   write the time history (t, x, v, a, F, energies, modes) as CSV\n");
}

static cJSON *tuning_json(const aems_lms_tuning *t)
{
    cJSON *o = cJSON_CreateObject();
    const aems_spring_tuning *s1 = &t->spring[0], *s2 = &t->spring[1];
    cJSON_AddNumberToObject(o, "fs1_N", s1->fs_N);
    cJSON_AddNumberToObject(o, "fp1_N", s1->fp_N);
    cJSON_AddNumberToObject(o, "k1_N_per_m", s1->kp_N_per_m);
    cJSON_AddNumberToObject(o, "fs2_N", s2->fs_N);
    cJSON_AddNumberToObject(o, "fp2_N", s2->fp_N);
    cJSON_AddNumberToObject(o, "k2_N_per_m", s2->kp_N_per_m);
    cJSON_AddNumberToObject(o, "fp2_over_fp1", t->fp2_over_fp1);
    cJSON_AddNumberToObject(o, "e1_J", s1->e_J);
    cJSON_AddNumberToObject(o, "e2_J", s2->e_J);
    cJSON_AddNumberToObject(o, "e_total_J", t->e_total_J);
    cJSON_AddNumberToObject(o, "ke0_J", t->ke0_J);
    cJSON_AddNumberToObject(o, "m2_kg", t->m2_kg);
    for (int j = 0; j < 2; j++) {
        char k[32];
        const aems_spring_tuning *s = &t->spring[j];
        snprintf(k, sizeof k, "dp%d_m", j + 1);
        cJSON_AddNumberToObject(o, k, s->dp_m);
        snprintf(k, sizeof k, "ds%d_m", j + 1);
        cJSON_AddNumberToObject(o, k, s->ds_m);
        snprintf(k, sizeof k, "b%d_N_per_m", j + 1);
        cJSON_AddNumberToObject(o, k, s->b_N_per_m);
    }
    return o;
}

static cJSON *metrics_json(const aems_lms_metrics *m)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddNumberToObject(o, "x1_max_m", m->x1_max_m);
    cJSON_AddNumberToObject(o, "d1_max_m", m->d_max_m[0]);
    cJSON_AddNumberToObject(o, "d2_max_m", m->d_max_m[1]);
    cJSON_AddNumberToObject(o, "peak_decel_g", m->peak_decel_g);
    cJSON_AddNumberToObject(o, "t_peak_decel_s", m->t_peak_decel_s);
    cJSON_AddItemToObject(o, "t_yield1_s", cli_json_number(m->t_yield_s[0]));
    cJSON_AddItemToObject(o, "t_yield2_s", cli_json_number(m->t_yield_s[1]));
    cJSON_AddItemToObject(o, "t_full1_s", cli_json_number(m->t_full_s[0]));
    cJSON_AddItemToObject(o, "t_full2_s", cli_json_number(m->t_full_s[1]));
    cJSON_AddItemToObject(o, "t_v1_zero_s", cli_json_number(m->t_v1_zero_s));
    cJSON_AddNumberToObject(o, "ke_end_J", m->ke_end_J);
    cJSON_AddNumberToObject(o, "work1_J", m->work_J[0]);
    cJSON_AddNumberToObject(o, "work2_J", m->work_J[1]);
    cJSON_AddNumberToObject(o, "stored1_J", m->stored_J[0]);
    cJSON_AddNumberToObject(o, "stored2_J", m->stored_J[1]);
    cJSON_AddNumberToObject(o, "absorbed1_J", m->absorbed_J[0]);
    cJSON_AddNumberToObject(o, "absorbed2_J", m->absorbed_J[1]);
    cJSON_AddNumberToObject(o, "impact_loss_J", m->impact_loss_J);
    cJSON_AddNumberToObject(o, "impact_dv1_m_per_s", m->impact_dv1_m_per_s);
    cJSON_AddNumberToObject(o, "n_impacts", m->n_impacts);
    cJSON_AddNumberToObject(o, "energy_balance_rel", m->energy_balance_rel);
    cJSON_AddItemToObject(o, "engine_rebound_m", cli_json_number(m->engine_rebound_m));
    cJSON_AddStringToObject(o, "crash_mode", m->crash_mode == 2 ? "CM2" : "CM1");
    return o;
}

static cJSON *result_json(const aems_lms_case *c, const aems_lms_options *opt,
                          const aems_lms_result *r)
{
    cJSON *root = cJSON_CreateObject();
    cJSON *cs = cJSON_AddObjectToObject(root, "case");
    cJSON_AddNumberToObject(cs, "v0_m_per_s", c->v0_m_per_s);
    cJSON_AddNumberToObject(cs, "m1_kg", c->m1_kg);
    cJSON_AddNumberToObject(cs, "rho", c->rho);
    cJSON_AddNumberToObject(cs, "gamma", c->gamma);
    cJSON_AddNumberToObject(cs, "r", c->r);
    cJSON_AddNumberToObject(cs, "e", c->e_restitution);
    cJSON_AddNumberToObject(cs, "v_lock_m_per_s", c->v_lock_m_per_s);
    cJSON_AddNumberToObject(cs, "t_end_s", c->t_end_s);
    for (int j = 0; j < 2; j++) {
        char k[16];
        const aems_spring_params *p = &c->spring[j];
        snprintf(k, sizeof k, "k%d", j + 1);
        cJSON *sp = cJSON_AddObjectToObject(cs, k);
        cJSON_AddNumberToObject(sp, "lc_m", p->lc_m);
        cJSON_AddNumberToObject(sp, "p", p->p);
        cJSON_AddNumberToObject(sp, "q", p->q);
        cJSON_AddNumberToObject(sp, "s", p->s);
    }
    cJSON_AddItemToObject(root, "tuning", tuning_json(&r->tuning));
    cJSON_AddItemToObject(root, "metrics", metrics_json(&r->metrics));
    cJSON *so = cJSON_AddObjectToObject(root, "solver");
    cJSON_AddNumberToObject(so, "steps", (double)r->stats.steps);
    cJSON_AddNumberToObject(so, "rhs_evals", (double)r->stats.rhs_evals);
    cJSON_AddNumberToObject(so, "root_evals", (double)r->stats.root_evals);
    cJSON_AddNumberToObject(so, "events", (double)r->stats.events);
    cJSON_AddNumberToObject(so, "reinits", (double)r->stats.reinits);
    cJSON_AddNumberToObject(so, "rtol", opt->rtol);
    cJSON_AddStringToObject(so, "method", opt->method == AEMS_LMS_BDF      ? "BDF"
                                          : opt->method == AEMS_LMS_TAYLOR ? "Taylor"
                                                                           : "Adams");
    cJSON *ev = cJSON_AddArrayToObject(root, "events");
    for (size_t i = 0; i < r->n_events; i++) {
        const aems_lms_event *e = &r->events[i];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddNumberToObject(o, "t_s", e->t_s);
        cJSON_AddNumberToObject(o, "spring", e->spring);
        cJSON_AddStringToObject(o, "from", aems_spring_mode_name(e->from_mode));
        cJSON_AddStringToObject(o, "to", aems_spring_mode_name(e->to_mode));
        cJSON_AddNumberToObject(o, "impact_loss_J", e->impact_loss_J);
        cJSON_AddItemToArray(ev, o);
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

static int write_csv(const char *path, const aems_lms_result *r, aems_error *err)
{
    aems_atomic_file *f;
    FILE *fp;
    int rc = aems_atomic_open(path, &f, &fp, err);
    if (rc != AEMS_OK)
        return rc;
    fprintf(fp, "t_s,x1_m,x2_m,v1_m_per_s,v2_m_per_s,a1_m_per_s2,a2_m_per_s2,F1_N,F2_N,ke_J,"
                "W1_J,W2_J,U1_J,U2_J,mode1,mode2,is_event\n");
    for (size_t i = 0; i < r->n_history; i++) {
        const aems_lms_sample *p = &r->history[i];
        fprintf(fp, "%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%s,%s,%d\n",
                p->t_s, p->x1_m, p->x2_m, p->v1_m_per_s, p->v2_m_per_s, p->a1_m_per_s2,
                p->a2_m_per_s2, p->f_N[0], p->f_N[1], p->ke_J, p->work_J[0], p->work_J[1],
                p->stored_J[0], p->stored_J[1], aems_spring_mode_name(p->mode[0]),
                aems_spring_mode_name(p->mode[1]), p->is_event);
    }
    return aems_atomic_commit(f, err);
}

int aems_cli_lms(int argc, char **argv)
{
    aems_lms_case c;
    aems_lms_options opt;
    aems_lms_case_validation(&c);
    aems_lms_options_default(&opt);
    int json = 0, tuning = AEMS_TUNING_PAPER;
    const char *csv = NULL;
    static aems_design d;
    static aems_crush_tuned tuned;
    /* DESIGN (issue 4): the design file's case and options first, the options on top */
    static const char *const lms_flags[] = {"--json", "--help", "-h", NULL};
    const char *design_file = cli_find_design_arg(argc, argv, lms_flags);
    if (!design_file)
        aems_design_default(&d);
    if (design_file) {
        if (cli_load_design(design_file, &d) != 0)
            return AEMS_EXIT_INPUT;
        c = d.lms;
        tuning = d.spring_tuning;
        opt.rtol = d.lms_options.rtol;
        opt.output_dt_s = d.output.history_dt_s;
    }
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        double *dst = NULL;
        if (a == design_file)
            continue;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return AEMS_EXIT_OK;
        } else if (!strcmp(a, "--json")) {
            json = 1;
            continue;
        } else if (!strcmp(a, "--csv")) {
            if (!v || !*v) {
                fprintf(stderr, "aems lms: --csv: missing file name\n");
                return AEMS_EXIT_INPUT;
            }
            csv = v;
            i++;
            continue;
        } else if (!strcmp(a, "--tuning")) {
            if (cli_parse_tuning(a, v, &tuning) != 0)
                return AEMS_EXIT_INPUT;
            i++;
            continue;
        } else if (!strcmp(a, "--method")) {
            if (cli_parse_method(a, v, &opt.method) != 0)
                return AEMS_EXIT_INPUT;
            i++;
            continue;
        } else if (!strcmp(a, "--r")) dst = &c.r;
        else if (!strcmp(a, "--gamma")) dst = &c.gamma;
        else if (!strcmp(a, "--v0")) dst = &c.v0_m_per_s;
        else if (!strcmp(a, "--rho")) dst = &c.rho;
        else if (!strcmp(a, "--m1")) dst = &c.m1_kg;
        else if (!strcmp(a, "--lc1")) dst = &c.spring[0].lc_m;
        else if (!strcmp(a, "--lc2")) dst = &c.spring[1].lc_m;
        else if (!strcmp(a, "--e")) dst = &c.e_restitution;
        else if (!strcmp(a, "--t-end")) dst = &c.t_end_s;
        else if (!strcmp(a, "--rtol")) dst = &opt.rtol;
        else if (!strcmp(a, "--dt")) dst = &opt.output_dt_s;
        else {
            fprintf(stderr, "aems lms: unknown option '%s'\n", a);
            usage(stderr);
            return AEMS_EXIT_INPUT;
        }
        if (cli_parse_double(a, v, dst) != 0)
            return AEMS_EXIT_INPUT;
        i++;
    }
    aems_error err;
    aems_lms_tuning tun;
    if (tuning == AEMS_TUNING_CRUSH) {
        static aems_column_input ci;
        if (aems_lms_case_check(&c, &err) != AEMS_OK) {
            fprintf(stderr, "aems lms: %s\n", err.message);
            return AEMS_EXIT_INPUT;
        }
        aems_pipeline_column_input(&d, NULL, &ci);
        if (cli_crush_tune("aems lms", &d, &c, &ci, &tuned) != 0)
            return AEMS_EXIT_INPUT;
        c = tuned.lms;
    }
    if (aems_lms_tune(&c, &tun, &err) != AEMS_OK) {
        fprintf(stderr, "aems lms: %s\n", err.message);
        return AEMS_EXIT_INPUT;
    }
    if (!(opt.rtol > 0.0 && opt.rtol < 1.0) || !(opt.output_dt_s > 0.0)) {
        fprintf(stderr, "aems lms: --rtol %g / --dt %g: need 0 < rtol < 1 and dt > 0 s\n",
                opt.rtol, opt.output_dt_s);
        return AEMS_EXIT_INPUT;
    }
    opt.record_history = csv != NULL;
    aems_lms_result r;
    aems_lms_result_init(&r);
    int rc = aems_lms_simulate(&c, &opt, &r, &err);
    if (rc != AEMS_OK) {
        fprintf(stderr, "aems lms: %s\n", err.message);
        aems_lms_result_free(&r);
        return rc == AEMS_EINVAL ? AEMS_EXIT_INPUT : AEMS_EXIT_INTERNAL;
    }
    int exit_code = AEMS_EXIT_OK;
    if (csv && write_csv(csv, &r, &err) != AEMS_OK) {
        fprintf(stderr, "aems lms: %s\n", err.message);
        exit_code = AEMS_EXIT_INPUT;
    }
    if (exit_code == AEMS_EXIT_OK) {
        if (json) {
            cJSON *root = result_json(&c, &opt, &r);
            cJSON_AddStringToObject(root, "spring_tuning", tuning ? "crush" : "paper");
            if (tuning)
                cJSON_AddItemToObject(root, "crush_tuning", aems_crush_tuned_to_json(&tuned));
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
