/* test_lms_faults.c — numerical faults are input errors (issue 7, item 4), tested against the
 * public API of include/aems/lms.h only:
 *   - a CVODE failure (too much work: max_steps tiny; tolerances too tight) is AEMS_ESOLVER or
 *     AEMS_EINVAL with a message holding the time, each spring's mode and the parameters,
 *     never an abort, and never a silent partial history (n_history = n_events = n_a1 = 0,
 *     also when the result held a complete earlier run);
 *   - the solver is usable again after a failure and gives bit-identical results;
 *   - every non-finite, zero or negative case field is AEMS_EINVAL naming the field;
 *   - absurd options (NaN tolerances, an output interval of 1e-15 s) are refused or fail
 *     cleanly, quickly, without an attempt to allocate 10^14 samples. */
#include <math.h>
#include <regex.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "aems/pipeline.h"
#include "aems/lms.h"

/* The message matches the extended regular expression `re` (a field is named as "NAME =" or
 * "NAME (unit)", optionally with the spring number: "lc1 (m)"). */
static void assert_matches(const char *msg, const char *re)
{
    regex_t rx;
    assert_int_equal(regcomp(&rx, re, REG_EXTENDED | REG_NOSUB), 0);
    int ok = regexec(&rx, msg, 0, NULL, 0) == 0;
    regfree(&rx);
    if (!ok)
        fail_msg("message '%s' does not match /%s/", msg, re);
}

/* The message of a solver failure: a time (t = 0.00123 or t=1.2e-05 s), a mode name of a
 * spring, and the case parameters r, gamma and V0 with their values. */
static void assert_solver_message(const char *msg, const aems_lms_case *c)
{
    char want[64];
    assert_true(strlen(msg) > 0);
    assert_matches(msg, "(^|[^A-Za-z_])t *= *[-+]?[0-9.]+(e[-+]?[0-9]+)?");
    assert_matches(msg, "(Z1|Z2|Z3|UNL|SEP|LOCK)");
    snprintf(want, sizeof want, "%g", c->r);
    if (!strstr(msg, want))
        fail_msg("message '%s' lacks r = %s", msg, want);
    snprintf(want, sizeof want, "%g", c->gamma);
    if (!strstr(msg, want))
        fail_msg("message '%s' lacks gamma = %s", msg, want);
    snprintf(want, sizeof want, "%g", c->v0_m_per_s);
    if (!strstr(msg, want))
        fail_msg("message '%s' lacks V0 = %s", msg, want);
}

/* A result that holds nothing of a run. */
static void assert_no_partial_output(const aems_lms_result *r)
{
    assert_int_equal(r->n_history, 0);
    assert_int_equal(r->n_events, 0);
    assert_int_equal(r->n_a1, 0);
}

/* Too much work: two steps per segment cannot reach the first event of the validation case. */
static void test_max_steps_tiny(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_options o;
    aems_lms_result r;
    aems_error err;
    aems_lms_case_validation(&c);
    aems_lms_options_default(&o);
    o.a1_dt_s = 1e-4;
    aems_lms_result_init(&r);
    for (long steps = 1; steps <= 3; steps++) {
        o.max_steps = steps;
        aems_error_clear(&err);
        int rc = aems_lms_simulate(&c, &o, &r, &err);
        assert_int_equal(rc, AEMS_ESOLVER);
        assert_int_equal(err.code, AEMS_ESOLVER);
        assert_solver_message(err.message, &c);
        assert_no_partial_output(&r);
    }
    aems_lms_result_free(&r);
}

/* A failure after a complete run into the same result must not leave that run's history
 * behind (a caller that ignores the status must not write stale samples). */
static void test_failure_clears_reused_result(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_options o;
    aems_lms_result r;
    aems_error err;
    aems_lms_case_validation(&c);
    aems_lms_options_default(&o);
    o.a1_dt_s = 1e-4;
    aems_lms_result_init(&r);
    assert_int_equal(aems_lms_simulate(&c, &o, &r, &err), AEMS_OK);
    assert_true(r.n_history > 100);
    assert_true(r.n_events > 0);
    assert_true(r.n_a1 > 100);
    o.max_steps = 2;
    assert_int_equal(aems_lms_simulate(&c, &o, &r, &err), AEMS_ESOLVER);
    assert_no_partial_output(&r);
    aems_lms_result_free(&r);
}

