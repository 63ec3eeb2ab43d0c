/* test_sweep_select.c — the five feasibility rules, the objective (lowest raw peak, tie →
 * larger r), the runner-up and its reason, the "nothing feasible" message naming the rule
 * that removed the most points, and the crash-mode change per row, on hand-built tables. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "aems/sweep.h"

static const double R[5] = {1.4, 1.5, 1.6, 1.7, 1.8};
static const double GAMMA[2] = {1.0, 1.2};

/* A 5 r x 2 gamma table built to be checked by hand:
 *   peak = 100 gamma / (1 + r) g (the shape of Fp1/(m1 g)); CFC peak = 0.6 peak;
 *   CM2 at r = 1.8 in both rows, so r = 1.7 fails rule 1 (its r + 0.1 is CM2);
 *   gamma 1.0 row: impact loss 8 % (fails rule 3);
 *   gamma 1.2 row: impact loss 1 %, KE left 0.5 %, except r = 1.4 with 2 % KE left (rule 4).
 * Feasible: gamma 1.2 at r 1.5 (48.00 g) and 1.6 (46.15 g): choose 1.6, runner-up 1.5. */
static void build(aems_sweep_result *res)
{
    aems_sweep_result_init(res);
    assert_int_equal(aems_sweep_result_alloc(res, 5, 2, 1, 1, NULL), AEMS_OK);
    for (size_t ig = 0; ig < 2; ig++)
        for (size_t ir = 0; ir < 5; ir++) {
            aems_sweep_point *p = &res->points[aems_sweep_index(res, ir, ig, 0, 0)];
            p->r = R[ir];
            p->gamma = GAMMA[ig];
            p->rho = 0.25;
            p->v0_m_per_s = 10.0;
            p->status = AEMS_OK;
            p->metrics.peak_decel_g = 100.0 * GAMMA[ig] / (1.0 + R[ir]);
            p->cfc_peak_g = 0.6 * p->metrics.peak_decel_g;
            p->metrics.crash_mode = ir == 4 ? 2 : 1;
            p->crash_mode_dr = ir >= 3 ? 2 : 1;
            p->metrics.t_full_s[0] = NAN;
            p->k1_crush_frac = 0.5;
            p->impact_loss_rel = ig == 0 ? 0.08 : 0.01;
            p->ke_end_rel = (ig == 1 && ir == 0) ? 0.02 : 0.005;
        }
}

static void test_choice_and_runner_up(void **state)
{
    (void)state;
    aems_sweep_result res;
    aems_sweep_rules rules;
    aems_sweep_rules_default(&rules);
    build(&res);
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.n_feasible, 2);
    assert_int_equal(res.chosen, (long)aems_sweep_index(&res, 2, 1, 0, 0));
    assert_int_equal(res.runner_up, (long)aems_sweep_index(&res, 1, 1, 0, 0));
    assert_non_null(strstr(res.reason, "r 1.6, gamma 1.2"));
    assert_non_null(strstr(res.reason, "runner-up r 1.5, gamma 1.2 at 48 g"));
    assert_non_null(strstr(res.reason, "46.15 g"));
    /* first failed rule of each point, and every rule's count (each rule on its own) */
    const int want[2][5] = {{3, 3, 3, 1, 1}, {4, 0, 0, 1, 1}};
    for (size_t ig = 0; ig < 2; ig++)
        for (size_t ir = 0; ir < 5; ir++)
            assert_int_equal(res.points[aems_sweep_index(&res, ir, ig, 0, 0)].failed_rule,
                             want[ig][ir]);
    assert_int_equal(res.rule_fail_count[0], 4); /* r 1.7, 1.8 in both rows */
    assert_int_equal(res.rule_fail_count[1], 0);
    assert_int_equal(res.rule_fail_count[2], 5); /* the whole gamma 1.0 row */
    assert_int_equal(res.rule_fail_count[3], 1);
    assert_int_equal(res.rule_fail_count[4], 0);
    /* gamma 1.0, r 1.7 fails rules 1 and 3 */
    assert_int_equal(res.points[aems_sweep_index(&res, 3, 0, 0, 0)].fail_mask, 0x5u);
    /* the crash-mode change: first CM2 at r = 1.8 in both rows */
    assert_int_equal(res.n_mode_change, 2);
    assert_true(res.mode_change[0].gamma == 1.0 && res.mode_change[0].r_first_cm2 == 1.8);
    assert_true(res.mode_change[1].gamma == 1.2 && res.mode_change[1].r_first_cm2 == 1.8);
    aems_sweep_result_free(&res);
}

/* Every threshold is an input: relaxing rule 3 to 10 % makes the gamma 1.0 row feasible at
 * r 1.5 and 1.6 (lower peaks: 40 g and 38.46 g): the choice moves to gamma 1.0, r 1.6, the
 * runner-up to gamma 1.0, r 1.5. Rule 1 with dr = 0 lets r 1.7 in: gamma 1.0, r 1.7. */
