/* test_pulse.c — the occupant load criterion and the sled pulse (issue 14 items 1–2): the OLC
 * of a constant pulse in closed form (OLC = a (1 + 2 s1/(2 s2)) = 60/47 a for 65 and 235 mm),
 * of a half-sine pulse against the same equations solved on its exact speed and travel, the
 * CFC filter's effect, a record too short, bad input; the LS-DYNA include card by card. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "aems/lms.h"
#include "aems/pulse.h"

#define G AEMS_G_M_PER_S2
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* |a - b| <= tol, with both numbers in the failure message. */
#define assert_near(a, b, tol)                                                             \
    do {                                                                                   \
        double a_ = (a), b_ = (b), t_ = (tol);                                             \
        if (!(fabs(a_ - b_) <= t_))                                                        \
            fail_msg("%s = %.17g, expected %.17g within %g", #a, a_, b_, t_);              \
    } while (0)

/* A constant deceleration a (g) until the vehicle stops, then 0; 10 kHz for t_end. */
static double *constant_pulse(double a_g, double v0, double t_end, size_t *n)
{
    *n = (size_t)(t_end / 1e-4) + 1;
    double *x = malloc(*n * sizeof *x);
    for (size_t k = 0; k < *n; k++)
        x[k] = (double)k * 1e-4 * a_g * G < v0 ? a_g : 0;
    return x;
}

/* Constant pulse: t1 = sqrt(2 s1/a), t2 − t1 = 2 s2/(a t1), OLC = a (1 + s1/s2) = 60/47 a,
 * while the vehicle still moves at t2 (v0 = 30 m/s, 20 g: t2 = 0.1188 s, stop at 0.153 s). */
static void test_olc_constant_pulse(void **state)
{
    (void)state;
    size_t n;
    double *x = constant_pulse(20, 30, 0.25, &n);
    aems_olc_result r;
    assert_int_equal(aems_olc_compute(x, n, 1e-4, 30, 0, &r, NULL), AEMS_OK);
    assert_true(r.found);
    double a = 20 * G, t1 = sqrt(2 * 0.065 / a), t2 = t1 + 2 * 0.235 / (a * t1);
    assert_near(r.t1_s, t1, 1e-12);
    assert_near(r.t2_s, t2, 1e-12);
    assert_near(r.olc_g, 20.0 * 60.0 / 47.0, 1e-9);
    assert_near(r.v_t2_m_per_s, 30 - a * t2, 1e-9);
    assert_true(r.cfc_hz == 0);
    free(x);
}

/* Half-sine a(t) = A sin(pi t/T): v = v0 − A T/pi (1 − cos(pi t/T)),
 * S = A T/pi (t − T/pi sin(pi t/T)); t1 and t2 from the OLC equations on these exact
 * expressions by bisection. */
static double hs_A, hs_T, hs_v0;
static double hs_v(double t)
{
    double tt = fmin(t, hs_T);
    return hs_v0 - hs_A * hs_T / M_PI * (1 - cos(M_PI * tt / hs_T));
}
static double hs_s(double t)
{
    double tt = fmin(t, hs_T);
    double s = hs_A * hs_T / M_PI * (tt - hs_T / M_PI * sin(M_PI * tt / hs_T));
    return s + (hs_v0 - hs_v(hs_T)) * (t - tt);
}
static double bisect(double (*f)(double, double), double p, double lo, double hi, double target)
{
    for (int i = 0; i < 200; i++) {
        double mid = 0.5 * (lo + hi);
        if (f(mid, p) < target)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}
static double f_travel(double t, double p)
{
    (void)p;
    return hs_s(t);
}
static double f_restraint(double t2, double t1)
{
    return hs_s(t2) - hs_s(t1) - 0.5 * (hs_v0 - hs_v(t2)) * (t2 - t1);
}

static void test_olc_half_sine(void **state)
{
    (void)state;
    hs_A = 30 * G, hs_T = 0.08, hs_v0 = 56 / 3.6;
    size_t n = 2001;
    double *x = malloc(n * sizeof *x);
    for (size_t k = 0; k < n; k++) {
        double t = (double)k * 1e-4;
        x[k] = t < hs_T ? 30 * sin(M_PI * t / hs_T) : 0;
    }
    double t1 = bisect(f_travel, 0, 0, 0.2, 0.065);
    double t2 = bisect(f_restraint, t1, t1, 0.2, 0.235);
    double olc = (hs_v0 - hs_v(t2)) / (t2 - t1) / G;
    aems_olc_result r;
    assert_int_equal(aems_olc_compute(x, n, 1e-4, hs_v0, 0, &r, NULL), AEMS_OK);
    assert_true(r.found);
    /* the trapezoid speed of a sampled sine is second-order: 1e-4 s steps, errors ~1e-6 */
    assert_near(r.t1_s, t1, 2e-6);
    assert_near(r.t2_s, t2, 2e-6);
    assert_near(r.olc_g, olc, 1e-4 * olc);
    /* CFC 180 (the TB 027 filter) moves a smooth 80 ms pulse's OLC by well under 1 % */
    aems_olc_result rf;
    assert_int_equal(aems_olc_compute(x, n, 1e-4, hs_v0, AEMS_OLC_CFC_DEFAULT, &rf, NULL),
                     AEMS_OK);
    assert_true(rf.found && rf.cfc_hz == 180);
    assert_true(fabs(rf.olc_g / olc - 1) < 0.01);
    assert_true(rf.olc_g != r.olc_g);
    free(x);
}

/* A record that ends before 300 mm of relative travel: not found, no error. */
static void test_olc_short_record(void **state)
{
    (void)state;
    size_t n;
    double *x = constant_pulse(20, 30, 0.05, &n);
    aems_olc_result r;
    assert_int_equal(aems_olc_compute(x, n, 1e-4, 30, 0, &r, NULL), AEMS_OK);
    assert_false(r.found);
    assert_true(isnan(r.olc_g));
    assert_true(r.t1_s > 0 || isnan(r.t1_s));
    free(x);
}

static void test_olc_bad_input(void **state)
{
    (void)state;
    double x[4] = {1, 2, NAN, 3};
    aems_olc_result r;
    aems_error err;
    assert_int_equal(aems_olc_compute(x, 4, 1e-4, 10, 0, &r, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "sample 2"));
    assert_int_equal(aems_olc_compute(x, 1, 1e-4, 10, 0, &r, &err), AEMS_EINVAL);
    assert_int_equal(aems_olc_compute(x, 2, 0, 10, 0, &r, &err), AEMS_EINVAL);
    assert_int_equal(aems_olc_compute(x, 2, 1e-4, -1, 0, &r, &err), AEMS_EINVAL);
}

/* The include: card 1 of each curve is 8 fields of 10, every pair line two fields of 20
 * that read back as the resampled pulse in mm-ms-kg, and the stub prescribes velocity. */
static void test_pulse_lsdyna_cards(void **state)
{
    (void)state;
    size_t n;
    double *x = constant_pulse(20, 30, 0.01, &n); /* 101 samples at 0.1 ms */
    aems_pulse p;
    assert_int_equal(aems_pulse_make(x, n, 1e-4, 30, 0, 5e-4, &p, NULL), AEMS_OK);
    assert_int_equal(p.n, 21);
    assert_near(p.v_m_per_s[20], 30 - 20 * G * 0.01, 1e-9);
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    aems_pulse_write_options o = {AEMS_PULSE_DECELERATION, "mm-ms-kg", 7, 100, "test"};
    assert_int_equal(aems_pulse_write_lsdyna(&p, &o, f, NULL), AEMS_OK);
    fclose(f);
    int curves = 0, pairs = 0, stub = 0;
    char *save = NULL;
    const char *prev = "";
    for (char *line = strtok_r(buf, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        if (line[0] == '$')
            continue;
        if (line[0] == '*') {
            if (!strcmp(line, "*DEFINE_CURVE_TITLE"))
                curves++;
            prev = line;
            continue;
        }
        if (!strcmp(prev, "*BOUNDARY_PRESCRIBED_MOTION_RIGID")) {
            assert_int_equal(strlen(line), 80);
            long pid, dof, vad, lcid;
            assert_int_equal(sscanf(line, "%10ld%10ld%10ld%10ld", &pid, &dof, &vad, &lcid), 4);
            assert_int_equal(pid, 7);
            assert_int_equal(dof, 1);
            assert_int_equal(vad, 0);
            assert_int_equal(lcid, 100);
            stub = 1;
            prev = "";
            continue;
        }
        if (strlen(line) == 80) { /* card 1 */
            long lcid;
            assert_int_equal(sscanf(line, "%10ld", &lcid), 1);
            assert_true(lcid == 100 || lcid == 101);
            prev = "";
            continue;
        }
        if (strlen(line) != 40)
            continue; /* title text */
        char a[21] = {0}, b[21] = {0};
        memcpy(a, line, 20);
        memcpy(b, line + 20, 20);
        double t_ms = strtod(a, NULL), y = strtod(b, NULL);
        size_t i = (size_t)llround(t_ms / 0.5);
        assert_near(t_ms, 0.5 * (double)i, 1e-9);
        if (curves == 1)
            assert_near(y, p.v_m_per_s[i], 1e-9 * 30); /* m/s = mm/ms */
        else
            assert_near(y, -20 * G * 1e-3, 1e-12); /* mm/ms^2 */
        pairs++;
    }
    assert_int_equal(curves, 2);
    assert_int_equal(pairs, 42);
    assert_true(stub);
    free(buf);
    aems_pulse_free(&p);
    free(x);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_olc_constant_pulse),
        cmocka_unit_test(test_olc_half_sine),
        cmocka_unit_test(test_olc_short_record),
        cmocka_unit_test(test_olc_bad_input),
        cmocka_unit_test(test_pulse_lsdyna_cards),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
