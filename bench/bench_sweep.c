/* bench_sweep.c — throughput of the AEMS sweep (issue 5 item 5, issue 13 item 5): on the
 * Table 2 case, the r axis of the 10^6-point grid (r 0.3..3.0 in steps of 0.1/37, 1000
 * values) times N/1000 of its γ rows (0.6..1.6 evenly), run on 1 and 2 threads, printing
 * points/s, CPU per point and the time 10^6 points would take, for both spring tunings:
 * paper (F̄s = F̄p/s) and crush (each point's springs the envelopes of the Table 5 members,
 * issue 13: a root solve per region and closing-speed rounds per point, warm-started along
 * the row). Whole rows of the 10^6 grid are run because the crush tuning's warm start works
 * along r: its cost per point depends on the r step, not on how many γ rows there are.
 * Then where the time of one point goes (LMS run with the uniform a1 samples, LMS run
 * metrics-only, CFC 60 + 3 ms clip), as medians of thread CPU time over 2000 points, and
 * the sweep's three filtered measures one by one (-a1/g, the OLC on CFC 180, the CFC 60
 * peak and clip of aems_decel_measures). The
 * sweep lines give wall time and process CPU time: on a shared machine the CPU figure is
 * what dedicated cores would do.
 *
 * usage: build/bench/bench_sweep [N [THREADS...]]   e.g. bench_sweep 20000 2
 * r + Δr (Δr = 0.1) is a grid point, so rule 1 needs no companion run except in the last
 * 0.1 of r. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "aems/filter.h"
#include "aems/pipeline.h"
#include "aems/pulse.h"
#include "aems/sweep.h"

/* CPU time of the calling thread (the breakdown: immune to other jobs on the machine). */
static double thread_cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU time of the whole process (all threads): on a machine shared with other jobs this,
 * not the wall clock, tells what dedicated cores would do. */
