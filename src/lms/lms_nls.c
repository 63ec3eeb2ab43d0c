/* lms_nls.c — LMS stage: the corrector solver CVODE's Adams method uses (a SUNDIALS
 * SUNNonlinearSolver of the fixed-point type).
 *
 * Why: between two events the right-hand side is the affine y' = A y + c of the current
 * modes (lms_model_build), so the Adams-Moulton corrector equation CVODE hands its nonlinear
 * solver, the fixed point x = G(x) = rl1 (h f(ypred + x) - zn1) of CVODE's cvNlsFPFunction,
 * is linear: (I - gamma A) x = gamma (A ypred + c) - rl1 zn1 with gamma = h rl1. This solver
 * solves it directly (A has rows e3, e4 on top, so it reduces to a 2x2 system), then makes
 * one ordinary fixed-point iteration from that solution through CVODE's own system function
 * and convergence test (cvNlsConvTest), which checks the solution and gives CVODE the norm
 * of the correction for its error test. The SUNDIALS fixed-point solver needs about two
 * iterations (two RHS evaluations) per step and is compiled without optimisation in Debian;
 * this one needs one, and the corrector is solved to rounding instead of to the
 * convergence test's tolerance. If the check fails (it should not) it continues with
 * ordinary fixed-point iterations, exactly like SUNNonlinSol_FixedPoint with m = 0.
 * CVODE's step, order and error control are unchanged. */
#include <math.h>
#include <stdlib.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_nonlinearsolver.h>

#include "lms_internal.h"

typedef struct lms_nls_content {
    const lms_model *model;
    SUNNonlinSolSysFn sys;
    SUNNonlinSolConvTestFn ctest;
    void *ctest_data;
    N_Vector yprev, gy, delta;
    int curiter, maxiters;
    long niters, nconvfails;
} lms_nls_content;

#define NLS_C(S) ((lms_nls_content *)(S)->content)

static SUNNonlinearSolver_Type nls_gettype(SUNNonlinearSolver s)
{
    (void)s;
    return SUNNONLINEARSOLVER_FIXEDPOINT;
}

static int nls_initialize(SUNNonlinearSolver s)
{
    lms_nls_content *c = NLS_C(s);
    if (!c->sys || !c->ctest)
        return SUN_NLS_MEM_NULL;
    c->niters = c->nconvfails = 0;
    return SUN_NLS_SUCCESS;
}

/* The exact solution of the linear corrector equation into x; -1 if it cannot be formed
 * (no CVODE data, or the 2x2 system is singular). */
static int exact_corrector(const lms_model *m, void *cvode_mem, double *x)
{
    sunrealtype tcur, gamma, rl1;
    N_Vector ypred, yn, fn, zn1;
    void *ud;
    if (CVodeGetNonlinearSystemData(cvode_mem, &tcur, &ypred, &yn, &fn, &gamma, &rl1, &zn1,
                                    &ud) != CV_SUCCESS)
        return -1;
    const double *zp = NV_DATA_S(ypred), *z1 = NV_DATA_S(zn1);
    const double *a2 = m->A[2], *a3 = m->A[3];
    const double g = gamma;
    /* b = gamma (A ypred + c) - rl1 zn1 */
    double b[4];
    b[0] = g * zp[2] - rl1 * z1[0];
    b[1] = g * zp[3] - rl1 * z1[1];
    b[2] = g * (a2[0] * zp[0] + a2[1] * zp[1] + a2[2] * zp[2] + a2[3] * zp[3] + m->c[2]) -
           rl1 * z1[2];
    b[3] = g * (a3[0] * zp[0] + a3[1] * zp[1] + a3[2] * zp[2] + a3[3] * zp[3] + m->c[3]) -
           rl1 * z1[3];
    /* x0 = b0 + g x2, x1 = b1 + g x3; rows 2, 3 then give M (x2, x3) = r */
    double g2 = g * g;
    double m00 = 1.0 - g * a2[2] - g2 * a2[0], m01 = -g * a2[3] - g2 * a2[1];
    double m10 = -g * a3[2] - g2 * a3[0], m11 = 1.0 - g * a3[3] - g2 * a3[1];
    double r0 = b[2] + g * (a2[0] * b[0] + a2[1] * b[1]);
    double r1 = b[3] + g * (a3[0] * b[0] + a3[1] * b[1]);
    double det = m00 * m11 - m01 * m10;
    if (!(fabs(det) > 1e-12 * (fabs(m00 * m11) + fabs(m01 * m10))))
        return -1;
    x[2] = (r0 * m11 - m01 * r1) / det;
    x[3] = (m00 * r1 - m10 * r0) / det;
    x[0] = b[0] + g * x[2];
    x[1] = b[1] + g * x[3];
    return isfinite(x[0] + x[1] + x[2] + x[3]) ? 0 : -1;
}

