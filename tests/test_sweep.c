/* test_sweep.c — the AEMS sweep on the paper's studies (spec lms-model.md "Choosing r and
 * γ", paper §3.1): the Table 2 grid choice and runner-up, the crash-mode change, the CFC 60
 * peak, the ρ study, the V0 study with re-tuned springs, rule 1's companion runs, identical
 * output for 1 and 2 threads, and configuration errors. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "aems/sweep.h"

static void assert_close(double got, double want, double tol)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("got %.10g, want %.10g (tol %g)", got, want, tol);
}

/* The Table 2 sweep, run once on 1 thread and once on 2. */
typedef struct table2 {
    aems_sweep_config cfg;
    aems_sweep_result one, two;
} table2;

static table2 t2;
static int t2_ready;

/* Run the two Table 2 sweeps on first use (the tests below share them). */
static table2 *get_table2(void)
{
    if (t2_ready)
        return &t2;
    table2 *t = &t2;
    aems_error err;
    assert_int_equal(aems_sweep_config_preliminary(&t->cfg, &err), AEMS_OK);
    aems_sweep_result_init(&t->one);
    aems_sweep_result_init(&t->two);
    t->cfg.threads = 1;
    if (aems_sweep_run(&t->cfg, &t->one, &err) != AEMS_OK)
        fail_msg("table 2 sweep: %s", err.message);
    t->cfg.threads = 2;
    if (aems_sweep_run(&t->cfg, &t->two, &err) != AEMS_OK)
        fail_msg("table 2 sweep (2 threads): %s", err.message);
    t2_ready = 1;
    return t;
}

static int teardown(void **state)
{
    (void)state;
    if (!t2_ready)
        return 0;
    table2 *t = &t2;
    aems_sweep_result_free(&t->one);
    aems_sweep_result_free(&t->two);
    aems_sweep_config_free(&t->cfg);
    return 0;
}

static const aems_sweep_point *at(const aems_sweep_result *res, double r, double gamma)
{
    for (size_t i = 0; i < res->n_points; i++)
        if (fabs(res->points[i].r - r) < 1e-9 && fabs(res->points[i].gamma - gamma) < 1e-9)
            return &res->points[i];
    fail_msg("no point r %g gamma %g", r, gamma);
    return NULL;
}

/* The paper's choice: r 1.6, γ 1.2 at 34.94 g raw (Fp1/(m1 g)); runner-up r 1.5, γ 1.2. */
static void test_table2_choice(void **state)
{
    (void)state;
    table2 *t = get_table2();
    const aems_sweep_result *res = &t->two;
    assert_int_equal(res->n_r, 28);
    assert_int_equal(res->n_gamma, 11);
    assert_int_equal(res->n_points, 308);
    assert_true(res->chosen >= 0 && res->runner_up >= 0);
    const aems_sweep_point *c = &res->points[res->chosen], *u = &res->points[res->runner_up];
    assert_close(c->r, 1.6, 1e-12);
    assert_close(c->gamma, 1.2, 1e-12);
    assert_close(u->r, 1.5, 1e-12);
    assert_close(u->gamma, 1.2, 1e-12);
    assert_close(c->metrics.peak_decel_g, 34.93645, 5e-5);
    assert_int_equal(c->metrics.crash_mode, 1);
    assert_int_equal(c->crash_mode_dr, 1);   /* r 1.7 is still CM1 */
    /* the spec: CFC 60 filtered peak about 23.4 g for γ 1.2, r 1.6 */
    assert_close(c->cfc_peak_g, 23.4, 0.05);
    /* the 3 ms clip of the filtered pulse lies below its peak */
    assert_true(c->clip3ms_g > 15.0 && c->clip3ms_g < c->cfc_peak_g);
    assert_non_null(strstr(res->reason, "r 1.6, gamma 1.2"));
    assert_non_null(strstr(res->reason, "runner-up r 1.5, gamma 1.2"));
    /* r 1.7, γ 1.2 is CM1 but fails rule 1 (r 1.8 is CM2) */
    const aems_sweep_point *p17 = at(res, 1.7, 1.2);
    assert_int_equal(p17->metrics.crash_mode, 1);
    assert_int_equal(p17->crash_mode_dr, 2);
    assert_int_equal(p17->failed_rule, 1);
    /* γ < 1 fails rule 3: the springs cannot absorb 1/2 m V0^2, the rest is lost bottoming
     * out (spec) — every point that ran */
    for (size_t i = 0; i < res->n_points; i++) {
        const aems_sweep_point *p = &res->points[i];
        if (p->gamma < 1.0 - 1e-9 && p->status == AEMS_OK && !(p->fail_mask & 4u))
            fail_msg("r %g gamma %g passes rule 3 (impact loss %.4g)", p->r, p->gamma,
                     p->impact_loss_rel);
    }
}

