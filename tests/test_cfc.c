/* test_cfc.c — the SAE J211 CFC filter against hand-computed responses (the coefficients of
 * the spec, the difference equation worked by hand for the first samples of a step, the
 * closed-form steady-state gain and zero phase of the forward-backward pair on sines, the
 * antisymmetry of a zero-phase step response) and the FMVSS 208 clip on constructed pulses. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "aems/filter.h"
#include "aems/lms.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static void assert_close(double got, double want, double tol)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("got %.15g, want %.15g (tol %g)", got, want, tol);
}

/* CFC 60 at 10 kHz, worked out from the spec's formulas:
 * wd = 2 pi 60 2.0775 = 783.19904854 rad/s; wa = tan(wd 1e-4 / 2) = tan(0.0391599524)
 * = 0.0391799820; D = 1 + sqrt2 wa + wa^2 = 1.0569432; a0 = wa^2/D = 1.45236747e-3;
 * b1 = -2(wa^2 - 1)/D = 1.88934322; b2 = (-1 + sqrt2 wa - wa^2)/D = -0.895152694. */
static void test_coefficients_cfc60_10khz(void **state)
{
    (void)state;
    aems_cfc_coeffs c;
    assert_int_equal(aems_cfc_coeffs_compute(60.0, 1e-4, &c, NULL), AEMS_OK);
    assert_close(c.wd_rad_per_s, 783.1990485399355, 1e-10);
    assert_close(c.wa, 0.039179982000053584, 1e-15);
    assert_close(c.a0, 0.0014523674735534124, 1e-16);
    assert_close(c.a1, 2.0 * 0.0014523674735534124, 1e-16);
    assert_close(c.a2, 0.0014523674735534124, 1e-16);
    assert_close(c.b1, 1.8893432242215735, 1e-14);
    assert_close(c.b2, -0.8951526941157872, 1e-14);
    /* unit DC gain: a0 + a1 + a2 = 1 - b1 - b2 (= 4 wa^2 / D) */
    assert_close(c.a0 + c.a1 + c.a2, 1.0 - c.b1 - c.b2, 1e-15);
}

/* The step 0, 1, 1, 1, ... through one forward pass from rest, by hand:
 * y0 = 0; y1 = a0; y2 = a0 + a1 + b1 y1 = 3a0 + b1 a0;
 * y3 = a0 + a1 + a2 + b1 y2 + b2 y1 = 4a0 + b1 y2 + b2 y1; y4 = 4a0 + b1 y3 + b2 y2. */
static void test_step_forward_first_samples(void **state)
{
    (void)state;
    aems_cfc_coeffs c;
    assert_int_equal(aems_cfc_coeffs_compute(60.0, 1e-4, &c, NULL), AEMS_OK);
    double x[6] = {0, 1, 1, 1, 1, 1}, y[6];
    aems_cfc_pass(&c, x, y, 6, 0);
    assert_close(y[0], 0.0, 0.0);
    assert_close(y[1], 0.0014523674735534124, 1e-17);
    assert_close(y[2], 0.007101123065898182, 1e-16);
    assert_close(y[3], 0.017925837986334427, 1e-16);
    assert_close(y[4], 0.03332094098850179, 1e-16);
    /* the same step backwards: the mirror image */
    double xb[6] = {1, 1, 1, 1, 1, 0}, yb[6];
    aems_cfc_pass(&c, xb, yb, 6, 1);
    assert_close(yb[4], 0.0014523674735534124, 1e-17);
    assert_close(yb[1], 0.03332094098850179, 1e-16);
    /* in place gives the same */
    aems_cfc_pass(&c, x, x, 6, 0);
    for (int i = 0; i < 6; i++)
        assert_close(x[i], y[i], 0.0);
}

/* A constant signal passes unchanged (steady-state start, DC gain 1), both ways. */
static void test_constant_unchanged(void **state)
{
    (void)state;
    double x[50];
    for (int i = 0; i < 50; i++)
        x[i] = 7.25;
    assert_int_equal(aems_cfc_filter(60.0, 1e-4, x, x, 50, NULL), AEMS_OK);
    for (int i = 0; i < 50; i++)
        assert_close(x[i], 7.25, 1e-11); /* round-off of a0..b2 only */
}

