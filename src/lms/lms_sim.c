/* lms_sim.c — LMS stage, part 4: the CVODE driver. Between two events the mode combination
 * is fixed and the motion (eq. 1) is the linear system assembled by lms_model_build; CVODE
 * integrates it and its rootfinding (CVodeRootInit with the root functions of the current
 * modes, CVodeSetRootDirection) locates the next transition; the transition (and any
 * impact) is applied by lms_modes.c and the integration restarts with CVodeReInit. The
 * right-hand side holds no zone logic: it is ydot = A y + c of the current segment. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "lms_internal.h"

/* A run with more events than this is chattering (a Zeno sequence the lock rule did not
 * end): it fails with AEMS_ESOLVER rather than crawling. */
#define LMS_MAX_EVENTS 20000
/* The exact corrector (lms_nls.c) at rtol up to this, the SUNDIALS fixed-point solver above
 * it. Measured against the exact reference (bench_lms, max |dx|), fixed point -> exact:
 * rtol 1e-10 Table 2 4.4e-9 -> 3.8e-9 m, Table 4 3.3e-8 -> 7.9e-9 m (and 5 % fewer
 * instructions); but rtol 1e-9 Table 4 4.8e-7 -> 1.0e-6 m and rtol 1e-6 Table 2 1.3e-5 ->
 * 3.6e-5 m: with a converged corrector CVODE's error estimate is smaller and at loose
 * tolerances the event locations drift more. */
#define LMS_EXACT_NLS_RTOL 1.0000001e-10
#define LMS_STR2(x) #x
#define LMS_STR(x) LMS_STR2(x)

/* Everything the event callback and the sampling need during one run. */
typedef struct run_ctx {
    aems_lms_solver *s;
    const lms_integrator *in;
    const aems_lms_case *c;
    const aems_lms_options *o;
    aems_lms_result *res;
    int oom;
    int sink_failed;             /* the history sink refused a sample: the run stops */
    double last_sample_t;        /* time of the last history sample (-inf: none yet) */
    double seg_d0[2], seg_w0[2]; /* crush and work of each spring at the segment start */
    double work[2];              /* work up to the last event */
    size_t next_out, next_a1;    /* index of the next uniform sample */
    double t_last;               /* time of CVODE's previous return (or the segment start) */
} run_ctx;

/* The run loop's state between two returns of the integrator. It lives in the solver, so
 * that a run paused when both springs crush (stop_when_crushing =
 * AEMS_LMS_PAUSE_WHEN_CRUSHING) goes on from there when resumed. */
typedef struct run_state {
    run_ctx rc;
    lms_integrator in;
    double y[4], t;
    int crushing[2]; /* spring j has been in Z2 or Z3 */
    int stop;        /* the run's stop_when_crushing (0 once a paused run resumes) */
    int paused;      /* 1 while a paused run waits for aems_lms_solver_resume */
} run_state;

struct aems_lms_solver {
    SUNContext ctx;
    N_Vector y, atol, tmp;
    void *mem[2];              /* per aems_lms_method, created on first use */
    SUNNonlinearSolver nls;    /* fixed point (Adams) */
    SUNNonlinearSolver nls_exact; /* exact corrector, fixed-point type (Adams; lms_nls.c) */
    SUNNonlinearSolver nls_on; /* the one attached to the Adams memory */
    SUNMatrix jac;             /* dense 4x4 (BDF) */
    SUNLinearSolver ls;
    lms_model model;
    int nrt_mem[2];            /* root functions each CVODE memory was last given */
    int nrt;                   /* ... and those of the current run's memory */
    double rtol;               /* the current run's rtol (ewt) */
    char cv_msg[320];          /* last message of CVODE's error handler */
    /* the current run's CVODE adapter (lms_integrator) */
    void *cv_mem;
    int cv_method;             /* index of cv_mem in mem[] */
    int cv_task;               /* CV_ONE_STEP with uniform samples to emit, else CV_NORMAL */
    long cv_seg_calls, cv_max_steps;
    double t_end;
    const char *what;          /* what failed, for the message */
    lms_taylor taylor;         /* AEMS_LMS_TAYLOR */
    run_state run;             /* the current (or paused) run */
};

void aems_lms_options_default(aems_lms_options *o)
{
    o->rtol = 1e-10;
    o->atol_scale = 1.0;
    o->output_dt_s = 1e-4;
    o->record_history = 1;
    o->max_steps = 100000;
    o->method = AEMS_LMS_ADAMS;
    o->a1_dt_s = 0.0;
    o->stop_when_crushing = 0;
    o->history_sink = NULL;
    o->history_sink_user = NULL;
}

void aems_lms_result_init(aems_lms_result *r)
{
    memset(r, 0, sizeof *r);
}

void aems_lms_result_free(aems_lms_result *r)
{
    if (!r)
        return;
    free(r->history);
    free(r->events);
    free(r->a1_m_per_s2);
    aems_lms_result_init(r);
}

/* ydot = A y + c of the current mode combination */
static int rhs(sunrealtype t, N_Vector yv, N_Vector ydv, void *ud)
{
    (void)t;
    const lms_model *m = &((aems_lms_solver *)ud)->model;
    const double *y = N_VGetArrayPointer(yv);
    double *yd = N_VGetArrayPointer(ydv);
    yd[0] = y[2];
    yd[1] = y[3];
    for (int r = 2; r < 4; r++)
        yd[r] = m->A[r][0] * y[0] + m->A[r][1] * y[1] + m->A[r][2] * y[2] + m->A[r][3] * y[3] +
                m->c[r];
    return 0;
}

