/* test_budget.c — the resource budget (aems/budget.h, issue 12 F13): the estimate of a run
 * and of a sweep worked out by hand from the documented per-item costs, the refusal past
 * the budget with the figures in the message, no limit with "none", the parsers of
 * --max-memory and --max-time, and the streamed LMS history (a sink sees exactly the samples
 * a held history keeps, bytewise). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "aems/budget.h"
#include "aems/pipeline.h" /* aems_lms_case_validation: the built-in case */
#include "aems/lms.h"
#include "aems/sweep.h"

static void assert_close(double got, double want, double rel)
{
    if (!(fabs(got - want) <= rel * fabs(want)))
        fail_msg("got %.15g, want %.15g (rel %g)", got, want, rel);
}

#define MIB (1024.0 * 1024.0)

/* One run at t_end 1000 s with a 0.1 ms history and the 10 kHz record (the review's F13
 * case): 10^7 + 1 samples each. Memory 24 MiB + (10^7 + 1)(400 + 40) B = 4.124 GiB; CPU
 * 150 us + (10^7 + 1)(0.1 us + 5 us) = 51.0 s. Refused at the 2 GiB default. */
static void test_run_estimate(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_case_validation(&c);
    c.t_end_s = 1000.0;
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.output_dt_s = 1e-4;
    o.a1_dt_s = 1e-4;
    aems_budget_estimate e;
    aems_budget_estimate_init(&e);
    aems_budget_add_run(&e, &c, &o, 0, 0);
    double n = 1e7 + 1.0;
    assert_close(e.history_samples, n, 1e-12);
    assert_close(e.a1_samples, n, 1e-12);
    assert_close(e.memory_bytes, 24.0 * MIB + n * 440.0, 1e-12);
    assert_close(e.history_bytes, n * 400.0, 1e-12); /* the held history's share */
    assert_close(e.cpu_s, 150e-6 + n * 5.1e-6, 1e-12);
    assert_close(e.wall_s, e.cpu_s, 1e-12);
    aems_budget b;
    aems_budget_default(&b);
    aems_error err;
    assert_int_equal(aems_budget_check(&e, &b, &err), AEMS_EINVAL);
    if (!strstr(err.message, "4.12 GiB of memory") || !strstr(err.message, "1e+07 history") ||
        !strstr(err.message, "budget of 2 GiB") || !strstr(err.message, "--max-memory"))
        fail_msg("message: %s", err.message);
    /* streamed, the history costs no memory: 24 MiB + n 40 B = 405 MiB, within 2 GiB */
    aems_budget_estimate_init(&e);
    aems_budget_add_run(&e, &c, &o, 0, 1);
    assert_close(e.memory_bytes, 24.0 * MIB + n * 40.0, 1e-12);
    assert_true(e.history_bytes == 0.0);
    assert_int_equal(aems_budget_check(&e, &b, &err), AEMS_OK);
    /* no limit */
    aems_budget_estimate_init(&e);
    aems_budget_add_run(&e, &c, &o, 0, 0);
    b.memory_bytes = 0.0;
    assert_int_equal(aems_budget_check(&e, &b, &err), AEMS_OK);
}

/* The built-in case (t_end 0.2 s, 0.1 ms history, 10 kHz record: 2001 samples each) fits
 * easily: 24 MiB + 2001 440 B, 150 us + 2001 5.1 us = 10.4 ms. */
static void test_paper_case_fits(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_case_validation(&c);
    c.t_end_s = 0.2;
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.a1_dt_s = 1e-4;
    aems_budget_estimate e;
    aems_budget_estimate_init(&e);
    aems_budget_add_run(&e, &c, &o, 0, 0);
    assert_close(e.history_samples, 2001.0, 1e-12);
    assert_close(e.cpu_s, 150e-6 + 2001.0 * 5.1e-6, 1e-12);
    aems_budget b;
    aems_budget_default(&b);
    assert_int_equal(aems_budget_check(&e, &b, NULL), AEMS_OK);
}

