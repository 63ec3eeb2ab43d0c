/* test_lms_sim.c — the LMS simulation on CVODE against the spec's reference rows, the
 * crash-mode threshold, the closed-form elastic solution, the energy balance on a sweep,
 * the solver's failure path, reuse and the uniform a1 samples. */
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

static void assert_abs(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("%s: got %.10g, want %.10g (abs tol %g)", what, got, want, tol);
}

static void run_ok(const aems_lms_case *c, const aems_lms_options *o, aems_lms_result *r)
{
    aems_error err;
    int rc = aems_lms_simulate(c, o, r, &err);
    if (rc != AEMS_OK)
        fail_msg("simulate failed: %s", err.message);
}

/* The spec's reference rows (Table 2 inputs, r 1.6, t_end 0.1 s): x1_max, delta1_max to
 * 1e-6 m, the peak deceleration to 1e-4 g, t_yield,1 to 1e-5 ms and t_full,2 to 1e-6 ms (one
 * unit of the last printed digit), crash mode CM1. */
static void test_reference_rows(void **state)
{
    (void)state;
    const lms_reference_row *rows = lms_reference_rows;
    char msg[256];
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.record_history = 0;
    aems_lms_result r;
    aems_lms_result_init(&r);
    for (size_t i = 0; i < 4; i++) {
        aems_lms_case c;
        aems_lms_case_preliminary(&c, 1.6, rows[i].gamma);
        c.e_restitution = rows[i].e;
        run_ok(&c, &o, &r);
        const aems_lms_metrics *m = &r.metrics;
        if (lms_check_reference_row(&rows[i], m, 1e-6, 1e-4, 1e-5, 1e-6, msg, sizeof msg) != 0)
            fail_msg("row e %g gamma %g: %s", rows[i].e, rows[i].gamma, msg);
        /* the peak is Fp1/(m1 g), reached when k1 first yields */
        assert_abs(m->peak_decel_g, r.tuning.spring[0].fp_N / (c.m1_kg * AEMS_G_M_PER_S2), 1e-6,
                   "peak = Fp1/(m1 g)");
        assert_abs(m->t_peak_decel_s, m->t_yield_s[0], 1e-12, "t_peak = t_yield1");
        assert_true(m->energy_balance_rel <= 1e-8);
        /* delta2 reaches Lc2 exactly (the rigid stop) */
        assert_abs(m->d_max_m[1], c.spring[1].lc_m, 1e-9, "delta2_max");
    }
    aems_lms_result_free(&r);
}

/* Same rows with BDF + dense Newton: the method does not change the answer. */
static void test_reference_rows_bdf(void **state)
{
    (void)state;
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.record_history = 0;
    o.method = AEMS_LMS_BDF;
    aems_lms_result r;
    aems_lms_result_init(&r);
    aems_lms_case c;
    aems_lms_case_preliminary(&c, 1.6, 1.2);
    run_ok(&c, &o, &r);
    assert_abs(r.metrics.x1_max_m, 0.3692526, 1e-6, "x1_max BDF");
    assert_abs(r.metrics.d_max_m[0], 0.1204983, 1e-6, "delta1_max BDF");
    assert_abs(r.metrics.t_full_s[1] * 1e3, 33.520525, 2e-6, "t_full2 BDF");
    aems_lms_result_free(&r);
}

static int crash_mode_at(double r_ratio, double gamma)
{
    aems_lms_case c;
    aems_lms_options o;
    aems_lms_result r;
    aems_lms_case_preliminary(&c, r_ratio, gamma);
    aems_lms_options_default(&o);
    o.record_history = 0;
    aems_lms_result_init(&r);
    run_ok(&c, &o, &r);
    int cm = r.metrics.crash_mode;
    /* the definition: CM2 iff k1 leaves Z1 before k2 reaches full crush */
    int cm2 = isfinite(r.metrics.t_yield_s[0]) &&
              (isnan(r.metrics.t_full_s[1]) || r.metrics.t_yield_s[0] < r.metrics.t_full_s[1]);
    assert_int_equal(cm, cm2 ? 2 : 1);
    aems_lms_result_free(&r);
    return cm;
}