/* the root functions of the current modes (affine in y) */
static int roots(sunrealtype t, N_Vector yv, sunrealtype *g, void *ud)
{
    (void)t;
    const aems_lms_solver *s = ud;
    const lms_model *m = &s->model;
    const double *y = N_VGetArrayPointer(yv);
    for (int i = 0; i < s->nrt; i++)
        g[i] = lms_root_value(&m->roots[i], y);
    return 0;
}

/* CVODE's error weights ewt_i = 1 / (rtol |y_i| + atol_i), what CVodeSVtolerances gives, in
 * one loop: CVODE calls this at every step, and its own version makes four vector calls
 * through the unoptimised library. Same operations, so bitwise the same weights. */
static int ewt_fn(N_Vector yv, N_Vector wv, void *ud)
{
    const aems_lms_solver *s = ud;
    const double *y = N_VGetArrayPointer(yv), *av = N_VGetArrayPointer(s->atol);
    double *w = N_VGetArrayPointer(wv);
    for (int i = 0; i < 4; i++) {
        double d = s->rtol * fabs(y[i]) + av[i];
        if (!(d > 0.0))
            return -1;
        w[i] = 1.0 / d;
    }
    return 0;
}

/* exact Jacobian for BDF/Newton: the matrix A */
static int jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *ud,
                    N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)t; (void)y; (void)fy; (void)t1; (void)t2; (void)t3;
    const lms_model *m = &((aems_lms_solver *)ud)->model;
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 4; k++)
            SM_ELEMENT_D(J, i, k) = m->A[i][k];
    return 0;
}

/* keep CVODE's messages for our error text instead of printing them */
static void err_handler(int code, const char *module, const char *fn, char *msg, void *ud)
{
    (void)code;
    aems_lms_solver *s = ud;
    snprintf(s->cv_msg, sizeof s->cv_msg, "%s/%s: %s", module, fn, msg);
}

void aems_lms_solver_free(aems_lms_solver *s)
{
    if (!s)
        return;
    for (int i = 0; i < 2; i++)
        if (s->mem[i])
            CVodeFree(&s->mem[i]);
    if (s->nls)
        SUNNonlinSolFree(s->nls);
    if (s->nls_exact)
        SUNNonlinSolFree(s->nls_exact);
    if (s->ls)
        SUNLinSolFree(s->ls);
    if (s->jac)
        SUNMatDestroy(s->jac);
    if (s->y)
        N_VDestroy(s->y);
    if (s->atol)
        N_VDestroy(s->atol);
    if (s->tmp)
        N_VDestroy(s->tmp);
    if (s->ctx)
        SUNContext_Free(&s->ctx);
    free(s);
}

int aems_lms_solver_new(aems_lms_solver **out, aems_error *err)
{
    *out = NULL;
    aems_lms_solver *s = calloc(1, sizeof *s);
    if (!s)
        return aems_error_set(err, AEMS_ENOMEM, "LMS solver: out of memory");
    if (SUNContext_Create(NULL, &s->ctx) != 0 || !(s->y = N_VNew_Serial(4, s->ctx)) ||
        !(s->atol = N_VNew_Serial(4, s->ctx)) || !(s->tmp = N_VNew_Serial(4, s->ctx))) {
        aems_lms_solver_free(s);
        return aems_error_set(err, AEMS_ENOMEM, "LMS solver: cannot create SUNDIALS context/vectors");
    }
    if (lms_nvec_speedup(s->y) || lms_nvec_speedup(s->atol) || lms_nvec_speedup(s->tmp)) {
        aems_lms_solver_free(s);
        return aems_error_set(err, AEMS_ESOLVER, "LMS solver: unexpected N_Vector layout");
    }
    N_VConst(0.0, s->y);
    *out = s;
    return AEMS_OK;
}

/* Create the CVODE memory of a method on first use (the solver keeps it for later runs). */
static int ensure_method(aems_lms_solver *s, int method, aems_error *err)
{
    if (s->mem[method])
        return AEMS_OK;
    void *mem = CVodeCreate(method == AEMS_LMS_BDF ? CV_BDF : CV_ADAMS, s->ctx);
    if (!mem)
        return aems_error_set(err, AEMS_ENOMEM, "LMS solver: CVodeCreate failed");
    s->mem[method] = mem;
    int f = CVodeInit(mem, rhs, 0.0, s->y);
    if (f == CV_SUCCESS)
        f = CVodeSetUserData(mem, s);
    if (f == CV_SUCCESS)
        f = CVodeSetErrHandlerFn(mem, err_handler, s);
    if (f == CV_SUCCESS)
        f = CVodeRootInit(mem, LMS_NG, roots);
    if (f == CV_SUCCESS)
        f = CVodeSetNoInactiveRootWarn(mem);
    s->nrt_mem[method] = LMS_NG;
    if (f == CV_SUCCESS && method == AEMS_LMS_ADAMS) {
        if (!s->nls && !(s->nls = SUNNonlinSol_FixedPoint(s->y, 0, s->ctx)))
            f = CV_MEM_FAIL;
        if (f == CV_SUCCESS && !s->nls_exact &&
            !(s->nls_exact = lms_nls_new(&s->model, s->y, s->ctx)))
            f = CV_MEM_FAIL;
        if (f == CV_SUCCESS)
            f = CVodeSetNonlinearSolver(mem, s->nls);
        s->nls_on = f == CV_SUCCESS ? s->nls : NULL;
    } else if (f == CV_SUCCESS) {
        if (!s->jac && !(s->jac = SUNDenseMatrix(4, 4, s->ctx)))
            f = CV_MEM_FAIL;
        if (f == CV_SUCCESS && !s->ls && !(s->ls = SUNLinSol_Dense(s->y, s->jac, s->ctx)))
            f = CV_MEM_FAIL;
        if (f == CV_SUCCESS)
            f = CVodeSetLinearSolver(mem, s->ls, s->jac);
        if (f == CV_SUCCESS)
            f = CVodeSetJacFn(mem, jacobian);
    }
    if (f != CV_SUCCESS) {
        CVodeFree(&s->mem[method]);
        return aems_error_set(err, AEMS_ESOLVER, "LMS solver: CVODE setup failed (flag %d)", f);
    }
    return AEMS_OK;
}

