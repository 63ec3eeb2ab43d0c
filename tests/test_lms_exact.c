/* test_lms_exact.c — CVODE histories against the independent exact piecewise reference
 * (tests/lms_exact.c) on a set of cases covering every mode, and the reference itself
 * against the spec's rows (it must reproduce them to the printed digits). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "aems/lms.h"
#include "lms_check.h"
#include "lms_exact.h"

static const char *current = "";

static void assert_abs(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("%s: %s: got %.12g, want %.12g (abs tol %g)", current, what, got, want, tol);
}

/* CVODE (default options, rtol 1e-10) within 1e-6 m of the exact solution on every case;
 * the same event sequence (up to the end of a bouncing sequence, where the exact solution
 * resolves bounces below the integrator's position tolerance) at the same times. */
static void test_cvode_vs_exact(void **state)
{
    (void)state;
    static lms_exact_result x;
    aems_lms_options o;
    aems_lms_options_default(&o);
    aems_lms_result r;
    aems_lms_result_init(&r);
    for (size_t i = 0; i < (size_t)LMS_CHECK_N_CASES; i++) {
        aems_lms_case c;
        lms_check_make_case(&lms_check_cases[i], &c);
        current = lms_check_cases[i].name;
        aems_error err;
        if (aems_lms_simulate(&c, &o, &r, &err) != AEMS_OK)
            fail_msg("%s: %s", lms_check_cases[i].name, err.message);
        assert_int_equal(lms_exact_run(&c, 1e-4, &x), 0);
        assert_int_equal(x.n_y, (size_t)llround(c.t_end_s / 1e-4) + 1);
        double t_at, e = lms_check_history_error(&r, &x, &t_at);
        print_message("%-40s max |dx| %.2e m (t %.4f s), events %zu / exact %zu\n", lms_check_cases[i].name,
                      e, t_at, r.n_events, x.n_events);
        if (!(e <= 1e-6))
            fail_msg("%s: CVODE history off the exact one by %g m at t = %g s", lms_check_cases[i].name, e,
                     t_at);
        /* events: same spring, modes, and time until the first divergence, which may only
         * be inside a bounce sequence of impacts smaller than 1e-3 J. An event time is as
         * good as the position error over the crossing speed: first yields and hard impacts
         * (fast crossings) to 1e-8 s; turning points (delta-dot = 0), reloads
         * (near-grazing), slow re-contacts and the late bounces to 1e-6 s */
        char msg[256];
        if (lms_check_events(&r, &x, 1e-8, 1e-6, 1e-6 * r.metrics.ke0_J, msg, sizeof msg) != 0)
            fail_msg("%s: %s", lms_check_cases[i].name, msg);
        if (lms_check_metrics(&r.metrics, &x.metrics, 1e-6, 1e-6, 1e-8, 1e-6, msg, sizeof msg) != 0)
            fail_msg("%s: %s", lms_check_cases[i].name, msg);
        const aems_lms_metrics *q = &x.metrics;
        /* the reference closes its own energy balance to rounding */
        assert_true(q->energy_balance_rel <= 1e-12);
        lms_exact_free(&x);
    }
    aems_lms_result_free(&r);
}

/* The exact reference reproduces the spec's rows to half a unit of every printed digit. */
static void test_exact_reference_rows(void **state)
{
    (void)state;
    const lms_reference_row *rows = lms_reference_rows;
    char msg[256];
    static lms_exact_result x;
    for (size_t i = 0; i < 4; i++) {
        aems_lms_case c;
        aems_lms_case_preliminary(&c, 1.6, rows[i].gamma);
        c.e_restitution = rows[i].e;
        assert_int_equal(lms_exact_run(&c, 0.0, &x), 0);
        if (lms_check_reference_row(&rows[i], &x.metrics, 0.5e-7, 0.5e-5, 0.5e-5, 0.5e-6, msg,
                                    sizeof msg) != 0)
            fail_msg("exact reference, row e %g gamma %g: %s", rows[i].e, rows[i].gamma, msg);
    }
}

/* The looser tolerance a sweep may use: rtol 1e-6 stays within 2e-5 m of the exact solution
 * (measured 1.3e-5 m; the spec: "reproduced to a few um") and keeps the crash mode. */