/* The crash-mode change: r = 1.7613 at gamma 1 and 1.7378 at gamma 1.2 (spec); on the
 * paper's grid of step 0.1 the first CM2 point is r = 1.8 for both. */
static void test_crash_mode_threshold(void **state)
{
    (void)state;
    assert_int_equal(crash_mode_at(1.76, 1.0), 1);
    assert_int_equal(crash_mode_at(1.77, 1.0), 2);
    assert_int_equal(crash_mode_at(1.73, 1.2), 1);
    assert_int_equal(crash_mode_at(1.74, 1.2), 2);
    assert_int_equal(crash_mode_at(1.7, 1.0), 1);
    assert_int_equal(crash_mode_at(1.8, 1.0), 2);
    assert_int_equal(crash_mode_at(1.7, 1.2), 1);
    assert_int_equal(crash_mode_at(1.8, 1.2), 2);
}

/* Closed form of the undamped two-mass two-spring system m1 x1'' = -k1 (x1 - x2),
 * m2 x2'' = k1 (x1 - x2) - k2 x2 with x(0) = 0, v(0) = V0 (1, 1): normal modes. */
static void elastic_closed_form(double m1, double m2, double k1, double k2, double v0, double t,
                                double *x1, double *x2)
{
    /* m1 m2 w^4 - (m1 (k1 + k2) + m2 k1) w^2 + k1 k2 = 0 */
    double a = m1 * m2, b = -(m1 * (k1 + k2) + m2 * k1), c = k1 * k2;
    double disc = sqrt(b * b - 4 * a * c);
    double w2[2] = {(-b - disc) / (2 * a), (-b + disc) / (2 * a)};
    *x1 = *x2 = 0.0;
    for (int i = 0; i < 2; i++) {
        double w = sqrt(w2[i]);
        /* mode shape: (k1 - m1 w^2) phi1 = k1 phi2, take phi2 = 1 */
        double p1 = k1 / (k1 - m1 * w2[i]), p2 = 1.0;
        double mnorm = m1 * p1 * p1 + m2 * p2 * p2;
        double amp = (m1 * p1 * v0 + m2 * p2 * v0) / (mnorm * w);
        *x1 += amp * p1 * sin(w * t);
        *x2 += amp * p2 * sin(w * t);
    }
}

/* With gamma large the springs are so stiff that neither leaves Z1: up to the first event
 * (a spring coming unloaded to delta = 0, Z1 -> SEP) the motion is the closed form above;
 * with CVODE (Adams) and with the Taylor series. */
static void elastic_closed_form_check(int method)
{
    aems_lms_case c;
    aems_lms_case_preliminary(&c, 1.0, 200.0);
    c.v0_m_per_s = 2.0;
    c.t_end_s = 0.02;
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.output_dt_s = 1e-5;
    o.method = method;
    aems_lms_result r;
    aems_lms_result_init(&r);
    run_ok(&c, &o, &r);
    assert_true(isnan(r.metrics.t_yield_s[0]) && isnan(r.metrics.t_yield_s[1]));
    assert_true(r.n_events >= 1);
    assert_int_equal(r.events[0].from_mode, AEMS_MODE_Z1);
    assert_int_equal(r.events[0].to_mode, AEMS_MODE_SEP);
    double t1 = r.events[0].t_s;
    const aems_lms_tuning *t = &r.tuning;
    double k1 = t->spring[0].kp_N_per_m, k2 = t->spring[1].kp_N_per_m;
    size_t checked = 0;
    double worst = 0.0;
    for (size_t i = 0; i < r.n_history; i++) {
        const aems_lms_sample *s = &r.history[i];
        if (s->t_s >= t1)
            break;
        double x1, x2;
        elastic_closed_form(t->m1_kg, t->m2_kg, k1, k2, c.v0_m_per_s, s->t_s, &x1, &x2);
        worst = fmax(worst, fmax(fabs(s->x1_m - x1), fabs(s->x2_m - x2)));
        checked++;
    }
    assert_true(checked > 50);
    if (!(worst <= 1e-9))
        fail_msg("elastic phase: max |x - closed form| = %g m", worst);
    /* the first event is the first zero of the crush of that spring in the closed form */
    int j = r.events[0].spring - 1;
    double lo = t1 * 0.5, hi = t1 * 1.5, x1, x2;
    elastic_closed_form(t->m1_kg, t->m2_kg, k1, k2, c.v0_m_per_s, lo, &x1, &x2);
    double glo = j == 0 ? x1 - x2 : x2;
    assert_true(glo > 0.0);
    for (int it = 0; it < 100; it++) {
        double mid = 0.5 * (lo + hi);
        elastic_closed_form(t->m1_kg, t->m2_kg, k1, k2, c.v0_m_per_s, mid, &x1, &x2);
        double g = j == 0 ? x1 - x2 : x2;
        if (g > 0.0)
            lo = mid;
        else
            hi = mid;
    }
    assert_abs(t1, 0.5 * (lo + hi), 1e-10, "first unloading time (s)");
    aems_lms_result_free(&r);
}