static void test_thresholds_are_inputs(void **state)
{
    (void)state;
    aems_sweep_result res;
    aems_sweep_rules rules;
    aems_sweep_rules_default(&rules);
    build(&res);
    rules.impact_loss_max_rel = 0.10;
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.n_feasible, 5);
    assert_int_equal(res.chosen, (long)aems_sweep_index(&res, 2, 0, 0, 0));
    assert_int_equal(res.runner_up, (long)aems_sweep_index(&res, 1, 0, 0, 0));
    rules.dr = 0.0;
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.chosen, (long)aems_sweep_index(&res, 3, 0, 0, 0));
    /* rule 5: a 27 g CFC ceiling removes every point whose CFC peak 0.6 peak > 27 g, i.e.
     * peak > 45 g: gamma 1.2 at r <= 1.6 (46.15 g and up) */
    aems_sweep_rules_default(&rules);
    rules.cfc_peak_max_g = 27.0;
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.chosen, -1);
    assert_int_equal(res.rule_fail_count[4], 3);
    /* a bad threshold is refused */
    aems_error err;
    rules.ke_end_max_rel = NAN;
    assert_int_equal(aems_sweep_select(&res, &rules, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "rule 4"));
    aems_sweep_result_free(&res);
}

/* Rule 2: k1 reaching full crush (a finite t_full,1) fails; INFINITY turns the rule off; a
 * crush fraction of 0.5 fails a 0.4 ceiling. */
/* Rule 6 (issue 14): the OLC ceiling, off by default. With OLC = 0.3 peak (gamma 1.2: r 1.5
 * 14.4 g, r 1.6 13.846 g) a 14 g ceiling keeps only r 1.6 (no runner-up), 13.8 g removes
 * both; an OLC that was not reached (NAN) fails the rule when it is on and is ignored when
 * it is off. */
static void test_rule6_olc(void **state)
{
    (void)state;
    aems_sweep_result res;
    aems_sweep_rules rules;
    aems_sweep_rules_default(&rules);
    assert_true(rules.olc_max_g == 0.0);
    build(&res);
    for (size_t i = 0; i < res.n_points; i++)
        res.points[i].metrics.olc_g = 0.3 * res.points[i].metrics.peak_decel_g;
    long r16 = (long)aems_sweep_index(&res, 2, 1, 0, 0), r15 = r16 - 1;
    res.points[0].metrics.olc_g = NAN; /* gamma 1.0, r 1.4: not reached */
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.chosen, r16);
    assert_int_equal(res.runner_up, r15);
    assert_int_equal(res.rule_fail_count[5], 0);
    char d[128];
    aems_sweep_rule_describe(&rules, 6, d, sizeof d);
    assert_string_equal(d, "rule 6: off (no OLC limit)");
    rules.olc_max_g = 14.0;
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.chosen, r16);
    assert_int_equal(res.runner_up, -1);
    assert_int_equal(res.n_feasible, 1);
    /* OLC > 14 g: 0.3 * 100 gamma / (1 + r) > 14 for gamma 1.2 at r 1.4, 1.5 and gamma 1.0
     * at r 1.4 (12.5 g, but NAN) -> 3 points */
    assert_int_equal(res.rule_fail_count[5], 3);
    assert_int_equal(res.points[r15].failed_rule, 6);
    aems_sweep_rule_describe(&rules, 6, d, sizeof d);
    assert_string_equal(d, "rule 6: occupant load criterion (OLC) <= 14 g");
    rules.olc_max_g = 13.8;
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.chosen, -1);
    assert_non_null(strstr(res.reason, "failing rule 1..6: 4, 0, 5, 1, 0, 4"));
    res.points[r16].metrics.olc_g = NAN; /* a not-reached OLC fails an active rule 6 */
    rules.olc_max_g = 20.0;
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.chosen, r15);
    assert_int_equal(res.points[r16].failed_rule, 6);
    aems_error err;
    rules.olc_max_g = -1.0;
    assert_int_equal(aems_sweep_select(&res, &rules, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "rule 6"));
    aems_sweep_result_free(&res);
}

