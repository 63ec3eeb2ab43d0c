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

/* --- Issue 13 item 5: the faster filter, clip and measures against the previous code. ---
 * The previous implementations, written out plainly here (one sample a turn; the clip over
 * all segments: quickselect of the m-th largest segment minimum, the segments reaching it,
 * bisection on the whole sum): the new code must give the same doubles bit for bit. */

static double old_fmax(double x, double y)
{
    if (x > y)
        return x;
    if (x <= y)
        return y;
    return x != x ? y : x;
}

static double old_fmin(double x, double y)
{
    if (x < y)
        return x;
    if (x >= y)
        return y;
    return x != x ? y : x;
}

static void old_pass(const aems_cfc_coeffs *c, const double *x, double *y, size_t n,
                     int backward)
{
    if (n == 0)
        return;
    ptrdiff_t step = backward ? -1 : 1;
    ptrdiff_t i = backward ? (ptrdiff_t)n - 1 : 0;
    double x1 = x[i], x2 = x[i], y1 = x[i], y2 = x[i];
    for (size_t k = 0; k < n; k++, i += step) {
        double xi = x[i];
        double yi = c->a0 * xi + c->a1 * x1 + c->a2 * x2 + c->b1 * y1 + c->b2 * y2;
        x2 = x1;
        x1 = xi;
        y2 = y1;
        y1 = yi;
        y[i] = yi;
    }
}

static double old_time(const double *seg, size_t n, double dt, double L)
{
    double t = 0.0;
    for (size_t k = 0; k < n; k++) {
        double lo = seg[2 * k], hi = seg[2 * k + 1];
        if (lo >= L)
            t += dt;
        else if (hi > L)
            t += dt * (hi - L) / (hi - lo);
    }
    return t;
}

static double old_kth_largest(double *v, size_t n, size_t k)
{
    size_t left = 0, right = n - 1, want = k - 1;
    while (left < right) {
        double pivot = v[left + (right - left) / 2];
        size_t i = left, j = right;
        while (i <= j) {
            while (v[i] > pivot)
                i++;
            while (v[j] < pivot)
                j--;
            if (i <= j) {
                double t = v[i];
                v[i] = v[j];
                v[j] = t;
                i++;
                if (j == 0)
                    break;
                j--;
            }
        }
        if (want <= j)
            right = j;
        else if (want >= i)
            left = i;
        else
            return v[want];
    }
    return v[want];
}

static double old_clip(const double *y, size_t n, double dt, double dur)
{
    if (n < 2 || !(dt > 0.0) || !(dur >= 0.0) || (double)(n - 1) * dt < dur * (1.0 - 1e-12))
        return NAN;
    size_t ns = n - 1;
    double hi = y[0];
    for (size_t i = 1; i < n; i++)
        hi = old_fmax(hi, y[i]);
    size_t m = (size_t)ceil(dur / dt - 1e-9);
    if (m == 0)
        return hi;
    if (m > ns)
        m = ns;
    double *seg = malloc(2 * ns * sizeof *seg);
    assert_non_null(seg);
    for (size_t i = 0; i < ns; i++)
        seg[i] = old_fmin(y[i], y[i + 1]);
    double lo = old_kth_largest(seg, ns, m);
    size_t nc = 0;
    for (size_t i = 0; i < ns; i++) {
        double a = old_fmin(y[i], y[i + 1]), b = old_fmax(y[i], y[i + 1]);
        if (b >= lo) {
            seg[2 * nc] = a;
            seg[2 * nc + 1] = b;
            nc++;
        }
    }
    if (old_time(seg, nc, dt, hi) >= dur) {
        free(seg);
        return hi;
    }
    for (int it = 0; it < 200; it++) {
        double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi)
            break;
        if (old_time(seg, nc, dt, mid) >= dur)
            lo = mid;
        else
            hi = mid;
    }
    free(seg);
    return lo;
}

