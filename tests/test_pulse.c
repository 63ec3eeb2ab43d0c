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

#include "aems/filter.h"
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

/* --- Issue 13 item 5: the OLC integrated only as far as its searches go, against the
 * previous code written out here (the whole record integrated first, the searches over the
 * arrays, the same bisections, the filter in place on a copy; test_cfc.c holds the filter
 * to the one-sample loop): the same result bit for bit. */

static void old_at(const double *v, const double *s, double v0, size_t k, double u, double dt,
                   double *vt, double *st)
{
    double dv = v[k + 1] - v[k];
    *vt = v[k] + u * dv;
    *st = s[k] + (v0 - v[k]) * u * dt - 0.5 * dv * u * u * dt;
}

static double old_restraint(double s2, double s1, double v0, double v2, double t2, double t1)
{
    return s2 - s1 - 0.5 * (v0 - v2) * (t2 - t1);
}

/* the bisection of the previous code on interval k: f = travel (restraint 0) or D */
static double old_solve(const double *v, const double *s, double v0, double dt, size_t k,
                        double t1, double s1, int restraint, double target)
{
    double lo = 0, hi = 1;
    for (int i = 0; i < 200 && hi - lo > 1e-15; i++) {
        double mid = 0.5 * (lo + hi), vt, st;
        old_at(v, s, v0, k, mid, dt, &vt, &st);
        double f = restraint ? old_restraint(st, s1, v0, vt, ((double)k + mid) * dt, t1) : st;
        if (f < target)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* The previous aems_olc_compute for valid arguments and a finite pulse. */
static void old_olc(const double *decel_g, size_t n, double dt, double v0, double cfc,
                    aems_olc_result *out)
{
    memset(out, 0, sizeof *out);
    out->olc_g = out->t1_s = out->t2_s = out->v_t2_m_per_s = NAN;
    out->cfc_hz = cfc > 0 ? cfc : 0;
    double *a = malloc(3 * n * sizeof *a), *v = a + n, *s = a + 2 * n;
    assert_non_null(a);
    memcpy(a, decel_g, n * sizeof *a);
    if (cfc > 0) /* in place on the copy, as before (test_cfc: equal to the old loop) */
        assert_int_equal(aems_cfc_filter(cfc, dt, a, a, n, NULL), AEMS_OK);
    v[0] = v0;
    s[0] = 0;
    for (size_t k = 1; k < n; k++) {
        v[k] = v[k - 1] - 0.5 * (a[k - 1] + a[k]) * G * dt;
        s[k] = s[k - 1] + (v0 - 0.5 * (v[k - 1] + v[k])) * dt;
    }
    size_t k = 0;
    while (k + 1 < n && s[k + 1] < AEMS_OLC_FREE_TRAVEL_M)
        k++;
    if (k + 1 >= n) {
        free(a);
        return;
    }
    double u = old_solve(v, s, v0, dt, k, 0, 0, 0, AEMS_OLC_FREE_TRAVEL_M), v1, s1;
    old_at(v, s, v0, k, u, dt, &v1, &s1);
    double t1 = ((double)k + u) * dt;
    size_t j = k;
    while (j + 1 < n && old_restraint(s[j + 1], s1, v0, v[j + 1], (double)(j + 1) * dt, t1) <
                            AEMS_OLC_RESTRAINT_TRAVEL_M)
        j++;
    if (j + 1 >= n) {
        free(a);
        return;
    }
    u = old_solve(v, s, v0, dt, j, t1, s1, 1, AEMS_OLC_RESTRAINT_TRAVEL_M);
    double v2, s2;
    old_at(v, s, v0, j, u, dt, &v2, &s2);
    out->found = 1;
    out->t1_s = t1;
    out->t2_s = ((double)j + u) * dt;
    out->v_t2_m_per_s = v2;
    out->olc_g = (v0 - v2) / (out->t2_s - out->t1_s) / G;
    free(a);
}

static int same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

/* Every field of the new OLC equals the previous one bit for bit on crash-like pulses
 * (a half sine of random height and length plus noise, a rebound after it, whole-g ties,
 * a pulse that accelerates the vehicle for a while, one that leaves it faster than v0), v0 5..35 m/s, records from 2 samples
 * to 0.15 s, no filter, CFC 60 and CFC 180: found and not found both come up. A pulse with
 * a NaN or an infinity anywhere is refused naming that sample, filter or not. */
static void test_olc_bitwise_previous(void **state)
{
    (void)state;
    static double x[1501];
    unsigned long long seed = 1312;
    size_t found = 0, not_found = 0;
    const double cfcs[3] = {0.0, 60.0, AEMS_OLC_CFC_DEFAULT};
    for (int trial = 0; trial < 900; trial++) {
        double u[4];
        for (int i = 0; i < 4; i++) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            u[i] = (double)(seed >> 11) / 9007199254740992.0;
        }
        size_t n = trial % 10 == 0 ? 2 + (size_t)trial % 30 : 2 + (size_t)(u[0] * 1499);
        double amp = 5.0 + 45.0 * u[1], len = 0.02 + 0.1 * u[2], v0 = 5.0 + 30.0 * u[3];
        for (size_t k = 0; k < n; k++) {
            double t = (double)k * 1e-4;
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            double noise = (double)(seed >> 11) / 9007199254740992.0 - 0.5;
            double p = t < len ? amp * sin(M_PI * t / len) : (t < 1.3 * len ? -0.2 * amp : 0);
            switch (trial % 5) {
            case 0: x[k] = p + noise; break;
            case 1: x[k] = p; break;
            case 2: x[k] = floor(p + 0.5); break;
            case 3: x[k] = t < 0.2 * len ? -5.0 : p; break;
            /* 50 g, then -100 g: the vehicle ends faster than v0, D(t2) > S(t2) − S(t1) */
            default: x[k] = t < 0.02 ? 50.0 : (t < 0.02 + 0.5 * len ? -4.0 * amp : 0.0); break;
            }
        }
        for (int ci = 0; ci < 3; ci++) {
            aems_olc_result got, want;
            assert_int_equal(aems_olc_compute(x, n, 1e-4, v0, cfcs[ci], &got, NULL), AEMS_OK);
            old_olc(x, n, 1e-4, v0, cfcs[ci], &want);
            if (got.found != want.found || !same_bits(got.olc_g, want.olc_g) ||
                !same_bits(got.t1_s, want.t1_s) || !same_bits(got.t2_s, want.t2_s) ||
                !same_bits(got.v_t2_m_per_s, want.v_t2_m_per_s) ||
                !same_bits(got.cfc_hz, want.cfc_hz))
                fail_msg("trial %d n %zu v0 %g CFC %g: found %d olc %a t2 %a, previous %d %a %a",
                         trial, n, v0, cfcs[ci], got.found, got.olc_g, got.t2_s, want.found,
                         want.olc_g, want.t2_s);
            found += want.found;
            not_found += !want.found;
        }
    }
    assert_true(found > 300 && not_found > 300);
    /* non-finite samples: refused, the first one named, whatever the filter */
    for (size_t k = 0; k < 200; k++)
        x[k] = 20.0;
    for (int ci = 0; ci < 3; ci++)
        for (size_t bad = 0; bad < 200; bad += 37) {
            x[bad] = bad % 2 ? INFINITY : NAN;
            aems_olc_result r;
            aems_error err;
            assert_int_equal(aems_olc_compute(x, 200, 1e-4, 10, cfcs[ci], &r, &err),
                             AEMS_EINVAL);
            char want[64];
            snprintf(want, sizeof want, "sample %zu of the pulse", bad);
            assert_non_null(strstr(err.message, want));
            assert_false(r.found);
            assert_true(isnan(r.olc_g));
            x[bad] = 20.0;
        }
    /* a filter class too high for the sampling and a NaN: the NaN is named first, as before */
    x[5] = NAN;
    aems_olc_result r;
    aems_error err;
    assert_int_equal(aems_olc_compute(x, 200, 1e-4, 10, 5000.0, &r, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "sample 5 of the pulse"));
    x[5] = 20.0;
    assert_int_equal(aems_olc_compute(x, 200, 1e-4, 10, 5000.0, &r, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "CFC"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_olc_constant_pulse),
        cmocka_unit_test(test_olc_half_sine),
        cmocka_unit_test(test_olc_short_record),
        cmocka_unit_test(test_olc_bad_input),
        cmocka_unit_test(test_olc_bitwise_previous),
        cmocka_unit_test(test_pulse_lsdyna_cards),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