static int grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return 0;
    size_t n = *cap ? *cap : 64;
    while (n < need)
        n *= 2;
    void *q = realloc(*p, n * elem);
    if (!q)
        return -1;
    *p = q;
    *cap = n;
    return 0;
}

static void on_event(void *ud, double t, int spring, int from, int to, double loss, int arrival)
{
    run_ctx *rc = ud;
    aems_lms_result *res = rc->res;
    lms_metrics_event(&res->metrics, t, spring, from, to, arrival);
    res->stats.events++;
    if (grow((void **)&res->events, &res->cap_events, res->n_events + 1, sizeof *res->events)) {
        rc->oom = 1;
        return;
    }
    res->events[res->n_events++] =
        (aems_lms_event){.t_s = t, .spring = spring + 1, .from_mode = from, .to_mode = to,
                         .impact_loss_J = loss};
}

/* Work of spring j at state y inside the current segment (exact: affine force law). */
static double work_at(const run_ctx *rc, int j, const double *y)
{
    return rc->seg_w0[j] +
           lms_work_increment(&rc->s->model, j, rc->seg_d0[j], lms_delta(j, y));
}

static void add_sample(run_ctx *rc, double t, const double *y, int is_event)
{
    aems_lms_result *res = rc->res;
    const lms_model *m = &rc->s->model;
    const aems_lms_options *o = rc->o;
    aems_lms_sample streamed, *p = &streamed;
    if (o->history_sink) {
        if (rc->sink_failed)
            return;
    } else {
        if (grow((void **)&res->history, &res->cap_history, res->n_history + 1,
                 sizeof *res->history)) {
            rc->oom = 1;
            return;
        }
        p = &res->history[res->n_history++];
    }
    memset(p, 0, sizeof *p); /* no stale padding: samples compare bytewise */
    p->t_s = t;
    p->x1_m = y[0];
    p->x2_m = y[1];
    p->v1_m_per_s = y[2];
    p->v2_m_per_s = y[3];
    lms_model_accel(m, y, &p->a1_m_per_s2, &p->a2_m_per_s2);
    p->ke_J = lms_kinetic_energy(m, y);
    for (int j = 0; j < 2; j++) {
        p->f_N[j] = lms_spring_force(m, j, y);
        p->work_J[j] = work_at(rc, j, y);
        p->stored_J[j] = lms_stored_energy(m, j, y);
        p->mode[j] = (unsigned char)m->sp[j].mode;
    }
    p->is_event = (unsigned char)is_event;
    rc->last_sample_t = t;
    if (o->history_sink && o->history_sink(p, o->history_sink_user) != 0)
        rc->sink_failed = 1;
}

/* Most terms of the series of a1_series: with |s A| about 1 (the largest steps CVODE takes
 * on an oscillating segment) 30 terms leave 1e-32 of the first. */
#define LMS_SERIES_TERMS 30

/* The uniform a1 samples t_k in [t_lo, t_hi] of the step CVODE just returned (t_lo the
 * previous return), from the state y_hi at t_hi: between two events the motion is the
 * linear system y' = A y + c of the current modes, so a1(t_hi + s) = sum_k s^k/k! y^(k+1)[2]
 * with y' = A y_hi + c and y^(k+1) = A y^(k) (the Taylor series of the exact flow through
 * CVODE's state; it differs from CVODE's own interpolant by the local error of the step).
 * The series is summed until its terms, bounded with |s| <= t_hi - t_lo, fall below
 * 1e-3 rtol of the largest; an interpolation with CVodeGetDky costs about 20 times as much per sample.
 * Returns 0 with the samples stored, or -1 (nothing stored) when the series does not
 * converge within LMS_SERIES_TERMS terms; the caller then interpolates. */
