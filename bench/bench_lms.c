/* bench_lms.c — speed and accuracy of the LMS stage (issue #2 item 7).
 *
 * Runs the paper's Table 4 (validation, t_end 0.2 s) and Table 2 (r 1.6, gamma 1.2,
 * t_end 0.1 s) cases many times with one reused solver and prints, per configuration, the
 * median CPU time per run (over 7 batches), runs/s, CVODE steps and RHS evaluations per run,
 * and the error against the exact piecewise reference (tests/lms_exact.c): the largest
 * |x - x_exact| over the 10 kHz history and the errors of x1_max and t_full,2. It also times
 * the exact reference itself and prints the ratios the project's goal is stated in: the
 * paper's approach (explicit RK45 with events at rtol = atol = 1e-3, about 25 ms per run in
 * Python) over ours, and ours over the exact reference.
 *
 * Both integrators are measured: CVODE (Adams, BDF; the default of aems lms) over a ladder of
 * tolerances and the exact-flow Taylor series (AEMS_LMS_TAYLOR, the sweep's method), and the
 * paper's approach itself is reproduced in C (tests/lms_rk45.c: solve_ivp's RK45 at
 * rtol = atol = 1e-3) to measure its accuracy: the last line of each case names the fastest
 * configuration whose three errors are all at most the RK45's ("equal or better accuracy").
 *
 * Usage: build/bench/bench_lms [runs_per_batch]   (default 100; make bench builds it) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "aems/pipeline.h"
#include "aems/lms.h"
#include "../tests/lms_check.h"

#define BATCHES 7
#define PAPER_S_PER_RUN 25e-3

static double cpu_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return v[n / 2];
}

typedef struct config {
    const char *name;
    double rtol;
    int method;
    int history;    /* record_history at 1e-4 s */
    double a1_dt_s; /* uniform a1 samples */
} config;

