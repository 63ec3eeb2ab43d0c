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

static void usage(FILE *out)
{
    fprintf(out,
            "usage: aems sweep [--r A:B:STEP] [--gamma A:B:STEP] [--rho LIST] [--v0 LIST]\n"
            "                  [--csv FILE] [--json] [--map] [--threads N] [case options]\n"
            "                  [threshold options]\n"
            "Runs the LMS model at every grid point and chooses r and gamma (paper 3.1):\n"
            "the feasible point with the lowest raw peak payload deceleration (tie: larger r).\n"
            "Grids: A:B:STEP ranges and/or comma-separated values, e.g. 0.05,0.1,0.15.\n"
            "  --r G          absorbable-energy ratio E2/E1 (default 0.3:3.0:0.1)\n"
            "  --gamma G      adjustment factor (default 0.6:1.6:0.1)\n"
            "  --rho G        engine-to-payload mass ratio (default 0.25)\n"
            "  --v0 G         impact speed, m/s (default 10); springs re-tuned at every V0\n"
            "Case (default: the paper's Table 2 preliminary case):\n"
            "  --m1 KG (820)  --lc1 M (0.25)  --lc2 M (0.25)  --e E (0.5)  --t-end S (0.1)\n"
            "  --rtol R       relative tolerance (default: aems lms's, 1e-10)\n"
            "  --method M     taylor (default: exact-flow series), adams or bdf (CVODE)\n"
            "  --tuning T     paper (F̄s = F̄p/s, default) or crush: each point's springs the\n"
            "                 envelopes of the design's tubes (built-in: Table 5 geometry)\n"
            "Feasibility rules (point feasible when all hold):\n"
            "  --dr D               1: CM1 and still CM1 at r + D (default 0.1)\n"
            "  --k1-crush-max F     2: k1 crush below F Lc1 (default 1: no full crush)\n"
            "  --allow-k1-full      2: off\n"
            "  --max-impact-loss F  3: impact losses <= F of 1/2 m V0^2 (default 0.05)\n"
            "  --max-ke-end F       4: kinetic energy left at t_end <= F (default 0.01)\n"
            "  --max-cfc-g G        5: CFC 60 peak payload deceleration <= G g (default 30)\n"
            "Output:\n"
            "  --csv FILE     one row per point (header with units), written atomically\n"
            "  --json         the summary as JSON on stdout (chosen, runner_up, points,\n"
            "                 feasible, mode_change, reason, rule_fail_count)\n"
            "  --map          print the crash-mode map (default without --json)\n"
            "  --threads N    worker threads (default: one per core)\n"
            "Exit: 0 chosen, 1 no feasible point, 2 bad input, 3 internal error.\n");
}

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

/* "--opt VALUE" or "--opt=VALUE": returns the value and advances *i, or NULL. */
static const char *opt_value(int argc, char **argv, int *i, const char *name, int *matched)
{
    const char *a = argv[*i];
    size_t n = strlen(name);
    *matched = 0;
    if (strncmp(a, name, n) != 0)
        return NULL;
    if (a[n] == '=') {
        *matched = 1;
        return a + n + 1;
    }
    if (a[n] != '\0')
        return NULL;
    *matched = 1;
    if (*i + 1 >= argc)
        return NULL;
    return argv[++*i];
}