static int a1_series(run_ctx *rc, double t_hi, const double *y_hi, int inclusive)
{
    const aems_lms_options *o = rc->o;
    aems_lms_result *res = rc->res;
    const lms_model *m = &rc->s->model;
    const double *r2 = m->A[2], *r3 = m->A[3];
    /* largest |s| of the samples: from the first pending sample to t_hi */
    double h = t_hi - lms_fmax(rc->t_last, (double)rc->next_a1 * o->a1_dt_s);
    h = fabs(h);
    /* d = y^(k+1) / k!: d[0..1] = y^(k)[2..3] / k! (rows 0, 1 of A), d[2..3] from rows 2, 3 */
    double d[4] = {y_hi[2], y_hi[3], 0.0, 0.0}, cf[LMS_SERIES_TERMS];
    d[2] = r2[0] * y_hi[0] + r2[1] * y_hi[1] + r2[2] * y_hi[2] + r2[3] * y_hi[3] + m->c[2];
    d[3] = r3[0] * y_hi[0] + r3[1] * y_hi[1] + r3[2] * y_hi[2] + r3[3] * y_hi[3] + m->c[3];
    /* term bound T_k = (|y^(k+1)[2]| + |y^(k+1)[3]|) h^k / k!; two consecutive T_k below
     * tol of the largest end the series (two exact zeros mean y^(k) = y^(k+1) = 0). tol is
     * 1e-3 of rtol: the truncation stays well below the error CVODE's state already has. */
    const double tol = lms_fmax(1e-16, 1e-3 * o->rtol);
    double scale = 1.0, biggest = 0.0; /* h^k */
    int n = 0, small = 0;
    for (;;) {
        cf[n] = d[2];
        double t_k = (fabs(d[2]) + fabs(d[3])) * scale;
        if (t_k > biggest)
            biggest = t_k;
        small = t_k <= tol * biggest ? small + 1 : 0;
        n++;
        if (small >= 2)
            break;
        if (n == LMS_SERIES_TERMS)
            return -1;
        double inv = 1.0 / (double)n;
        double n2 = (r2[0] * d[0] + r2[1] * d[1] + r2[2] * d[2] + r2[3] * d[3]) * inv;
        double n3 = (r3[0] * d[0] + r3[1] * d[1] + r3[2] * d[2] + r3[3] * d[3]) * inv;
        d[0] = d[2] * inv;
        d[1] = d[3] * inv;
        d[2] = n2;
        d[3] = n3;
        scale *= h;
    }
    /* the samples of the step: a run of indices from next_a1 (t_k grows with k) */
    size_t first = rc->next_a1, end = first;
    for (;;) {
        double tk = (double)end * o->a1_dt_s;
        if (end >= res->cap_a1 || tk > t_hi || (!inclusive && tk >= t_hi))
            break;
        end++;
    }
    /* each sample by Horner's rule, four at a time: the four sums are independent, so they
     * overlap in the pipeline instead of waiting on one another (each is the same sum as
     * alone, so the same value) */
    double *out = res->a1_m_per_s2;
    size_t i = first;
    for (; i + 4 <= end; i += 4) {
        double s0 = lms_fmin((double)i * o->a1_dt_s, t_hi) - t_hi;
        double s1 = lms_fmin((double)(i + 1) * o->a1_dt_s, t_hi) - t_hi;
        double s2 = lms_fmin((double)(i + 2) * o->a1_dt_s, t_hi) - t_hi;
        double s3 = lms_fmin((double)(i + 3) * o->a1_dt_s, t_hi) - t_hi;
        double a0 = cf[n - 1], a1 = a0, a2 = a0, a3 = a0;
        for (int k = n - 2; k >= 0; k--) {
            a0 = a0 * s0 + cf[k];
            a1 = a1 * s1 + cf[k];
            a2 = a2 * s2 + cf[k];
            a3 = a3 * s3 + cf[k];
        }
        out[i] = a0;
        out[i + 1] = a1;
        out[i + 2] = a2;
        out[i + 3] = a3;
    }
    for (; i < end; i++) {
        double sk = lms_fmin((double)i * o->a1_dt_s, t_hi) - t_hi, a1 = cf[n - 1];
        for (int k = n - 2; k >= 0; k--)
            a1 = a1 * sk + cf[k];
        out[i] = a1;
    }
    rc->next_a1 = end;
    if (end > first)
        res->n_a1 = end;
    return 0;
}

/* The state over the step CVODE just returned, [t_lo, t_hi] (t_lo the previous return), as
 * the Taylor series of the segment's exact flow through CVODE's state y_hi at t_hi: between
 * two events the motion is the linear system y' = A y + c of the current modes, so
 * y(t_hi + s) = sum_k s^k D_k with D_0 = y_hi, D_1 = A y_hi + c, D_(k+1) = A D_k / (k+1).
 * Like a1_series it differs from CVODE's own interpolant (CVodeGetDky) by the local error of
 * the step; the history uses it so that its a1 and the a1 array agree to rounding. */
typedef struct state_series {
    double d[LMS_SERIES_TERMS][4];
    int n; /* terms; 0: not built for this step, -1: does not converge (use CVodeGetDky) */
} state_series;

/* Build the series for |s| <= h: summed until two consecutive term bounds
 * (|D_k| h^k, velocities scaled by h) fall below 1e-3 rtol of the largest; two exact zeros
 * mean D_k = D_(k+1) = 0. */
static void series_build(state_series *ss, const lms_model *m, const double *y_hi, double h,
                         double rtol)
{
    const double *r2 = m->A[2], *r3 = m->A[3];
    const double tol = lms_fmax(1e-16, 1e-3 * rtol);
    double (*d)[4] = ss->d;
    memcpy(d[0], y_hi, sizeof d[0]);
    double scale = 1.0, biggest = 0.0; /* h^k */
    int n = 0, small = 0;
    for (;;) {
        const double *p = d[n];
        double t_k = (fabs(p[0]) + fabs(p[1]) + h * (fabs(p[2]) + fabs(p[3]))) * scale;
        if (t_k > biggest)
            biggest = t_k;
        small = t_k <= tol * biggest ? small + 1 : 0;
        n++;
        if (small >= 2)
            break;
        if (n == LMS_SERIES_TERMS) {
            ss->n = -1;
            return;
        }
        double inv = 1.0 / (double)n, *q = d[n];
        q[0] = p[2] * inv;
        q[1] = p[3] * inv;
        q[2] = (r2[0] * p[0] + r2[1] * p[1] + r2[2] * p[2] + r2[3] * p[3] +
                (n == 1 ? m->c[2] : 0.0)) * inv;
        q[3] = (r3[0] * p[0] + r3[1] * p[1] + r3[2] * p[2] + r3[3] * p[3] +
                (n == 1 ? m->c[3] : 0.0)) * inv;
        scale *= h;
    }
    ss->n = n;
}