/* The same solver after a failure gives exactly what a fresh solver gives. */
static void test_solver_recovers(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_options o, bad;
    aems_lms_result fresh, again;
    aems_lms_solver *s;
    aems_error err;
    aems_lms_case_validation(&c);
    aems_lms_options_default(&o);
    bad = o;
    bad.max_steps = 2;
    aems_lms_result_init(&fresh);
    aems_lms_result_init(&again);
    assert_int_equal(aems_lms_simulate(&c, &o, &fresh, &err), AEMS_OK);
    assert_int_equal(aems_lms_solver_new(&s, &err), AEMS_OK);
    assert_int_equal(aems_lms_solver_run(s, &c, &bad, &again, &err), AEMS_ESOLVER);
    assert_int_equal(aems_lms_solver_run(s, &c, &o, &again, &err), AEMS_OK);
    aems_lms_solver_free(s);
    assert_int_equal(again.n_history, fresh.n_history);
    assert_int_equal(again.n_events, fresh.n_events);
    assert_true(again.metrics.x1_max_m == fresh.metrics.x1_max_m);
    assert_true(again.metrics.peak_decel_g == fresh.metrics.peak_decel_g);
    assert_int_equal(again.metrics.crash_mode, fresh.metrics.crash_mode);
    assert_int_equal(memcmp(again.history, fresh.history, fresh.n_history * sizeof *fresh.history), 0);
    aems_lms_result_free(&fresh);
    aems_lms_result_free(&again);
}

/* Tolerances CVODE cannot meet (rtol 1e-300) or that are not numbers: a clean error (input or
 * solver), never an abort, nothing partial. */
static void test_impossible_tolerances(void **state)
{
    (void)state;
    const double rtols[] = {1e-300, 0.0, -1e-6, NAN, INFINITY};
    aems_lms_case c;
    aems_lms_options o;
    aems_lms_result r;
    aems_error err;
    aems_lms_case_validation(&c);
    aems_lms_result_init(&r);
    for (size_t i = 0; i < sizeof rtols / sizeof rtols[0]; i++) {
        aems_lms_options_default(&o);
        o.rtol = rtols[i];
        aems_error_clear(&err);
        int rc = aems_lms_simulate(&c, &o, &r, &err);
        if (rc != AEMS_EINVAL && rc != AEMS_ESOLVER)
            fail_msg("rtol %g: status %d (%s), want EINVAL or ESOLVER", rtols[i], rc, err.message);
        assert_int_equal(err.code, rc);
        assert_true(strlen(err.message) > 0);
        if (rc == AEMS_ESOLVER)
            assert_solver_message(err.message, &c);
        assert_no_partial_output(&r);
    }
    for (int k = 0; k < 2; k++) {
        aems_lms_options_default(&o);
        if (k == 0)
            o.atol_scale = NAN;
        else
            o.atol_scale = -1.0;
        aems_error_clear(&err);
        int rc = aems_lms_simulate(&c, &o, &r, &err);
        if (rc != AEMS_EINVAL && rc != AEMS_ESOLVER)
            fail_msg("atol_scale %g: status %d, want EINVAL or ESOLVER", o.atol_scale, rc);
        assert_no_partial_output(&r);
    }
    aems_lms_result_free(&r);
}

/* Every double field of the case set to NaN, +inf, -inf, 0 or -1 where those are invalid:
 * AEMS_EINVAL, the message names the field, nothing partial, no abort. */
static void test_bad_case_fields(void **state)
{
    (void)state;
    static const struct {
        const char *name; /* as the message names it (the prefix check allows "k1: lc") */
        size_t off;
        int zero_ok;      /* 0 is a valid value of this field */
    } fields[] = {
        {"v0", offsetof(aems_lms_case, v0_m_per_s), 0},
        {"m1", offsetof(aems_lms_case, m1_kg), 0},
        {"rho", offsetof(aems_lms_case, rho), 0},
        {"gamma", offsetof(aems_lms_case, gamma), 0},
        {"r", offsetof(aems_lms_case, r), 0},
        {"e", offsetof(aems_lms_case, e_restitution), 1},
        {"t_end", offsetof(aems_lms_case, t_end_s), 0},
        {"lc", offsetof(aems_lms_case, spring[0].lc_m), 0},
        {"p", offsetof(aems_lms_case, spring[0].p), 0},
        {"q", offsetof(aems_lms_case, spring[0].q), 0},
        {"s", offsetof(aems_lms_case, spring[0].s), 0},
        {"lc", offsetof(aems_lms_case, spring[1].lc_m), 0},
        {"p", offsetof(aems_lms_case, spring[1].p), 0},
        {"q", offsetof(aems_lms_case, spring[1].q), 0},
        {"s", offsetof(aems_lms_case, spring[1].s), 0},
    };
    const double bad[] = {NAN, INFINITY, -INFINITY, 0.0, -1.0};
    aems_lms_options o;
    aems_lms_result r;
    aems_error err;
    aems_lms_options_default(&o);
    aems_lms_result_init(&r);
    for (size_t f = 0; f < sizeof fields / sizeof fields[0]; f++) {
        for (size_t b = 0; b < sizeof bad / sizeof bad[0]; b++) {
            if (bad[b] == 0.0 && fields[f].zero_ok)
                continue;
            aems_lms_case c;
            aems_lms_case_validation(&c);
            *(double *)((char *)&c + fields[f].off) = bad[b];
            aems_error_clear(&err);
            int rc = aems_lms_simulate(&c, &o, &r, &err);
            if (rc != AEMS_EINVAL)
                fail_msg("%s = %g: status %d (%s), want EINVAL", fields[f].name, bad[b], rc,
                         err.message);
            char re[64];
            snprintf(re, sizeof re, "(^|[^a-z_])%s[0-9]? *(=|\\()", fields[f].name);
            assert_matches(err.message, re);
            assert_no_partial_output(&r);
        }
    }
    aems_lms_result_free(&r);
}