static void test_elastic_closed_form(void **state)
{
    (void)state;
    elastic_closed_form_check(AEMS_LMS_ADAMS);
    elastic_closed_form_check(AEMS_LMS_TAYLOR);
}

/* 1/2 m V0^2 = KE + W1 + W2 + impact losses to 1e-8 on a sweep of r, gamma, e. */
static void test_energy_balance_sweep(void **state)
{
    (void)state;
    const double rs[] = {0.3, 0.9, 1.6, 2.3, 3.0};
    const double gs[] = {0.6, 1.0, 1.4};
    const double es[] = {0.0, 0.5, 1.0};
    aems_lms_solver *s;
    assert_int_equal(aems_lms_solver_new(&s, NULL), AEMS_OK);
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.record_history = 0;
    aems_lms_result r;
    aems_lms_result_init(&r);
    double worst = 0.0;
    for (size_t a = 0; a < 5; a++)
        for (size_t b = 0; b < 3; b++)
            for (size_t k = 0; k < 3; k++) {
                aems_lms_case c;
                aems_lms_case_preliminary(&c, rs[a], gs[b]);
                c.e_restitution = es[k];
                aems_error err;
                if (aems_lms_solver_run(s, &c, &o, &r, &err) != AEMS_OK)
                    fail_msg("r %g gamma %g e %g: %s", rs[a], gs[b], es[k], err.message);
                double bal = r.metrics.energy_balance_rel;
                if (!(bal <= 1e-8))
                    fail_msg("r %g gamma %g e %g: energy balance %g", rs[a], gs[b], es[k], bal);
                worst = fmax(worst, bal);
                /* e = 1: impacts lose nothing */
                if (es[k] == 1.0)
                    assert_true(fabs(r.metrics.impact_loss_J) <= 1e-9 * r.metrics.ke0_J);
                /* absorbed = work - stored */
                for (int j = 0; j < 2; j++)
                    assert_abs(r.metrics.absorbed_J[j], r.metrics.work_J[j] - r.metrics.stored_J[j],
                               1e-9 * r.metrics.ke0_J, "absorbed");
            }
    aems_lms_case c;
    aems_lms_case_validation(&c);
    assert_int_equal(aems_lms_solver_run(s, &c, &o, &r, NULL), AEMS_OK);
    assert_true(r.metrics.energy_balance_rel <= 1e-8);
    print_message("energy balance: worst %.2e over 45 cases\n", worst);
    aems_lms_result_free(&r);
    aems_lms_solver_free(s);
}

/* A CVODE failure is AEMS_ESOLVER with the time, the modes and the case in the message, and
 * no partial history. */