static void series_eval(const state_series *ss, double s, double *y)
{
    lms_series_eval(ss->d, ss->n, s, y);
}

/* The state at tk (t_lo <= tk <= t_hi) into yv: from the series, built on first use in this
 * step, or from the integrator's interpolant when the series does not converge. 0, or -1. */
static int state_at(run_ctx *rc, state_series *ss, double tk, double t_hi, const double *y_hi,
                    N_Vector yv)
{
    if (ss->n == 0)
        series_build(ss, &rc->s->model, y_hi, fabs(t_hi - rc->t_last), rc->o->rtol);
    if (ss->n > 0) {
        series_eval(ss, lms_fmin(tk, t_hi) - t_hi, N_VGetArrayPointer(yv));
        return 0;
    }
    return rc->in->interp(rc->in->ctx, lms_fmin(tk, t_hi), N_VGetArrayPointer(yv));
}

/* Emit the uniform samples (history and a1 array) with t_k < t_hi (or <= when inclusive) of
 * the step CVODE just returned: the history from the state series, the a1 array from the
 * series of a1 alone (one component: cheaper); y_hi is the state at t_hi. */
static int emit_uniform(run_ctx *rc, double t_hi, const double *y_hi, int inclusive)
{
    const aems_lms_options *o = rc->o;
    N_Vector yv = rc->s->tmp;
    const double *yy = N_VGetArrayPointer(yv);
    const lms_model *m = &rc->s->model;
    state_series ss;
    ss.n = 0;
    if (o->record_history && o->output_dt_s > 0.0) {
        for (;;) {
            double tk = (double)rc->next_out * o->output_dt_s;
            if (tk > rc->c->t_end_s * (1.0 + 1e-12) || tk > t_hi || (!inclusive && tk >= t_hi))
                break;
            if (state_at(rc, &ss, tk, t_hi, y_hi, yv) != 0)
                return -1;
            add_sample(rc, tk, yy, 0);
            rc->next_out++;
        }
    }
    if (o->a1_dt_s > 0.0) {
        aems_lms_result *res = rc->res;
        double tk = (double)rc->next_a1 * o->a1_dt_s;
        if (rc->next_a1 < res->cap_a1 && tk <= t_hi && (inclusive || tk < t_hi) &&
            a1_series(rc, t_hi, y_hi, inclusive) != 0) { /* no convergent series */
            ss.n = -1; /* nor for the state: interpolate */
            for (;;) {
                tk = (double)rc->next_a1 * o->a1_dt_s;
                if (rc->next_a1 >= res->cap_a1 || tk > t_hi || (!inclusive && tk >= t_hi))
                    break;
                if (state_at(rc, &ss, tk, t_hi, y_hi, yv) != 0)
                    return -1;
                double a1, a2;
                lms_model_accel(m, yy, &a1, &a2);
                res->a1_m_per_s2[rc->next_a1++] = a1;
                res->n_a1 = rc->next_a1;
            }
        }
    }
    return 0;
}

/* --- CVODE as an lms_integrator --- */

static void cv_add_stats(void *ctx, aems_lms_stats *st)
{
    void *mem = ((aems_lms_solver *)ctx)->cv_mem;
    long v = 0;
    if (CVodeGetNumSteps(mem, &v) == CV_SUCCESS)
        st->steps += v;
    if (CVodeGetNumRhsEvals(mem, &v) == CV_SUCCESS)
        st->rhs_evals += v;
    if (CVodeGetNumGEvals(mem, &v) == CV_SUCCESS)
        st->root_evals += v;
}

/* (Re)start CVODE at t from y with the root functions of the current modes (armed). */
static int cv_restart(void *ctx, double t, const double *y)
{
    aems_lms_solver *s = ctx;
    void *mem = s->cv_mem;
    double *yv = N_VGetArrayPointer(s->y);
    memcpy(yv, y, 4 * sizeof *yv);
    int n = s->model.n_live, *nmem = &s->nrt_mem[s->cv_method];
    int dirs[LMS_NG];
    for (int i = 0; i < n; i++)
        dirs[i] = s->model.roots[i].dir;
    s->what = "CVodeReInit failed";
    int f = CVodeReInit(mem, t, s->y);
    if (f == CV_SUCCESS && n != *nmem) { /* CVODE reallocates its root arrays */
        *nmem = 0;
        f = CVodeRootInit(mem, n, roots);
        if (f == CV_SUCCESS)
            f = CVodeSetNoInactiveRootWarn(mem);
        if (f == CV_SUCCESS)
            *nmem = n;
    }
    s->nrt = n;
    if (f == CV_SUCCESS)
        f = CVodeSetRootDirection(mem, dirs);
    if (f == CV_SUCCESS)
        f = CVodeSetStopTime(mem, s->t_end);
    s->cv_seg_calls = 0;
    return f == CV_SUCCESS ? 0 : (f < 0 ? f : -1);
}

/* To CVODE's next return: one internal step when samples are emitted, else the next root or
 * t_end (max_steps applies per segment either way). */
static int cv_advance(void *ctx, double *t, double *y, int *rootsfound)
{
    aems_lms_solver *s = ctx;
    double tret = *t;
    s->what = "CVODE failed";
    int f = CVode(s->cv_mem, s->t_end, s->y, &tret, s->cv_task);
    *t = tret;
    if (f < 0)
        return f;
    if (s->cv_task == CV_ONE_STEP && ++s->cv_seg_calls > s->cv_max_steps)
        return CV_TOO_MUCH_WORK;
    memcpy(y, N_VGetArrayPointer(s->y), 4 * sizeof *y);
    if (f == CV_ROOT_RETURN) {
        memset(rootsfound, 0, LMS_NG * sizeof *rootsfound); /* CVODE fills the live ones */
        s->what = "CVodeGetRootInfo failed";
        int g = CVodeGetRootInfo(s->cv_mem, rootsfound);
        if (g != CV_SUCCESS)
            return g < 0 ? g : -1;
        return LMS_ADV_ROOT;
    }
    return (f == CV_TSTOP_RETURN || tret >= s->t_end) ? LMS_ADV_END : LMS_ADV_STEP;
}

