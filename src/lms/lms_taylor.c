/* lms_taylor.c — LMS stage, part 5: aems's own integrator (AEMS_LMS_TAYLOR), an exact-flow
 * Taylor series method. Between two events the motion is the linear system y' = A y + c of
 * the current modes (eq. 1 with the spring laws of the modes), so over a step of length h
 *   y(t + s h) = sum_k e_k s^k,  e_0 = y,  e_1 = h (A y + c),  e_(k+1) = h A e_k / (k + 1),
 * summed until the terms fall below 1e-3 rtol (at most 1e-16) of the largest: the flow to
 * rounding, with no error control to do. Steps are h omega <= 1 (omega bounds the fastest
 * angular frequency of the segment). The root functions are affine in y, so along a step
 * each is a polynomial F(s) = dir (w . y(s) + w0); its first crossing to the far side is found
 * rigorously (scan_interval: F and F' at the scan points and a bound of |F''| from the series
 * exclude, certify or halve each interval, so a function that crosses and comes back between
 * two scan points is not missed) and located by the Illinois method to 4 eps of t. The run
 * loop (lms_sim.c) applies the transitions, as for CVODE: same events, metrics and samples.
 * Why it exists: Debian's CVODE is an unoptimised build and costs ~6 000 instructions a step
 * of its own; this reaches the exact reference's accuracy at about a tenth of the time
 * (docs/lms-model.md, "Speed"). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "lms_internal.h"

#define TL_THETA 1.0 /* largest h omega of a step (measured: 0.5..1.5 alike, 2+ slower) */
#define TL_TERMS LMS_TAYLOR_TERMS
#define TL_SCAN 2    /* scan intervals of a step for the root functions */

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

/* The crush, crush rate and velocity combinations of y the model's root functions are made
 * of (all but a lock's reaction): their curvature bounds are computed once a step. */
#define TL_COMBOS 5
static const double TL_COMBO[TL_COMBOS][4] = {
    {1, -1, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, -1}, {0, 0, 0, 1}, {0, 0, 1, 0}};

/* g[k] = w . e[k] for the n vectors e[k] (a series' terms, the states at the scan points),
 * for w = TL_COMBO[c] with its products by 0 and 1 left out (c < 0: the general sum). Such a
 * product only adds a signed zero, which changes no comparison the scan makes and no value
 * it computes, so the scan decides and locates as with the general sum. */
#define TL_TERM_DOTS(EXPR)                     \
    for (int k = 0; k < n; k++) {              \
        const double *y = e[k];                \
        g[k] = (EXPR);                         \
    }
static void combo_terms(int c, const double *w, const double (*e)[4], int n, double *g)
{
    switch (c) {
    case 0: TL_TERM_DOTS(y[0] - y[1]) break;
    case 1: TL_TERM_DOTS(y[1]) break;
    case 2: TL_TERM_DOTS(y[2] - y[3]) break;
    case 3: TL_TERM_DOTS(y[3]) break;
    case 4: TL_TERM_DOTS(y[2]) break;
    default: TL_TERM_DOTS(w[0] * y[0] + w[1] * y[1] + w[2] * y[2] + w[3] * y[3]) break;
    }
}
#undef TL_TERM_DOTS

/* Which combination of TL_COMBO root r's w is, or -1. */
static int root_combo(const lms_root *r)
{
    const double *w = r->w;
    for (int k = 0; k < TL_COMBOS; k++) {
        const double *c = TL_COMBO[k];
        if (w[0] == c[0] && w[1] == c[1] && w[2] == c[2] && w[3] == c[3])
            return k;
    }
    return -1;
}

