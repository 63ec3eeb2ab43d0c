/* lms_rk45.c — the paper's approach (explicit RK45 with events, solve_ivp's algorithm) on the
 * LMS model, for the benchmark; see lms_rk45.h. */
#include "lms_rk45.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lms_internal.h"

#define RK_MAX_EVENTS 20000
#define RK_SAFETY 0.9
#define RK_MIN_FACTOR 0.2
#define RK_MAX_FACTOR 10.0

/* Dormand-Prince 5(4), as scipy.integrate.RK45 (the system is autonomous: no nodes): stages, 5th-order weights, error
 * weights (7 stages with the FSAL one) and the dense-output matrix P (7 x 4). */
static const double RK_A[6][5] = {
    {0},
    {1.0 / 5},
    {3.0 / 40, 9.0 / 40},
    {44.0 / 45, -56.0 / 15, 32.0 / 9},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656}};
static const double RK_B[6] = {35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84};
static const double RK_E[7] = {-71.0 / 57600, 0.0, 71.0 / 16695, -71.0 / 1920, 17253.0 / 339200,
                               -22.0 / 525, 1.0 / 40};
static const double RK_P[7][4] = {
    {1.0, -8048581381.0 / 2820520608, 8663915743.0 / 2820520608, -12715105075.0 / 11282082432},
    {0, 0, 0, 0},
    {0, 131558114200.0 / 32700410799, -68118460800.0 / 10900136933, 87487479700.0 / 32700410799},
    {0, -1754552775.0 / 470086768, 14199869525.0 / 1410260304, -10690763975.0 / 1880347072},
    {0, 127303824393.0 / 49829197408, -318862633887.0 / 49829197408, 701980252875.0 / 199316789632},
    {0, -282668133.0 / 205662961, 2019193451.0 / 616988883, -1453857185.0 / 822651844},
    {0, 40617522.0 / 29380423, -110615467.0 / 29380423, 69997945.0 / 29380423}};

typedef struct rk_run {
    lms_model m;
    lms_rk45_result *res;
    const aems_lms_case *c;
    double rtol, atol;
    size_t cap_y, next_out;
    double seg_d0[2], seg_w0[2], work[2];
    int oom;
} rk_run;

static void rhs(const lms_model *m, const double *y, double *yd)
{
    yd[0] = y[2];
    yd[1] = y[3];
    for (int r = 2; r < 4; r++)
        yd[r] = m->A[r][0] * y[0] + m->A[r][1] * y[1] + m->A[r][2] * y[2] + m->A[r][3] * y[3] +
                m->c[r];
}

static double rms_scaled(const double *v, const double *scale)
{
    double s = 0.0;
    for (int i = 0; i < 4; i++)
        s += (v[i] / scale[i]) * (v[i] / scale[i]);
    return sqrt(s / 4.0);
}

/* scipy's select_initial_step for an order-4 error estimator */
static double initial_step(rk_run *rr, const double *y0, const double *f0, double t_span)
{
    double scale[4], y1[4], f1[4], df[4];
    for (int i = 0; i < 4; i++)
        scale[i] = rr->atol + fabs(y0[i]) * rr->rtol;
    double d0 = rms_scaled(y0, scale), d1 = rms_scaled(f0, scale);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = fmin(h0, t_span);
    for (int i = 0; i < 4; i++)
        y1[i] = y0[i] + h0 * f0[i];
    rhs(&rr->m, y1, f1);
    rr->res->rhs_evals++;
    for (int i = 0; i < 4; i++)
        df[i] = f1[i] - f0[i];
    double d2 = rms_scaled(df, scale) / h0;
    double h1 = (d1 <= 1e-15 && d2 <= 1e-15) ? fmax(1e-6, h0 * 1e-3)
                                             : pow(0.01 / fmax(d1, d2), 1.0 / 5.0);
    return fmin(fmin(100.0 * h0, h1), t_span);
}