static int cv_interp(void *ctx, double t, double *y)
{
    aems_lms_solver *s = ctx;
    if (CVodeGetDky(s->cv_mem, t, 0, s->tmp) != CV_SUCCESS)
        return -1;
    memcpy(y, N_VGetArrayPointer(s->tmp), 4 * sizeof *y);
    return 0;
}

/* CVODE's name of a return flag (malloc'ed, as CVodeGetReturnFlagName) */
static char *cv_flag_name(int flag)
{
    return CVodeGetReturnFlagName(flag);
}

/* The segment bookkeeping of the run loop at a (re)start: work origins and the sample
 * series origin; then the integrator's own restart. */
static int restart(run_ctx *rc, double t, const double *y, int first)
{
    lms_arm_roots(&rc->s->model, y);
    if (!first)
        rc->res->stats.reinits++;
    for (int j = 0; j < 2; j++) {
        rc->seg_d0[j] = lms_delta(j, y);
        rc->seg_w0[j] = rc->work[j];
    }
    rc->t_last = t;
    return rc->in->restart(rc->in->ctx, t, y);
}

static int fail(run_ctx *rc, double t, const char *what, int flag, aems_error *err)
{
    const aems_lms_case *c = rc->c;
    const lms_model *m = &rc->s->model;
    aems_lms_result *res = rc->res;
    res->n_history = res->n_events = res->n_a1 = 0;
    char *fname = flag && rc->in->flag_name ? rc->in->flag_name(flag) : NULL;
    int code = aems_error_set(
        err, AEMS_ESOLVER,
        "LMS: %s at t = %.9g s (%s%s%s) with k1 in %s, k2 in %s; case V0 = %g m/s, m1 = %g kg, "
        "rho = %g, gamma = %g, r = %g, e = %g, Lc1 = %g m, Lc2 = %g m, t_end = %g s, rtol = %g",
        what, t, fname ? fname : "", fname && rc->s->cv_msg[0] ? ": " : "", rc->s->cv_msg,
        aems_spring_mode_name(m->sp[0].mode), aems_spring_mode_name(m->sp[1].mode),
        c->v0_m_per_s, c->m1_kg, c->rho, c->gamma, c->r, c->e_restitution, c->spring[0].lc_m,
        c->spring[1].lc_m, c->t_end_s, rc->o->rtol);
    free(fname);
    return code;
}

/* Most samples a history or an a1 array may hold (about 1.5 GB of history): an interval of
 * 1e-15 s over 0.2 s would otherwise mean 2e14 samples, a run that never ends. */
#define LMS_MAX_SAMPLES AEMS_LMS_MAX_SAMPLES

static int check_options(const aems_lms_options *o, const aems_lms_case *c, aems_error *err)
{
    if (!(o->rtol > 0.0 && o->rtol < 1.0))
        return aems_error_set(err, AEMS_EINVAL, "LMS options: rtol = %g: need 0 < rtol < 1", o->rtol);
    if (!(o->atol_scale > 0.0) || !isfinite(o->atol_scale))
        return aems_error_set(err, AEMS_EINVAL, "LMS options: atol_scale = %g: need > 0", o->atol_scale);
    if (!isfinite(o->output_dt_s) || !isfinite(o->a1_dt_s) || o->a1_dt_s < 0.0)
        return aems_error_set(err, AEMS_EINVAL, "LMS options: output_dt_s = %g, a1_dt_s = %g: need finite, a1_dt_s >= 0",
                              o->output_dt_s, o->a1_dt_s);
    if (o->record_history && o->output_dt_s > 0.0 && c->t_end_s / o->output_dt_s > LMS_MAX_SAMPLES)
        return aems_error_set(err, AEMS_EINVAL, "LMS options: output_dt_s = %g s gives %.3g history "
                              "samples over t_end = %g s, more than %.0e: raise the interval",
                              o->output_dt_s, c->t_end_s / o->output_dt_s, c->t_end_s, LMS_MAX_SAMPLES);
    if (o->a1_dt_s > 0.0 && c->t_end_s / o->a1_dt_s > LMS_MAX_SAMPLES)
        return aems_error_set(err, AEMS_EINVAL, "LMS options: a1_dt_s = %g s gives %.3g a1 samples "
                              "over t_end = %g s, more than %.0e: raise the interval",
                              o->a1_dt_s, c->t_end_s / o->a1_dt_s, c->t_end_s, LMS_MAX_SAMPLES);
    if (o->max_steps <= 0)
        return aems_error_set(err, AEMS_EINVAL, "LMS options: max_steps = %ld: need > 0", o->max_steps);
    if (o->method != AEMS_LMS_ADAMS && o->method != AEMS_LMS_BDF && o->method != AEMS_LMS_TAYLOR)
        return aems_error_set(err, AEMS_EINVAL, "LMS options: method = %d: need 0 (Adams), 1 (BDF) or 2 (Taylor)", o->method);
    return AEMS_OK;
}

