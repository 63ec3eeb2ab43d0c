/* lms_taylor.c — LMS stage, part 5: aems's own integrator (AEMS_LMS_TAYLOR), an exact-flow
 * Taylor series method. Between two events the motion is the linear system y' = A y + c of
 * the current modes (eq. 1 with the spring laws of the modes), so over a step of length h
 *   y(t + s h) = sum_k e_k s^k,  e_0 = y,  e_1 = h (A y + c),  e_(k+1) = h A e_k / (k + 1),
 * summed until the terms fall below 1e-3 rtol (at most 1e-16) of the largest: the flow to
 * rounding, with no error control to do. Steps are h omega <= 1 (omega bounds the fastest
 * angular frequency of the segment). The root functions are affine in y, so along a step
 * each is the polynomial G(s) = w . y(s) + w0; a crossing in the root's direction is found
 * on a scan of the step (with a check of the extremum between two scan points, so that a
 * function that crosses and comes back within a scan interval is not missed) and located by
 * the Illinois method to 4 eps of t. The run loop (lms_sim.c) applies the transitions, as for
 * CVODE: same events, metrics and samples. Why it exists: Debian's CVODE is an unoptimised
 * build and costs ~6 000 instructions a step of its own; this reaches the exact reference's
 * accuracy at about a tenth of the time (docs/lms-model.md, "Speed"). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "lms_internal.h"

#ifndef TL_THETA
#define TL_THETA 1.0 /* largest h omega of a step (measured: 0.5..1.5 alike, 2+ slower) */
#endif
#define TL_TERMS 32  /* most series terms (the size of lms_taylor.e) */
#ifndef TL_SCAN
#define TL_SCAN 2    /* scan intervals of a step for the root functions */
#endif

/* omega: sqrt of the largest row sum of the stiffness block of A plus that of its velocity
 * block, a bound of |eigenvalue| (the series' terms shrink like (h omega)^k / k!). */
static double segment_omega(const lms_model *m)
{
    double kn = 0.0, cn = 0.0;
    for (int r = 2; r < 4; r++) {
        kn = fmax(kn, fabs(m->A[r][0]) + fabs(m->A[r][1]));
        cn = fmax(cn, fabs(m->A[r][2]) + fabs(m->A[r][3]));
    }
    return sqrt(kn) + cn;
}

static int tl_restart(void *ctx, double t, const double *y)
{
    lms_taylor *tl = ctx;
    tl->t = t;
    memcpy(tl->y, y, sizeof tl->y);
    tl->omega = segment_omega(tl->m);
    memset(tl->masked, 0, sizeof tl->masked);
    tl->seg_steps = 0;
    tl->n = 0;
    return 0;
}

/* The series of the step of length h from (t, y): 0, or -1 if it does not converge within
 * TL_TERMS terms (h too long for the bound). Term bound |e0| + |e1| + h (|e2| + |e3|). */
static int build_series(lms_taylor *tl, double h)
{
    const lms_model *m = tl->m;
    const double *r2 = m->A[2], *r3 = m->A[3];
    const double tol = fmax(1e-16, 1e-3 * tl->rtol);
    double (*e)[4] = tl->e;
    memcpy(e[0], tl->y, sizeof e[0]);
    double biggest = 0.0;
    int n = 0, small = 0;
    for (;;) {
        const double *p = e[n];
        double b = fabs(p[0]) + fabs(p[1]) + h * (fabs(p[2]) + fabs(p[3]));
        if (b > biggest)
            biggest = b;
        small = b <= tol * biggest ? small + 1 : 0;
        n++;
        if (small >= 2)
            break;
        if (n == TL_TERMS)
            return -1;
        double f = h / (double)n, *q = e[n];
        q[0] = p[2] * f;
        q[1] = p[3] * f;
        q[2] = (r2[0] * p[0] + r2[1] * p[1] + r2[2] * p[2] + r2[3] * p[3] + (n == 1 ? m->c[2] : 0.0)) * f;
        q[3] = (r3[0] * p[0] + r3[1] * p[1] + r3[2] * p[2] + r3[3] * p[3] + (n == 1 ? m->c[3] : 0.0)) * f;
    }
    tl->n = n;
    tl->terms += n;
    return 0;
}

static void series_state(const lms_taylor *tl, double s, double *y)
{
    const double (*e)[4] = tl->e;
    int n = tl->n;
    for (int i = 0; i < 4; i++)
        y[i] = e[n - 1][i];
    for (int k = n - 2; k >= 0; k--)
        for (int i = 0; i < 4; i++)
            y[i] = y[i] * s + e[k][i];
}

/* a root function along the step: F(s) = dir G(s) = sum_k p_k s^k (F < 0: near side) */
typedef struct root_poly {
    double p[TL_TERMS];
    int n;
} root_poly;