/* y(t_old + x h) from the step's stages K (dense output of order 4) */
static void dense_eval(const double *y_old, double (*K)[4], double h, double x, double *y)
{
    double p[4] = {x, x * x, x * x * x, x * x * x * x};
    for (int i = 0; i < 4; i++) {
        double s = 0.0;
        for (int k = 0; k < 7; k++)
            s += K[k][i] * (RK_P[k][0] * p[0] + RK_P[k][1] * p[1] + RK_P[k][2] * p[2] +
                            RK_P[k][3] * p[3]);
        y[i] = y_old[i] + h * s;
    }
}

/* Brent's method (as scipy's brentq, xtol = rtol = 4 eps) for the root of g on the step's
 * dense output, t in [t_old, t_old + h] with g(t_old) = g0 and g(t_old + h) = g1 of opposite
 * sign; returns x = (t - t_old) / h. */
static double event_time(const lms_root *r, const double *y_old, double (*K)[4], double t_old,
                         double h, double g0, double g1)
{
    double a = t_old, b = t_old + h, c = b, fa = g0, fb = g1, fc = fb, d = b - a, e = d, y[4];
    for (int it = 0; it < 200; it++) {
        if ((fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0)) {
            c = a;
            fc = fa;
            e = d = b - a;
        }
        if (fabs(fc) < fabs(fb)) {
            a = b; b = c; c = a;
            fa = fb; fb = fc; fc = fa;
        }
        double tol = 0.5 * (4.0 * DBL_EPSILON + 4.0 * DBL_EPSILON * fabs(b)), xm = 0.5 * (c - b);
        if (fabs(xm) <= tol || fb == 0.0)
            break;
        if (fabs(e) >= tol && fabs(fa) > fabs(fb)) {
            double s = fb / fa, p, q;
            if (a == c) {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                double qa = fa / fc, rb = fb / fc;
                p = s * (2.0 * xm * qa * (qa - rb) - (b - a) * (rb - 1.0));
                q = (qa - 1.0) * (rb - 1.0) * (s - 1.0);
            }
            if (p > 0.0)
                q = -q;
            p = fabs(p);
            if (2.0 * p < fmin(3.0 * xm * q - fabs(tol * q), fabs(e * q))) {
                e = d;
                d = p / q;
            } else {
                d = e = xm;
            }
        } else {
            d = e = xm;
        }
        a = b;
        fa = fb;
        b += fabs(d) > tol ? d : (xm > 0.0 ? tol : -tol);
        dense_eval(y_old, K, h, (b - t_old) / h, y);
        fb = lms_root_value(r, y);
    }
    return (b - t_old) / h;
}

static void on_event(void *ud, double t, int spring, int from, int to, double loss, int arrival)
{
    (void)loss;
    rk_run *rr = ud;
    lms_metrics_event(&rr->res->metrics, t, spring, from, to, arrival);
    rr->res->events++;
}

static double work_at(const rk_run *rr, int j, const double *y)
{
    return rr->seg_w0[j] + lms_work_increment(&rr->m, j, rr->seg_d0[j], lms_delta(j, y));
}

static void segment_start(rk_run *rr, const double *y)
{
    lms_arm_roots(&rr->m, y);
    for (int j = 0; j < 2; j++) {
        rr->seg_d0[j] = lms_delta(j, y);
        rr->seg_w0[j] = rr->work[j];
    }
}

/* uniform samples with t_old < t_k <= t_new (t_k < t_new when the step ends on an event) */
static void emit(rk_run *rr, const double *y_old, double (*K)[4], double t_old, double h,
                 double t_new, int inclusive)
{
    lms_rk45_result *r = rr->res;
    if (r->dt_s <= 0.0)
        return;
    for (;;) {
        double tk = (double)rr->next_out * r->dt_s;
        if (tk > rr->c->t_end_s * (1.0 + 1e-12) || tk > t_new || (!inclusive && tk >= t_new))
            break;
        if (r->n_y == rr->cap_y) {
            size_t n = rr->cap_y ? 2 * rr->cap_y : 1024;
            void *p = realloc(r->y, n * sizeof *r->y);
            if (!p) {
                rr->oom = 1;
                return;
            }
            r->y = p;
            rr->cap_y = n;
        }
        dense_eval(y_old, K, h, (tk - t_old) / h, r->y[r->n_y++]);
        rr->next_out++;
    }
}

