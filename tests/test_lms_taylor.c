/* test_lms_taylor.c — the exact-flow Taylor integrator (AEMS_LMS_TAYLOR, src/lms_taylor.c)
 * against the independent exact reference (tests/lms_exact.c) and against CVODE: it must
 * reach the reference's accuracy (nm and sub-ns where CVODE at rtol 1e-10 reaches ~10 nm),
 * the same events, the spec's rows, the closed-form elastic case, and fail cleanly. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "aems/pipeline.h"
#include "aems/lms.h"
#include "lms_check.h"
#include "lms_exact.h"

static void taylor_options(aems_lms_options *o)
{
    aems_lms_options_default(o);
    o->method = AEMS_LMS_TAYLOR;
}

/* Every case: history within 1e-9 m of the exact one, the same events (spring, modes) at
 * the same times until a bounce tail below 1 mJ, metrics to 1e-9 m / 1e-10 s, energy
 * balance to 1e-12. */
static void test_taylor_vs_exact(void **state)
{
    (void)state;
    static lms_exact_result x;
    aems_lms_options o;
    taylor_options(&o);
    aems_lms_result r;
    aems_lms_result_init(&r);
    for (size_t i = 0; i < (size_t)LMS_CHECK_N_CASES; i++) {
        aems_lms_case c;
        lms_check_make_case(&lms_check_cases[i], &c);
        aems_error err;
        if (aems_lms_simulate(&c, &o, &r, &err) != AEMS_OK)
            fail_msg("%s: %s", lms_check_cases[i].name, err.message);
        assert_int_equal(lms_exact_run(&c, 1e-4, &x), 0);
        double e = lms_check_history_error(&r, &x, NULL);
        print_message("%-40s max |dx| %.2e m, events %zu / exact %zu, balance %.1e, %ld steps\n",
                      lms_check_cases[i].name, e, r.n_events, x.n_events, r.metrics.energy_balance_rel,
                      r.stats.steps);
        if (!(e <= 1e-9))
            fail_msg("%s: Taylor history off the exact one by %g m", lms_check_cases[i].name, e);
        /* first yields and hard impacts (fast crossings) to the spec's 1e-10 s; the rest as
         * well as their conditioning allows: a reload that only grazes the envelope
         * (UNL -> Z2 -> UNL at once) moves by sqrt(position error / acceleration) */
        char msg[256];
        if (lms_check_events(&r, &x, 1e-10, 1e-7, 1e-9 * r.metrics.ke0_J, msg, sizeof msg) != 0)
            fail_msg("%s: %s", lms_check_cases[i].name, msg);
        const aems_lms_metrics *m = &r.metrics;
        if (lms_check_metrics(m, &x.metrics, 1e-9, 1e-8, 1e-10, 1e-9, msg, sizeof msg) != 0)
            fail_msg("%s: %s", lms_check_cases[i].name, msg);
        if (!(m->energy_balance_rel <= 1e-12))
            fail_msg("%s: energy balance %g", lms_check_cases[i].name, m->energy_balance_rel);
        lms_exact_free(&x);
    }
    aems_lms_result_free(&r);
}

/* The spec's reference rows (Table 2 inputs, e = 0.5 and 0) to the printed digits. */
static void test_taylor_reference_rows(void **state)
{
    (void)state;
    const lms_reference_row *rows = lms_reference_rows;
    char msg[256];
    aems_lms_options o;
    taylor_options(&o);
    o.record_history = 0;
    aems_lms_result r;
    aems_lms_result_init(&r);
    for (size_t i = 0; i < 4; i++) {
        aems_lms_case c;
        aems_lms_case_preliminary(&c, 1.6, rows[i].gamma);
        c.e_restitution = rows[i].e;
        assert_int_equal(aems_lms_simulate(&c, &o, &r, NULL), AEMS_OK);
        if (lms_check_reference_row(&rows[i], &r.metrics, 0.5e-7, 0.5e-5, 0.5e-5, 0.5e-6, msg,
                                    sizeof msg) != 0)
            fail_msg("Taylor, row e %g gamma %g: %s", rows[i].e, rows[i].gamma, msg);
    }
    /* the crash-mode change between r = 1.76 and 1.77 at gamma = 1 (spec: 1.7613) */
    aems_lms_case c;
    aems_lms_case_preliminary(&c, 1.76, 1.0);
    assert_int_equal(aems_lms_simulate(&c, &o, &r, NULL), AEMS_OK);
    assert_int_equal(r.metrics.crash_mode, 1);
    aems_lms_case_preliminary(&c, 1.77, 1.0);
    assert_int_equal(aems_lms_simulate(&c, &o, &r, NULL), AEMS_OK);
    assert_int_equal(r.metrics.crash_mode, 2);
    aems_lms_result_free(&r);
}

