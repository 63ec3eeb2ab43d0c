/* test_doe.c — the DOE plan (issue 15): full factorial order and count, the Latin hypercube's
 * one-point-per-stratum property and its reproducibility from the seed, ranges expanded to
 * levels, and the Slurm --array lists. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "aems/doe.h"

static void plan2(aems_doe_plan *p, int method)
{
    aems_doe_plan_init(p);
    strcpy(p->design_path, "t.xml");
    p->method = method;
    p->n_factors = 2;
    p->factor[0].quantity = AEMS_DOE_THICKNESS_SCALE;
    p->factor[0].n_levels = 3;
    p->factor[0].levels[0] = 0.9;
    p->factor[0].levels[1] = 1.0;
    p->factor[0].levels[2] = 1.1;
    p->factor[1].quantity = AEMS_DOE_V0;
    p->factor[1].n_levels = 2;
    p->factor[1].levels[0] = 36;
    p->factor[1].levels[1] = 40;
}

/* 3 x 2 levels: 6 points, the last factor fastest, every combination once. */
static void test_full_factorial(void **state)
{
    (void)state;
    aems_doe_plan p;
    plan2(&p, AEMS_DOE_FULL_FACTORIAL);
    assert_int_equal(aems_doe_plan_points(&p, NULL), AEMS_OK);
    assert_int_equal(p.n_points, 6);
    const double want[6][2] = {{0.9, 36}, {0.9, 40}, {1.0, 36}, {1.0, 40}, {1.1, 36}, {1.1, 40}};
    for (size_t k = 0; k < 6; k++) {
        assert_true(p.values[2 * k] == want[k][0]);
        assert_true(p.values[2 * k + 1] == want[k][1]);
    }
    aems_doe_plan_free(&p);
}

/* A factor without levels cannot be factorial; too many points are refused. */
static void test_full_factorial_refusals(void **state)
{
    (void)state;
    aems_doe_plan p;
    aems_error err;
    plan2(&p, AEMS_DOE_FULL_FACTORIAL);
    p.factor[1].n_levels = 0;
    p.factor[1].line = 7;
    assert_int_equal(aems_doe_plan_points(&p, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "t.xml:7: error:"));
    plan2(&p, AEMS_DOE_FULL_FACTORIAL);
    p.n_factors = 3;
    p.factor[0].n_levels = p.factor[1].n_levels = p.factor[2].n_levels = 64;
    assert_int_equal(aems_doe_plan_points(&p, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "more than 10000 points"));
    aems_doe_plan_free(&p);
}

/* Latin hypercube over ranges: each of the n strata of each factor holds exactly one point,
 * values inside [from, to), and the same seed gives the same points, another seed others. */
static void test_latin_hypercube(void **state)
{
    (void)state;
    aems_doe_plan p, q;
    for (int rep = 0; rep < 2; rep++) {
        aems_doe_plan *x = rep ? &q : &p;
        aems_doe_plan_init(x);
        x->method = AEMS_DOE_LATIN_HYPERCUBE;
        x->n_points = 20;
        x->seed = 42;
        x->n_factors = 2;
        x->factor[0].has_range = x->factor[1].has_range = 1;
        x->factor[0].from = 0.8;
        x->factor[0].to = 1.2;
        x->factor[1].from = 30;
        x->factor[1].to = 50;
        assert_int_equal(aems_doe_plan_points(x, NULL), AEMS_OK);
    }
    for (size_t f = 0; f < 2; f++) {
        int hits[20] = {0};
        for (size_t k = 0; k < 20; k++) {
            double v = p.values[2 * k + f];
            double u = (v - p.factor[f].from) / (p.factor[f].to - p.factor[f].from);
            assert_true(u >= 0 && u < 1);
            hits[(int)floor(u * 20)]++;
        }
        for (int s = 0; s < 20; s++)
            assert_int_equal(hits[s], 1);
    }
    assert_memory_equal(p.values, q.values, 40 * sizeof(double));
    q.seed = 43;
    assert_int_equal(aems_doe_plan_points(&q, NULL), AEMS_OK);
    assert_true(memcmp(p.values, q.values, 40 * sizeof(double)) != 0);
    aems_doe_plan_free(&p);
    aems_doe_plan_free(&q);
}

/* A Latin hypercube of a factor given by levels uses each level for its share of strata. */
static void test_latin_hypercube_levels(void **state)
{
    (void)state;
    aems_doe_plan p;
    plan2(&p, AEMS_DOE_LATIN_HYPERCUBE);
    p.n_points = 6;
    assert_int_equal(aems_doe_plan_points(&p, NULL), AEMS_OK);
    int n09 = 0, n36 = 0;
    for (size_t k = 0; k < 6; k++) {
        n09 += p.values[2 * k] == 0.9;
        n36 += p.values[2 * k + 1] == 36;
    }
    assert_int_equal(n09, 2); /* 6 strata over 3 levels: 2 each */
    assert_int_equal(n36, 3);
    aems_doe_plan_free(&p);
}

static void test_array_spec(void **state)
{
    (void)state;
    char buf[64];
    const long a[] = {0, 1, 2, 3, 5, 7, 8, 10};
    aems_doe_array_spec(a, 8, buf, sizeof buf);
    assert_string_equal(buf, "0-3,5,7-8,10");
    aems_doe_array_spec(a + 4, 1, buf, sizeof buf);
    assert_string_equal(buf, "5");
    aems_doe_array_spec(a, 0, buf, sizeof buf);
    assert_string_equal(buf, "");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_full_factorial),
        cmocka_unit_test(test_full_factorial_refusals),
        cmocka_unit_test(test_latin_hypercube),
        cmocka_unit_test(test_latin_hypercube_levels),
        cmocka_unit_test(test_array_spec),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
