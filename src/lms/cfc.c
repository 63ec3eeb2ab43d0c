/* cfc.c — SAE J211-1 channel-frequency-class filter and the FMVSS 208 clip level
 * (include/aems/filter.h; spec lms-model.md "Choosing r and γ", rule 5). */
#include "aems/filter.h"

#include <float.h>
#include <math.h>

#include <stdlib.h>
#include <string.h>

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

/* The J211 difference equation, one sample at a time (any coefficients): x[0..n) into y,
 * forward (backward == 0) or from the end. The history before the first sample is that
 * sample held constant (the section's DC gain is exactly 1, so the output starts in steady
 * state: no start-up transient, zero state for a pulse starting at 0). Returns the largest
 * output, NaN not counted (-inf if none). */
static double cfc_run_plain(const aems_cfc_coeffs *c, const double *x, double *y, size_t n,
                            int backward)
{
    ptrdiff_t step = backward ? -1 : 1;
    ptrdiff_t i = backward ? (ptrdiff_t)n - 1 : 0;
    double x1 = x[i], x2 = x[i], y1 = x[i], y2 = x[i], pk = -INFINITY;
    const double a0 = c->a0, a1 = c->a1, a2 = c->a2, b1 = c->b1, b2 = c->b2;
    for (size_t k = 0; k < n; k++, i += step) {
        double xi = x[i];
        double yi = a0 * xi + a1 * x1 + a2 * x2 + b1 * y1 + b2 * y2;
        x2 = x1;
        x1 = xi;
        y2 = y1;
        y1 = yi;
        y[i] = yi;
        pk = yi > pk ? yi : pk;
    }
    return pk;
}

/* The same for the J211 section, whose a2 is a0: the product a0 x_i of one sample is the
 * a2 x2 of the sample after next, so it is kept rather than worked out again (the same
 * operands, the same bits), and two samples a turn keep the history in place. Each sample
 * is still a0 x + a1 x1 + a2 x2 + b1 y1 + b2 y2 summed left to right: the output is
 * cfc_run_plain's bit for bit. Forward. */
static void cfc_fwd_sym(const aems_cfc_coeffs *c, const double *x, double *y, size_t n)
{
    const double a0 = c->a0, a1 = c->a1, b1 = c->b1, b2 = c->b2;
    double x1 = x[0], y1 = x[0], y2 = x[0];
    double p1 = a0 * x1, p2 = p1; /* a0 x at the last two samples */
    size_t i = 0;
    for (; i + 2 <= n; i += 2) {
        double xa = x[i], pa = a0 * xa;
        double ya = pa + a1 * x1 + p2 + b1 * y1 + b2 * y2;
        y[i] = ya;
        double xb = x[i + 1], pb = a0 * xb;
        double yb = pb + a1 * xa + p1 + b1 * ya + b2 * y1;
        y[i + 1] = yb;
        x1 = xb, p2 = pa, p1 = pb, y2 = ya, y1 = yb;
    }
    if (i < n)
        y[i] = a0 * x[i] + a1 * x1 + p2 + b1 * y1 + b2 * y2;
}

/* cfc_fwd_sym from the end, returning the largest output by a maxsd a sample: when the
 * output is finite and that largest value is not zero, it is the value (and the bits) of
 * cfc_run_plain's; otherwise it may be NaN or the other zero, which its caller checks. */
static double cfc_bwd_sym(const aems_cfc_coeffs *c, const double *x, double *y, size_t n)
{
    const double a0 = c->a0, a1 = c->a1, b1 = c->b1, b2 = c->b2;
    double x1 = x[n - 1], y1 = x[n - 1], y2 = x[n - 1];
    double p1 = a0 * x1, p2 = p1, pk = -INFINITY;
    size_t i = n; /* the samples below i are still to do */
    for (; i >= 2; i -= 2) {
        double xa = x[i - 1], pa = a0 * xa;
        double ya = pa + a1 * x1 + p2 + b1 * y1 + b2 * y2;
        y[i - 1] = ya;
        double xb = x[i - 2], pb = a0 * xb;
        double yb = pb + a1 * xa + p1 + b1 * ya + b2 * y1;
        y[i - 2] = yb;
        pk = pk > ya ? pk : ya;
        pk = pk > yb ? pk : yb;
        x1 = xb, p2 = pa, p1 = pb, y2 = ya, y1 = yb;
    }
    if (i == 1) {
        double ya = a0 * x[0] + a1 * x1 + p2 + b1 * y1 + b2 * y2;
        y[0] = ya;
        pk = pk > ya ? pk : ya;
    }
    return pk;
}