/* A sweep of 1024 x 1024 points at t_end 999 s on 2 threads (the review's "6 days"):
 * per point 150 us + 9 990 001 x 0.1 us = 1.149 s; with the rule-1 companions 1.25 n runs:
 * CPU 1.25 x 1048576 x 1.149 s = 1.506e6 s, wall that over min(2, cores). */
static void test_sweep_estimate(void **state)
{
    (void)state;
    aems_sweep_config cfg;
    aems_sweep_config_default(&cfg);
    assert_int_equal(aems_sweep_grid_range(&cfg.r, 1.0, 2.023, 0.001, NULL), AEMS_OK);
    assert_int_equal(aems_sweep_grid_range(&cfg.gamma, 0.5, 1.523, 0.001, NULL), AEMS_OK);
    assert_int_equal((int)cfg.r.n, 1024);
    assert_int_equal((int)cfg.gamma.n, 1024);
    cfg.base.t_end_s = 999.0;
    cfg.threads = 2;
    aems_budget_estimate e;
    aems_budget_estimate_init(&e);
    aems_budget_add_sweep(&e, &cfg);
    double n = 1048576.0, a1 = 9990001.0, per_point = 150e-6 + a1 * 1e-7;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    double run_on = cores >= 2 ? 2.0 : 1.0;
    assert_close(e.points, n, 1e-12);
    assert_int_equal(e.threads, 2);
    assert_close(e.cpu_s, 1.25 * n * per_point, 1e-12);
    assert_close(e.wall_s, 1.25 * n * per_point / run_on, 1e-12);
    assert_close(e.memory_bytes,
                 24.0 * MIB + n * (double)sizeof(aems_sweep_point) * 1.5 +
                     2.0 * (2.0 * MIB + a1 * 24.0),
                 1e-12);
    aems_budget b;
    aems_budget_default(&b);
    aems_error err;
    assert_int_equal(aems_budget_check(&e, &b, &err), AEMS_EINVAL);
    if (!strstr(err.message, "days") || !strstr(err.message, "1.05e+06 LMS runs on 2 threads") ||
        !strstr(err.message, "--max-time"))
        fail_msg("message: %s", err.message);
    aems_sweep_config_free(&cfg);
}

static void test_parsers(void **state)
{
    (void)state;
    double v = -1.0;
    assert_int_equal(aems_budget_memory_parse("512M", &v), 0);
    assert_close(v, 512.0 * MIB, 1e-15);
    assert_int_equal(aems_budget_memory_parse("2G", &v), 0);
    assert_close(v, 2048.0 * MIB, 1e-15);
    assert_int_equal(aems_budget_memory_parse("1.5GiB", &v), 0);
    assert_close(v, 1536.0 * MIB, 1e-15);
    assert_int_equal(aems_budget_memory_parse("4096", &v), 0);
    assert_close(v, 4096.0, 1e-15);
    assert_int_equal(aems_budget_memory_parse("none", &v), 0);
    assert_true(v == 0.0);
    assert_int_equal(aems_budget_memory_parse("2X", &v), -1);
    assert_int_equal(aems_budget_memory_parse("-1G", &v), -1);
    assert_int_equal(aems_budget_memory_parse("0", &v), -1);
    assert_int_equal(aems_budget_memory_parse("", &v), -1);
    assert_int_equal(aems_budget_memory_parse("1e400G", &v), -1);
    assert_int_equal(aems_budget_time_parse("90s", &v), 0);
    assert_close(v, 90.0, 1e-15);
    assert_int_equal(aems_budget_time_parse("30min", &v), 0);
    assert_close(v, 1800.0, 1e-15);
    assert_int_equal(aems_budget_time_parse("2h", &v), 0);
    assert_close(v, 7200.0, 1e-15);
    assert_int_equal(aems_budget_time_parse("NONE", &v), 0);
    assert_true(v == 0.0);
    assert_int_equal(aems_budget_time_parse("1d", &v), -1);
    assert_int_equal(aems_budget_time_parse("nan", &v), -1);
}

typedef struct sink_copy {
    aems_lms_sample *s;
    size_t n, cap;
} sink_copy;

static int copy_sample(const aems_lms_sample *s, void *user)
{
    sink_copy *c = user;
    if (c->n == c->cap) {
        c->cap = c->cap ? 2 * c->cap : 256;
        c->s = realloc(c->s, c->cap * sizeof *c->s);
        assert_non_null(c->s);
    }
    c->s[c->n++] = *s;
    return 0;
}