/* Steady state of the forward-backward pair on sin(2 pi f t): the bilinear transform maps
 * f to Omega = tan(pi f T); each pass has |H|^2 = wa^4 / (wa^4 + Omega^4) with opposite
 * phases, so the output is G sin(2 pi f t) with G = 1 / (1 + (tan(pi f T)/wa)^4) and no
 * phase shift: 0.974807 at 50 Hz, 0.707255 at 100 Hz (-3 dB), 0.5 at 124.65 Hz (-6 dB),
 * 0.130738 at 200 Hz. Checked sample by sample away from the ends (the poles have radius
 * sqrt(-b2) = 0.946 per sample, so the start-up transient is below 1e-12 after 600 samples). */
static void test_sine_gain_and_zero_phase(void **state)
{
    (void)state;
    const double T = 1e-4;
    const size_t n = 10000; /* 1 s */
    const double f[4] = {50.0, 100.0, 124.65, 200.0};
    const double g[4] = {0.9748067615125297, 0.7072546459018897, 0.5, 0.13073752119379092};
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
    assert_non_null(x);
    assert_non_null(y);
    for (int k = 0; k < 4; k++) {
        for (size_t i = 0; i < n; i++)
            x[i] = sin(2.0 * M_PI * f[k] * (double)i * T);
        assert_int_equal(aems_cfc_filter(60.0, T, x, y, n, NULL), AEMS_OK);
        for (size_t i = 2000; i < 8000; i++)
            assert_close(y[i], g[k] * x[i], 1e-9);
    }
    free(x);
    free(y);
}

/* A zero-phase filter has a symmetric impulse response h, so its step response s obeys
 * s(n) + s(-n-1) = 1 about the step sample k0. Also 0 long before, 1 long after. */
static void test_step_zero_phase_antisymmetry(void **state)
{
    (void)state;
    const size_t n = 20000, k0 = 10000;
    double *x = malloc(n * sizeof *x);
    assert_non_null(x);
    for (size_t i = 0; i < n; i++)
        x[i] = i >= k0 ? 1.0 : 0.0;
    assert_int_equal(aems_cfc_filter(60.0, 1e-4, x, x, n, NULL), AEMS_OK);
    for (size_t m = 0; m < 300; m++)
        assert_close(x[k0 + m] + x[k0 - 1 - m], 1.0, 1e-12);
    assert_close(x[0], 0.0, 1e-12);
    assert_close(x[n - 1], 1.0, 1e-12);
    /* halfway: s(0) + s(-1) = 1 with s(0) > 1/2 > s(-1); the response is smooth there */
    assert_true(x[k0] > 0.5 && x[k0 - 1] < 0.5);
    free(x);
}

static void test_bad_arguments(void **state)
{
    (void)state;
    aems_cfc_coeffs c;
    aems_error err;
    assert_int_equal(aems_cfc_coeffs_compute(0.0, 1e-4, &c, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "CFC"));
    assert_int_equal(aems_cfc_coeffs_compute(60.0, -1.0, &c, &err), AEMS_EINVAL);
    /* the prewarp needs wd T/2 < 0.45 pi = 1.414: T = 2 ms (0.78 rad) passes, 5 ms
     * (1.96 rad) is refused */
    assert_int_equal(aems_cfc_coeffs_compute(60.0, 2e-3, &c, &err), AEMS_OK);
    assert_int_equal(aems_cfc_coeffs_compute(60.0, 5e-3, &c, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "too coarse"));
}

/* Triangle pulse peak A, base W, vertices on samples: time(y >= L) = W (1 - L/A), so the
 * 3 ms clip is A (1 - 3/W): 40 g over 12 ms gives 30 g. */
static void test_clip_triangle(void **state)
{
    (void)state;
    const double T = 1e-4;
    double y[200];
    memset(y, 0, sizeof y);
    for (int i = 0; i <= 120; i++) /* 0 at i = 0 and 120, 40 at i = 60 */
        y[20 + i] = 40.0 * (1.0 - fabs(i - 60.0) / 60.0);
    assert_close(aems_clip_level(y, 200, T, 3e-3), 30.0, 1e-9);
    assert_close(aems_clip_level(y, 200, T, 6e-3), 20.0, 1e-9);
    assert_close(aems_clip_level(y, 200, T, 0.0), 40.0, 0.0);
}

/* Trapezoid: 1 ms ramps up and down to a 2 ms plateau of 50 g: time(y >= L) =
 * 2 + 2 (1 - L/50) ms, which is 3 ms at L = 25 g; a 2 ms window gives the plateau, 50 g. */