/* One pass (n > 0) by the fast loops when a2 and a0 are the same double, else the plain
 * one. Returns the largest output, to be checked as cfc_bwd_sym's when backward (forward:
 * -inf or cfc_run_plain's). */
static double cfc_run(const aems_cfc_coeffs *c, const double *x, double *y, size_t n,
                      int backward)
{
    if (memcmp(&c->a0, &c->a2, sizeof c->a0) != 0)
        return cfc_run_plain(c, x, y, n, backward);
    if (backward)
        return cfc_bwd_sym(c, x, y, n);
    cfc_fwd_sym(c, x, y, n);
    return -INFINITY;
}

/* cfc_fwd_sym (backward 0) or cfc_bwd_sym (backward 1) for two sections side by side: xa
 * into ya with ca, xb into yb with cb (forward: both read the record, xa = xb = x; backward:
 * each its forward output, in place). The two recursions do not depend on each other, so in
 * one loop each waits less for its own last result; each sample of each is the one-section
 * loop's sum, so the same bits. Every sample is read before it is written. Returns yb's
 * peak as cfc_bwd_sym does (meaningful backward). */
static double cfc_pass_pair(const aems_cfc_coeffs *ca, const aems_cfc_coeffs *cb,
                            const double *xa, const double *xb, double *ya, double *yb,
                            size_t n, int backward)
{
    const double a0 = ca->a0, a1 = ca->a1, b1 = ca->b1, b2 = ca->b2;
    const double c0 = cb->a0, c1 = cb->a1, d1 = cb->b1, d2 = cb->b2;
    const ptrdiff_t step = backward ? -1 : 1;
    ptrdiff_t i = backward ? (ptrdiff_t)n - 1 : 0;
    double x1 = xa[i], y1 = x1, y2 = x1, p1 = a0 * x1, p2 = p1;           /* section a */
    double w1 = xb[i], z1 = w1, z2 = w1, q1 = c0 * w1, q2 = q1, pk = -INFINITY; /* b */
    size_t k = 0;
    for (; k + 2 <= n; k += 2, i += 2 * step) {
        double xs = xa[i], xt = xa[i + step], ws = xb[i], wt = xb[i + step];
        double ps = a0 * xs, qs = c0 * ws;
        double us = ps + a1 * x1 + p2 + b1 * y1 + b2 * y2;
        double vs = qs + c1 * w1 + q2 + d1 * z1 + d2 * z2;
        double pt = a0 * xt, qt = c0 * wt;
        double ut = pt + a1 * xs + p1 + b1 * us + b2 * y1;
        double vt = qt + c1 * ws + q1 + d1 * vs + d2 * z1;
        ya[i] = us, ya[i + step] = ut;
        yb[i] = vs, yb[i + step] = vt;
        pk = pk > vs ? pk : vs;
        pk = pk > vt ? pk : vt;
        x1 = xt, p2 = ps, p1 = pt, y2 = us, y1 = ut;
        w1 = wt, q2 = qs, q1 = qt, z2 = vs, z1 = vt;
    }
    if (k < n) {
        double us = a0 * xa[i] + a1 * x1 + p2 + b1 * y1 + b2 * y2;
        double vs = c0 * xb[i] + c1 * w1 + q2 + d1 * z1 + d2 * z2;
        ya[i] = us;
        yb[i] = vs;
        pk = pk > vs ? pk : vs;
    }
    return pk;
}

/* Two J211 sections' phaseless filters of one record x: ya with ca, yb with cb (ya, yb
 * distinct; yb may be x), each aems_cfc_filter's output bit for bit, and yb's peak for
 * aems_decel_measures_filtered. Both sections must be the J211 section (a2 == a0, as
 * aems_cfc_coeffs_compute makes them): 0; otherwise -1, nothing written. */
int aems_cfc_filter_pair(const aems_cfc_coeffs *ca, const aems_cfc_coeffs *cb,
                         const double *x, double *ya, double *yb, size_t n, double *peak_b)
{
    if (memcmp(&ca->a0, &ca->a2, sizeof ca->a0) != 0 ||
        memcmp(&cb->a0, &cb->a2, sizeof cb->a0) != 0)
        return -1;
    *peak_b = -INFINITY;
    if (n == 0)
        return 0;
    cfc_pass_pair(ca, cb, x, x, ya, yb, n, 0);
    *peak_b = cfc_pass_pair(ca, cb, ya, yb, ya, yb, n, 1);
    return 0;
}