static void root_poly_build(root_poly *q, const lms_taylor *tl, const lms_root *r)
{
    q->n = tl->n;
    for (int k = 0; k < tl->n; k++) {
        const double *e = tl->e[k];
        q->p[k] = r->dir * (r->w[0] * e[0] + r->w[1] * e[1] + r->w[2] * e[2] + r->w[3] * e[3] +
                            (k == 0 ? r->w0 : 0.0));
    }
}

static double poly_at(const root_poly *q, double s)
{
    double v = q->p[q->n - 1];
    for (int k = q->n - 2; k >= 0; k--)
        v = v * s + q->p[k];
    return v;
}

/* F'(s) and F''(s) */
static void poly_slopes(const root_poly *q, double s, double *d1, double *d2)
{
    double a = 0.0, b = 0.0;
    for (int k = q->n - 1; k >= 1; k--) {
        b = b * s + (double)k * (double)(k - 1) * q->p[k];
        a = a * s + (double)k * q->p[k];
    }
    *d1 = a;
    *d2 = b / s; /* b was built one power too high for k >= 2 */
    if (!(s > 0.0)) {
        *d2 = q->n > 2 ? 2.0 * q->p[2] : 0.0;
    }
}

/* Illinois on [a, b] with F(a) < 0 <= F(b), to tol_s; returns the far-side end b. */
static double locate(const root_poly *q, double a, double fa, double b, double fb, double tol_s)
{
    int side = 0;
    for (int it = 0; it < 200 && b - a > tol_s; it++) {
        double x = b - fb * (b - a) / (fb - fa);
        /* keep x strictly inside, at least tol_s/2 from either end */
        if (!(x > a + 0.5 * tol_s))
            x = a + 0.5 * tol_s;
        if (!(x < b - 0.5 * tol_s))
            x = b - 0.5 * tol_s;
        double fx = poly_at(q, x);
        if (fx >= 0.0) {
            b = x;
            fb = fx;
            if (side == 1)
                fa *= 0.5;
            side = 1;
        } else {
            a = x;
            fa = fx;
            if (side == -1)
                fb *= 0.5;
            side = -1;
        }
    }
    return b;
}

/* The maximum of F on [sa, sb] where F' goes from + to -: Newton on F' = 0 from the maximum
 * of the cubic Hermite interpolant, kept inside the interval (bisection when it leaves). */
static double interval_max(const root_poly *q, double sa, double fa, double da, double sb,
                           double fb, double db, double *s_max)
{
    double lo = sa, hi = sb, x = 0.5 * (sa + sb);
    /* Hermite cubic's slope is quadratic in u; its root in (0, 1) is the start */
    double L = sb - sa, A = 3.0 * (da + db) * L - 6.0 * (fb - fa), B = 6.0 * (fb - fa) - 2.0 * (2.0 * da + db) * L,
           C = da * L, disc = B * B - 4.0 * A * C;
    if (A != 0.0 && disc >= 0.0) {
        double r1 = (-B - sqrt(disc)) / (2.0 * A), r2 = (-B + sqrt(disc)) / (2.0 * A);
        double u = (r1 > 0.0 && r1 < 1.0) ? r1 : r2;
        if (u > 0.0 && u < 1.0)
            x = sa + u * L;
    }
    for (int it = 0; it < 8; it++) {
        double d1, d2;
        poly_slopes(q, x, &d1, &d2);
        if (d1 > 0.0)
            lo = x;
        else
            hi = x;
        double nx = d2 < 0.0 ? x - d1 / d2 : 0.5 * (lo + hi);
        if (!(nx > lo && nx < hi))
            nx = 0.5 * (lo + hi);
        if (fabs(nx - x) <= 1e-12 * L) {
            x = nx;
            break;
        }
        x = nx;
    }
    *s_max = x;
    return poly_at(q, x);
}

#define TL_NPT (TL_SCAN + 1)

/* First crossing of root r to its far side in (skip_s, 1] of the step, or 2 if none. F and
 * its slope at the scan points come from the states there (F' = dir h w . (A y + c)); the
 * root's polynomial is built only when a crossing or a maximum needs it. */
static double first_crossing(const lms_taylor *tl, const lms_root *r, const double (*ys)[4],
                             const double (*yd)[4], double tol_s, double skip_s)
{
    double f[TL_NPT], d[TL_NPT];
    for (int j = 0; j < TL_NPT; j++) {
        f[j] = r->dir * (r->w[0] * ys[j][0] + r->w[1] * ys[j][1] + r->w[2] * ys[j][2] +
                         r->w[3] * ys[j][3] + r->w0);
        d[j] = r->dir * tl->h * (r->w[0] * yd[j][0] + r->w[1] * yd[j][1] + r->w[2] * yd[j][2] +
                                 r->w[3] * yd[j][3]);
    }
    root_poly q;
    q.n = 0;
    for (int j = 0; j < TL_SCAN; j++) {
        double sa = (double)j / TL_SCAN, sb = (double)(j + 1) / TL_SCAN, root = 2.0;
        if (f[j] < 0.0 && f[j + 1] >= 0.0) {
            if (!q.n)
                root_poly_build(&q, tl, r);
            root = locate(&q, sa, f[j], sb, f[j + 1], tol_s);
        } else if (f[j] < 0.0 && f[j + 1] < 0.0 && d[j] > 0.0 && d[j + 1] < 0.0) {
            if (!q.n)
                root_poly_build(&q, tl, r);
            double sm, fm = interval_max(&q, sa, f[j], d[j], sb, f[j + 1], d[j + 1], &sm);
            if (fm >= 0.0)
                root = locate(&q, sa, f[j], sm, fm, tol_s);
        }
        if (root <= 1.0 && root > skip_s)
            return root;
    }
    return 2.0;
}