static void test_solver_failure(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_case_preliminary(&c, 1.6, 1.2);
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.max_steps = 5;
    aems_lms_result r;
    aems_lms_result_init(&r);
    aems_error err;
    assert_int_equal(aems_lms_simulate(&c, &o, &r, &err), AEMS_ESOLVER);
    assert_int_equal(err.code, AEMS_ESOLVER);
    assert_non_null(strstr(err.message, "t = "));
    assert_non_null(strstr(err.message, "k1 in Z1"));
    assert_non_null(strstr(err.message, "k2 in"));
    assert_non_null(strstr(err.message, "V0 = 10 m/s"));
    assert_non_null(strstr(err.message, "r = 1.6"));
    assert_non_null(strstr(err.message, "CV_TOO_MUCH_WORK"));
    assert_int_equal(r.n_history, 0);
    assert_int_equal(r.n_events, 0);
    /* bad options and cases are EINVAL, naming the field */
    aems_lms_options_default(&o);
    o.rtol = 0.0;
    assert_int_equal(aems_lms_simulate(&c, &o, &r, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "rtol"));
    aems_lms_options_default(&o);
    c.e_restitution = 1.5;
    assert_int_equal(aems_lms_simulate(&c, &o, &r, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "e = 1.5"));
    aems_lms_result_free(&r);
}

/* A reused solver and result give exactly what a fresh one gives. */
static void test_solver_reuse(void **state)
{
    (void)state;
    aems_lms_solver *s;
    assert_int_equal(aems_lms_solver_new(&s, NULL), AEMS_OK);
    aems_lms_options o;
    aems_lms_options_default(&o);
    aems_lms_case a, b;
    aems_lms_case_preliminary(&a, 1.6, 1.2);
    aems_lms_case_validation(&b);
    aems_lms_result r1, r2;
    aems_lms_result_init(&r1);
    aems_lms_result_init(&r2);
    run_ok(&a, &o, &r1);
    assert_int_equal(aems_lms_solver_run(s, &b, &o, &r2, NULL), AEMS_OK);
    o.method = AEMS_LMS_BDF;
    assert_int_equal(aems_lms_solver_run(s, &a, &o, &r2, NULL), AEMS_OK);
    o.method = AEMS_LMS_ADAMS;
    assert_int_equal(aems_lms_solver_run(s, &a, &o, &r2, NULL), AEMS_OK);
    assert_true(r1.metrics.x1_max_m == r2.metrics.x1_max_m);
    assert_true(r1.metrics.t_full_s[1] == r2.metrics.t_full_s[1]);
    assert_true(r1.metrics.energy_balance_rel == r2.metrics.energy_balance_rel);
    assert_int_equal(r1.n_history, r2.n_history);
    assert_int_equal(r1.n_events, r2.n_events);
    assert_int_equal(r1.stats.steps, r2.stats.steps);
    assert_memory_equal(r1.history, r2.history, r1.n_history * sizeof *r1.history);
    aems_lms_result_free(&r1);
    aems_lms_result_free(&r2);
    aems_lms_solver_free(s);
}

/* The uniform a1 array (for the CFC 60 filter) equals the history's a1 at the same times,
 * also when the history is off; it holds floor(t_end/dt) + 1 samples. */
static void test_a1_uniform(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_case_preliminary(&c, 1.6, 1.2);
    aems_lms_options o;
    aems_lms_options_default(&o);
    o.output_dt_s = 1e-4;
    o.a1_dt_s = 1e-4;
    aems_lms_result h, f;
    aems_lms_result_init(&h);
    aems_lms_result_init(&f);
    run_ok(&c, &o, &h);
    o.record_history = 0;
    run_ok(&c, &o, &f);
    assert_int_equal(f.n_history, 0);
    assert_int_equal(f.n_a1, 1001);
    assert_int_equal(h.n_a1, 1001);
    assert_true(f.a1_dt_s == 1e-4);
    assert_true(f.a1_m_per_s2[0] == 0.0);
    size_t matched = 0;
    double peak = 0.0;
    for (size_t i = 0; i < h.n_history; i++) {
        const aems_lms_sample *s = &h.history[i];
        if (s->is_event)
            continue;
        size_t k = (size_t)llround(s->t_s / 1e-4);
        if (fabs((double)k * 1e-4 - s->t_s) > 1e-12 || k >= f.n_a1)
            continue;
        assert_abs(f.a1_m_per_s2[k], s->a1_m_per_s2, 1e-9 * 400.0, "a1 sample");
        /* a1 = -F1/m1 while k1 is not locked */
        if (s->mode[0] != AEMS_MODE_LOCK && s->mode[1] != AEMS_MODE_LOCK)
            assert_abs(s->a1_m_per_s2, -s->f_N[0] / c.m1_kg, 1e-9 * 400.0, "a1 = -F1/m1");
        matched++;
    }
    assert_true(matched >= 1000);
    for (size_t k = 0; k < f.n_a1; k++)
        peak = fmax(peak, -f.a1_m_per_s2[k] / AEMS_G_M_PER_S2);
    assert_true(peak <= f.metrics.peak_decel_g + 1e-9);
    assert_true(peak > 0.8 * f.metrics.peak_decel_g);
    aems_lms_result_free(&h);
    aems_lms_result_free(&f);
}