int main(int argc, char **argv)
{
    int n = argc > 1 ? atoi(argv[1]) : 100;
    if (n < 1)
        n = 1;
    static const config cfgs[] = {
        {"Adams rtol 1e-3, metrics only (the paper's tolerance)", 1e-3, AEMS_LMS_ADAMS, 0, 0.0},
        {"Adams rtol 3e-4, metrics only", 3e-4, AEMS_LMS_ADAMS, 0, 0.0},
        {"Adams rtol 1e-4, metrics only", 1e-4, AEMS_LMS_ADAMS, 0, 0.0},
        {"Adams rtol 3e-5, metrics only", 3e-5, AEMS_LMS_ADAMS, 0, 0.0},
        {"Adams rtol 1e-5, metrics only", 1e-5, AEMS_LMS_ADAMS, 0, 0.0},
        {"Adams rtol 1e-6, metrics only", 1e-6, AEMS_LMS_ADAMS, 0, 0.0},
        {"Adams rtol 1e-6, a1 at 10 kHz", 1e-6, AEMS_LMS_ADAMS, 0, 1e-4},
        {"Adams rtol 1e-8, metrics only", 1e-8, AEMS_LMS_ADAMS, 0, 0.0},
        {"Adams rtol 1e-9, metrics only", 1e-9, AEMS_LMS_ADAMS, 0, 0.0},
        {"Adams rtol 1e-10 (default), metrics", 1e-10, AEMS_LMS_ADAMS, 0, 0.0},
        {"Adams rtol 1e-10, a1 at 10 kHz (sweep)", 1e-10, AEMS_LMS_ADAMS, 0, 1e-4},
        {"Adams rtol 1e-10, history 10 kHz", 1e-10, AEMS_LMS_ADAMS, 1, 0.0},
        {"BDF rtol 1e-6, metrics only", 1e-6, AEMS_LMS_BDF, 0, 0.0},
        {"BDF rtol 1e-9, metrics only", 1e-9, AEMS_LMS_BDF, 0, 0.0},
        {"Taylor rtol 1e-10 (default), metrics", 1e-10, AEMS_LMS_TAYLOR, 0, 0.0},
        {"Taylor rtol 1e-10, a1 at 10 kHz (sweep)", 1e-10, AEMS_LMS_TAYLOR, 0, 1e-4},
        {"Taylor rtol 1e-10, history 10 kHz", 1e-10, AEMS_LMS_TAYLOR, 1, 0.0},
        {"Taylor rtol 1e-13 (16-digit series)", 1e-13, AEMS_LMS_TAYLOR, 0, 0.0},
    };
    const int ncfg = (int)(sizeof cfgs / sizeof cfgs[0]);
    aems_lms_solver *s;
    aems_error err;
    if (aems_lms_solver_new(&s, &err) != AEMS_OK) {
        fprintf(stderr, "bench_lms: %s\n", err.message);
        return 1;
    }
    static lms_exact_result ex;
    aems_lms_result r, rh;
    aems_lms_result_init(&r);
    aems_lms_result_init(&rh);
    printf("bench_lms: %d runs per batch, median of %d batches, CPU time of one thread\n", n,
           BATCHES);
    for (int ci = 0; ci < 2; ci++) {
        aems_lms_case c;
        if (ci == 0)
            aems_lms_case_validation(&c);
        else
            aems_lms_case_preliminary(&c, 1.6, 1.2);
        printf("\n== %s (V0 %g m/s, r %g, gamma %g, e %g, t_end %g s)\n",
               ci == 0 ? "Table 4 validation case" : "Table 2 case r 1.6, gamma 1.2", c.v0_m_per_s,
               c.r, c.gamma, c.e_restitution, c.t_end_s);
        /* the exact reference: its cost, and the truth for the errors */
        double times[BATCHES];
        int nx = n / 4 > 0 ? n / 4 : 1;
        for (int b = 0; b < BATCHES; b++) {
            double t0 = cpu_now();
            for (int i = 0; i < nx; i++)
                if (lms_exact_run(&c, 0.0, &ex) != 0) {
                    fprintf(stderr, "bench_lms: exact reference failed\n");
                    return 1;
                }
            times[b] = (cpu_now() - t0) / nx;
        }
        double t_exact = median(times, BATCHES);
        for (int b = 0; b < BATCHES; b++) {
            double t0 = cpu_now();
            for (int i = 0; i < nx; i++) {
                lms_exact_run(&c, 1e-4, &ex);
                lms_exact_free(&ex);
            }
            times[b] = (cpu_now() - t0) / nx;
        }
        double t_exact_hist = median(times, BATCHES);
        if (lms_exact_run(&c, 1e-4, &ex) != 0)
            return 1;
        printf("exact reference: %8.1f us/run (metrics), %8.1f us/run (10 kHz states); "
               "%ld segments, %zu events, energy balance %.1e\n",
               t_exact * 1e6, t_exact_hist * 1e6, ex.segments, ex.n_events,
               ex.metrics.energy_balance_rel);
        /* the paper's approach, reproduced in C (tests/lms_rk45.c): its accuracy is the bar */
        lms_rk45_result rk;
        int nrk = 4 * n;
        for (int b = 0; b < BATCHES; b++) {
            double t0 = cpu_now();
            for (int i = 0; i < nrk; i++)
                if (lms_rk45_run(&c, 1e-3, 1e-3, 0.0, &rk) != 0) {
                    fprintf(stderr, "bench_lms: RK45 failed\n");
                    return 1;
                }
            times[b] = (cpu_now() - t0) / nrk;
        }
        double t_rk = median(times, BATCHES);
        if (lms_rk45_run(&c, 1e-3, 1e-3, 1e-4, &rk) != 0)
            return 1;
        double rk_err[3] = {lms_check_rk45_error(&rk, &ex),
                            fabs(rk.metrics.x1_max_m - ex.metrics.x1_max_m),
                            fabs(rk.metrics.t_full_s[1] - ex.metrics.t_full_s[1])};
        printf("paper's approach (RK45 as solve_ivp, rtol = atol = 1e-3) in C: %.1f us/run, %ld "
               "steps, %ld RHS, %ld events; max|dx| %.2e m, dx1max %.2e m, dtfull2 %.2e s "
               "(in Python: about %.0f ms/run)\n",
               t_rk * 1e6, rk.steps, rk.rhs_evals, rk.events, rk_err[0], rk_err[1], rk_err[2],
               PAPER_S_PER_RUN * 1e3);
        lms_rk45_free(&rk);
        int best = -1;
        double best_t = INFINITY;
        printf("%-38s %9s %9s %7s %7s %10s %10s %10s %8s %8s\n", "configuration", "us/run",
               "runs/s", "steps", "RHS", "max|dx| m", "dx1max m", "dtfull2 s", "paper/x", "x/exact");
        for (int k = 0; k < ncfg; k++) {
            aems_lms_options o;
            aems_lms_options_default(&o);
            o.rtol = cfgs[k].rtol;
            o.method = cfgs[k].method;
            o.record_history = cfgs[k].history;
            o.a1_dt_s = cfgs[k].a1_dt_s;
            /* a configuration that fails (loose CVODE tolerances can chatter) is reported */
            if (aems_lms_solver_run(s, &c, &o, &r, &err) != AEMS_OK) {
                printf("%-38s failed: %.160s\n", cfgs[k].name, err.message);
                continue;
            }
            for (int b = 0; b < BATCHES; b++) {
                double t0 = cpu_now();
                for (int i = 0; i < n; i++)
                    aems_lms_solver_run(s, &c, &o, &r, &err);
                times[b] = (cpu_now() - t0) / n;
            }
            double t = median(times, BATCHES);
            /* accuracy from one run with the history on */
            aems_lms_options oh = o;
            oh.record_history = 1;
            oh.output_dt_s = 1e-4;
            if (aems_lms_solver_run(s, &c, &oh, &rh, &err) != AEMS_OK)
                return 1;
            double ex_hist = lms_check_history_error(&rh, &ex, NULL);
            printf("%-38s %9.1f %9.0f %7ld %7ld %10.2e %10.2e %10.2e %8.0f %8.2f\n", cfgs[k].name,
                   t * 1e6, 1.0 / t, r.stats.steps, r.stats.rhs_evals, ex_hist,
                   fabs(r.metrics.x1_max_m - ex.metrics.x1_max_m),
                   fabs(r.metrics.t_full_s[1] - ex.metrics.t_full_s[1]), PAPER_S_PER_RUN / t,
                   t / t_exact);
            /* at the paper's accuracy: every error at most the RK45's */
            if (ex_hist <= rk_err[0] && fabs(r.metrics.x1_max_m - ex.metrics.x1_max_m) <= rk_err[1] &&
                fabs(r.metrics.t_full_s[1] - ex.metrics.t_full_s[1]) <= rk_err[2] && t < best_t &&
                !cfgs[k].history && cfgs[k].a1_dt_s == 0.0) {
                best = k;
                best_t = t;
            }
        }
        if (best >= 0)
            printf("fastest at equal or better accuracy than the paper's approach: %s, %.1f us/run "
                   "= %.0fx faster than %.0f ms (goal >= 200x), %.2fx the exact reference\n",
                   cfgs[best].name, best_t * 1e6, PAPER_S_PER_RUN / best_t, PAPER_S_PER_RUN * 1e3,
                   best_t / t_exact);
        lms_exact_free(&ex);
    }
    /* the sweep's budget: 1e6 runs of the Table 2 case, metrics + a1 at 10 kHz, 2 threads,
     * with the sweep's method (the Taylor series) and with CVODE at rtol 1e-10 and 1e-6 */
    static const struct {
        int method;
        double rtol;
        const char *name;
    } sw[] = {{AEMS_LMS_TAYLOR, 1e-10, "Taylor (the sweep's method)"},
              {AEMS_LMS_ADAMS, 1e-10, "CVODE Adams"},
              {AEMS_LMS_ADAMS, 1e-6, "CVODE Adams"}};
    for (int k = 0; k < 3; k++) {
        aems_lms_case c;
        aems_lms_case_preliminary(&c, 1.6, 1.2);
        aems_lms_options o;
        aems_lms_options_default(&o);
        o.method = sw[k].method;
        o.rtol = sw[k].rtol;
        o.record_history = 0;
        o.a1_dt_s = 1e-4;
        double times[BATCHES];
        for (int b = 0; b < BATCHES; b++) {
            double t0 = cpu_now();
            for (int i = 0; i < n; i++)
                aems_lms_solver_run(s, &c, &o, &r, NULL);
            times[b] = (cpu_now() - t0) / n;
        }
        double t = median(times, BATCHES);
        printf("%ssweep estimate (Table 2 case, %s, rtol %g, a1 at 10 kHz): %.1f us/run -> 1e6 "
               "runs on 2 threads in %.0f s (LMS part only)\n", k == 0 ? "\n" : "", sw[k].name,
               o.rtol, t * 1e6, 1e6 * t / 2.0);
    }
    aems_lms_result_free(&r);
    aems_lms_result_free(&rh);
    aems_lms_solver_free(s);
    return 0;
}