/* The spring-shape rules of the spec: p >= q, q >= 1 and s <= 1 are input errors. */
static void test_bad_spring_shape(void **state)
{
    (void)state;
    aems_lms_options o;
    aems_lms_result r;
    aems_error err;
    aems_lms_options_default(&o);
    aems_lms_result_init(&r);
    for (int j = 0; j < 2; j++) {
        for (int k = 0; k < 5; k++) {
            aems_lms_case c;
            aems_lms_case_validation(&c);
            aems_spring_params *s = &c.spring[j];
            switch (k) {
            case 0: s->p = s->q; break;          /* p = q */
            case 1: s->p = s->q * 1.5; break;    /* p > q */
            case 2: s->q = 1.0; break;           /* q = 1 */
            case 3: s->s = 1.0; break;           /* s = 1 */
            default: s->s = 0.5; break;          /* s < 1 */
            }
            aems_error_clear(&err);
            int rc = aems_lms_simulate(&c, &o, &r, &err);
            if (rc != AEMS_EINVAL)
                fail_msg("spring %d case %d: status %d (%s), want EINVAL", j + 1, k, rc,
                         err.message);
            char k_name[8];
            snprintf(k_name, sizeof k_name, "k%d", j + 1);
            if (!strstr(err.message, k_name))
                fail_msg("spring %d case %d: message '%s' does not name %s", j + 1, k,
                         err.message, k_name);
            assert_no_partial_output(&r);
        }
    }
    aems_lms_result_free(&r);
}

/* An output interval of 1e-15 s over 0.2 s would be 2e14 samples: the run must be refused
 * (EINVAL) or fail cleanly (ENOMEM), within seconds. Run in a child with an address-space cap
 * and an alarm, so a run that tries anyway fails this test instead of the machine. Skipped
 * under the sanitizers (ASan needs an unlimited address space). */
static void test_absurd_output_interval(void **state)
{
    (void)state;
    const char *san = getenv("AEMS_SANITIZE");
    if (san && *san == '1')
        skip();
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        struct rlimit lim = {(rlim_t)2 << 30, (rlim_t)2 << 30};
        setrlimit(RLIMIT_AS, &lim);
        alarm(30);
        int code = 0;
        for (int k = 0; k < 2 && code == 0; k++) {
            aems_lms_case c;
            aems_lms_options o;
            aems_lms_result r;
            aems_error err;
            aems_lms_case_validation(&c);
            aems_lms_options_default(&o);
            if (k == 0)
                o.output_dt_s = 1e-15;
            else
                o.a1_dt_s = 1e-15;
            aems_lms_result_init(&r);
            int rc = aems_lms_simulate(&c, &o, &r, &err);
            if (rc != AEMS_EINVAL && rc != AEMS_ENOMEM) {
                fprintf(stderr, "interval 1e-15 (%s): status %d, want EINVAL or ENOMEM\n",
                        k ? "a1_dt_s" : "output_dt_s", rc);
                code = 1;
            } else if (r.n_history != 0 || r.n_a1 != 0) {
                fprintf(stderr, "interval 1e-15: partial output left\n");
                code = 2;
            }
            aems_lms_result_free(&r);
        }
        _exit(code);
    }
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    if (WIFSIGNALED(st))
        fail_msg("absurd output interval: child killed by signal %d (alarm = hang, "
                 "SEGV/ABRT = crash or out of memory)", WTERMSIG(st));
    assert_int_equal(WEXITSTATUS(st), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_max_steps_tiny),
        cmocka_unit_test(test_failure_clears_reused_result),
        cmocka_unit_test(test_solver_recovers),
        cmocka_unit_test(test_impossible_tolerances),
        cmocka_unit_test(test_bad_case_fields),
        cmocka_unit_test(test_bad_spring_shape),
        cmocka_unit_test(test_absurd_output_interval),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
