/* cfc.c — SAE J211-1 channel-frequency-class filter and the FMVSS 208 clip level
 * (include/aems/filter.h; spec lms-model.md "Choosing r and γ", rule 5). */
#include "aems/filter.h"

#include <math.h>

#include <stdlib.h>

#include "aems/lms.h"
#include "lms_internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef M_SQRT2
#define M_SQRT2 1.41421356237309504880
#endif

/* J211-1: a 2-pole Butterworth section by the bilinear transform with the cut-off prewarped
 * to wd = 2 pi CFC 2.0775, so that the forward-backward pair is -3 dB at 1.667 CFC (100 Hz
 * for CFC 60) and -6 dB at 2.0775 CFC. */
int aems_cfc_coeffs_compute(double cfc, double dt_s, aems_cfc_coeffs *c, aems_error *err)
{
    if (!isfinite(cfc) || cfc <= 0.0)
        return aems_error_set(err, AEMS_EINVAL, "CFC class = %g: must be a number > 0", cfc);
    if (!isfinite(dt_s) || dt_s <= 0.0)
        return aems_error_set(err, AEMS_EINVAL, "filter sampling interval = %g s: must be > 0",
                              dt_s);
    double wd = 2.0 * M_PI * cfc * 2.0775;
    if (wd * dt_s / 2.0 >= 0.45 * M_PI)
        return aems_error_set(err, AEMS_EINVAL,
                              "CFC %g with a sampling interval of %g s: sampling too coarse "
                              "(need dt < %g s; J211 asks for at least 10 kHz)",
                              cfc, dt_s, 0.9 * M_PI / wd);
    double wa = tan(wd * dt_s / 2.0);
    double den = 1.0 + M_SQRT2 * wa + wa * wa;
    c->wd_rad_per_s = wd;
    c->wa = wa;
    c->a0 = wa * wa / den;
    c->a1 = 2.0 * c->a0;
    c->a2 = c->a0;
    c->b1 = -2.0 * (wa * wa - 1.0) / den;
    c->b2 = (-1.0 + M_SQRT2 * wa - wa * wa) / den;
    return AEMS_OK;
}

/* The J211 difference equation, causal in the chosen direction. The history before the first
 * sample is that sample held constant (the section's DC gain is exactly 1, so the output
 * starts in steady state: no start-up transient, zero state for a pulse starting at 0). */
void aems_cfc_pass(const aems_cfc_coeffs *c, const double *x, double *y, size_t n,
                   int backward)
{
    if (n == 0)
        return;
    ptrdiff_t step = backward ? -1 : 1;
    ptrdiff_t i = backward ? (ptrdiff_t)n - 1 : 0;
    double x1 = x[i], x2 = x[i], y1 = x[i], y2 = x[i];
    /* the coefficients in locals: y may alias c for all the compiler knows, which would
     * reload them at every sample (the same products and sums either way) */
    const double a0 = c->a0, a1 = c->a1, a2 = c->a2, b1 = c->b1, b2 = c->b2;
    for (size_t k = 0; k < n; k++, i += step) {
        double xi = x[i];
        double yi = a0 * xi + a1 * x1 + a2 * x2 + b1 * y1 + b2 * y2;
        x2 = x1;
        x1 = xi;
        y2 = y1;
        y1 = yi;
        y[i] = yi;
    }
}

/* Forward then backward: the phaseless filter J211 prescribes for CFC channels. */
int aems_cfc_filter(double cfc, double dt_s, const double *x, double *y, size_t n,
                    aems_error *err)
{
    aems_cfc_coeffs c;
    int rc = aems_cfc_coeffs_compute(cfc, dt_s, &c, err);
    if (rc != AEMS_OK)
        return rc;
    aems_cfc_pass(&c, x, y, n, 0);
    aems_cfc_pass(&c, y, y, n, 1);
    return AEMS_OK;
}