/* History: starts at t = 0 with V0, ends at t_end, times non-decreasing, every event has a
 * sample, and before the first impact KE + W1 + W2 = 1/2 m V0^2 at every sample. */
static void test_history(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_case_preliminary(&c, 1.6, 1.0);
    aems_lms_options o;
    aems_lms_options_default(&o);
    aems_lms_result r;
    aems_lms_result_init(&r);
    run_ok(&c, &o, &r);
    assert_true(r.n_history > 1000);
    assert_true(r.history[0].t_s == 0.0 && r.history[0].v1_m_per_s == 10.0);
    assert_abs(r.history[r.n_history - 1].t_s, c.t_end_s, 1e-15, "last sample");
    size_t n_ev = 0;
    double ke0 = r.metrics.ke0_J, t_imp = r.metrics.t_full_s[1];
    for (size_t i = 0; i < r.n_history; i++) {
        const aems_lms_sample *s = &r.history[i];
        if (i)
            assert_true(s->t_s >= r.history[i - 1].t_s);
        n_ev += s->is_event;
        if (s->t_s < t_imp)
            assert_abs(s->ke_J + s->work_J[0] + s->work_J[1], ke0, 1e-8 * ke0, "energy");
        for (int j = 0; j < 2; j++)
            if (s->mode[j] != AEMS_MODE_SEP && s->mode[j] != AEMS_MODE_LOCK)
                assert_abs(s->stored_J[j],
                           s->f_N[j] * s->f_N[j] / (2 * r.tuning.spring[j].kp_N_per_m), 1e-9,
                           "stored");
    }
    assert_true(n_ev >= 1);
    assert_int_equal(r.stats.events, (long)r.n_events);
    assert_true(r.stats.steps > 0 && r.stats.rhs_evals >= r.stats.steps);
    assert_int_equal(r.stats.reinits, n_ev);
    aems_lms_result_free(&r);
}

/* Two results of the same run are the same bit for bit: metrics, stats, history, events and
 * the a1 record. */
static void assert_same_run(const aems_lms_result *a, const aems_lms_result *b)
{
    assert_memory_equal(&a->metrics, &b->metrics, sizeof a->metrics);
    assert_memory_equal(&a->stats, &b->stats, sizeof a->stats);
    assert_int_equal(a->n_history, b->n_history);
    assert_memory_equal(a->history, b->history, a->n_history * sizeof *a->history);
    assert_int_equal(a->n_events, b->n_events);
    for (size_t i = 0; i < a->n_events; i++) { /* field by field: the struct has padding */
        const aems_lms_event *x = &a->events[i], *y = &b->events[i];
        assert_true(x->t_s == y->t_s && x->impact_loss_J == y->impact_loss_J);
        assert_true(x->spring == y->spring && x->from_mode == y->from_mode &&
                    x->to_mode == y->to_mode);
    }
    assert_int_equal(a->n_a1, b->n_a1);
    assert_memory_equal(a->a1_m_per_s2, b->a1_m_per_s2, a->n_a1 * sizeof *a->a1_m_per_s2);
}

/* stop_when_crushing = AEMS_LMS_PAUSE_WHEN_CRUSHING (issue 13 item 5): the run pauses at the
 * first event after which both springs have crushed, with the part a stopped run gives (same
 * history), and resumed it is the whole run bit for bit (Taylor and CVODE Adams, history and
 * a1 samples on); a run on the solver in between discards the pause; a case where one spring
 * never yields runs to t_end unpaused; resume without a pause is AEMS_EINVAL. */