/* Solve the corrector equation for the correction ycor (input: the initial guess). */
static int nls_solve(SUNNonlinearSolver s, N_Vector y0, N_Vector ycor, N_Vector w,
                     sunrealtype tol, sunbooleantype call_setup, void *mem)
{
    (void)y0;
    (void)call_setup;
    lms_nls_content *c = NLS_C(s);
    c->niters = c->nconvfails = 0;
    c->curiter = 0;
    double *yc = NV_DATA_S(ycor), *yp = NV_DATA_S(c->yprev), *gy = NV_DATA_S(c->gy);
    double *dl = NV_DATA_S(c->delta);
    double x[4];
    int retval, r0 = -1;
    if (exact_corrector(c->model, mem, x) == 0) {
        /* iteration 0: from the initial guess to the exact solution (the convergence test
         * then takes the norm of the correction, cvNlsConvTest with m = 0) */
        for (int i = 0; i < 4; i++) {
            dl[i] = x[i] - yc[i];
            yc[i] = x[i];
        }
        c->niters++;
        r0 = c->ctest(s, ycor, c->delta, tol, w, c->ctest_data);
        if (r0 != 0 && r0 != SUN_NLS_CONTINUE) {
            c->nconvfails++;
            return r0;
        }
        /* iteration 1, through CVODE's system function, always: it checks the solution (its
         * change is rounding) and, when iteration 0 did not pass the test, sets the norm of
         * the whole correction (m > 0) */
        c->curiter = 1;
    }
    for (;;) {
        for (int i = 0; i < 4; i++)
            yp[i] = yc[i];
        retval = c->sys(ycor, c->gy, mem);
        if (retval != 0)
            break;
        double ss = 0.0;
        for (int i = 0; i < 4; i++) {
            yc[i] = gy[i];
            dl[i] = yc[i] - yp[i];
            ss += (dl[i] * NV_DATA_S(w)[i]) * (dl[i] * NV_DATA_S(w)[i]);
        }
        c->niters++;
        if (r0 == 0) {
            /* iteration 0 passed (CVODE has the norm of the correction): only the check, at
             * least as strict as cvNlsConvTest */
            r0 = -1;
            if (sqrt(ss / 4.0) <= tol)
                return SUN_NLS_SUCCESS;
        }
        retval = c->ctest(s, ycor, c->delta, tol, w, c->ctest_data);
        if (retval == 0)
            return SUN_NLS_SUCCESS;
        if (retval != SUN_NLS_CONTINUE) {
            c->nconvfails++;
            return retval;
        }
        if (c->niters >= c->maxiters) {
            retval = SUN_NLS_CONV_RECVR;
            break;
        }
        c->curiter++;
    }
    c->nconvfails++;
    return retval < 0 ? retval : SUN_NLS_CONV_RECVR;
}

static int nls_free(SUNNonlinearSolver s)
{
    if (!s)
        return SUN_NLS_SUCCESS;
    lms_nls_content *c = NLS_C(s);
    if (c) {
        if (c->yprev)
            N_VDestroy(c->yprev);
        if (c->gy)
            N_VDestroy(c->gy);
        if (c->delta)
            N_VDestroy(c->delta);
        free(c);
    }
    s->content = NULL;
    SUNNonlinSolFreeEmpty(s);
    return SUN_NLS_SUCCESS;
}

static int nls_setsysfn(SUNNonlinearSolver s, SUNNonlinSolSysFn f)
{
    if (!f)
        return SUN_NLS_ILL_INPUT;
    NLS_C(s)->sys = f;
    return SUN_NLS_SUCCESS;
}

static int nls_setctestfn(SUNNonlinearSolver s, SUNNonlinSolConvTestFn f, void *data)
{
    if (!f)
        return SUN_NLS_ILL_INPUT;
    NLS_C(s)->ctest = f;
    NLS_C(s)->ctest_data = data;
    return SUN_NLS_SUCCESS;
}

static int nls_setmaxiters(SUNNonlinearSolver s, int n)
{
    if (n < 1)
        return SUN_NLS_ILL_INPUT;
    NLS_C(s)->maxiters = n;
    return SUN_NLS_SUCCESS;
}

static int nls_getnumiters(SUNNonlinearSolver s, long *n)
{
    *n = NLS_C(s)->niters;
    return SUN_NLS_SUCCESS;
}

static int nls_getcuriter(SUNNonlinearSolver s, int *it)
{
    *it = NLS_C(s)->curiter;
    return SUN_NLS_SUCCESS;
}

static int nls_getnumconvfails(SUNNonlinearSolver s, long *n)
{
    *n = NLS_C(s)->nconvfails;
    return SUN_NLS_SUCCESS;
}

/* A corrector solver for the model m (whose A, c it reads at every solve), with work vectors
 * cloned from tmpl; NULL when out of memory. */
SUNNonlinearSolver lms_nls_new(const lms_model *m, N_Vector tmpl, SUNContext ctx)
{
    SUNNonlinearSolver s = SUNNonlinSolNewEmpty(ctx);
    if (!s)
        return NULL;
    lms_nls_content *c = calloc(1, sizeof *c);
    if (!c) {
        SUNNonlinSolFreeEmpty(s);
        return NULL;
    }
    s->content = c;
    c->model = m;
    c->maxiters = 3;
    s->ops->gettype = nls_gettype;
    s->ops->initialize = nls_initialize;
    s->ops->solve = nls_solve;
    s->ops->free = nls_free;
    s->ops->setsysfn = nls_setsysfn;
    s->ops->setctestfn = nls_setctestfn;
    s->ops->setmaxiters = nls_setmaxiters;
    s->ops->getnumiters = nls_getnumiters;
    s->ops->getcuriter = nls_getcuriter;
    s->ops->getnumconvfails = nls_getnumconvfails;
    if (!(c->yprev = N_VClone(tmpl)) || !(c->gy = N_VClone(tmpl)) || !(c->delta = N_VClone(tmpl))) {
        nls_free(s);
        return NULL;
    }
    return s;
}