/* One step, or up to the first root in it. */
static int tl_advance(void *ctx, double *t_out, double *y, int *rootsfound)
{
    lms_taylor *tl = ctx;
    const lms_model *m = tl->m;
    if (++tl->seg_steps > tl->max_steps) {
        tl->what = "Taylor series: more than max_steps steps in one segment";
        return -1;
    }
    double t = tl->t, h = tl->t_end - t;
    if (tl->omega > 0.0 && h * tl->omega > TL_THETA)
        h = TL_THETA / tl->omega;
    while (build_series(tl, h) != 0) {
        h *= 0.5;
        if (!(h > 0.0)) {
            tl->what = "Taylor series: no convergent step";
            return -1;
        }
    }
    tl->t0 = t;
    tl->h = h;
    tl->steps++;
    /* the states and their rates at the scan points */
    double ys[TL_NPT][4], yd[TL_NPT][4];
    memcpy(ys[0], tl->y, sizeof ys[0]);
    for (int j = 1; j < TL_NPT; j++)
        series_state(tl, (double)j / TL_SCAN, ys[j]);
    for (int j = 0; j < TL_NPT; j++) {
        yd[j][0] = ys[j][2];
        yd[j][1] = ys[j][3];
        for (int r = 2; r < 4; r++)
            yd[j][r] = m->A[r][0] * ys[j][0] + m->A[r][1] * ys[j][1] + m->A[r][2] * ys[j][2] +
                       m->A[r][3] * ys[j][3] + m->c[r];
    }
    const double tol_s = 4.0 * DBL_EPSILON * (fabs(t) + h) / h;
    double s_at[LMS_NG], s_min = 2.0;
    for (int i = 0; i < m->n_live; i++) {
        const lms_root *r = &m->roots[i];
        s_at[i] = 2.0;
        if (r->dir == 0)
            continue;
        tl->root_evals++;
        /* a root returned at t is not found again at t (within 1e-12 s) */
        double skip = tl->masked[i] ? 1e-12 * fmax(1.0, fabs(t)) / h : -1.0;
        s_at[i] = first_crossing(tl, r, (const double (*)[4])ys, (const double (*)[4])yd, tol_s, skip);
        if (s_at[i] < s_min)
            s_min = s_at[i];
    }
    memset(tl->masked, 0, sizeof tl->masked);
    if (s_min > 1.0) {
        memcpy(y, ys[TL_SCAN], 4 * sizeof *y);
        tl->t = t + h >= tl->t_end ? tl->t_end : t + h;
        memcpy(tl->y, y, sizeof tl->y);
        *t_out = tl->t;
        return tl->t >= tl->t_end ? LMS_ADV_END : LMS_ADV_STEP;
    }
    memset(rootsfound, 0, LMS_NG * sizeof *rootsfound);
    for (int i = 0; i < m->n_live; i++)
        if (s_at[i] <= s_min + tol_s)
            rootsfound[i] = tl->masked[i] = 1;
    series_state(tl, s_min, y);
    tl->t = t + s_min * h;
    memcpy(tl->y, y, sizeof tl->y);
    *t_out = tl->t;
    return LMS_ADV_ROOT;
}

/* the state at t inside the last step (for the samples, when their own series fails) */
static int tl_interp(void *ctx, double t, double *y)
{
    lms_taylor *tl = ctx;
    if (tl->n <= 0 || !(tl->h > 0.0))
        return -1;
    series_state(tl, (t - tl->t0) / tl->h, y);
    return 0;
}

static void tl_add_stats(void *ctx, aems_lms_stats *st)
{
    lms_taylor *tl = ctx;
    st->steps += tl->steps;
    st->rhs_evals += tl->terms;
    st->root_evals += tl->root_evals;
    tl->steps = tl->terms = tl->root_evals = 0;
}

void lms_taylor_integrator(lms_taylor *tl, const lms_model *m, const aems_lms_options *o,
                           double t_end, lms_integrator *out)
{
    memset(tl, 0, sizeof *tl);
    tl->m = m;
    tl->rtol = o->rtol;
    tl->t_end = t_end;
    tl->max_steps = o->max_steps;
    tl->what = "Taylor series failed";
    *out = (lms_integrator){.ctx = tl, .restart = tl_restart, .advance = tl_advance,
                            .interp = tl_interp, .add_stats = tl_add_stats, .flag_name = NULL,
                            .what = &tl->what};
}