/* The crash-mode change on a grid of step 0.1: first CM2 at r = 1.8 for γ = 1 and 1.2. */
static void test_table2_mode_change(void **state)
{
    (void)state;
    table2 *t = get_table2();
    const aems_sweep_result *res = &t->two;
    assert_int_equal(res->n_mode_change, 11);
    int seen = 0;
    for (size_t k = 0; k < res->n_mode_change; k++) {
        const aems_sweep_mode_change *m = &res->mode_change[k];
        if (fabs(m->gamma - 1.0) < 1e-9 || fabs(m->gamma - 1.2) < 1e-9) {
            assert_close(m->r_first_cm2, 1.8, 1e-12);
            seen++;
        }
    }
    assert_int_equal(seen, 2);
    assert_int_equal(at(res, 1.7, 1.0)->metrics.crash_mode, 1);
    assert_int_equal(at(res, 1.8, 1.0)->metrics.crash_mode, 2);
}

/* Threads own their solvers and results are stored by point: 1 and 2 threads give the same
 * CSV, byte for byte. */
static void test_threads_identical(void **state)
{
    (void)state;
    table2 *t = get_table2();
    char *b1 = NULL, *b2 = NULL;
    size_t n1 = 0, n2 = 0;
    FILE *f1 = open_memstream(&b1, &n1), *f2 = open_memstream(&b2, &n2);
    assert_non_null(f1);
    assert_non_null(f2);
    assert_int_equal(aems_sweep_write_csv_stream(&t->one, f1, NULL), AEMS_OK);
    assert_int_equal(aems_sweep_write_csv_stream(&t->two, f2, NULL), AEMS_OK);
    fclose(f1);
    fclose(f2);
    assert_int_equal(t->one.threads_used, 1);
    assert_int_equal(t->two.threads_used, 2);
    assert_true(n1 > 308 * 100);
    assert_int_equal(n1, n2);
    assert_memory_equal(b1, b2, n1);
    assert_int_equal(t->one.chosen, t->two.chosen);
    assert_int_equal(t->one.runner_up, t->two.runner_up);
    free(b1);
    free(b2);
}

/* The sweep's default method (the Taylor series) and CVODE Adams (rtol 1e-10) give the same
 * sweep on the Table 2 grid: per point the same crash mode, mode at r + Δr and feasibility;
 * the same chosen point and runner-up; metrics within CVODE's own error (x1_max 1e-7 m,
 * energies 1e-6 of 1/2 m V0^2, CFC 60 peak and 3 ms clip 1e-3 g but on 1 % of the points,
 * 2e-2 g there). */
static void test_methods_agree(void **state)
{
    (void)state;
    table2 *t = get_table2();
    assert_int_equal(t->cfg.lms.method, AEMS_LMS_TAYLOR);
    aems_sweep_config cfg = t->cfg;
    cfg.lms.method = AEMS_LMS_ADAMS;
    cfg.threads = 2;
    aems_sweep_result cv;
    aems_sweep_result_init(&cv);
    aems_error err;
    if (aems_sweep_run(&cfg, &cv, &err) != AEMS_OK)
        fail_msg("CVODE sweep: %s", err.message);
    const aems_sweep_result *ty = &t->one;
    assert_int_equal(cv.n_points, ty->n_points);
    double worst_x = 0.0, worst_cfc = 0.0;
    long steps_ty = 0, steps_cv = 0;
    int n_off = 0;
    for (size_t i = 0; i < cv.n_points; i++) {
        const aems_sweep_point *a = &ty->points[i], *b = &cv.points[i];
        if (a->metrics.crash_mode != b->metrics.crash_mode || a->crash_mode_dr != b->crash_mode_dr ||
            a->failed_rule != b->failed_rule || a->fail_mask != b->fail_mask)
            fail_msg("r %g gamma %g: Taylor CM%d/%d rule %d, CVODE CM%d/%d rule %d", a->r, a->gamma,
                     a->metrics.crash_mode, a->crash_mode_dr, a->failed_rule, b->metrics.crash_mode,
                     b->crash_mode_dr, b->failed_rule);
        assert_close(a->metrics.x1_max_m, b->metrics.x1_max_m, 1e-7);
        /* the filter sees a1 at 0.1 ms samples: an event (here: the lock that ends a bounce
         * sequence, which CVODE's position error brings forward by 1 us) that moves across a
         * sample instant changes that sample, and the CFC 60 peak and clip by up to ~1e-2 g */
        assert_close(a->cfc_peak_g, b->cfc_peak_g, 2e-2);
        assert_close(a->clip3ms_g, b->clip3ms_g, 2e-2);
        n_off += fabs(a->cfc_peak_g - b->cfc_peak_g) > 1e-3 || fabs(a->clip3ms_g - b->clip3ms_g) > 1e-3;
        assert_close(a->impact_loss_rel, b->impact_loss_rel, 1e-6);
        assert_close(a->ke_end_rel, b->ke_end_rel, 1e-6);
        worst_x = fmax(worst_x, fabs(a->metrics.x1_max_m - b->metrics.x1_max_m));
        worst_cfc = fmax(worst_cfc, fabs(a->cfc_peak_g - b->cfc_peak_g));
        steps_ty += a->stats.steps;
        steps_cv += b->stats.steps;
    }
    assert_int_equal(cv.chosen, ty->chosen);
    assert_int_equal(cv.runner_up, ty->runner_up);
    print_message("Taylor vs CVODE: worst x1_max %.1e m, CFC 60 %.1e g (%d of %zu points beyond "
                  "1e-3 g); steps %ld vs %ld\n", worst_x, worst_cfc, n_off, cv.n_points, steps_ty,
                  steps_cv);
    assert_true(n_off <= (int)(cv.n_points / 100)); /* the rest within 1e-3 g */
    aems_sweep_result_free(&cv);
}