int lms_rk45_run(const aems_lms_case *c, double rtol, double atol, double dt_s,
                 lms_rk45_result *res)
{
    memset(res, 0, sizeof *res);
    res->dt_s = dt_s;
    aems_lms_tuning tun;
    if (aems_lms_tune(c, &tun, NULL) != AEMS_OK)
        return -1;
    static rk_run zero;
    rk_run rr = zero;
    rr.res = res;
    rr.c = c;
    rr.rtol = rtol;
    rr.atol = atol;
    lms_model *m = &rr.m;
    lms_model_init(m, c, &tun);
    lms_metrics_begin(&res->metrics, m);
    double y[4] = {0.0, 0.0, c->v0_m_per_s, c->v0_m_per_s}, t = 0.0;
    if (lms_settle(m, y, t, on_event, &rr) != AEMS_OK)
        return -1;
    lms_metrics_point(&res->metrics, m, t, y);
    segment_start(&rr, y);
    if (dt_s > 0.0) { /* the t = 0 sample */
        rr.cap_y = 1024;
        if (!(res->y = malloc(rr.cap_y * sizeof *res->y)))
            return -1;
        memcpy(res->y[0], y, sizeof y);
        res->n_y = rr.next_out = 1;
    }
    double K[7][4], g_old[LMS_NG], h = 0.0;
    int new_segment = 1, rejected = 0;
    while (t < c->t_end_s) {
        if (new_segment) { /* a new solve_ivp call: f0, the first step */
            rhs(m, y, K[0]);
            res->rhs_evals++;
            h = initial_step(&rr, y, K[0], c->t_end_s - t);
            for (int i = 0; i < m->n_live; i++)
                g_old[i] = lms_root_value(&m->roots[i], y);
            new_segment = 0;
            rejected = 0;
        }
        double min_step = 10.0 * fabs(nextafter(t, INFINITY) - t), y_new[4], err[4], scale[4];
        if (h < min_step)
            return -1; /* solve_ivp: "Required step size is less than spacing between numbers" */
        double t_new;
        for (;;) { /* one accepted step */
            t_new = t + h;
            if (t_new > c->t_end_s)
                t_new = c->t_end_s;
            h = t_new - t;
            for (int s = 1; s < 6; s++) {
                double ys[4];
                for (int i = 0; i < 4; i++) {
                    double dy = 0.0;
                    for (int k = 0; k < s; k++)
                        dy += RK_A[s][k] * K[k][i];
                    ys[i] = y[i] + h * dy;
                }
                rhs(m, ys, K[s]);
            }
            for (int i = 0; i < 4; i++) {
                double dy = 0.0;
                for (int k = 0; k < 6; k++)
                    dy += RK_B[k] * K[k][i];
                y_new[i] = y[i] + h * dy;
            }
            rhs(m, y_new, K[6]);
            res->rhs_evals += 6;
            for (int i = 0; i < 4; i++) {
                double e = 0.0;
                for (int k = 0; k < 7; k++)
                    e += RK_E[k] * K[k][i];
                err[i] = h * e;
                scale[i] = atol + fmax(fabs(y[i]), fabs(y_new[i])) * rtol;
            }
            double en = rms_scaled(err, scale);
            if (en < 1.0) {
                double f = en == 0.0 ? RK_MAX_FACTOR
                                     : fmin(RK_MAX_FACTOR, RK_SAFETY * pow(en, -0.2));
                if (rejected)
                    f = fmin(1.0, f);
                h *= f;
                rejected = 0;
                break;
            }
            h *= fmax(RK_MIN_FACTOR, RK_SAFETY * pow(en, -0.2));
            rejected = 1;
            if (h < min_step)
                return -1;
        }
        res->steps++;
        double h_step = t_new - t;
        /* events: sign changes in the root direction over the step, located by Brent */
        double x_first = 2.0;
        int fired[LMS_NG] = {0}, n_fired = 0;
        double g_new[LMS_NG], x_at[LMS_NG];
        for (int i = 0; i < m->n_live; i++) {
            const lms_root *r = &m->roots[i];
            g_new[i] = lms_root_value(r, y_new);
            int up = g_old[i] < 0.0 && g_new[i] >= 0.0, down = g_old[i] > 0.0 && g_new[i] <= 0.0;
            if (!((up && r->dir > 0) || (down && r->dir < 0)))
                continue;
            x_at[i] = event_time(r, y, K, t, h_step, g_old[i], g_new[i]);
            fired[i] = 1;
            n_fired++;
            if (r->kind < LMS_R_MET_DMAX && x_at[i] < x_first)
                x_first = x_at[i];
        }
        /* metric-only roots before the first transition: the metrics see those points */
        for (int i = 0; i < m->n_live && n_fired; i++) {
            if (!fired[i] || m->roots[i].kind < LMS_R_MET_DMAX || x_at[i] > x_first)
                continue;
            double ye[4], te = t + x_at[i] * h_step;
            dense_eval(y, K, h_step, x_at[i], ye);
            lms_metrics_point(&res->metrics, m, te, ye);
            if (m->roots[i].kind == LMS_R_MET_V1 && isnan(res->metrics.t_v1_zero_s))
                res->metrics.t_v1_zero_s = te;
        }
        if (x_first <= 1.0) { /* terminal: stop at the first transition, apply, restart */
            double te = t + x_first * h_step, ye[4];
            dense_eval(y, K, h_step, x_first, ye);
            emit(&rr, y, K, t, h_step, te, 0);
            lms_metrics_point(&res->metrics, m, te, ye);
            for (int j = 0; j < 2; j++)
                rr.work[j] = work_at(&rr, j, ye);
            lms_root found[LMS_NG];
            int nf = 0, arrivals = 0, mode0[2] = {m->sp[0].mode, m->sp[1].mode};
            for (int i = 0; i < m->n_live; i++)
                if (fired[i] && m->roots[i].kind < LMS_R_MET_DMAX && x_at[i] <= x_first)
                    found[nf++] = m->roots[i];
            double v1_before = ye[2];
            for (int i = 0; i < nf; i++) {
                if (m->sp[found[i].spring].mode != mode0[found[i].spring])
                    continue;
                if (lms_fire_root(m, ye, te, &found[i], on_event, &rr) == 1)
                    arrivals |= 1 << found[i].spring;
            }
            if (arrivals)
                lms_impact(m, ye, te, arrivals, on_event, &rr);
            if (lms_settle(m, ye, te, on_event, &rr) != AEMS_OK || res->events > RK_MAX_EVENTS)
                return -1;
            if (v1_before > 0.0 && ye[2] <= 0.0 && isnan(res->metrics.t_v1_zero_s))
                res->metrics.t_v1_zero_s = te;
            lms_metrics_point(&res->metrics, m, te, ye);
            memcpy(y, ye, sizeof y);
            t = te;
            segment_start(&rr, y);
            new_segment = 1;
        } else {
            emit(&rr, y, K, t, h_step, t_new, 1);
            memcpy(y, y_new, sizeof y);
            memcpy(K[0], K[6], sizeof K[0]); /* FSAL */
            memcpy(g_old, g_new, sizeof g_old);
            t = t_new;
            lms_metrics_point(&res->metrics, m, t, y);
        }
        if (rr.oom)
            return -1;
    }
    for (int j = 0; j < 2; j++)
        rr.work[j] = work_at(&rr, j, y);
    lms_metrics_end(&res->metrics, m, c, y, rr.work);
    return 0;
}

void lms_rk45_free(lms_rk45_result *r)
{
    free(r->y);
    r->y = NULL;
    r->n_y = 0;
}