static void print_point(const char *label, const aems_sweep_result *res, long i)
{
    if (i < 0) {
        printf("%-10s none\n", label);
        return;
    }
    const aems_sweep_point *p = &res->points[i];
    printf("%-10s r %g, gamma %g, rho %g, V0 %g m/s: peak %.4g g (CFC 60 %.4g g, 3 ms clip "
           "%.4g g), x1_max %.4g m, delta1_max %.4g m, CM%d\n",
           label, p->r, p->gamma, p->rho, p->v0_m_per_s, p->metrics.peak_decel_g,
           p->cfc_peak_g, p->clip3ms_g, p->metrics.x1_max_m, p->metrics.d_max_m[0],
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
    aems_sweep_config_default(&cfg);
    const char *csv = NULL;
    int json = 0, map = -1, rc = AEMS_EXIT_INPUT;
    int have_r = 0, have_gamma = 0;
    /* DESIGN (issue 4): the design file's case, grids and criteria first, options on top */
    static const char *const sweep_flags[] = {"--json", "--map", "--allow-k1-full", "--help",
                                              "-h", NULL};
    const char *design_file = cli_find_design_arg(argc, argv, sweep_flags);
    static aems_design d;
    static aems_column_input crush_columns;
    int tuning = AEMS_TUNING_PAPER;
    aems_design_default(&d);
    if (design_file) {
        if (cli_load_design(design_file, &d) != 0) {
            aems_sweep_config_free(&cfg);
            return AEMS_EXIT_INPUT;
        }
        aems_sweep_config_free(&cfg);
        if (aems_pipeline_sweep_config(&d, &cfg, &err) != AEMS_OK) {
            fprintf(stderr, "aems sweep: %s: %s\n", design_file, err.message);
            return AEMS_EXIT_INPUT;
        }
        have_r = have_gamma = 1; /* the design's grids, or its single r and gamma */
        tuning = d.spring_tuning;
    }
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = NULL;
        int m = 0;
        aems_sweep_grid *grid = NULL;
        double *num = NULL;
        if (a == design_file)
            continue;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            aems_sweep_config_free(&cfg);
            return AEMS_EXIT_OK;
        } else if (!strcmp(a, "--json")) {
            json = 1;
            continue;
        } else if (!strcmp(a, "--map")) {
            map = 1;
            continue;
        } else if (!strcmp(a, "--allow-k1-full")) {
            cfg.rules.k1_crush_max_frac = INFINITY;
            continue;
        }
        static const char *const grids[4] = {"--r", "--gamma", "--rho", "--v0"};
        aems_sweep_grid *gp[4] = {&cfg.r, &cfg.gamma, &cfg.rho, &cfg.v0};
        for (int k = 0; k < 4 && !m; k++) {
            v = opt_value(argc, argv, &i, grids[k], &m);
            if (m) {
                grid = gp[k];
                have_r |= k == 0;
                have_gamma |= k == 1;
            }
        }
        if (grid) {
            if (!v) {
                fprintf(stderr, "aems sweep: %s: missing value\n", a);
                goto out;
            }
            if (aems_sweep_grid_parse(grid, v, a, &err) != AEMS_OK) {
                fprintf(stderr, "aems sweep: %s\n", err.message);
                goto out;
            }
            continue;
        }
        static const char *const nums[11] = {"--m1", "--lc1", "--lc2", "--e", "--t-end",
                                             "--dr", "--k1-crush-max", "--max-impact-loss",
                                             "--max-ke-end", "--max-cfc-g", "--rtol"};
        double *np[11] = {&cfg.base.m1_kg, &cfg.base.spring[0].lc_m, &cfg.base.spring[1].lc_m,
                          &cfg.base.e_restitution, &cfg.base.t_end_s, &cfg.rules.dr,
                          &cfg.rules.k1_crush_max_frac, &cfg.rules.impact_loss_max_rel,
                          &cfg.rules.ke_end_max_rel, &cfg.rules.cfc_peak_max_g, &cfg.lms.rtol};
        const char *name = NULL;
        for (int k = 0; k < 11 && !m; k++) {
            v = opt_value(argc, argv, &i, nums[k], &m);
            if (m) {
                num = np[k];
                name = nums[k];
            }
        }
        if (num) {
            if (cli_parse_double(name, v, num))
                goto out;
            continue;
        }
        if ((v = opt_value(argc, argv, &i, "--method", &m)) || m) {
            if (cli_parse_method("--method", v, &cfg.lms.method))
                goto out;
            continue;
        }
        if ((v = opt_value(argc, argv, &i, "--tuning", &m)) || m) {
            if (cli_parse_tuning("--tuning", v, &tuning))
                goto out;
            continue;
        }
        if ((v = opt_value(argc, argv, &i, "--csv", &m)) || m) {
            if (!v || !*v) {
                fprintf(stderr, "aems sweep: --csv: missing file name\n");
                goto out;
            }
            csv = v;
            continue;
        }
        if ((v = opt_value(argc, argv, &i, "--threads", &m)) || m) {
            long t;
            if (cli_parse_long("--threads", v, 0, 1024, &t))
                goto out;
            cfg.threads = (int)t;
            continue;
        }
        fprintf(stderr, "aems sweep: unknown option '%s' (aems sweep --help)\n", a);
        goto out;
    }
    if (!have_r && aems_sweep_grid_range(&cfg.r, 0.3, 3.0, 0.1, &err) != AEMS_OK)
        goto fail_internal;
    if (!have_gamma && aems_sweep_grid_range(&cfg.gamma, 0.6, 1.6, 0.1, &err) != AEMS_OK)
        goto fail_internal;
    if (map < 0)
        map = !json;
    if (tuning == AEMS_TUNING_CRUSH) {
        aems_pipeline_column_input(&d, NULL, &crush_columns);
        cfg.crush_columns = &crush_columns;
    }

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
    int st = aems_sweep_run(&cfg, &res, &err);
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
            rc = AEMS_EXIT_INTERNAL;
        } else if (aems_atomic_commit(af, &err) != AEMS_OK) {
            fprintf(stderr, "aems sweep: %s\n", err.message);
            rc = AEMS_EXIT_INTERNAL;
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

fail_internal:
    fprintf(stderr, "aems sweep: %s\n", err.message);
    rc = AEMS_EXIT_INTERNAL;
out:
    aems_sweep_config_free(&cfg);
    return rc;
}