static int tl_restart(void *ctx, double t, const double *y)
{
    lms_taylor *tl = ctx;
    tl->t = t;
    memcpy(tl->y, y, sizeof tl->y);
    tl->omega = segment_omega(tl->m);
    memset(tl->masked, 0, sizeof tl->masked);
    for (int i = 0; i < tl->m->n_live; i++)
        tl->combo[i] = root_combo(&tl->m->roots[i]);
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

/* The step's state at s in [0, 1] (y(t0 + s h)). */
static void series_state(const lms_taylor *tl, double s, double *y)
{
    lms_series_eval(tl->e, tl->n, s, y);
}

/* series_state at two points at once: the eight Horner sums are independent, so they overlap
 * in the pipeline (each is the sum series_state makes, so the same value) */
static void series_state2(const lms_taylor *tl, double sa, double *ya, double sb, double *yb)
{
    const double (*c)[4] = (const double (*)[4])tl->e;
    const int n = tl->n;
    for (int i = 0; i < 4; i++)
        ya[i] = yb[i] = c[n - 1][i];
    for (int k = n - 2; k >= 0; k--)
        for (int i = 0; i < 4; i++) {
            ya[i] = ya[i] * sa + c[k][i];
            yb[i] = yb[i] * sb + c[k][i];
        }
}

/* a root function along the step: F(s) = dir G(s) = sum_k p_k s^k (F < 0: near side), with
 * the coefficients of F' (k p_k) and of the curvature bound (k (k - 1) |p_k|) computed once
 * when it is built: the scan evaluates them at every halving (the same products as computing
 * them there, so the same values, at a fraction of the work) */
typedef struct root_poly {
    double p[TL_TERMS], dp[TL_TERMS], cb[TL_TERMS];
    int n;
} root_poly;

static void root_poly_build(root_poly *q, const lms_taylor *tl, const lms_root *r, int combo)
{
    double g[TL_TERMS];
    combo_terms(combo, r->w, tl->e, tl->n, g);
    q->n = tl->n;
    for (int k = 0; k < tl->n; k++) {
        q->p[k] = r->dir * (g[k] + (k == 0 ? r->w0 : 0.0));
        q->dp[k] = (double)k * q->p[k];
        q->cb[k] = (double)k * (double)(k - 1) * fabs(q->p[k]);
    }
}

static double poly_at(const root_poly *q, double s)
{
    double v = q->p[q->n - 1];
    for (int k = q->n - 2; k >= 0; k--)
        v = v * s + q->p[k];
    return v;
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

#define TL_NPT (TL_SCAN + 1)

/* Deepest halving of a scan interval (2^-40 of a step: below the event tolerance). */
#define TL_MAX_DEPTH 40

static inline double dmin(double a, double b) { return a < b ? a : b; }
static inline double dmax(double a, double b) { return a > b ? a : b; }

/* A bound of |F''| on [0, sb] (sum k (k - 1) |p_k| sb^(k-2)), and F and F' at sm, each by
 * Horner's rule, in one loop: the three sums are independent and overlap in the pipeline
 * (the scan needs F at sm only when it halves, but computing it alongside costs less than
 * waiting for it after). */
static double curvature_and_mid(const root_poly *q, double sb, double sm, double *fm,
                                double *dm)
{
    double m2 = 0.0, v = q->p[q->n - 1], d = 0.0;
    int k = q->n - 1;
    for (; k >= 2; k--) {
        m2 = m2 * sb + q->cb[k];
        d = d * sm + q->dp[k];
        v = v * sm + q->p[k - 1];
    }
    for (; k >= 1; k--) {
        d = d * sm + q->dp[k];
        v = v * sm + q->p[k - 1];
    }
    *fm = v;
    *dm = d;
    return m2;
}

/* The first near-to-far crossing of F in [sa, sb] (F, F' known at both ends), or 2. On an
 * interval of length L, |F''| <= M2 (the bound on [0, sb]) bounds the slope between
 * max(da, db) - M2 L and min(da, db) + M2 L, and F between the two quadratics through each
 * end (above by min(max(fa, fa + da L + M2 L^2 / 2), max(fb, fb - db L + M2 L^2 / 2)), below
 * likewise). A decreasing interval has no crossing; an increasing one crosses once if
 * fa < 0 <= fb, at the root Illinois finds; one that starts on the near side (fa < 0) and
 * stays there, or starts on the far side and cannot dip below 0, has none; any other is
 * halved, left half first, so that the first crossing is the one found. */
static double scan_interval(const root_poly *q, double sa, double fa, double da, double sb,
                            double fb, double db, double tol_s, int depth)
{
    double sm = 0.5 * (sa + sb), dm, fm, m2 = curvature_and_mid(q, sb, sm, &fm, &dm);
    double L = sb - sa, c = 0.5 * m2 * L * L;
    int crosses = fa < 0.0 && fb >= 0.0;
    if (dmin(da, db) + m2 * L < 0.0)
        return 2.0;
    if (dmax(da, db) - m2 * L > 0.0 || depth >= TL_MAX_DEPTH || L <= tol_s)
        return crosses ? locate(q, sa, fa, sb, fb, tol_s) : 2.0;
    if (fa < 0.0) {
        if (dmin(dmax(fa, fa + da * L + c), dmax(fb, fb - db * L + c)) < 0.0)
            return 2.0;
    } else if (dmax(dmin(fa, fa + da * L - c), dmin(fb, fb - db * L - c)) >= 0.0) {
        return 2.0;
    }
    double root = scan_interval(q, sa, fa, da, sm, fm, dm, tol_s, depth + 1);
    if (root <= 1.0)
        return root;
    return scan_interval(q, sm, fm, dm, sb, fb, db, tol_s, depth + 1);
}

/* step_curvature of the five combinations of TL_COMBO in one pass over the terms, each dot
 * product written out: 1 e0 − 1 e1 + 0 e2 + 0 e3 is e0 − e1 for finite terms (a zero
 * product only adds a signed zero, which fabs drops), and k (k − 1) is the same product as in
 * step_curvature, so each bound is the general sum's, bit for bit, at a fraction of the work
 * (these bounds were ~10 % of a sweep point). */
static void combo_curvatures(const lms_taylor *tl, double v[TL_COMBOS])
{
    double v0 = 0.0, v1 = 0.0, v2 = 0.0, v3 = 0.0, v4 = 0.0;
    for (int k = 2; k < tl->n; k++) {
        const double *e = tl->e[k], kk = (double)k * (double)(k - 1);
        v0 += kk * fabs(e[0] - e[1]);
        v1 += kk * fabs(e[1]);
        v2 += kk * fabs(e[2] - e[3]);
        v3 += kk * fabs(e[3]);
        v4 += kk * fabs(e[2]);
    }
    v[0] = v0;
    v[1] = v1;
    v[2] = v2;
    v[3] = v3;
    v[4] = v4;
}

/* sum over k >= 2 of k (k - 1) |w . e_k|: a bound of |F''| on the whole step */
static double step_curvature(const lms_taylor *tl, const double *w)
{
    double v = 0.0;
    for (int k = 2; k < tl->n; k++) {
        const double *e = tl->e[k];
        v += (double)k * (double)(k - 1) * fabs(w[0] * e[0] + w[1] * e[1] + w[2] * e[2] + w[3] * e[3]);
    }
    return v;
}

/* First crossing of root r to its far side in (0, 1] of the step, or 2 if none. F and its
 * slope at the scan points come from the states there (F' = dir h w . (A y + c)); m2 bounds
 * |F''| on the step. A first pass decides each scan interval from those alone; the root's
 * polynomial is built only for the first interval it cannot rule out. A root returned at the
 * start of the step (masked) counts as on the far side there: it must come back to the near
 * side before it crosses again. */
static double first_crossing(const lms_taylor *tl, const lms_root *r, int combo,
                             const double (*ys)[4], const double (*yd)[4], double m2,
                             double tol_s, int masked)
{
    double f[TL_NPT], d[TL_NPT], g[TL_NPT], gd[TL_NPT];
    combo_terms(combo, r->w, ys, TL_NPT, g);
    combo_terms(combo, r->w, yd, TL_NPT, gd);
    for (int j = 0; j < TL_NPT; j++) {
        f[j] = r->dir * (g[j] + r->w0);
        d[j] = r->dir * tl->h * gd[j];
    }
    if (masked && f[0] < 0.0)
        f[0] = 0.0;
    const double L = 1.0 / TL_SCAN, c = 0.5 * m2 * L * L;
    int j = 0;
    for (; j < TL_SCAN; j++) { /* the tests of scan_interval that need no polynomial */
        double fa = f[j], fb = f[j + 1], da = d[j], db = d[j + 1];
        if (dmin(da, db) + m2 * L < 0.0)
            continue;
        if (dmax(da, db) - m2 * L > 0.0 && !(fa < 0.0 && fb >= 0.0))
            continue;
        if (fa < 0.0 && !(fb >= 0.0) &&
            dmin(dmax(fa, fa + da * L + c), dmax(fb, fb - db * L + c)) < 0.0)
            continue;
        if (fa >= 0.0 && dmax(dmin(fa, fa + da * L - c), dmin(fb, fb - db * L - c)) >= 0.0)
            continue;
        break;
    }
    if (j == TL_SCAN)
        return 2.0;
    root_poly q;
    root_poly_build(&q, tl, r, combo);
    for (; j < TL_SCAN; j++) {
        double root = scan_interval(&q, (double)j / TL_SCAN, f[j], d[j], (double)(j + 1) / TL_SCAN,
                                    f[j + 1], d[j + 1], tol_s, 0);
        if (root <= 1.0)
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
#if TL_SCAN == 2
    series_state2(tl, 0.5, ys[1], 1.0, ys[2]);
#else
    for (int j = 1; j < TL_NPT; j++)
        series_state(tl, (double)j / TL_SCAN, ys[j]);
#endif
    for (int j = 0; j < TL_NPT; j++) {
        yd[j][0] = ys[j][2];
        yd[j][1] = ys[j][3];
        for (int r = 2; r < 4; r++)
            yd[j][r] = m->A[r][0] * ys[j][0] + m->A[r][1] * ys[j][1] + m->A[r][2] * ys[j][2] +
                       m->A[r][3] * ys[j][3] + m->c[r];
    }
    const double tol_s = 4.0 * DBL_EPSILON * (fabs(t) + h) / h;
    /* the combinations' bounds, computed together when a live root first needs one */
    double combo_m2[TL_COMBOS];
    int have_combo_m2 = 0;
    double s_at[LMS_NG], s_min = 2.0;
    for (int i = 0; i < m->n_live; i++) {
        const lms_root *r = &m->roots[i];
        s_at[i] = 2.0;
        if (r->dir == 0)
            continue;
        tl->root_evals++;
        const int k = tl->combo[i];
        double m2;
        if (k >= 0) {
            if (!have_combo_m2) {
                combo_curvatures(tl, combo_m2);
                have_combo_m2 = 1;
            }
            m2 = combo_m2[k];
        } else {
            m2 = step_curvature(tl, r->w);
        }
        s_at[i] = first_crossing(tl, r, k, (const double (*)[4])ys, (const double (*)[4])yd, m2,
                                 tol_s, tl->masked[i]);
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