static void test_clip_trapezoid(void **state)
{
    (void)state;
    const double T = 1e-4;
    double y[100];
    memset(y, 0, sizeof y);
    for (int i = 0; i <= 10; i++) {
        y[10 + i] = 5.0 * i;       /* up: 0 .. 50 over 1 ms */
        y[40 + i] = 50.0 - 5.0 * i; /* down: 50 .. 0 over 1 ms */
    }
    for (int i = 20; i <= 40; i++)
        y[i] = 50.0;
    assert_close(aems_clip_level(y, 100, T, 3e-3), 25.0, 1e-9);
    assert_close(aems_clip_level(y, 100, T, 2e-3), 50.0, 0.0); /* plateau lasts 2 ms */
}

/* Cumulative, not contiguous: 2 ms at 50 g and, later, 2 ms at exactly 40 g (one-sample
 * ramps). Above any level over 40 g only the first pulse counts (2.0x ms < 3 ms); at 40 g
 * both do (4.04 ms): the clip is 40 g. A single 100 g spike of one sample does not move it. */
static void test_clip_cumulative(void **state)
{
    (void)state;
    const double T = 1e-4;
    double y[300];
    memset(y, 0, sizeof y);
    for (int i = 21; i <= 41; i++)
        y[i] = 50.0;
    for (int i = 101; i <= 121; i++)
        y[i] = 40.0;
    assert_close(aems_clip_level(y, 300, T, 3e-3), 40.0, 1e-9);
    y[200] = 100.0;
    assert_close(aems_clip_level(y, 300, T, 3e-3), 40.0, 1e-9);
    /* a record shorter than the window has no clip */
    assert_true(isnan(aems_clip_level(y, 20, T, 3e-3)));
}

/* Reference: time above L over the whole curve, by the definition, and plain bisection. */
static double ref_time(const double *y, size_t n, double dt, double L)
{
    double t = 0.0;
    for (size_t i = 0; i + 1 < n; i++) {
        double a = y[i], b = y[i + 1];
        double lo = a < b ? a : b, hi = a < b ? b : a;
        if (lo >= L)
            t += dt;
        else if (hi > L)
            t += dt * (hi - L) / (hi - lo);
    }
    return t;
}