/* The uniform a1 array (the sweep's CFC 60 input) equals the history's a1 at the same
 * times: both come from the series of the step. */
static void test_taylor_samples_agree(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_case_preliminary(&c, 1.6, 1.2);
    aems_lms_options o;
    taylor_options(&o);
    o.a1_dt_s = 1e-4;
    aems_lms_result r;
    aems_lms_result_init(&r);
    assert_int_equal(aems_lms_simulate(&c, &o, &r, NULL), AEMS_OK);
    assert_true(r.n_a1 == 1001);
    size_t checked = 0;
    for (size_t i = 0; i < r.n_history; i++) {
        const aems_lms_sample *s = &r.history[i];
        if (s->is_event)
            continue;
        size_t k = (size_t)llround(s->t_s / 1e-4);
        if (k < r.n_a1 && fabs((double)k * 1e-4 - s->t_s) < 1e-12) {
            if (!(fabs(s->a1_m_per_s2 - r.a1_m_per_s2[k]) <= 1e-6 * (1.0 + fabs(s->a1_m_per_s2))))
                fail_msg("a1 at t = %g: history %.12g, array %.12g", s->t_s, s->a1_m_per_s2,
                         r.a1_m_per_s2[k]);
            checked++;
        }
    }
    assert_true(checked >= 990);
    aems_lms_result_free(&r);
}

/* The Table 2 grid at rho 0.25: Taylor and CVODE (default rtol 1e-10) agree on the crash
 * mode everywhere and on x1_max to 1e-7 m; Taylor closes every energy balance to 1e-12. */
static void test_taylor_grid_vs_cvode(void **state)
{
    (void)state;
    aems_lms_solver *s;
    assert_int_equal(aems_lms_solver_new(&s, NULL), AEMS_OK);
    aems_lms_options ot, oc;
    taylor_options(&ot);
    ot.record_history = 0;
    ot.a1_dt_s = 1e-4;
    aems_lms_options_default(&oc);
    oc.record_history = 0;
    aems_lms_result rt, rc;
    aems_lms_result_init(&rt);
    aems_lms_result_init(&rc);
    double worst_x = 0.0, worst_bal = 0.0;
    long steps_t = 0, steps_c = 0;
    for (int i = 3; i <= 30; i++)
        for (int k = 6; k <= 16; k++) {
            aems_lms_case c;
            aems_lms_case_preliminary(&c, 0.1 * i, 0.1 * k);
            aems_error err;
            if (aems_lms_solver_run(s, &c, &ot, &rt, &err) != AEMS_OK)
                fail_msg("Taylor r %g gamma %g: %s", c.r, c.gamma, err.message);
            if (aems_lms_solver_run(s, &c, &oc, &rc, &err) != AEMS_OK)
                fail_msg("CVODE r %g gamma %g: %s", c.r, c.gamma, err.message);
            if (rt.metrics.crash_mode != rc.metrics.crash_mode)
                fail_msg("r %g gamma %g: Taylor CM%d, CVODE CM%d", c.r, c.gamma,
                         rt.metrics.crash_mode, rc.metrics.crash_mode);
            worst_x = fmax(worst_x, fabs(rt.metrics.x1_max_m - rc.metrics.x1_max_m));
            worst_bal = fmax(worst_bal, rt.metrics.energy_balance_rel);
            steps_t += rt.stats.steps;
            steps_c += rc.stats.steps;
        }
    print_message("grid: worst |x1_max Taylor - CVODE| %.2e m, worst Taylor balance %.1e, steps "
                  "%ld vs CVODE %ld\n", worst_x, worst_bal, steps_t, steps_c);
    assert_true(worst_x <= 1e-7);
    assert_true(worst_bal <= 1e-12);
    assert_true(steps_t < steps_c / 4);
    aems_lms_result_free(&rt);
    aems_lms_result_free(&rc);
    aems_lms_solver_free(s);
}

/* 300 random cases far outside the paper's (r 0.2-4, gamma 0.5-3, rho 0.03-1, e 0-1 with a
 * quarter plastic, V0 1-20 m/s, Lc 0.1-0.8 m, t_end 0.05-0.3 s; a fixed LCG, so the same
 * cases every run, with any compiler): every run succeeds and agrees with the exact reference
 * on the crash mode, x1_max to 1e-9 m and the final kinetic energy to 1e-6 of 1/2 m V0^2, and
 * closes its energy balance to 1e-12. Light engines pressed into the barrier bounce, lock and release there
 * here, the cases that once chattered (missed grazing arrivals, bounces fed by the arming
 * offset). */