/* Set up CVODE for this run as the loop's integrator. */
static int cvode_begin(aems_lms_solver *s, const aems_lms_case *c, const aems_lms_options *o,
                       lms_integrator *in, aems_error *err)
{
    int code = ensure_method(s, o->method, err);
    if (code != AEMS_OK)
        return code;
    void *mem = s->mem[o->method];
    s->cv_mem = mem;
    s->cv_method = o->method;
    s->cv_msg[0] = '\0';
    if (o->method == AEMS_LMS_ADAMS) {
        SUNNonlinearSolver want = o->rtol <= LMS_EXACT_NLS_RTOL ? s->nls_exact : s->nls;
        if (want != s->nls_on) {
            int fl = CVodeSetNonlinearSolver(mem, want);
            if (fl != CV_SUCCESS)
                return aems_error_set(err, AEMS_ESOLVER, "LMS solver: CVodeSetNonlinearSolver failed (flag %d)", fl);
            s->nls_on = want;
        }
    }
    const lms_model *m = &s->model;
    double *av = N_VGetArrayPointer(s->atol);
    double ax = o->rtol * o->atol_scale * m->lmax, avel = o->rtol * o->atol_scale * c->v0_m_per_s;
    av[0] = av[1] = ax;
    av[2] = av[3] = avel;
    s->rtol = o->rtol;
    s->t_end = c->t_end_s;
    s->cv_max_steps = o->max_steps;
    /* with uniform samples to emit, step by step (the series on each step); else CVODE
     * runs to the next root or t_end on its own */
    s->cv_task = (o->a1_dt_s > 0.0 || (o->record_history && o->output_dt_s > 0.0)) ? CV_ONE_STEP
                                                                                 : CV_NORMAL;
    int f = CVodeWFtolerances(mem, ewt_fn);
    if (f == CV_SUCCESS)
        f = CVodeSetMaxNumSteps(mem, o->max_steps);
    if (f != CV_SUCCESS)
        return aems_error_set(err, AEMS_ESOLVER, "LMS: CVODE setup failed (%d)", f);
    *in = (lms_integrator){.ctx = s, .restart = cv_restart, .advance = cv_advance,
                           .interp = cv_interp, .add_stats = cv_add_stats,
                           .flag_name = cv_flag_name, .what = &s->what};
    return AEMS_OK;
}

/* The run loop from the state in s->run to t_end, or to the pause (AEMS_OK with
 * s->run.paused set): the integrator moves between returns; at a root the transitions and
 * impacts are applied (lms_modes.c) and the integration restarts. */
static int run_loop(aems_lms_solver *s, aems_error *err)
{
    run_state *st = &s->run;
    run_ctx *rc = &st->rc;
    lms_integrator *in = &st->in;
    const aems_lms_case *c = rc->c;
    const aems_lms_options *o = rc->o;
    aems_lms_result *out = rc->res;
    lms_model *m = &s->model;
    double *y = st->y, t = st->t;
    int f, rootsfound[LMS_NG], stopped = 0;
    for (;;) {
        double tret = t;
        int adv = in->advance(in->ctx, &tret, y, rootsfound);
        if (adv < 0) {
            in->add_stats(in->ctx, &out->stats);
            return fail(rc, tret, *in->what, adv, err);
        }
        int n_trans = 0;
        if (adv == LMS_ADV_ROOT) {
            for (int i = 0; i < LMS_NG; i++)
                if (rootsfound[i] && m->roots[i].kind != LMS_R_NONE && m->roots[i].kind < LMS_R_MET_DMAX)
                    n_trans++;
        }
        if (emit_uniform(rc, tret, y, n_trans == 0) != 0)
            return fail(rc, tret, "interpolation of the samples failed", 0, err);
        rc->t_last = tret;
        lms_metrics_point(&out->metrics, m, tret, y);
        if (adv == LMS_ADV_ROOT) {
            for (int i = 0; i < LMS_NG; i++)
                if (rootsfound[i] && m->roots[i].kind == LMS_R_MET_V1 &&
                    isnan(out->metrics.t_v1_zero_s))
                    out->metrics.t_v1_zero_s = tret;
        }
        if (n_trans) {
            t = tret;
            in->add_stats(in->ctx, &out->stats);
            for (int j = 0; j < 2; j++)
                rc->work[j] = work_at(rc, j, y);
            double v1_before = y[2];
            lms_root found[LMS_NG];
            int nf = 0, arrivals = 0;
            for (int i = 0; i < LMS_NG; i++)
                if (rootsfound[i] && m->roots[i].kind != LMS_R_NONE && m->roots[i].kind < LMS_R_MET_DMAX)
                    found[nf++] = m->roots[i];
            int mode0[2] = {m->sp[0].mode, m->sp[1].mode};
            for (int i = 0; i < nf; i++) {
                if (m->sp[found[i].spring].mode != mode0[found[i].spring])
                    continue; /* that spring already changed in this batch */
                if (lms_fire_root(m, y, t, &found[i], on_event, rc) == 1)
                    arrivals |= 1 << found[i].spring;
            }
            if (arrivals)
                lms_impact(m, y, t, arrivals, on_event, rc);
            if (lms_settle(m, y, t, on_event, rc) != AEMS_OK)
                return fail(rc, t, "transitions do not settle", 0, err);
            if (out->stats.events > LMS_MAX_EVENTS)
                return fail(rc, t, "more than " LMS_STR(LMS_MAX_EVENTS) " events (chattering)", 0, err);
            if (rc->oom)
                return aems_error_set(err, AEMS_ENOMEM, "LMS: out of memory for events/history");
            if (rc->sink_failed)
                return aems_error_set(err, AEMS_EIO, "LMS: the history sink failed at t = %.9g s",
                                      t);
            if (v1_before > 0.0 && y[2] <= 0.0 && isnan(out->metrics.t_v1_zero_s))
                out->metrics.t_v1_zero_s = t;
            lms_metrics_point(&out->metrics, m, t, y);
            if ((f = restart(rc, t, y, 0)) != 0)
                return fail(rc, t, *in->what, f, err);
            if (o->record_history) /* after restart: the work origin is the new segment's */
                add_sample(rc, t, y, 1);
            if (st->stop) {
                for (int j = 0; j < 2; j++)
                    st->crushing[j] |= m->sp[j].mode == AEMS_MODE_Z2 || m->sp[j].mode == AEMS_MODE_Z3;
                if (st->crushing[0] && st->crushing[1]) {
                    if (st->stop == AEMS_LMS_PAUSE_WHEN_CRUSHING) {
                        st->t = t; /* the loop goes on from here when resumed */
                        st->paused = 1;
                        return AEMS_OK;
                    }
                    stopped = 1;
                    break;
                }
            }
            continue;
        }
        if (adv == LMS_ADV_END || tret >= c->t_end_s)
            break;
    }
    in->add_stats(in->ctx, &out->stats);
    for (int j = 0; j < 2; j++)
        rc->work[j] = work_at(rc, j, y);
    if (o->record_history && !stopped && rc->last_sample_t < c->t_end_s)
        add_sample(rc, c->t_end_s, y, 0);
    if (rc->oom)
        return aems_error_set(err, AEMS_ENOMEM, "LMS: out of memory for events/history");
    if (rc->sink_failed)
        return aems_error_set(err, AEMS_EIO, "LMS: the history sink failed before t_end = %.9g s",
                              c->t_end_s);
    lms_metrics_end(&out->metrics, m, c, y, rc->work);
    return AEMS_OK;
}