static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, size_t n)
{
    qsort(v, n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Time per point of each part, on `samples` points spread over the grid. */
static int breakdown(size_t samples, double rtol, int method)
{
    aems_lms_solver *s;
    aems_error err;
    if (aems_lms_solver_new(&s, &err) != AEMS_OK) {
        fprintf(stderr, "bench_sweep: %s\n", err.message);
        return -1;
    }
    aems_lms_result res;
    aems_lms_result_init(&res);
    aems_lms_options with_a1, metrics_only;
    aems_lms_options_default(&with_a1);
    with_a1.record_history = 0;
    with_a1.rtol = rtol;
    with_a1.method = method;
    with_a1.a1_dt_s = 1e-4;
    metrics_only = with_a1;
    metrics_only.a1_dt_s = 0.0;
    double *t_a1 = malloc(samples * sizeof *t_a1), *t_m = malloc(samples * sizeof *t_m);
    double *t_f = malloc(samples * sizeof *t_f), *steps = malloc(samples * sizeof *steps);
    double *events = malloc(samples * sizeof *events);
    /* the sweep's own per-point measures, each on its own (filtered_measures in sweep.c) */
    double *t_d = malloc(samples * sizeof *t_d), *t_o = malloc(samples * sizeof *t_o);
    double *t_dm = malloc(samples * sizeof *t_dm);
    double buf[4096];
    aems_cfc_coeffs cfc;
    aems_cfc_coeffs_compute(60.0, 1e-4, &cfc, NULL);
    size_t ok = 0, n_fail = 0;
    double t_fail = 0.0;
    for (size_t k = 0; k < samples; k++) {
        aems_lms_case c;
        double r = 0.3 + 2.7 * (double)((k * 37) % samples) / (double)samples;
        double g = 0.6 + 1.0 * (double)((k * 101) % samples) / (double)samples;
        aems_lms_case_preliminary(&c, r, g);
        double t0 = thread_cpu_s();
        if (aems_lms_solver_run(s, &c, &metrics_only, &res, &err) != AEMS_OK) {
            t_fail += thread_cpu_s() - t0;
            n_fail++;
            continue;
        }
        double t1 = thread_cpu_s();
        if (aems_lms_solver_run(s, &c, &with_a1, &res, &err) != AEMS_OK)
            continue;
        double t2 = thread_cpu_s();
        size_t n = res.n_a1 < 4096 ? res.n_a1 : 4096;
        for (size_t i = 0; i < n; i++)
            buf[i] = -res.a1_m_per_s2[i] / AEMS_G_M_PER_S2;
        aems_cfc_pass(&cfc, buf, buf, n, 0);
        aems_cfc_pass(&cfc, buf, buf, n, 1);
        double peak = -INFINITY;
        for (size_t i = 0; i < n; i++)
            peak = fmax(peak, buf[i]);
        volatile double clip = aems_clip_level(buf, n, 1e-4, 3e-3);
        (void)clip;
        (void)peak;
        double t3 = thread_cpu_s();
        aems_decel_from_a1(res.a1_m_per_s2, n, buf);
        double t4 = thread_cpu_s();
        aems_olc_result olc;
        volatile int olc_rc = aems_olc_compute(buf, n, 1e-4, c.v0_m_per_s,
                                               AEMS_OLC_CFC_DEFAULT, &olc, NULL);
        (void)olc_rc;
        double t5 = thread_cpu_s();
        double dm_peak, dm_clip;
        aems_decel_measures(&cfc, buf, n, 1e-4, 3e-3, &dm_peak, &dm_clip);
        volatile double dm_sink = dm_peak + dm_clip;
        (void)dm_sink;
        double t6 = thread_cpu_s();
        t_d[ok] = t4 - t3;
        t_o[ok] = t5 - t4;
        t_dm[ok] = t6 - t5;
        t_m[ok] = t1 - t0;
        t_a1[ok] = t2 - t1;
        t_f[ok] = t3 - t2;
        steps[ok] = (double)res.stats.steps;
        events[ok] = (double)res.stats.events;
        ok++;
    }
    if (ok) {
        double mm = median(t_m, ok), ma = median(t_a1, ok), mf = median(t_f, ok);
        printf("%s rtol %g, per point, thread CPU time (median of %zu): LMS metrics-only %.1f us, LMS + a1 at 10 kHz %.1f "
               "us, CFC 60 + 3 ms clip %.1f us; steps %.0f, events %.0f\n",
               method == AEMS_LMS_TAYLOR ? "Taylor" : "CVODE Adams", rtol, ok, 1e6 * mm, 1e6 * ma, 1e6 * mf, median(steps, ok), median(events, ok));
        if (n_fail)
            printf("failed runs: %zu of %zu, mean %.1f us each\n", n_fail, samples,
                   1e6 * t_fail / (double)n_fail);
        printf("a1 sampling costs %.0f %% of a run; the filter %.0f %% of a point\n",
               100.0 * (ma - mm) / ma, 100.0 * mf / (ma + mf));
        double md = median(t_d, ok), mo = median(t_o, ok), mdm = median(t_dm, ok);
        printf("the sweep's filtered measures per point (median thread CPU of %zu): -a1/g %.2f "
               "us, OLC (CFC 180) %.2f us, CFC 60 peak + 3 ms clip (aems_decel_measures) %.2f "
               "us; together %.2f us = %.0f %% of LMS + a1\n",
               ok, 1e6 * md, 1e6 * mo, 1e6 * mdm, 1e6 * (md + mo + mdm),
               100.0 * (md + mo + mdm) / ma);
    }
    free(t_d);
    free(t_o);
    free(t_dm);
    free(t_a1);
    free(t_m);
    free(t_f);
    free(steps);
    free(events);
    aems_lms_result_free(&res);
    aems_lms_solver_free(s);
    return 0;
}

/* Issue 13 item 5: one point in each tuning, as medians of thread CPU time over `samples`
 * points spread over the Table 2 grid, in the same process: paper = the LMS run with the
 * sweep's options (metrics + a1 at 10 kHz); crush = the crush tuning of the point with the
 * Table 5 members (root solves, the closing-speed rounds, the last round's run being the
 * point's run, as in the sweep). Neither includes the CFC filter, the clip or the OLC. */
static int crush_breakdown(size_t samples)
{
    aems_lms_solver *s;
    aems_error err;
    if (aems_lms_solver_new(&s, &err) != AEMS_OK) {
        fprintf(stderr, "bench_sweep: %s\n", err.message);
        return -1;
    }
    aems_lms_result res;
    aems_lms_result_init(&res);
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.record_history = 0;
    o.method = AEMS_SWEEP_METHOD;
    o.a1_dt_s = 1e-4;
    static aems_column_input ci;
    aems_column_input_validation(&ci);
    aems_crush_design_options co;
    aems_crush_design_options_default(&co);
    static aems_crush_tuned tu;
    double *tp = malloc(samples * sizeof *tp), *tc = malloc(samples * sizeof *tc);
    double rounds = 0.0;
    size_t ok = 0, settled = 0;
    for (size_t k = 0; tp && tc && k < samples; k++) {
        aems_lms_case c;
        double r = 0.3 + 2.7 * (double)((k * 37) % samples) / (double)samples;
        double g = 0.6 + 1.0 * (double)((k * 101) % samples) / (double)samples;
        aems_lms_case_preliminary(&c, r, g);
        double t0 = thread_cpu_s();
        int rc = aems_lms_solver_run(s, &c, &o, &res, &err);
        double t1 = thread_cpu_s();
        if (rc == AEMS_OK)
            rc = aems_crush_tune_on(s, &res, NULL, &c, &ci, &co, &o, &tu, &err);
        double t2 = thread_cpu_s();
        if (rc != AEMS_OK)
            continue;
        tp[ok] = t1 - t0;
        tc[ok] = t2 - t1;
        rounds += tu.iterations;
        settled += tu.converged;
        ok++;
    }
    if (ok) {
        double mp = median(tp, ok), mc = median(tc, ok);
        printf("one point, thread CPU time (median of %zu): paper tuning (LMS run + a1) %.1f us, "
               "crush tuning from a cold start (root solves, rounds, the point's run) %.1f us = "
               "%.2f x paper; "
               "rounds %.2f on average, %zu settled\n",
               ok, 1e6 * mp, 1e6 * mc, mc / mp, rounds / (double)ok, settled);
    }
    free(tp);
    free(tc);
    aems_lms_result_free(&res);
    aems_lms_solver_free(s);
    return ok ? 0 : -1;
}

int main(int argc, char **argv)
{
    double n_target = argc > 1 ? atof(argv[1]) : 1e6;
    if (!(n_target >= 4)) {
        fprintf(stderr, "usage: bench_sweep [N [THREADS...]]\n");
        return 2;
    }
    int threads[8] = {1, 2}, n_threads = 2;
    if (argc > 2) {
        n_threads = 0;
        for (int i = 2; i < argc && n_threads < 8; i++)
            threads[n_threads++] = atoi(argv[i]);
    }
    /* the 10^6 grid's r axis (step 0.1/37: 1000 values), N/1000 of its gamma rows */
    double k = 37.0, n_r = 27.0 * k + 1.0, n_g = fmax(2.0, round(n_target / n_r));
    aems_sweep_config cfg;
    aems_error err;
    aems_sweep_config_default(&cfg);
    if (aems_sweep_grid_range(&cfg.r, 0.3, 3.0, 0.1 / k, &err) != AEMS_OK ||
        aems_sweep_grid_range(&cfg.gamma, 0.6, 1.6, 1.0 / (n_g - 1.0), &err) != AEMS_OK) {
        fprintf(stderr, "bench_sweep: %s\n", err.message);
        return 3;
    }
    printf("bench_sweep: %zu r (step %.6g, the 10^6 grid's) x %zu gamma (step %.6g) = %zu "
           "points, Table 2 case, t_end 0.1 s, CFC 60 at 10 kHz\n",
           cfg.r.n, 0.1 / k, cfg.gamma.n, 1.0 / (n_g - 1.0), cfg.r.n * cfg.gamma.n);
    static aems_column_input crush_columns;
    aems_column_input_validation(&crush_columns);
    for (int tu = 0; tu < 2; tu++) {
    cfg.crush_columns = tu ? &crush_columns : NULL;
    printf("%s tuning:\n", tu ? "crush" : "paper");
    double rate1 = 0.0;
    for (int t = 0; t < n_threads; t++) {
        aems_sweep_result res;
        aems_sweep_result_init(&res);
        cfg.threads = threads[t];
        double c0 = cpu_s();
        int rc = aems_sweep_run(&cfg, &res, &err);
        double cpu = cpu_s() - c0;
        if (rc != AEMS_OK) {
            fprintf(stderr, "bench_sweep: %s\n", err.message);
            return 3;
        }
        double rate = (double)res.n_points / res.elapsed_s;
        if (t == 0)
            rate1 = rate;
        printf("threads %d: %zu points (%ld LMS runs, %zu failed) in %.2f s = %.0f points/s"
               "  (10^6 points: %.0f s)  speed-up vs first %.2f\n"
               "  CPU %.2f s = %.0f points per CPU-second, %.1f us per point; CPU/wall %.2f\n",
               res.threads_used, res.n_points, res.lms_runs, res.n_run_failed, res.elapsed_s,
               rate, 1e6 / rate, rate / rate1, cpu, (double)res.n_points / cpu,
               1e6 * cpu / (double)res.n_points, cpu / res.elapsed_s);
        /* what 10^6 points take on 2 cores that do nothing else: the CPU time, not the wall
         * time (on a shared machine the wall time also counts the other jobs) */
        double cpu_1e6_s = 1e6 * cpu / (double)res.n_points;
        printf("  10^6 points on 2 dedicated cores (CPU time / 2): %.0f s", 0.5 * cpu_1e6_s);
        if (tu)
            printf("; issue 13's goal, under 60 s: %s", 0.5 * cpu_1e6_s < 60.0 ? "met" : "not met");
        printf("\n");
        if (res.chosen >= 0)
            printf("  chosen r %.6g gamma %.6g (%.4g g)\n", res.points[res.chosen].r,
                   res.points[res.chosen].gamma, res.points[res.chosen].metrics.peak_decel_g);
        if (tu) {
            size_t warm = 0, cycles = 0, rounds = 0;
            for (size_t i = 0; i < res.n_points; i++) {
                warm += (size_t)res.points[i].crush_warm;
                cycles += res.points[i].crush_rounds == AEMS_CRUSH_TUNE_MAX_ITERATIONS;
                rounds += res.points[i].crush_warm ? (size_t)res.points[i].crush_rounds : 0;
            }
            printf("  crush starts: %zu warm (%.2f rounds each), %zu cold, %zu of them never "
                   "settled (cycles of the rounds)\n",
                   warm, warm ? (double)rounds / (double)warm : 0.0, res.n_points - warm, cycles);
        }
        aems_sweep_result_free(&res);
    }
    }
    aems_sweep_config_free(&cfg);
    if (crush_breakdown(2000) != 0 || breakdown(2000, 1e-10, AEMS_LMS_TAYLOR) != 0 || breakdown(2000, 1e-10, AEMS_LMS_ADAMS) != 0 ||
        breakdown(2000, 1e-6, AEMS_LMS_ADAMS) != 0)
        return 3;
    return 0;
}
