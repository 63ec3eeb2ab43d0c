/* cli_sweep.c — `aems sweep` (issue #5): parse the grids, the case and the thresholds, run
 * the sweep (include/aems/sweep.h), print the choice, the crash-mode map or JSON, write CSV. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "aems/io.h"
#include "aems/sweep.h"
#include "aems/design.h"
#include "aems/pipeline.h"
#include "cli.h"

enum {
    OPT_R = 1, OPT_GAMMA, OPT_RHO, OPT_V0, OPT_M1, OPT_LC1, OPT_LC2, OPT_E, OPT_T_END,
    OPT_RTOL, OPT_METHOD, OPT_TUNING, OPT_DR, OPT_K1_CRUSH_MAX, OPT_ALLOW_K1_FULL, OPT_MAX_IMPACT_LOSS,
    OPT_MAX_KE_END, OPT_MAX_CFC_G, OPT_MAX_OLC_G, OPT_OLC_CFC, OPT_CSV, OPT_JSON, OPT_MAP, OPT_THREADS,
    OPT_MAX_MEMORY, OPT_MAX_TIME
};

static const cli_option options[] = {
    {NULL, 0, 0, NULL, "Grids: A:B:STEP ranges and/or comma-separated values, e.g. 0.05,0.1,0.15."},
    {"r", OPT_R, 0, "G", "absorbable-energy ratio E2/E1 (default 0.3:3.0:0.1)"},
    {"gamma", OPT_GAMMA, 0, "G", "adjustment factor (default 0.6:1.6:0.1)"},
    {"rho", OPT_RHO, 0, "G", "engine-to-payload mass ratio (default 0.25)"},
    {"v0", OPT_V0, 0, "G", "impact speed, m/s (default 10); springs re-tuned at every V0"},
    {NULL, 0, 0, NULL, "Case (default: the paper's Table 2 preliminary case):"},
    {"m1", OPT_M1, 0, "KG", "payload mass (default 820)"},
    {"lc1", OPT_LC1, 0, "M", "crushable length of k1 (default 0.25)"},
    {"lc2", OPT_LC2, 0, "M", "crushable length of k2 (default 0.25)"},
    {"e", OPT_E, 0, "E", "restitution at full crush (default 0.5)"},
    {"t-end", OPT_T_END, 0, "S", "simulated time (default 0.1)"},
    {"rtol", OPT_RTOL, 0, "R", "relative tolerance (default: aems lms's, 1e-10)"},
    {"method", OPT_METHOD, 0, "M", "taylor (default: exact-flow series), adams or bdf (CVODE)"},
    {"tuning", OPT_TUNING, 0, "T",
     "paper (F̄s = F̄p/s, default) or crush: each point's springs the\n"
     "envelopes of the design's tubes (built-in: Table 5 geometry)"},
    {NULL, 0, 0, NULL, "Feasibility rules (point feasible when all hold):"},
    {"dr", OPT_DR, 0, "D", "1: CM1 and still CM1 at r + D (default 0.1)"},
    {"k1-crush-max", OPT_K1_CRUSH_MAX, 0, "F", "2: k1 crush below F Lc1 (default 1: no full crush)"},
    {"allow-k1-full", OPT_ALLOW_K1_FULL, 0, NULL, "2: off"},
    {"max-impact-loss", OPT_MAX_IMPACT_LOSS, 0, "F",
     "3: impact losses <= F of 1/2 m V0^2 (default 0.05)"},
    {"max-ke-end", OPT_MAX_KE_END, 0, "F", "4: kinetic energy left at t_end <= F (default 0.01)"},
    {"max-cfc-g", OPT_MAX_CFC_G, 0, "G",
     "5: CFC 60 peak payload deceleration <= G g (default 30)"},
    {"max-olc-g", OPT_MAX_OLC_G, 0, "G",
     "6: occupant load criterion (OLC, Euro NCAP TB 027) <= G g\n"
     "(default 0: off; an OLC not reached within t_end fails it)"},
    {"olc-cfc", OPT_OLC_CFC, 0, "C", "SAE J211 class of the OLC's pulse: 180 (default), 60, 0 raw"},
    {NULL, 0, 0, NULL, "Output:"},
    {"csv", OPT_CSV, 0, "FILE", "one row per point (header with units), written atomically"},
    {"json", OPT_JSON, 0, NULL,
     "the summary as JSON on stdout (chosen, runner_up, points,\n"
     "feasible, mode_change, reason, rule_fail_count)"},
    {"map", OPT_MAP, 0, NULL, "print the crash-mode map (default without --json)"},
    {"threads", OPT_THREADS, 0, "N", "worker threads (default: one per core)"},
    CLI_BUDGET_OPTIONS(OPT_MAX_MEMORY, OPT_MAX_TIME),
    {0},
};

static const cli_command command = {
    "sweep", "[DESIGN] [--r A:B:STEP] [--gamma A:B:STEP] [--rho LIST] [--v0 LIST]\n"
    "                  [--csv FILE] [--json] [--map] [--threads N] [case options]\n"
    "                  [threshold options]",
    "Runs the LMS model at every grid point and chooses r and gamma (paper 3.1):\n"
    "the feasible point with the lowest raw peak payload deceleration (tie: larger r).\n"
    "DESIGN: a design file's case, grids and criteria (the options below override them).\n",
    options,
    "exit status: 0 chosen, 1 no feasible point, 2 bad input, 3 internal error\n",
};

/* Progress bar on stderr: points done, rate, time left; at most ~10 updates a second. */
typedef struct progress_state {
    double t0, last;
    int shown;
} progress_state;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void progress(size_t done, size_t total, void *user)
{
    progress_state *p = user;
    double t = now_s();
    if (done < total && t - p->last < 0.1)
        return;
    p->last = t;
    p->shown = 1;
    double el = t - p->t0, rate = el > 0 ? (double)done / el : 0.0;
    double left = rate > 0 ? (double)(total - done) / rate : 0.0;
    int w = 30, fill = (int)((double)w * (double)done / (double)total);
    char bar[64];
    for (int i = 0; i < w; i++)
        bar[i] = i < fill ? '#' : '.';
    bar[w] = '\0';
    fprintf(stderr, "\r[%s] %zu/%zu points  %.0f points/s  %.*f s left ", bar, done, total,
            rate, left < 10.0 ? 1 : 0, left);
    fflush(stderr);
}