static int refuse_after_10(const aems_lms_sample *s, void *user)
{
    (void)s;
    return ++*(int *)user > 10;
}

/* The history sink sees, bytewise, the samples a held history keeps (events included),
 * the result then holds none; a sink that fails stops the run with AEMS_EIO. */
static void test_history_sink(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_case_validation(&c);
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.output_dt_s = 1e-3;
    aems_lms_result held, streamed;
    aems_lms_result_init(&held);
    aems_lms_result_init(&streamed);
    aems_error err;
    assert_int_equal(aems_lms_simulate(&c, &o, &held, &err), AEMS_OK);
    sink_copy copy = {0};
    o.history_sink = copy_sample;
    o.history_sink_user = &copy;
    assert_int_equal(aems_lms_simulate(&c, &o, &streamed, &err), AEMS_OK);
    assert_true(held.n_history > 200);
    assert_int_equal(streamed.n_history, 0);
    assert_int_equal(copy.n, held.n_history);
    assert_memory_equal(copy.s, held.history, held.n_history * sizeof *held.history);
    assert_memory_equal(&streamed.metrics, &held.metrics, sizeof held.metrics);
    int calls = 0;
    o.history_sink = refuse_after_10;
    o.history_sink_user = &calls;
    assert_int_equal(aems_lms_simulate(&c, &o, &streamed, &err), AEMS_EIO);
    assert_int_equal(calls, 11);
    free(copy.s);
    aems_lms_result_free(&held);
    aems_lms_result_free(&streamed);
}

/* The crush tuning's factors: a single run tunes from a cold start (3 x a paper run's base
 * cost), a sweep point mostly warm from its neighbours (1.6 x, bench_sweep's measured ratio
 * rounded up); the per-sample costs do not change. Table 2 case, t_end 0.1 s. */
static void test_crush_estimates(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_case_validation(&c);
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.record_history = 0;
    o.a1_dt_s = 1e-4;
    aems_budget_estimate paper, crush;
    aems_budget_estimate_init(&paper);
    aems_budget_estimate_init(&crush);
    aems_budget_add_run(&paper, &c, &o, 0, 0);
    aems_budget_add_run(&crush, &c, &o, 1, 0);
    double a1 = floor(c.t_end_s / 1e-4) + 1.0;
    assert_close(paper.cpu_s, 150e-6 + a1 * 1e-7, 1e-12);
    assert_close(crush.cpu_s, 3.0 * 150e-6 + a1 * 1e-7, 1e-12);

    aems_sweep_config cfg;
    aems_sweep_config_default(&cfg);
    assert_int_equal(aems_sweep_grid_range(&cfg.r, 0.3, 3.0, 0.1, NULL), AEMS_OK);
    assert_int_equal(aems_sweep_grid_range(&cfg.gamma, 0.6, 1.6, 0.1, NULL), AEMS_OK);
    static aems_column_input ci;
    aems_column_input_validation(&ci);
    cfg.threads = 1;
    double n = (double)(cfg.r.n * cfg.gamma.n), s = floor(cfg.base.t_end_s / cfg.cfc_dt_s) + 1.0;
    aems_budget_estimate_init(&paper);
    aems_budget_add_sweep(&paper, &cfg);
    cfg.crush_columns = &ci;
    aems_budget_estimate_init(&crush);
    aems_budget_add_sweep(&crush, &cfg);
    assert_close(paper.cpu_s, 1.25 * n * (150e-6 + s * 1e-7), 1e-12);
    assert_close(crush.cpu_s, 1.25 * n * (1.6 * 150e-6 + s * 1e-7), 1e-12);
    cfg.crush_columns = NULL;
    aems_sweep_config_free(&cfg);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_run_estimate),
        cmocka_unit_test(test_paper_case_fits),
        cmocka_unit_test(test_sweep_estimate),
        cmocka_unit_test(test_crush_estimates),
        cmocka_unit_test(test_parsers),
        cmocka_unit_test(test_history_sink),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
