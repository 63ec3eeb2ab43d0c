/* test_fe_study.c — the member crush test's first peak and mean crushing force
 * (aems_member_crush_force, include/aems/fe_study.h, docs/fe-study.md) on hand-made
 * force-crush histories, values checked by hand in the comments. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "aems/fe_study.h"

/* Crush 0..4 mm in 1 mm steps, force 0, 100, 40, 120, 40 kN; peak window 2.5 mm (2H): the
 * first peak is 100 kN at 1 mm (the 120 kN at 3 mm is a later fold). Work (trapezoids) =
 * (50 + 70 + 80 + 80) kN mm = 280 J over 4 mm: mean 70 kN. */
static void test_peak_and_mean(void **state)
{
    (void)state;
    const double d[] = {0, 1e-3, 2e-3, 3e-3, 4e-3};
    const double f[] = {0, 100e3, 40e3, 120e3, 40e3};
    double pk, at, mean, dmax;
    aems_member_crush_force(d, f, 5, 2.5e-3, &pk, &at, &mean, &dmax);
    assert_true(pk == 100e3);
    assert_true(at == 1e-3);
    assert_true(fabs(mean - 70e3) < 1e-9);
    assert_true(dmax == 4e-3);
    /* a window over the whole crush takes the 120 kN */
    aems_member_crush_force(d, f, 5, 1.0, &pk, &at, &mean, &dmax);
    assert_true(pk == 120e3 && at == 3e-3);
}

/* Unloading steps (the crush going back: elastic spring-back) add no work: crush 0, 2, 1,
 * 3 mm with force 0, 60, 20, 60 kN: loading steps 0->2 (60 kN mm) and 1->3 (80 kN mm):
 * 140 J over 3 mm = 46.667 kN. No crush at all: mean NAN, peak the largest force. */
static void test_unloading_and_none(void **state)
{
    (void)state;
    const double d[] = {0, 2e-3, 1e-3, 3e-3};
    const double f[] = {0, 60e3, 20e3, 60e3};
    double pk, at, mean, dmax;
    aems_member_crush_force(d, f, 4, 1.0, &pk, &at, &mean, &dmax);
    assert_true(fabs(mean - 140.0 / 3e-3) < 1e-6);
    assert_true(pk == 60e3 && at == 2e-3 && dmax == 3e-3);
    const double z[] = {0, 0};
    const double g[] = {5, 7};
    aems_member_crush_force(z, g, 2, 1.0, &pk, &at, &mean, &dmax);
    assert_true(isnan(mean) && pk == 7 && dmax == 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_peak_and_mean),
        cmocka_unit_test(test_unloading_and_none),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