static void print_point(const char *label, const aems_sweep_result *res, long i)
{
    if (i < 0) {
        printf("%-10s none\n", label);
        return;
    }
    const aems_sweep_point *p = &res->points[i];
    char olc[32] = "not reached";
    if (isfinite(p->metrics.olc_g))
        snprintf(olc, sizeof olc, "%.4g g", p->metrics.olc_g);
    printf("%-10s r %g, gamma %g, rho %g, V0 %g m/s: peak %.4g g (CFC 60 %.4g g, 3 ms clip "
           "%.4g g, OLC %s), x1_max %.4g m, delta1_max %.4g m, CM%d\n",
           label, p->r, p->gamma, p->rho, p->v0_m_per_s, p->metrics.peak_decel_g,
           p->cfc_peak_g, p->clip3ms_g, olc, p->metrics.x1_max_m, p->metrics.d_max_m[0],
           p->metrics.crash_mode);
}

static void print_summary(const aems_sweep_result *res, const aems_sweep_rules *rules)
{
    printf("points     %zu (%zu feasible, %zu failed runs; %ld LMS runs on %d threads)\n",
           res->n_points, res->n_feasible, res->n_run_failed, res->lms_runs,
           res->threads_used);
    print_point("chosen", res, res->chosen);
    print_point("runner-up", res, res->runner_up);
    printf("reason     %s\n", res->reason);
    if (res->n_run_failed)
        printf("failed run %s\n", res->first_run_error);
    for (int k = 1; k <= AEMS_SWEEP_N_RULES; k++) {
        char d[160];
        aems_sweep_rule_describe(rules, k, d, sizeof d);
        printf("  %-62s fails %zu\n", d, res->rule_fail_count[k - 1]);
    }
    for (size_t k = 0; k < res->n_mode_change && res->n_r > 1; k++) {
        const aems_sweep_mode_change *m = &res->mode_change[k];
        if (isfinite(m->r_first_cm2))
            printf("mode change gamma %g, rho %g, V0 %g: first CM2 at r = %g\n", m->gamma,
                   m->rho, m->v0_m_per_s, m->r_first_cm2);
        else
            printf("mode change gamma %g, rho %g, V0 %g: no CM2 on the grid\n", m->gamma,
                   m->rho, m->v0_m_per_s);
    }
}