/* The same double, bit for bit (NaN equals NaN, 0 differs from -0). */
static int same_bits(double a, double b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

static unsigned long long lcg_state = 20261221;
static double lcg_uniform(void)
{
    lcg_state = lcg_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(lcg_state >> 11) / 9007199254740992.0;
}

/* Signal family `kind` over n samples: crash-like pulses (a half sine of random height and
 * length with noise, filtered or not), ties (whole g), flat, signed zeros, negative, a
 * single spike, a plateau of exactly 3 ms, a long flat top (more candidates than the fast
 * path keeps), values so large their sum overflows, and NaN / infinity. */
#define SIGNAL_KINDS 13
static void make_signal(int kind, double *y, size_t n)
{
    double amp = 5.0 + 60.0 * lcg_uniform(), len = 0.2 + 0.8 * lcg_uniform();
    for (size_t i = 0; i < n; i++) {
        double s = sin(M_PI * (double)i / ((double)n * len));
        double pulse = (double)i < (double)n * len ? amp * s : 0.0;
        switch (kind) {
        case 0: y[i] = pulse + 2.0 * (lcg_uniform() - 0.5); break;
        case 1: y[i] = pulse; break;
        case 2: y[i] = floor(40.0 * lcg_uniform()); break;
        case 3: y[i] = 7.25; break;
        case 4: y[i] = lcg_uniform() < 0.5 ? 0.0 : -0.0; break;
        case 5: y[i] = -pulse - 1.0; break;
        case 6: y[i] = i == n / 3 ? 100.0 : 0.0; break;
        case 7: y[i] = floor(pulse); break;
        case 8: y[i] = i < n / 4 ? 50.0 * (double)i / (double)(n / 4 + 1) : 50.0; break;
        case 9: y[i] = 1e307 * (1.0 + lcg_uniform()); break;
        case 10: y[i] = lcg_uniform() < 0.5 ? -0.0 : -3.0 * lcg_uniform(); break;
        case 11: y[i] = pulse; break;
        default: y[i] = pulse; break;
        }
    }
    if (kind == 6 && n > 2)
        y[n / 3 + 1] = 100.0; /* a spike of one segment at the top */
    if (kind == 11 && n > 40) {
        /* a plateau of exactly 3 ms (31 samples = 30 segments at 1e-4 s) above the rest */
        size_t i0 = n / 5;
        for (size_t i = i0; i < i0 + 31 && i < n; i++)
            y[i] = 80.0;
    }
    if (kind == 12 && n > 3)
        y[(size_t)(lcg_uniform() * (double)(n - 1))] = lcg_uniform() < 0.5 ? NAN : INFINITY;
}

/* aems_clip_level equals the previous clip bit for bit on every signal family, record
 * lengths from 2 samples (shorter than the clip: NAN) to 1500, clip durations from 0 to
 * 10 ms and two sampling intervals. */
static void test_clip_bitwise_previous(void **state)
{
    (void)state;
    static double y[1500];
    const double durs[] = {0.0, 1e-4, 3e-4, 2.95e-3, 3e-3, 1e-2};
    const double dts[] = {1e-4, 5e-5};
    size_t checked = 0, nan_seen = 0;
    for (int trial = 0; trial < 1200; trial++) {
        int kind = trial % SIGNAL_KINDS;
        size_t n = trial % 7 == 0 ? 2 + (size_t)trial % 40 : 2 + (size_t)(lcg_uniform() * 1498);
        make_signal(kind, y, n);
        for (size_t d = 0; d < sizeof durs / sizeof *durs; d++)
            for (size_t k = 0; k < 2; k++) {
                double want = old_clip(y, n, dts[k], durs[d]);
                double got = aems_clip_level(y, n, dts[k], durs[d]);
                if (!same_bits(got, want))
                    fail_msg("kind %d n %zu dt %g dur %g: got %a, previous %a", kind, n,
                             dts[k], durs[d], got, want);
                checked++;
                nan_seen += isnan(want);
            }
    }
    assert_true(checked == 1200 * 12);
    assert_true(nan_seen > 100); /* the short records did come up */
    /* the edges named by the issue: 30 samples (2.9 ms) have no 3 ms clip, 31 have */
    for (size_t i = 0; i < 31; i++)
        y[i] = 10.0 + (double)(i % 5);
    assert_true(isnan(aems_clip_level(y, 30, 1e-4, 3e-3)));
    assert_true(same_bits(aems_clip_level(y, 31, 1e-4, 3e-3), old_clip(y, 31, 1e-4, 3e-3)));
    assert_true(aems_clip_level(y, 31, 1e-4, 3e-3) == 10.0);
}

/* aems_cfc_pass and aems_cfc_filter equal the one-sample loop bit for bit: both directions,
 * in place and not, every length from 0 to 9 and 1001, the J211 coefficients (a2 = a0: the
 * kept product) and others (a2 != a0: the plain loop). */
static void test_cfc_pass_bitwise_previous(void **state)
{
    (void)state;
    static double x[1001], y[1001], r[1001], z[1001];
    aems_cfc_coeffs c60, c180, odd;
    assert_int_equal(aems_cfc_coeffs_compute(60.0, 1e-4, &c60, NULL), AEMS_OK);
    assert_int_equal(aems_cfc_coeffs_compute(180.0, 1e-4, &c180, NULL), AEMS_OK);
    odd = c60;
    odd.a2 = 0.75 * c60.a0;
    const aems_cfc_coeffs *cs[3] = {&c60, &c180, &odd};
    for (size_t n = 0; n <= 1001; n = n < 9 ? n + 1 : 1001) {
        for (size_t i = 0; i < n; i++)
            x[i] = 50.0 * lcg_uniform() - 10.0;
        for (int ci = 0; ci < 3; ci++)
            for (int bw = 0; bw < 2; bw++) {
                old_pass(cs[ci], x, r, n, bw);
                aems_cfc_pass(cs[ci], x, y, n, bw);
                assert_memory_equal(y, r, n * sizeof *y);
                memcpy(z, x, n * sizeof *z);
                aems_cfc_pass(cs[ci], z, z, n, bw);
                assert_memory_equal(z, r, n * sizeof *z);
            }
        old_pass(&c180, x, r, n, 0);
        old_pass(&c180, r, r, n, 1);
        assert_int_equal(aems_cfc_filter(180.0, 1e-4, x, y, n, NULL), AEMS_OK);
        assert_memory_equal(y, r, n * sizeof *y);
        if (n == 1001)
            break;
    }
}

/* aems_decel_measures equals the previous sequence (check every sample finite, forward and
 * backward pass in place, lms_fmax peak from -inf, the clip) bit for bit: the peak, the clip
 * and the filtered record, on every signal family (a record with a NaN or an infinity: both
 * NAN and the record untouched; one whose filter overflows: the plain path). */
static void test_decel_measures_bitwise_previous(void **state)
{
    (void)state;
    static double d[1500], r[1500];
    aems_cfc_coeffs c;
    assert_int_equal(aems_cfc_coeffs_compute(60.0, AEMS_DECEL_DT_S, &c, NULL), AEMS_OK);
    for (int trial = 0; trial < 600; trial++) {
        int kind = trial % SIGNAL_KINDS;
        size_t n = trial % 9 == 0 ? (size_t)trial % 40 : 1 + (size_t)(lcg_uniform() * 1499);
        make_signal(kind, d, n);
        memcpy(r, d, n * sizeof *r);
        double want_peak = NAN, want_clip = NAN;
        int finite = n > 0;
        for (size_t k = 0; k < n; k++)
            finite = finite && isfinite(r[k]);
        if (finite) {
            old_pass(&c, r, r, n, 0);
            old_pass(&c, r, r, n, 1);
            want_peak = -INFINITY;
            for (size_t k = 0; k < n; k++)
                want_peak = old_fmax(want_peak, r[k]);
            want_clip = old_clip(r, n, AEMS_DECEL_DT_S, AEMS_CLIP_DURATION_S);
        }
        double peak, clip;
        aems_decel_measures(&c, d, n, AEMS_DECEL_DT_S, AEMS_CLIP_DURATION_S, &peak, &clip);
        if (!same_bits(peak, want_peak) || !same_bits(clip, want_clip))
            fail_msg("kind %d n %zu: peak %a clip %a, previous %a %a", kind, n, peak, clip,
                     want_peak, want_clip);
        assert_memory_equal(d, r, n * sizeof *d);
    }
}

/* aems_cfc_filter_pair (the sweep's OLC filter, CFC 180, and rule 5's CFC 60 side by side)
 * gives each filter's output as aems_cfc_filter does, bit for bit, also with the CFC 60
 * output written over the input; aems_decel_measures_filtered on it with the pair's peak is
 * aems_decel_measures; a section that is not J211's (a2 != a0) is refused, nothing written. */
static void test_cfc_filter_pair_bitwise(void **state)
{
    (void)state;
    static double x[1500], ya[1500], yb[1500], wa[1500], wb[1500];
    aems_cfc_coeffs c180, c60;
    assert_int_equal(aems_cfc_coeffs_compute(180.0, AEMS_DECEL_DT_S, &c180, NULL), AEMS_OK);
    assert_int_equal(aems_cfc_coeffs_compute(60.0, AEMS_DECEL_DT_S, &c60, NULL), AEMS_OK);
    for (int trial = 0; trial < 400; trial++) {
        int kind = trial % (SIGNAL_KINDS - 1); /* finite records: the sweep's precondition */
        size_t n = trial % 9 == 0 ? 1 + (size_t)trial % 40 : 1 + (size_t)(lcg_uniform() * 1499);
        make_signal(kind, x, n);
        assert_int_equal(aems_cfc_filter(180.0, AEMS_DECEL_DT_S, x, wa, n, NULL), AEMS_OK);
        memcpy(wb, x, n * sizeof *wb);
        double want_peak, want_clip;
        aems_decel_measures(&c60, wb, n, AEMS_DECEL_DT_S, AEMS_CLIP_DURATION_S, &want_peak,
                            &want_clip);
        double pk, peak, clip;
        int in_place = trial % 2;
        if (in_place)
            memcpy(yb, x, n * sizeof *yb);
        assert_int_equal(aems_cfc_filter_pair(&c180, &c60, in_place ? yb : x, ya, yb, n, &pk), 0);
        assert_memory_equal(ya, wa, n * sizeof *ya);
        assert_memory_equal(yb, wb, n * sizeof *yb);
        if (aems_all_finite(x, n)) {
            aems_decel_measures_filtered(yb, n, AEMS_DECEL_DT_S, AEMS_CLIP_DURATION_S, pk, &peak,
                                         &clip);
            if (!same_bits(peak, want_peak) || !same_bits(clip, want_clip))
                fail_msg("kind %d n %zu: peak %a clip %a, one by one %a %a", kind, n, peak, clip,
                         want_peak, want_clip);
        }
    }
    aems_cfc_coeffs bad = c60;
    bad.a2 = nextafter(bad.a0, 1.0);
    ya[0] = yb[0] = 123.0;
    double pk = 0.0;
    assert_int_equal(aems_cfc_filter_pair(&c180, &bad, x, ya, yb, 10, &pk), -1);
    assert_true(ya[0] == 123.0 && yb[0] == 123.0 && pk == 0.0);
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
        cmocka_unit_test(test_cfc_filter_pair_bitwise),
        cmocka_unit_test(test_decel_measures),
        cmocka_unit_test(test_clip_bitwise_previous),
        cmocka_unit_test(test_cfc_pass_bitwise_previous),
        cmocka_unit_test(test_decel_measures_bitwise_previous),
        cmocka_unit_test(test_history_cfc_interpolation),
        cmocka_unit_test(test_history_cfc60_record),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