static void test_cvode_rtol_1e6(void **state)
{
    (void)state;
    static lms_exact_result x;
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.rtol = 1e-6;
    aems_lms_result r;
    aems_lms_result_init(&r);
    for (size_t i = 0; i < 4; i++) {
        aems_lms_case c;
        lms_check_make_case(&lms_check_cases[i], &c);
        assert_int_equal(aems_lms_simulate(&c, &o, &r, NULL), AEMS_OK);
        assert_int_equal(lms_exact_run(&c, 1e-4, &x), 0);
        double t_at, e = lms_check_history_error(&r, &x, &t_at);
        print_message("rtol 1e-6 %-30s max |dx| %.2e m, x1_max off by %.2e m\n", lms_check_cases[i].name, e,
                      fabs(r.metrics.x1_max_m - x.metrics.x1_max_m));
        /* with e = 0 the engine grazes its stop again near 73 ms; whether that counts as a
         * contact is decided by micrometres, so only the e = 0.5 histories are compared */
        if (lms_check_cases[i].e > 0.0)
            assert_true(e <= 2e-5);
        assert_abs(r.metrics.x1_max_m, x.metrics.x1_max_m, 2e-5, "x1_max at rtol 1e-6");
        assert_int_equal(r.metrics.crash_mode, x.metrics.crash_mode);
        lms_exact_free(&x);
    }
    aems_lms_result_free(&r);
}

/* The paper's Table 2 grid (r 0.3..3.0 step 0.1, gamma 0.6..1.6 step 0.1) at rho 0.25 and
 * at rho 0.05 (a light engine ping-pongs between barrier and payload once both strokes are
 * used up: the alternating impacts must be resolved, not fail as a Zeno sequence): every
 * run succeeds, closes its energy balance to 1e-8, and agrees with the exact reference on
 * the crash mode and on x1_max to 1e-6 m. */
static void test_grid_vs_exact(void **state)
{
    (void)state;
    static lms_exact_result x;
    aems_lms_solver *s;
    assert_int_equal(aems_lms_solver_new(&s, NULL), AEMS_OK);
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.record_history = 0;
    o.a1_dt_s = 1e-4; /* the sweep's configuration */
    aems_lms_result r;
    aems_lms_result_init(&r);
    static const double rhos[] = {0.25, 0.05};
    int n = 0, cm2 = 0;
    double worst_x = 0.0, worst_bal = 0.0;
    for (int a = 0; a < 2; a++)
        for (int i = 3; i <= 30; i++)
            for (int k = 6; k <= 16; k++) {
                aems_lms_case c;
                aems_lms_case_preliminary(&c, 0.1 * i, 0.1 * k);
                c.rho = rhos[a];
                aems_error err;
                if (aems_lms_solver_run(s, &c, &o, &r, &err) != AEMS_OK)
                    fail_msg("r %g gamma %g rho %g: %s", c.r, c.gamma, c.rho, err.message);
                if (lms_exact_run(&c, 0.0, &x) != 0)
                    fail_msg("exact reference failed at r %g gamma %g rho %g", c.r, c.gamma, c.rho);
                if (r.metrics.crash_mode != x.metrics.crash_mode)
                    fail_msg("r %g gamma %g rho %g: crash mode CM%d, exact CM%d", c.r, c.gamma,
                             c.rho, r.metrics.crash_mode, x.metrics.crash_mode);
                if (!(r.metrics.energy_balance_rel <= 1e-8))
                    fail_msg("r %g gamma %g rho %g: energy balance %g", c.r, c.gamma, c.rho,
                             r.metrics.energy_balance_rel);
                worst_x = fmax(worst_x, fabs(r.metrics.x1_max_m - x.metrics.x1_max_m));
                worst_bal = fmax(worst_bal, r.metrics.energy_balance_rel);
                cm2 += r.metrics.crash_mode == 2;
                n++;
            }
    print_message("grid: %d runs, %d CM2, worst |x1_max - exact| %.2e m, worst balance %.2e\n", n,
                  cm2, worst_x, worst_bal);
    assert_true(worst_x <= 1e-6);
    assert_true(cm2 > 0 && cm2 < n);
    /* the ping-pong case itself: both springs end at their stop with many impacts */
    aems_lms_case c;
    aems_lms_case_preliminary(&c, 1.2, 0.7);
    c.rho = 0.05;
    assert_int_equal(aems_lms_solver_run(s, &c, &o, &r, NULL), AEMS_OK);
    assert_true(isfinite(r.metrics.t_full_s[0]) && isfinite(r.metrics.t_full_s[1]));
    assert_true(r.metrics.n_impacts > 20);
    aems_lms_result_free(&r);
    aems_lms_solver_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cvode_vs_exact),
        cmocka_unit_test(test_exact_reference_rows),
        cmocka_unit_test(test_cvode_rtol_1e6),
        cmocka_unit_test(test_grid_vs_exact),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
