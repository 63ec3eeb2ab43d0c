/* test_lms_rk45.c — the benchmark's reproduction of the paper's approach (tests/lms_rk45.c:
 * solve_ivp's RK45 with events on the model's own modes) is itself checked: at a tight
 * tolerance it converges to the exact reference, and at the paper's rtol = atol = 1e-3 its
 * errors are the millimetres the benchmark quotes (so the accuracy bar is a real one). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include <cmocka.h>

#include "aems/pipeline.h"
#include "aems/lms.h"
#include "lms_check.h"

static void test_rk45_converges(void **state)
{
    (void)state;
    static lms_exact_result x;
    for (int ci = 0; ci < 2; ci++) {
        aems_lms_case c;
        if (ci == 0)
            aems_lms_case_validation(&c);
        else
            aems_lms_case_preliminary(&c, 1.6, 1.2);
        assert_int_equal(lms_exact_run(&c, 1e-4, &x), 0);
        lms_rk45_result tight, paper;
        assert_int_equal(lms_rk45_run(&c, 1e-10, 1e-10, 1e-4, &tight), 0);
        assert_int_equal(lms_rk45_run(&c, 1e-3, 1e-3, 1e-4, &paper), 0);
        assert_int_equal(tight.n_y, x.n_y);
        assert_int_equal(paper.n_y, x.n_y);
        double e_tight = lms_check_rk45_error(&tight, &x), e_paper = lms_check_rk45_error(&paper, &x);
        print_message("case %d: RK45 1e-10 max |dx| %.2e m (%ld steps), 1e-3 %.2e m (%ld steps)\n",
                      ci, e_tight, tight.steps, e_paper, paper.steps);
        assert_true(e_tight <= 1e-7);
        assert_true(fabs(tight.metrics.x1_max_m - x.metrics.x1_max_m) <= 1e-7);
        /* the same events but for the tail of a bouncing sequence: the model ends it when a
         * rebound can no longer rise above the position tolerance, the reference later */
        assert_true(labs(tight.events - (long)x.n_events) <= 4);
        assert_true(e_paper > 1e-4 && e_paper < 1e-2);
        assert_int_equal(paper.metrics.crash_mode, x.metrics.crash_mode);
        lms_rk45_free(&tight);
        lms_rk45_free(&paper);
        lms_exact_free(&x);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_rk45_converges)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