static void test_pause_resume(void **state)
{
    (void)state;
    aems_lms_solver *s;
    assert_int_equal(aems_lms_solver_new(&s, NULL), AEMS_OK);
    aems_lms_case c, never;
    aems_lms_case_preliminary(&c, 1.6, 1.2); /* CM2: both springs crush */
    aems_lms_case_validation(&never);        /* Table 4 to 0.1 s: k1 never yields */
    never.t_end_s = 0.1;
    aems_lms_result whole, part, paused;
    aems_lms_result_init(&whole);
    aems_lms_result_init(&part);
    aems_lms_result_init(&paused);
    aems_error err;
    const int methods[2] = {AEMS_LMS_TAYLOR, AEMS_LMS_ADAMS};
    for (int k = 0; k < 2; k++) {
        aems_lms_options o;
        aems_lms_options_default(&o);
        o.method = methods[k];
        o.output_dt_s = 0.0;
        o.a1_dt_s = 1e-4;
        assert_int_equal(aems_lms_solver_run(s, &c, &o, &whole, NULL), AEMS_OK);
        assert_int_equal(aems_lms_solver_paused(s), 0);
        aems_lms_options op = o;
        op.stop_when_crushing = 1;
        assert_int_equal(aems_lms_solver_run(s, &c, &op, &part, NULL), AEMS_OK);
        op.stop_when_crushing = AEMS_LMS_PAUSE_WHEN_CRUSHING;
        assert_int_equal(aems_lms_solver_run(s, &c, &op, &paused, NULL), AEMS_OK);
        assert_int_equal(aems_lms_solver_paused(s), 1);
        assert_int_equal(paused.n_history, part.n_history);
        assert_memory_equal(paused.history, part.history, part.n_history * sizeof *part.history);
        assert_true(paused.n_history < whole.n_history && paused.n_a1 < whole.n_a1);
        assert_int_equal(aems_lms_solver_resume(s, &part, &err), AEMS_EINVAL); /* not its run */
        assert_int_equal(aems_lms_solver_resume(s, &paused, NULL), AEMS_OK);
        assert_int_equal(aems_lms_solver_paused(s), 0);
        assert_same_run(&paused, &whole);
        assert_int_equal(aems_lms_solver_resume(s, &paused, &err), AEMS_EINVAL);
        assert_non_null(strstr(err.message, "no paused run"));
        /* another run in between discards the pause */
        assert_int_equal(aems_lms_solver_run(s, &c, &op, &paused, NULL), AEMS_OK);
        assert_int_equal(aems_lms_solver_run(s, &c, &o, &part, NULL), AEMS_OK);
        assert_int_equal(aems_lms_solver_paused(s), 0);
        assert_int_equal(aems_lms_solver_resume(s, &paused, NULL), AEMS_EINVAL);
        /* one spring never yields: to t_end, as the unpaused run */
        assert_int_equal(aems_lms_solver_run(s, &never, &o, &whole, NULL), AEMS_OK);
        assert_true(isnan(whole.metrics.t_yield_s[0]));
        assert_int_equal(aems_lms_solver_run(s, &never, &op, &paused, NULL), AEMS_OK);
        assert_int_equal(aems_lms_solver_paused(s), 0);
        assert_same_run(&paused, &whole);
    }
    aems_lms_result_free(&whole);
    aems_lms_result_free(&part);
    aems_lms_result_free(&paused);
    aems_lms_solver_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reference_rows),
        cmocka_unit_test(test_reference_rows_bdf),
        cmocka_unit_test(test_crash_mode_threshold),
        cmocka_unit_test(test_elastic_closed_form),
        cmocka_unit_test(test_energy_balance_sweep),
        cmocka_unit_test(test_solver_failure),
        cmocka_unit_test(test_solver_reuse),
        cmocka_unit_test(test_a1_uniform),
        cmocka_unit_test(test_history),
        cmocka_unit_test(test_pause_resume),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