static double lcg_uniform(unsigned long long *st, double a, double b)
{
    *st = *st * 6364136223846793005ULL + 1442695040888963407ULL;
    return a + (b - a) * (double)(*st >> 11) / 9007199254740992.0;
}

static void test_taylor_random_cases(void **state)
{
    (void)state;
    static lms_exact_result x;
    aems_lms_solver *s;
    assert_int_equal(aems_lms_solver_new(&s, NULL), AEMS_OK);
    aems_lms_options o;
    taylor_options(&o);
    o.record_history = 0;
    aems_lms_result r;
    aems_lms_result_init(&r);
    unsigned long long st = 20261212ULL;
    int n = 0;
    double worst = 0.0;
    while (n < 300) {
        aems_lms_case c;
        double r_draw = lcg_uniform(&st, 0.2, 4.0); /* one draw a statement: the same cases */
        double g_draw = lcg_uniform(&st, 0.5, 3.0); /* whatever order a compiler gives args */
        aems_lms_case_preliminary(&c, r_draw, g_draw);
        c.rho = lcg_uniform(&st, 0.03, 1.0);
        double e = lcg_uniform(&st, 0.0, 1.0);
        c.e_restitution = lcg_uniform(&st, 0.0, 1.0) < 0.25 ? 0.0 : e;
        c.v0_m_per_s = lcg_uniform(&st, 1.0, 20.0);
        c.spring[0].lc_m = lcg_uniform(&st, 0.1, 0.6);
        c.spring[1].lc_m = lcg_uniform(&st, 0.1, 0.8);
        c.t_end_s = lcg_uniform(&st, 0.05, 0.3);
        if (aems_lms_case_check(&c, NULL) != AEMS_OK || lms_exact_run(&c, 0.0, &x) != 0)
            continue;
        aems_error err;
        if (aems_lms_solver_run(s, &c, &o, &r, &err) != AEMS_OK)
            fail_msg("case %d (r %g gamma %g rho %g e %g V0 %g Lc %g/%g t_end %g): %s", n, c.r,
                     c.gamma, c.rho, c.e_restitution, c.v0_m_per_s, c.spring[0].lc_m,
                     c.spring[1].lc_m, c.t_end_s, err.message);
        /* KE at t_end to 1e-6 of 1/2 m V0^2, not to rounding: a spring that comes back to its
         * stop only to graze it (closer than ~1e-13 m) may count as a contact for one
         * solution and not the other (with e = 0 that contact locks and releases at once) */
        double dx = fabs(r.metrics.x1_max_m - x.metrics.x1_max_m);
        double dke = fabs(r.metrics.ke_end_J - x.metrics.ke_end_J) / r.metrics.ke0_J;
        if (r.metrics.crash_mode != x.metrics.crash_mode || !(dx <= 1e-9) || !(dke <= 1e-6) ||
            !(r.metrics.energy_balance_rel <= 1e-12))
            fail_msg("case %d (r %g gamma %g rho %g e %g V0 %g): CM%d/%d, x1_max off %g m, KE "
                     "at t_end off %g of 1/2 m V0^2, balance %g", n, c.r, c.gamma, c.rho,
                     c.e_restitution, c.v0_m_per_s, r.metrics.crash_mode, x.metrics.crash_mode,
                     dx, dke, r.metrics.energy_balance_rel);
        worst = fmax(worst, dx);
        n++;
    }
    print_message("300 random cases: worst |x1_max - exact| %.1e m\n", worst);
    aems_lms_result_free(&r);
    aems_lms_solver_free(s);
}

/* max_steps reached: AEMS_ESOLVER naming the Taylor series and the case, no partial history;
 * an unknown method is refused before anything runs. */
static void test_taylor_failures(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_case_validation(&c);
    aems_lms_options o;
    taylor_options(&o);
    o.max_steps = 2;
    aems_lms_result r;
    aems_lms_result_init(&r);
    aems_error err;
    assert_int_equal(aems_lms_simulate(&c, &o, &r, &err), AEMS_ESOLVER);
    assert_non_null(strstr(err.message, "Taylor series: more than max_steps"));
    assert_non_null(strstr(err.message, "V0 = 10 m/s"));
    assert_int_equal(r.n_history, 0);
    assert_int_equal(r.n_events, 0);
    o.max_steps = 100000;
    o.method = 3;
    assert_int_equal(aems_lms_simulate(&c, &o, &r, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "method = 3"));
    aems_lms_result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_taylor_vs_exact),
        cmocka_unit_test(test_taylor_reference_rows),
        cmocka_unit_test(test_taylor_samples_agree),
        cmocka_unit_test(test_taylor_grid_vs_cvode),
        cmocka_unit_test(test_taylor_random_cases),
        cmocka_unit_test(test_taylor_failures),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