/* The paper's ρ study (r 1.6, γ 1.2, ρ 0.05..0.5): CM2 at 0.05, 0.10, 0.15, CM1 from 0.20. */
static void test_rho_study(void **state)
{
    (void)state;
    aems_sweep_config cfg;
    aems_sweep_result res;
    aems_error err;
    aems_sweep_config_default(&cfg);
    aems_sweep_result_init(&res);
    assert_int_equal(aems_sweep_grid_parse(&cfg.rho, "0.05:0.5:0.05", "rho", NULL), AEMS_OK);
    cfg.threads = 2;
    if (aems_sweep_run(&cfg, &res, &err) != AEMS_OK)
        fail_msg("%s", err.message);
    assert_int_equal(res.n_points, 10);
    assert_int_equal(res.n_rho, 10);
    for (size_t i = 0; i < 10; i++) {
        const aems_sweep_point *p = &res.points[i];
        assert_close(p->r, 1.6, 0.0);
        assert_close(p->gamma, 1.2, 0.0);
        assert_close(p->rho, 0.05 * (double)(i + 1), 1e-12);
        assert_int_equal(p->status, AEMS_OK);
        if (p->metrics.crash_mode != (i < 3 ? 2 : 1))
            fail_msg("rho %g: CM%d", p->rho, p->metrics.crash_mode);
    }
    aems_sweep_result_free(&res);
    aems_sweep_config_free(&cfg);
}

/* The V0 study with re-tuned springs (t_end 0.1 s): the motion scales with 1/V0 in time, so
 * at low speed k1 is still elastic (never yields) at t_end: for V0 <= 3 m/s, not at 3.5. */
static void test_v0_study(void **state)
{
    (void)state;
    aems_sweep_config cfg;
    aems_sweep_result res;
    aems_error err;
    aems_sweep_config_default(&cfg);
    aems_sweep_result_init(&res);
    assert_int_equal(aems_sweep_grid_parse(&cfg.v0, "1:3.5:0.5", "v0", NULL), AEMS_OK);
    cfg.threads = 2;
    if (aems_sweep_run(&cfg, &res, &err) != AEMS_OK)
        fail_msg("%s", err.message);
    assert_int_equal(res.n_points, 6);
    assert_int_equal(res.n_v0, 6);
    for (size_t i = 0; i < 6; i++) {
        const aems_sweep_point *p = &res.points[i];
        assert_int_equal(p->status, AEMS_OK);
        /* re-tuned: 1/2 m V0^2 follows V0 */
        assert_close(p->ke0_J, 0.5 * 1025.0 * p->v0_m_per_s * p->v0_m_per_s, 1e-9);
        double dp1 = 0.01 * 0.25;
        int elastic = isnan(p->metrics.t_yield_s[0]) && p->metrics.d_max_m[0] <= dp1 * 1.000001;
        if (elastic != (p->v0_m_per_s <= 3.0))
            fail_msg("V0 %g: k1 %s (t_yield1 %g s, delta1_max %g m)", p->v0_m_per_s,
                     elastic ? "elastic" : "yielded", p->metrics.t_yield_s[0],
                     p->metrics.d_max_m[0]);
    }
    aems_sweep_result_free(&res);
    aems_sweep_config_free(&cfg);
}