/* Tune and simulate one case over [0, t_end] (spec "State and motion", "Events", "Metrics"):
 * set up the integrator (CVODE or the Taylor series), the first samples and the state at
 * t = 0, then the run loop. */
int aems_lms_solver_run(aems_lms_solver *s, const aems_lms_case *c, const aems_lms_options *o,
                        aems_lms_result *out, aems_error *err)
{
    int code;
    run_state *st = &s->run;
    st->paused = 0; /* a paused run is discarded */
    out->n_history = out->n_events = out->n_a1 = 0;
    out->stats = (aems_lms_stats){0};
    out->a1_dt_s = o->a1_dt_s;
    if ((code = aems_lms_tune(c, &out->tuning, err)) != AEMS_OK)
        return code;
    if ((code = check_options(o, c, err)) != AEMS_OK)
        return code;
    lms_model *m = &s->model;
    lms_model_init(m, c, &out->tuning);
    lms_integrator *in = &st->in;
    if (o->method == AEMS_LMS_TAYLOR)
        lms_taylor_integrator(&s->taylor, m, o, c->t_end_s, in);
    else if ((code = cvode_begin(s, c, o, in, err)) != AEMS_OK)
        return code;
    lms_metrics_begin(&out->metrics, m);
    st->rc = (run_ctx){.s = s, .in = in, .c = c, .o = o, .res = out, .last_sample_t = -INFINITY};
    run_ctx *rc = &st->rc;
    st->stop = o->stop_when_crushing;
    st->crushing[0] = st->crushing[1] = 0;
    if (o->a1_dt_s > 0.0) {
        size_t n = (size_t)floor(c->t_end_s / o->a1_dt_s * (1.0 + 1e-12)) + 1;
        if (grow((void **)&out->a1_m_per_s2, &out->cap_a1, n, sizeof(double)))
            return aems_error_set(err, AEMS_ENOMEM, "LMS: out of memory for %zu a1 samples", n);
        out->cap_a1 = n; /* the exact count wanted: emit_uniform stops there */
    }
    double *y = st->y, t = 0.0;
    y[0] = y[1] = 0.0;
    y[2] = y[3] = c->v0_m_per_s;
    int f;
    if (lms_settle(m, y, t, on_event, rc) != AEMS_OK)
        return fail(rc, t, "transitions do not settle", 0, err);
    lms_metrics_point(&out->metrics, m, t, y);
    if ((f = restart(rc, t, y, 1)) != 0)
        return fail(rc, t, *in->what, f, err);
    if (o->record_history && o->output_dt_s <= 0.0)
        add_sample(rc, t, y, 0);
    if (o->a1_dt_s > 0.0) { /* the t = 0 sample */
        double a1, a2;
        lms_model_accel(m, y, &a1, &a2);
        out->a1_m_per_s2[0] = a1;
        out->n_a1 = rc->next_a1 = 1;
    }
    if (o->record_history && o->output_dt_s > 0.0) {
        add_sample(rc, t, y, 0);
        rc->next_out = 1;
    }
    st->t = t;
    return run_loop(s, err);
}

int aems_lms_solver_paused(const aems_lms_solver *s)
{
    return s->run.paused;
}

int aems_lms_solver_resume(aems_lms_solver *s, aems_lms_result *out, aems_error *err)
{
    run_state *st = &s->run;
    if (!st->paused || st->rc.res != out)
        return aems_error_set(err, AEMS_EINVAL, "LMS: no paused run of this result to resume");
    st->paused = 0;
    st->stop = 0;
    return run_loop(s, err);
}

int aems_lms_simulate(const aems_lms_case *c, const aems_lms_options *o, aems_lms_result *out,
                      aems_error *err)
{
    aems_lms_solver *s;
    int code = aems_lms_solver_new(&s, err);
    if (code != AEMS_OK)
        return code;
    code = aems_lms_solver_run(s, c, o, out, err);
    aems_lms_solver_free(s);
    return code;
}