int aems_cli_sweep(int argc, char **argv)
{
    aems_sweep_config cfg;
    aems_error err;
    aems_error_clear(&err);
    const char *csv = NULL, *design_file = NULL;
    int json = 0, map = -1, rc = AEMS_EXIT_INPUT;
    cli_args a;
    static aems_design d;
    int early = cli_begin_design(&command, argc, argv, &a, &d, &design_file);
    if (early >= 0)
        return early;
    static aems_column_input crush_columns;
    int tuning = d.spring_tuning;
    aems_budget budget;
    aems_budget_default(&budget);
    if (design_file) {
        /* the design file's case, grids and criteria first, the options on top */
        if (aems_pipeline_sweep_config(&d, &cfg, &err) != AEMS_OK) {
            fprintf(stderr, "aems sweep: %s: %s\n", design_file, err.message);
            return AEMS_EXIT_INPUT;
        }
    } else if (aems_sweep_config_preliminary(&cfg, &err) != AEMS_OK) {
        fprintf(stderr, "aems sweep: %s\n", err.message);
        return AEMS_EXIT_INTERNAL;
    }
    for (int i = 0; i < a.n_opts; i++) {
        const char *name = a.opt[i].name, *v = a.opt[i].value;
        aems_sweep_grid *grid = NULL;
        double *num = NULL;
        switch (a.opt[i].key) {
        case OPT_JSON: json = 1; continue;
        case OPT_MAP: map = 1; continue;
        case OPT_ALLOW_K1_FULL: cfg.rules.k1_crush_max_frac = INFINITY; continue;
        case OPT_CSV: csv = v; continue;
        case OPT_TUNING:
            if (cli_parse_tuning(name, v, &tuning))
                goto out;
            continue;
        case OPT_METHOD:
            if (cli_parse_method(name, v, &cfg.lms.method))
                goto out;
            continue;
        case OPT_MAX_MEMORY:
        case OPT_MAX_TIME:
            if (cli_parse_budget(name, v, a.opt[i].key == OPT_MAX_TIME, &budget))
                goto out;
            continue;
        case OPT_THREADS: {
            long t;
            if (cli_parse_long(name, v, 0, 1024, &t))
                goto out;
            cfg.threads = (int)t;
            continue;
        }
        case OPT_R: grid = &cfg.r; break;
        case OPT_GAMMA: grid = &cfg.gamma; break;
        case OPT_RHO: grid = &cfg.rho; break;
        case OPT_V0: grid = &cfg.v0; break;
        case OPT_M1: num = &cfg.base.m1_kg; break;
        case OPT_LC1: num = &cfg.base.spring[0].lc_m; break;
        case OPT_LC2: num = &cfg.base.spring[1].lc_m; break;
        case OPT_E: num = &cfg.base.e_restitution; break;
        case OPT_T_END: num = &cfg.base.t_end_s; break;
        case OPT_DR: num = &cfg.rules.dr; break;
        case OPT_K1_CRUSH_MAX: num = &cfg.rules.k1_crush_max_frac; break;
        case OPT_MAX_IMPACT_LOSS: num = &cfg.rules.impact_loss_max_rel; break;
        case OPT_MAX_KE_END: num = &cfg.rules.ke_end_max_rel; break;
        case OPT_MAX_CFC_G: num = &cfg.rules.cfc_peak_max_g; break;
        case OPT_MAX_OLC_G: num = &cfg.rules.olc_max_g; break;
        case OPT_OLC_CFC: num = &cfg.olc_cfc_class; break;
        case OPT_RTOL: num = &cfg.lms.rtol; break;
        default: continue;
        }
        if (grid && aems_sweep_grid_parse(grid, v, name, &err) != AEMS_OK) {
            fprintf(stderr, "aems sweep: %s\n", err.message);
            goto out;
        }
        if (num && cli_parse_double(name, v, num))
            goto out;
    }
    if (map < 0)
        map = !json;
    if (tuning == AEMS_TUNING_CRUSH) {
        aems_pipeline_column_input(&d, NULL, &crush_columns);
        cfg.crush_columns = &crush_columns;
    }
    /* estimated memory and time refused past the budget before any point runs */
    aems_budget_estimate need;
    aems_pipeline_estimate_sweep(&cfg, &need);
    if (cli_check_budget("sweep", "the sweep", &need, &budget) != 0)
        goto out;

    /* open the CSV before the runs: a bad path fails at once, not after the sweep; the file
     * appears only once complete (a failed sweep leaves the previous one untouched) */
    aems_atomic_file *af = NULL;
    FILE *csv_fp = NULL;
    if (csv && aems_atomic_open(csv, &af, &csv_fp, &err) != AEMS_OK) {
        fprintf(stderr, "aems sweep: --csv: %s\n", err.message);
        goto out;
    }
    progress_state ps = {now_s(), 0.0, 0};
    if (isatty(STDERR_FILENO)) {
        cfg.progress = progress;
        cfg.progress_user = &ps;
    }
    aems_sweep_result res;
    aems_sweep_result_init(&res);
    int st = aems_pipeline_sweep(&cfg, &res, &err);
    if (ps.shown)
        fprintf(stderr, "\r%*s\r", 80, "");
    if (st != AEMS_OK) {
        aems_atomic_abort(af);
        fprintf(stderr, "aems sweep: %s\n", err.message);
        rc = st == AEMS_EINVAL ? AEMS_EXIT_INPUT : AEMS_EXIT_INTERNAL;
        goto out;
    }
    rc = res.chosen >= 0 ? AEMS_EXIT_OK : AEMS_EXIT_VERDICT;
    if (af) {
        if (aems_sweep_write_csv_stream(&res, csv_fp, &err) != AEMS_OK) {
            aems_atomic_abort(af);
            fprintf(stderr, "aems sweep: %s: %s\n", csv, err.message);
            rc = AEMS_EXIT_INPUT; /* a CSV that cannot be written: the user's to fix */
        } else if (aems_atomic_commit(af, &err) != AEMS_OK) {
            fprintf(stderr, "aems sweep: %s\n", err.message);
            rc = AEMS_EXIT_INPUT;
        }
    }
    if (json) {
        if (cli_print_json(aems_sweep_summary_json(&res, &cfg.rules)) != 0) {
            fprintf(stderr, "aems sweep: cannot print the JSON summary\n");
            rc = AEMS_EXIT_INTERNAL;
        }
    } else {
        print_summary(&res, &cfg.rules);
    }
    if (map) {
        FILE *mo = json ? stderr : stdout;
        fputc('\n', mo);
        aems_sweep_write_map(&res, mo);
    }
    if (res.chosen < 0)
        fprintf(stderr, "aems sweep: %s\n", res.reason);
    aems_sweep_result_free(&res);
    goto out;

out:
    aems_sweep_config_free(&cfg);
    return rc;
}