/* Time the n segments (lo[k], hi[k]) of the piecewise-linear curve spend at or above L. */
static double time_at_or_above(const double *seg, size_t n, double dt_s, double L)
{
    double t = 0.0;
    for (size_t k = 0; k < n; k++) {
        double lo = seg[2 * k], hi = seg[2 * k + 1];
        if (lo >= L)
            t += dt_s;
        else if (hi > L)
            t += dt_s * (hi - L) / (hi - lo);
    }
    return t;
}

/* The k-th largest (k >= 1) of v[0..n), reordering v (quickselect, middle pivot). */
static double kth_largest(double *v, size_t n, size_t k)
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

/* FMVSS 208 S6.3 reads "shall not exceed X g except for intervals whose cumulative duration
 * is not more than 3 ms": the clip is the largest L with time(y >= L) >= duration. time() is
 * continuous except at flat stretches and non-increasing in L. If m = ceil(duration/dt)
 * segments lie wholly at or above a level, time there is >= duration: so the clip is at
 * least LB, the m-th largest segment minimum, and only segments reaching LB matter above it
 * (for a crash pulse a few dozen of a thousand). Bisection on those between LB and the
 * maximum finds the clip to the last bits of a double. */
double aems_clip_level(const double *y, size_t n, double dt_s, double duration_s)
{
    if (n < 2 || !(dt_s > 0.0) || !(duration_s >= 0.0) ||
        (double)(n - 1) * dt_s < duration_s * (1.0 - 1e-12))
        return NAN;
    size_t ns = n - 1;
    double hi = y[0];
    for (size_t i = 1; i < n; i++)
        hi = lms_fmax(hi, y[i]);
    size_t m = (size_t)ceil(duration_s / dt_s - 1e-9);
    if (m == 0)
        return hi;
    if (m > ns)
        m = ns;
    double *seg = malloc(2 * ns * sizeof *seg);
    if (!seg)
        return NAN;
    for (size_t i = 0; i < ns; i++)
        seg[i] = lms_fmin(y[i], y[i + 1]);
    double lo = kth_largest(seg, ns, m);
    size_t nc = 0;
    for (size_t i = 0; i < ns; i++) {
        double a = lms_fmin(y[i], y[i + 1]), b = lms_fmax(y[i], y[i + 1]);
        if (b >= lo) {
            seg[2 * nc] = a;
            seg[2 * nc + 1] = b;
            nc++;
        }
    }
    if (time_at_or_above(seg, nc, dt_s, hi) >= duration_s) {
        free(seg);
        return hi;
    }
    /* invariant: time(lo) >= duration > time(hi) */
    for (int it = 0; it < 200; it++) {
        double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi)
            break;
        if (time_at_or_above(seg, nc, dt_s, mid) >= duration_s)
            lo = mid;
        else
            hi = mid;
    }
    free(seg);
    return lo;
}

/* -a1/g, sample by sample. */
void aems_decel_from_a1(const double *a1_m_per_s2, size_t n, double *decel_g)
{
    for (size_t k = 0; k < n; k++)
        decel_g[k] = -a1_m_per_s2[k] / AEMS_G_M_PER_S2;
}

/* One place for the filtered deceleration's peak and clip (issue 11): the sweep used to turn
 * a non-finite sample into 0 g and the pipeline to filter it as it was; here such a record
 * has no measures, so a point whose run went wrong cannot pass rule 5 with a made-up peak. */
void aems_decel_measures(const aems_cfc_coeffs *c, double *decel_g, size_t n, double dt_s,
                         double clip_s, double *peak_g, double *clip_g)
{
    *peak_g = *clip_g = NAN;
    for (size_t k = 0; k < n; k++)
        if (!isfinite(decel_g[k]))
            return;
    if (n == 0)
        return;
    aems_cfc_pass(c, decel_g, decel_g, n, 0);
    aems_cfc_pass(c, decel_g, decel_g, n, 1);
    double peak = -INFINITY;
    for (size_t k = 0; k < n; k++)
        peak = lms_fmax(peak, decel_g[k]);
    *peak_g = peak;
    *clip_g = aems_clip_level(decel_g, n, dt_s, clip_s);
}