/* Rule 1 when r + Δr is not on the grid: a companion run decides. At γ 1.2 the mode changes
 * at r = 1.7378 (spec): r 1.6 → 1.7 is CM1 (passes), r 1.65 → 1.75 is CM2 (fails). With
 * r = {1.6, 1.7} the first point uses the grid's 1.7, the second needs 1.8. */
static void test_rule1_companions(void **state)
{
    (void)state;
    aems_sweep_config cfg;
    aems_sweep_result res;
    aems_error err;
    aems_sweep_config_default(&cfg);
    aems_sweep_result_init(&res);
    assert_int_equal(aems_sweep_grid_parse(&cfg.r, "1.6,1.65", "r", NULL), AEMS_OK);
    cfg.threads = 1;
    if (aems_sweep_run(&cfg, &res, &err) != AEMS_OK)
        fail_msg("%s", err.message);
    assert_int_equal(res.lms_runs, 4);
    assert_int_equal(res.points[0].crash_mode_dr, 1);
    assert_int_equal(res.points[1].metrics.crash_mode, 1);
    assert_int_equal(res.points[1].crash_mode_dr, 2);
    assert_int_equal(res.points[1].failed_rule, 1);
    assert_int_equal(res.chosen, 0);
    assert_int_equal(aems_sweep_grid_parse(&cfg.r, "1.6,1.7", "r", NULL), AEMS_OK);
    if (aems_sweep_run(&cfg, &res, &err) != AEMS_OK)
        fail_msg("%s", err.message);
    assert_int_equal(res.lms_runs, 3);
    assert_int_equal(res.points[0].crash_mode_dr, 1);
    assert_int_equal(res.points[1].crash_mode_dr, 2);
    /* an unsorted list: the lookup of r + Δr sorts the axis (issue 12 F14: no n^2 search),
     * so 1.6's partner 1.7 is still found at the end of the list and 1.5 finds 1.6 */
    assert_int_equal(aems_sweep_grid_parse(&cfg.r, "1.6,1.5,1.7", "r", NULL), AEMS_OK);
    if (aems_sweep_run(&cfg, &res, &err) != AEMS_OK)
        fail_msg("%s", err.message);
    assert_int_equal(res.lms_runs, 4); /* 3 points + a companion at 1.8 for 1.7 only */
    assert_int_equal(res.points[0].crash_mode_dr, 1); /* 1.6 -> 1.7 (grid) is CM1 */
    assert_int_equal(res.points[1].crash_mode_dr, 1); /* 1.5 -> 1.6 (grid) is CM1 */
    assert_int_equal(res.points[2].crash_mode_dr, 2); /* 1.7 -> 1.8 (companion) is CM2 */
    aems_sweep_result_free(&res);
    aems_sweep_config_free(&cfg);
}

static void test_bad_config(void **state)
{
    (void)state;
    aems_sweep_config cfg;
    aems_sweep_result res;
    aems_error err;
    aems_sweep_config_default(&cfg);
    aems_sweep_result_init(&res);
    assert_int_equal(aems_sweep_grid_parse(&cfg.gamma, "1.0,-1.2", "gamma", NULL), AEMS_OK);
    assert_int_equal(aems_sweep_run(&cfg, &res, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "gamma value 2 of 2 is -1.2"));
    assert_int_equal(aems_sweep_grid_parse(&cfg.gamma, "1.2", "gamma", NULL), AEMS_OK);
    cfg.cfc_dt_s = 1e-3;
    assert_int_equal(aems_sweep_run(&cfg, &res, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "10 kHz"));
    cfg.cfc_dt_s = 1e-4;
    cfg.rules.cfc_peak_max_g = -1.0;
    assert_int_equal(aems_sweep_run(&cfg, &res, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "rule 5"));
    cfg.rules.cfc_peak_max_g = 30.0;
    cfg.base.spring[0].lc_m = 0.0;
    assert_int_equal(aems_sweep_run(&cfg, &res, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "lc1"));
    assert_int_equal(res.n_points, 0);
    aems_sweep_result_free(&res);
    aems_sweep_config_free(&cfg);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table2_choice),
        cmocka_unit_test(test_table2_mode_change),
        cmocka_unit_test(test_threads_identical),
        cmocka_unit_test(test_methods_agree),
        cmocka_unit_test(test_rho_study),
        cmocka_unit_test(test_v0_study),
        cmocka_unit_test(test_rule1_companions),
        cmocka_unit_test(test_bad_config),
    };
    return cmocka_run_group_tests(tests, NULL, teardown);
}