/* One causal pass of the J211 section (cfc_run: the same bits as the one-sample loop). */
void aems_cfc_pass(const aems_cfc_coeffs *c, const double *x, double *y, size_t n,
                   int backward)
{
    if (n > 0)
        cfc_run(c, x, y, n, backward);
}

/* Forward then backward: the phaseless filter J211 prescribes for CFC channels. */
int aems_cfc_filter(double cfc, double dt_s, const double *x, double *y, size_t n,
                    aems_error *err)
{
    aems_cfc_coeffs c;
    int rc = aems_cfc_coeffs_compute(cfc, dt_s, &c, err);
    if (rc != AEMS_OK)
        return rc;
    if (n > 0) {
        cfc_run(&c, x, y, n, 0);
        cfc_run(&c, y, y, n, 1);
    }
    return AEMS_OK;
}

/* 1 when every x[0..n) is finite. A sum of finite values is finite unless it overflows and
 * a NaN or an infinity makes it non-finite, so the sum (two partial sums, one add a sample)
 * decides unless it is not finite; then each sample is looked at. */
int aems_all_finite(const double *x, size_t n)
{
    double s0 = 0.0, s1 = 0.0;
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        s0 += x[i];
        s1 += x[i + 1];
        s0 += x[i + 2];
        s1 += x[i + 3];
    }
    for (; i < n; i++)
        s0 += x[i];
    if (isfinite(s0) && isfinite(s1))
        return 1;
    for (i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

/* Time the segments seg[2k] <= seg[2k+1], k < n, of the piecewise-linear curve spend at or
 * above L is at least duration_s. Each term is >= 0, so the running sum never decreases:
 * once it reaches duration_s the answer is yes, whatever the rest adds. Up to there the sum
 * is the plain one in segment order (a segment below L adds nothing, not even 0). */
static int time_reaches(const double *seg, size_t n, double dt_s, double L, double duration_s)
{
    double t = 0.0;
    for (size_t k = 0; k < n; k++) {
        double lo = seg[2 * k], hi = seg[2 * k + 1];
        if (lo >= L)
            t += dt_s;
        else if (hi > L)
            t += dt_s * (hi - L) / (hi - lo);
        else
            continue;
        if (t >= duration_s)
            return 1;
    }
    return 0;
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

/* The clip between lo and hi on the nc segments seg (invariant: time(lo) >= duration >
 * time(hi)), by bisection to the last bits of a double. */
static double clip_bisect(const double *seg, size_t nc, double dt_s, double duration_s,
                          double lo, double hi)
{
    for (int it = 0; it < 200; it++) {
        double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi)
            break;
        if (time_reaches(seg, nc, dt_s, mid, duration_s))
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* The blocks and candidates of the pre-selection (clip_top): their number bounds the stack
 * scratch; a record that needs more candidates (a long flat top) takes clip_all_segments. */
#define CLIP_MAX_BLOCKS 256
#define CLIP_MAX_CAND 256

/* The segments of a bisection bracket (lo, hi), in order, as the sum time() does at a level
 * L strictly inside it: one below lo adds nothing (dropped), one wholly at or above hi adds
 * dt (counted: run[k] of them come before active segment k, run[na] after the last), the
 * others (active) are worked out at L. A plan of a bracket holds for every bracket inside. */
typedef struct clip_plan {
    size_t na;
    double lo[CLIP_MAX_CAND], hi[CLIP_MAX_CAND];
    size_t run[CLIP_MAX_CAND + 1];
} clip_plan;

static void clip_plan_build(clip_plan *p, const double *seg, size_t nc, double lo, double hi)
{
    p->na = 0;
    p->run[0] = 0;
    for (size_t k = 0; k < nc; k++) {
        double a = seg[2 * k], b = seg[2 * k + 1];
        if (b <= lo)
            continue;
        if (a >= hi) {
            p->run[p->na]++;
            continue;
        }
        p->lo[p->na] = a;
        p->hi[p->na] = b;
        p->run[++p->na] = 0;
    }
}

/* time_reaches on a plan: the same additions in the same order, less the ones that add
 * nothing. */
static int clip_plan_reaches(const clip_plan *p, double dt_s, double L, double duration_s)
{
    double t = 0.0;
    for (size_t k = 0;; k++) {
        size_t r = p->run[k];
        for (; r >= 4; r -= 4) {
            t += dt_s;
            t += dt_s;
            t += dt_s;
            t += dt_s;
        }
        for (; r > 0; r--)
            t += dt_s;
        if (k == p->na)
            return t >= duration_s;
        double lo = p->lo[k], hi = p->hi[k];
        if (lo >= L)
            t += dt_s;
        else if (hi > L)
            t += dt_s * (hi - L) / (hi - lo);
        if (t >= duration_s)
            return 1;
    }
}

/* 1 when every active segment of the plan of (lo, hi) lies across the whole bracket (its
 * minimum <= lo, its maximum >= hi): then at each L inside, each adds its part
 * dt (hi_k - L)/(hi_k - lo_k), each operation of which is monotone in L, as are the sums:
 * time(L) cannot increase with L there, so the answer of time_reaches switches once, at
 * some level L*. *est is where the straight line through those parts meets duration_s. */
static int clip_plan_straight(const clip_plan *p, double dt_s, double duration_s, double lo,
                              double hi, double *est)
{
    double c = 0.0, slope = 0.0;
    for (size_t k = 0; k <= p->na; k++)
        c += (double)p->run[k] * dt_s;
    for (size_t k = 0; k < p->na; k++) {
        if (!(p->lo[k] <= lo && p->hi[k] >= hi))
            return 0;
        double d = p->hi[k] - p->lo[k];
        c += dt_s * p->hi[k] / d;
        slope += dt_s / d;
    }
    if (!(slope > 0.0))
        return 0;
    *est = (c - duration_s) / slope;
    return 1;
}

/* L*, the largest double L in (lo, hi) at which the plan reaches duration_s (lo if none),
 * when the answer switches once (clip_plan_straight): from the estimate outward in steps
 * that double, then bisection between the last yes and the first no, then one double at a
 * time up to the first no. Typically a handful of sums instead of the ~50 of the bisection
 * over the whole bracket. */
static double clip_plan_switch(const clip_plan *p, double dt_s, double duration_s, double lo,
                               double hi, double est)
{
    double x = lo, y = hi; /* x = lo or reaches; y does not */
    if (est > lo && est < hi) {
        double step = fabs(est) * 0x1p-52;
        if (!(step > 0.0))
            step = DBL_MIN;
        if (clip_plan_reaches(p, dt_s, est, duration_s)) {
            x = est;
            for (;; step *= 2.0) {
                double c = x + step;
                if (!(c < y))
                    break;
                if (!clip_plan_reaches(p, dt_s, c, duration_s)) {
                    y = c;
                    break;
                }
                x = c;
            }
        } else {
            y = est;
            for (;; step *= 2.0) {
                double c = y - step;
                if (!(c > x))
                    break;
                if (clip_plan_reaches(p, dt_s, c, duration_s)) {
                    x = c;
                    break;
                }
                y = c;
            }
        }
    }
    for (;;) {
        double m = 0.5 * (x + y);
        if (m <= x || m >= y)
            break;
        if (clip_plan_reaches(p, dt_s, m, duration_s))
            x = m;
        else
            y = m;
    }
    for (double c = nextafter(x, INFINITY); c < y; c = nextafter(x, INFINITY)) {
        if (!clip_plan_reaches(p, dt_s, c, duration_s))
            break;
        x = c;
    }
    return x;
}

/* clip_bisect on at most CLIP_MAX_CAND segments, summing by a plan of the bracket that is
 * rebuilt as the bracket narrows (iterations 2, 4, 8, ...): the same mids, the same answers.
 * Once a plan shows the answer switching once (clip_plan_straight), L* is found directly and
 * the rest of the bisection runs on mid <= L*, which is then time_reaches' answer. */
static double clip_bisect_planned(const double *seg, size_t nc, double dt_s,
                                  double duration_s, double lo, double hi)
{
    clip_plan p;
    clip_plan_build(&p, seg, nc, lo, hi);
    int known = 0;
    double lstar = 0.0, est;
    for (int it = 0; it < 200; it++) {
        if (!known && it >= 2 && (it & (it - 1)) == 0) {
            clip_plan_build(&p, seg, nc, lo, hi);
            if (clip_plan_straight(&p, dt_s, duration_s, lo, hi, &est)) {
                lstar = clip_plan_switch(&p, dt_s, duration_s, lo, hi, est);
                known = 1;
            }
        }
        double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi)
            break;
        if (known ? mid <= lstar : clip_plan_reaches(&p, dt_s, mid, duration_s))
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* The clip over all n - 1 segments (the general case: any record, NaN and infinities
 * included): lo = the m-th largest segment minimum by quickselect over all of them, then the
 * segments reaching lo, in order. NAN if the scratch array cannot be allocated. */
static double clip_all_segments(const double *y, size_t n, double dt_s, double duration_s,
                                double hi, size_t m)
{
    size_t ns = n - 1;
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
    double clip = hi;
    if (!time_reaches(seg, nc, dt_s, hi, duration_s))
        clip = clip_bisect(seg, nc, dt_s, duration_s, lo, hi);
    free(seg);
    return clip;
}

/* The lms_fmax fold of y[0..n) from y[0]: the maximum aems_clip_level starts from. */
static double fold_max(const double *y, size_t n)
{
    double hi = y[0];
    for (size_t i = 1; i < n; i++)
        hi = lms_fmax(hi, y[i]);
    return hi;
}

/* The clip (*clip, with m = ceil(duration/dt) >= 1 and the record long enough) of a finite
 * record from the top of the signal only; 0 if the record is not finite (nothing done).
 * pk is its largest sample, taken when not 0 (else the fold is done here: the zeros' sign),
 * and the maximum used goes to *hi_out. LB, the m-th largest segment minimum, is at least
 * T = the largest min(y) over two adjacent blocks of B >= m/2 segments (those 2B >= m
 * segments all lie at or above T). So LB is the m-th largest of the segment minima >= T,
 * and the segments that can reach LB are among those reaching T, which lie in the blocks
 * whose max reaches T (for a crash pulse a few blocks around the peak). Same lo, same
 * segments in the same order as clip_all_segments, hence the same bisection and the same
 * bits. It hands over to clip_all_segments when it cannot tell: blocks too few, too many
 * candidates, or lo = 0 (quickselect on another array might pick the other zero). The one
 * pass over the samples (block min and max) also sums them: finite sum, finite record. */
static int clip_top(const double *y, size_t n, double dt_s, double duration_s, size_t m,
                    double pk, double *hi_out, double *clip)
{
    size_t ns = n - 1, B = (m + 1) / 2;
    if (B < (ns + CLIP_MAX_BLOCKS - 1) / CLIP_MAX_BLOCKS)
        B = (ns + CLIP_MAX_BLOCKS - 1) / CLIP_MAX_BLOCKS;
    size_t nb = ns / B;
    /* bmin/bmax of block b: over y[bB .. (b+1)B], the samples of its B segments */
    double bmin[CLIP_MAX_BLOCKS], bmax[CLIP_MAX_BLOCKS];
    double sum = y[0];
    for (size_t b = 0; b < nb && nb >= 2; b++) {
        const double *p = y + b * B;
        double lo = p[0], up = p[0];
        size_t i = 1;
        for (; i + 2 <= B + 1; i += 2) {
            lo = lo < p[i] ? lo : p[i];
            up = up > p[i] ? up : p[i];
            sum += p[i];
            lo = lo < p[i + 1] ? lo : p[i + 1];
            up = up > p[i + 1] ? up : p[i + 1];
            sum += p[i + 1];
        }
        if (i <= B) {
            lo = lo < p[i] ? lo : p[i];
            up = up > p[i] ? up : p[i];
            sum += p[i];
        }
        bmin[b] = lo;
        bmax[b] = up;
    }
    for (size_t i = nb >= 2 ? nb * B + 1 : 1; i < n; i++)
        sum += y[i];
    if (!isfinite(sum) && !aems_all_finite(y, n))
        return 0;
    double hi = pk != 0.0 ? pk : fold_max(y, n);
    *hi_out = hi;
    if (nb < 2) {
        *clip = clip_all_segments(y, n, dt_s, duration_s, hi, m);
        return 1;
    }
    double T = -INFINITY;
    for (size_t b = 0; b + 1 < nb; b++) {
        double w = bmin[b] < bmin[b + 1] ? bmin[b] : bmin[b + 1];
        T = w > T ? w : T;
    }
    /* the segments reaching T, in order: those of the blocks reaching T, then the tail */
    double seg[2 * CLIP_MAX_CAND], mins[CLIP_MAX_CAND];
    size_t nc = 0, nm = 0;
    for (size_t b = 0; b <= nb; b++) {
        size_t i0 = b * B, i1 = b < nb ? i0 + B : ns;
        if (b < nb && bmax[b] < T)
            continue;
        for (size_t i = i0; i < i1; i++) {
            double a = lms_fmin(y[i], y[i + 1]), u = lms_fmax(y[i], y[i + 1]);
            if (!(u >= T))
                continue;
            if (nc == CLIP_MAX_CAND) {
                *clip = clip_all_segments(y, n, dt_s, duration_s, hi, m);
                return 1;
            }
            seg[2 * nc] = a;
            seg[2 * nc + 1] = u;
            nc++;
            if (a >= T)
                mins[nm++] = a;
        }
    }
    double lo = nm >= m ? kth_largest(mins, nm, m) : 0.0;
    if (lo == 0.0) {
        *clip = clip_all_segments(y, n, dt_s, duration_s, hi, m);
        return 1;
    }
    /* keep the segments reaching lo (as clip_all_segments does) */
    size_t k = 0;
    for (size_t i = 0; i < nc; i++)
        if (seg[2 * i + 1] >= lo) {
            seg[2 * k] = seg[2 * i];
            seg[2 * k + 1] = seg[2 * i + 1];
            k++;
        }
    *clip = time_reaches(seg, k, dt_s, hi, duration_s)
                ? hi
                : clip_bisect_planned(seg, k, dt_s, duration_s, lo, hi);
    return 1;
}

/* 1 when the record can have a clip of duration_s at interval dt_s (2 samples or more,
 * dt > 0, duration >= 0 and not longer than the record); *m the number of whole segments
 * the duration covers (ceil(duration/dt), at most n - 1). */
static int clip_window(size_t n, double dt_s, double duration_s, size_t *m)
{
    if (n < 2 || !(dt_s > 0.0) || !(duration_s >= 0.0) ||
        (double)(n - 1) * dt_s < duration_s * (1.0 - 1e-12))
        return 0;
    *m = (size_t)ceil(duration_s / dt_s - 1e-9);
    if (*m > n - 1)
        *m = n - 1;
    return 1;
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
    size_t m;
    if (!clip_window(n, dt_s, duration_s, &m))
        return NAN;
    double hi = fold_max(y, n), clip;
    if (m == 0)
        return hi;
    if (clip_top(y, n, dt_s, duration_s, m, hi, &hi, &clip))
        return clip;
    return clip_all_segments(y, n, dt_s, duration_s, hi, m);
}

/* -a1/g, sample by sample. */
void aems_decel_from_a1(const double *a1_m_per_s2, size_t n, double *decel_g)
{
    size_t k = 0;
    for (; k + 2 <= n; k += 2) {
        decel_g[k] = -a1_m_per_s2[k] / AEMS_G_M_PER_S2;
        decel_g[k + 1] = -a1_m_per_s2[k + 1] / AEMS_G_M_PER_S2;
    }
    if (k < n)
        decel_g[k] = -a1_m_per_s2[k] / AEMS_G_M_PER_S2;
}

/* One place for the filtered deceleration's peak and clip (issue 11): the sweep used to turn
 * a non-finite sample into 0 g and the pipeline to filter it as it was; here such a record
 * has no measures, so a point whose run went wrong cannot pass rule 5 with a made-up peak.
 * The peak comes out of the backward pass; when the filtered record is finite (it can
 * overflow) that is the maximum aems_clip_level would find (clip_top checks both), so its
 * fold is not redone. */
void aems_decel_measures(const aems_cfc_coeffs *c, double *decel_g, size_t n, double dt_s,
                         double clip_s, double *peak_g, double *clip_g)
{
    *peak_g = *clip_g = NAN;
    if (n == 0 || !aems_all_finite(decel_g, n))
        return;
    cfc_run(c, decel_g, decel_g, n, 0);
    double pk = cfc_run(c, decel_g, decel_g, n, 1);
    aems_decel_measures_filtered(decel_g, n, dt_s, clip_s, pk, peak_g, clip_g);
}

/* The second half of aems_decel_measures: the peak and clip of the filtered record y, given
 * the backward pass's peak pk. */
void aems_decel_measures_filtered(const double *decel_g, size_t n, double dt_s, double clip_s,
                                  double pk, double *peak_g, double *clip_g)
{
    size_t m;
    if (clip_window(n, dt_s, clip_s, &m) && m > 0 &&
        clip_top(decel_g, n, dt_s, clip_s, m, pk, peak_g, clip_g))
        return;
    /* a record too short for a clip, a zero-length clip or a filtered record that is not
     * finite (an overflow): the plain peak, aems_clip_level */
    double peak = -INFINITY;
    for (size_t k = 0; k < n; k++)
        peak = lms_fmax(peak, decel_g[k]);
    *peak_g = peak;
    *clip_g = aems_clip_level(decel_g, n, dt_s, clip_s);
}
