/* test_lms_tune.c — the LMS tuning (eqs. 5–10) against the spec's Table 4 values, and the
 * envelope area against E_j. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "aems/pipeline.h"
#include "aems/lms.h"

/* |got - want| <= half a unit of the last digit the spec prints */
static void assert_abs(double got, double want, double tol)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("got %.10g, want %.10g (abs tol %g)", got, want, tol);
}

/* |got - want| <= rel * |want| */
static void assert_rel(double got, double want, double rel)
{
    if (!(fabs(got - want) <= rel * fabs(want)))
        fail_msg("got %.10g, want %.10g (rel tol %g)", got, want, rel);
}

/* Table 4 inputs: the spec's hand-checked numbers (the paper prints them x1.0854). */
static void test_table4_tuning(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_tuning t;
    aems_lms_case_validation(&c);
    assert_int_equal(aems_lms_tune(&c, &t, NULL), AEMS_OK);
    /* E = 0.5 * 1.2 * 1025 * 100 = 61500 J; E1 = 61500/2.6; E2 = 1.6 E1 */
    assert_rel(t.e_total_J, 61500.0, 1e-12);
    assert_rel(t.spring[0].e_J, 61500.0 / 2.6, 1e-12);
    assert_rel(t.spring[1].e_J, 61500.0 * 1.6 / 2.6, 1e-12);
    /* The spec gives 6 significant figures; these are the exact closed forms. */
    assert_rel(t.spring[0].fs_N, 2.0 * (61500.0 / 2.6) / (0.35 * 2.02), 1e-12);
    /* spec Table 4 check: kN to 3 decimals, MN/m to 3 decimals, ratio to 6 decimals */
    assert_abs(t.spring[0].fp_N, 200.740e3, 0.5);
    assert_abs(t.spring[1].fp_N, 149.147e3, 0.5);
    assert_abs(t.spring[0].fs_N, 66.913e3, 0.5);
    assert_abs(t.spring[1].fs_N, 49.716e3, 0.5);
    assert_abs(t.spring[0].kp_N_per_m, 57.354e6, 0.5e3);
    assert_abs(t.spring[1].kp_N_per_m, 9.943e6, 0.5e3);
    assert_abs(t.fp2_over_fp1, 0.742989, 5e-7);
    /* the paper prints every force x1.0854 (m1 = 890 kg would give them) */
    assert_abs(t.spring[0].fp_N * 1.0854, 217.88e3, 0.05e3);
    assert_true(t.spring[0].b_N_per_m < 0.0 && t.spring[1].b_N_per_m < 0.0);
}

/* The area under each envelope up to Lc is E_j (eq. 7), for several cases. */
static void test_envelope_area_is_energy(void **state)
{
    (void)state;
    const double rs[] = {0.3, 1.0, 1.6, 3.0};
    const double gs[] = {0.6, 1.0, 1.2, 1.6};
    for (int i = 0; i < 4; i++) {
        aems_lms_case c;
        aems_lms_tuning t;
        aems_lms_case_preliminary(&c, rs[i], gs[i]);
        assert_int_equal(aems_lms_tune(&c, &t, NULL), AEMS_OK);
        for (int j = 0; j < 2; j++) {
            const aems_spring_tuning *s = &t.spring[j];
            assert_rel(aems_spring_envelope_area(s, s->lc_m), s->e_J, 1e-12);
            /* eq. 7 written out */
            double eq7 = 0.5 * s->ds_m * s->fp_N + s->fs_N * (s->lc_m - 0.5 * (s->ds_m + s->dp_m));
            assert_rel(eq7, s->e_J, 1e-12);
            /* envelope continuity at deltap and deltas */
            assert_rel(aems_spring_envelope_force(s, s->dp_m), s->fp_N, 1e-12);
            assert_rel(aems_spring_envelope_force(s, s->ds_m), s->fs_N, 1e-12);
        }
    }
}

/* Bad cases name the field. */
static void test_case_check(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_tuning t;
    aems_error err;
    aems_lms_case_validation(&c);
    c.m1_kg = -1.0;
    assert_int_equal(aems_lms_tune(&c, &t, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "m1"));
    aems_lms_case_validation(&c);
    c.spring[1].q = c.spring[1].p;
    assert_int_equal(aems_lms_tune(&c, &t, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "k2"));
    aems_lms_case_validation(&c);
    c.spring[0].s = 1.0;
    assert_int_equal(aems_lms_tune(&c, &t, &err), AEMS_EINVAL);
    aems_lms_case_validation(&c);
    c.v0_m_per_s = NAN;
    assert_int_equal(aems_lms_tune(&c, &t, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "v0"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table4_tuning),
        cmocka_unit_test(test_envelope_area_is_energy),
        cmocka_unit_test(test_case_check),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