static double ref_clip(const double *y, size_t n, double dt, double dur)
{
    double lo = y[0], hi = y[0];
    for (size_t i = 1; i < n; i++) {
        lo = y[i] < lo ? y[i] : lo;
        hi = y[i] > hi ? y[i] : hi;
    }
    if (ref_time(y, n, dt, hi) >= dur)
        return hi;
    for (int it = 0; it < 300; it++) {
        double mid = 0.5 * (lo + hi);
        if (ref_time(y, n, dt, mid) >= dur)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* The fast clip (only the segments that can matter) equals the definition on random
 * signals, including many equal values (quantised to 1 g) and flat stretches. */
static void test_clip_matches_definition(void **state)
{
    (void)state;
    unsigned long long seed = 12345;
    double y[500];
    for (int trial = 0; trial < 60; trial++) {
        size_t n = 20 + (size_t)(trial * 7) % 480;
        for (size_t i = 0; i < n; i++) {
            seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
            double u = (double)(seed >> 11) / 9007199254740992.0;
            y[i] = trial % 2 ? floor(40.0 * u) : 40.0 * u * sin(0.01 * (double)i);
        }
        const double dur[3] = {3e-4, 3e-3, 1e-2};
        for (int k = 0; k < 3; k++) {
            double want = ref_clip(y, n, 1e-4, dur[k]);
            double got = aems_clip_level(y, n, 1e-4, dur[k]);
            if ((double)(n - 1) * 1e-4 < dur[k]) {
                assert_true(isnan(got));
                continue;
            }
            if (!(fabs(got - want) <= 1e-9 * (1.0 + fabs(want))))
                fail_msg("trial %d n %zu dur %g: got %.15g, want %.15g", trial, n, dur[k], got,
                         want);
        }
    }
}

/* aems_decel_measures (issue 11: the one CFC peak and 3 ms clip of the sweep and the pipeline):
 * on a half-sine pulse it equals aems_cfc_filter + the peak + aems_clip_level to the bit; a
 * record with a NaN sample has no measures (the sweep used to count it as 0 g). */
static void test_decel_measures(void **state)
{
    (void)state;
    enum { N = 1001 };
    static double a1[N], d[N], ref[N];
    for (int k = 0; k < N; k++) {
        double t = k * AEMS_DECEL_DT_S;
        a1[k] = t < 0.08 ? -25.0 * AEMS_G_M_PER_S2 * sin(M_PI * t / 0.08) : 0.0;
        ref[k] = -a1[k] / AEMS_G_M_PER_S2;
    }
    aems_cfc_coeffs c;
    assert_int_equal(aems_cfc_coeffs_compute(60.0, AEMS_DECEL_DT_S, &c, NULL), AEMS_OK);
    assert_int_equal(aems_cfc_filter(60.0, AEMS_DECEL_DT_S, ref, ref, N, NULL), AEMS_OK);
    double peak_ref = -INFINITY;
    for (int k = 0; k < N; k++)
        peak_ref = fmax(peak_ref, ref[k]);
    double clip_ref = aems_clip_level(ref, N, AEMS_DECEL_DT_S, AEMS_CLIP_DURATION_S);
    double peak, clip;
    aems_decel_from_a1(a1, N, d);
    aems_decel_measures(&c, d, N, AEMS_DECEL_DT_S, AEMS_CLIP_DURATION_S, &peak, &clip);
    assert_true(peak == peak_ref && clip == clip_ref);
    assert_true(peak > 24.0 && peak < 25.0 && clip < peak && clip > 23.0);
    assert_memory_equal(d, ref, sizeof ref);
    a1[500] = NAN;
    aems_decel_from_a1(a1, N, d);
    aems_decel_measures(&c, d, N, AEMS_DECEL_DT_S, AEMS_CLIP_DURATION_S, &peak, &clip);
    assert_true(isnan(peak) && isnan(clip));
    aems_decel_measures(&c, d, 0, AEMS_DECEL_DT_S, AEMS_CLIP_DURATION_S, &peak, &clip);
    assert_true(isnan(peak) && isnan(clip));
}

/* The history CSV's CFC 60 column (lms_csv.c): the filtered record interpolated at a row's
 * time, worked by hand: samples 1, 3, 2 at 0, 0.1, 0.2 ms; t = 0.05 ms is halfway (2),
 * 0.175 ms three quarters into [3, 2] (2.25); before 0 and past the end the end values. */
static void test_history_cfc_interpolation(void **state)
{
    (void)state;
    const double g[3] = {1.0, 3.0, 2.0};
    assert_close(aems_lms_history_cfc_at(g, 3, 1e-4, 0.0), 1.0, 0);
    assert_close(aems_lms_history_cfc_at(g, 3, 1e-4, 0.5e-4), 2.0, 1e-12);
    assert_close(aems_lms_history_cfc_at(g, 3, 1e-4, 1.75e-4), 2.25, 1e-12);
    assert_close(aems_lms_history_cfc_at(g, 3, 1e-4, 2e-4), 2.0, 0);
    assert_close(aems_lms_history_cfc_at(g, 3, 1e-4, 5e-4), 2.0, 0);
    assert_close(aems_lms_history_cfc_at(g, 3, 1e-4, -1e-4), 1.0, 0);
    assert_true(isnan(aems_lms_history_cfc_at(NULL, 0, 1e-4, 0.0)));
}

/* The column's filter is CFC 60 of -a1/g on the run's a1 record: a constant 98.0665 m/s^2
 * deceleration record (steady state) stays 10 g through both passes; no a1 record gives no
 * column (NULL, 0: the rows get an empty field). */
static void test_history_cfc60_record(void **state)
{
    (void)state;
    aems_lms_result r;
    aems_lms_result_init(&r);
    double a1[50];
    for (size_t i = 0; i < 50; i++)
        a1[i] = -10.0 * AEMS_G_M_PER_S2;
    r.a1_m_per_s2 = a1;
    r.n_a1 = 50;
    r.a1_dt_s = 1e-4;
    double *g = NULL;
    size_t n = 0;
    assert_int_equal(aems_lms_history_cfc60(&r, &g, &n, NULL), AEMS_OK);
    assert_int_equal(n, 50);
    for (size_t i = 0; i < n; i++)
        assert_close(g[i], 10.0, 1e-9);
    free(g);
    r.n_a1 = 0;
    assert_int_equal(aems_lms_history_cfc60(&r, &g, &n, NULL), AEMS_OK);
    assert_null(g);
    assert_int_equal(n, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_coefficients_cfc60_10khz),
        cmocka_unit_test(test_step_forward_first_samples),
        cmocka_unit_test(test_constant_unchanged),
        cmocka_unit_test(test_sine_gain_and_zero_phase),
        cmocka_unit_test(test_step_zero_phase_antisymmetry),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_clip_triangle),
        cmocka_unit_test(test_clip_trapezoid),
        cmocka_unit_test(test_clip_cumulative),
        cmocka_unit_test(test_clip_matches_definition),
        cmocka_unit_test(test_decel_measures),
        cmocka_unit_test(test_history_cfc_interpolation),
        cmocka_unit_test(test_history_cfc60_record),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