static void test_rule2_and_failed_runs(void **state)
{
    (void)state;
    aems_sweep_result res;
    aems_sweep_rules rules;
    aems_sweep_rules_default(&rules);
    build(&res);
    size_t ic = aems_sweep_index(&res, 2, 1, 0, 0), iu = aems_sweep_index(&res, 1, 1, 0, 0);
    res.points[ic].metrics.t_full_s[0] = 0.05;
    res.points[ic].k1_crush_frac = 0.99999999999; /* at the stop, up to rounding */
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.points[ic].failed_rule, 2);
    assert_int_equal(res.chosen, (long)iu);
    assert_int_equal(res.runner_up, -1);
    assert_non_null(strstr(res.reason, "the only feasible point"));
    rules.k1_crush_max_frac = INFINITY;
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.chosen, (long)ic);
    rules.k1_crush_max_frac = 2.0; /* any fraction above 1 is "off" too */
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.chosen, (long)ic);
    char d[160];
    aems_sweep_rule_describe(&rules, 2, d, sizeof d);
    assert_string_equal(d, "rule 2: off (k1 may reach full crush)");
    rules.k1_crush_max_frac = 0.4;
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.chosen, -1);
    assert_int_equal(res.rule_fail_count[1], 10);
    /* a failed LMS run is neither feasible nor counted against a rule; a row whose CM2 point
     * failed has no mode change */
    aems_sweep_rules_default(&rules);
    res.points[iu].status = AEMS_ESOLVER;
    res.points[aems_sweep_index(&res, 4, 0, 0, 0)].status = AEMS_ESOLVER;
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.n_run_failed, 2);
    assert_int_equal(res.points[iu].failed_rule, AEMS_SWEEP_RUN_FAILED);
    assert_int_equal(res.chosen, -1);
    assert_true(isnan(res.mode_change[0].r_first_cm2));
    assert_true(res.mode_change[1].r_first_cm2 == 1.8);
    aems_sweep_result_free(&res);
}

/* Nothing feasible: the message names the rule that removed the most points and gives every
 * rule's count. A 1 % impact ceiling still passes the gamma 1.2 row (exactly 1 %: <=); at
 * 0.5 % all 10 points fail rule 3. */
static void test_nothing_feasible_message(void **state)
{
    (void)state;
    aems_sweep_result res;
    aems_sweep_rules rules;
    aems_sweep_rules_default(&rules);
    build(&res);
    rules.impact_loss_max_rel = 0.01;
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.chosen, (long)aems_sweep_index(&res, 2, 1, 0, 0));
    rules.impact_loss_max_rel = 0.005;
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.chosen, -1);
    assert_int_equal(res.runner_up, -1);
    assert_int_equal(res.n_feasible, 0);
    assert_non_null(strstr(res.reason, "no feasible point among 10"));
    assert_non_null(strstr(res.reason, "rule 3: impact (bottoming-out) loss <= 0.5 %"));
    assert_non_null(strstr(res.reason, "(10 points)"));
    assert_non_null(strstr(res.reason, "rule 1..6: 4, 0, 10, 1, 0, 0"));
    aems_sweep_result_free(&res);
}

/* Ties on the raw peak (equal E1 = E/(1 + r) up to rounding): the larger r wins, and the
 * reason says so. (r 1.0, gamma 1.0) and (r 1.4, gamma 1.2) both give 50 g. */
static void test_tie_goes_to_larger_r(void **state)
{
    (void)state;
    aems_sweep_result res;
    aems_sweep_rules rules;
    aems_sweep_rules_default(&rules);
    aems_sweep_result_init(&res);
    assert_int_equal(aems_sweep_result_alloc(&res, 2, 2, 1, 1, NULL), AEMS_OK);
    const double r[2] = {1.0, 1.4}, g[2] = {1.0, 1.2};
    for (size_t ig = 0; ig < 2; ig++)
        for (size_t ir = 0; ir < 2; ir++) {
            aems_sweep_point *p = &res.points[aems_sweep_index(&res, ir, ig, 0, 0)];
            p->r = r[ir];
            p->gamma = g[ig];
            p->metrics.peak_decel_g = 100.0 * g[ig] / (1.0 + r[ir]);
            p->metrics.crash_mode = 1;
            p->crash_mode_dr = 1;
            p->metrics.t_full_s[0] = NAN;
            p->cfc_peak_g = 20.0;
        }
    /* only the two 50 g points are feasible: (1.0, 1.0) and (1.4, 1.2) */
    res.points[aems_sweep_index(&res, 1, 0, 0, 0)].ke_end_rel = 0.5;
    res.points[aems_sweep_index(&res, 0, 1, 0, 0)].ke_end_rel = 0.5;
    assert_int_equal(aems_sweep_select(&res, &rules, NULL), AEMS_OK);
    assert_int_equal(res.chosen, (long)aems_sweep_index(&res, 1, 1, 0, 0));
    assert_int_equal(res.runner_up, (long)aems_sweep_index(&res, 0, 0, 0, 0));
    assert_non_null(strstr(res.reason, "the larger r wins"));
    aems_sweep_result_free(&res);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_choice_and_runner_up),
        cmocka_unit_test(test_thresholds_are_inputs),
        cmocka_unit_test(test_rule2_and_failed_runs),
        cmocka_unit_test(test_rule6_olc),
        cmocka_unit_test(test_nothing_feasible_message),
        cmocka_unit_test(test_tie_goes_to_larger_r),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
