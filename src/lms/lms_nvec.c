/* lms_nvec.c — LMS stage: fast vector operations for CVODE's 4-component state.
 *
 * Why: the Debian SUNDIALS 6.4.1 libraries are compiled without optimisation, and with a
 * state of only 4 numbers CVODE spends most of its time in the serial N_Vector kernels
 * (function-call and loop overhead). SUNDIALS lets an application supply its own vector
 * operations; here the ops table of a serial vector of length 4 is pointed at unrolled
 * kernels compiled with the project's flags, including the fused operations
 * (linear combination, scale-add-multi) that CVODE uses when they exist. Clones inherit the
 * table (N_VClone copies the ops), so every vector CVODE derives from it is fast too. The
 * data layout stays the serial one, so N_VGetArrayPointer and CVodeGetDky are unchanged. */
#include <float.h>
#include <math.h>

#include <nvector/nvector_serial.h>

#include "lms_internal.h"

#define D(v) NV_DATA_S(v)
/* written out four times (gcc -O2 does not unroll the loop, and at 4 elements the loop
 * control was half of each kernel); the same order of operations as the loop */
#define FOR4(stmt)                                                                           \
    do {                                                                                     \
        { const int i = 0; stmt; }                                                           \
        { const int i = 1; stmt; }                                                           \
        { const int i = 2; stmt; }                                                           \
        { const int i = 3; stmt; }                                                           \
    } while (0)

static void v_linearsum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z)
{
    const double *xd = D(x), *yd = D(y);
    double *zd = D(z);
    FOR4(zd[i] = a * xd[i] + b * yd[i]);
}

static void v_const(sunrealtype c, N_Vector z)
{
    double *zd = D(z);
    FOR4(zd[i] = c);
}

static void v_prod(N_Vector x, N_Vector y, N_Vector z)
{
    const double *xd = D(x), *yd = D(y);
    double *zd = D(z);
    FOR4(zd[i] = xd[i] * yd[i]);
}

static void v_div(N_Vector x, N_Vector y, N_Vector z)
{
    const double *xd = D(x), *yd = D(y);
    double *zd = D(z);
    FOR4(zd[i] = xd[i] / yd[i]);
}

static void v_scale(sunrealtype c, N_Vector x, N_Vector z)
{
    const double *xd = D(x);
    double *zd = D(z);
    FOR4(zd[i] = c * xd[i]);
}

static void v_abs(N_Vector x, N_Vector z)
{
    const double *xd = D(x);
    double *zd = D(z);
    FOR4(zd[i] = fabs(xd[i]));
}

static void v_inv(N_Vector x, N_Vector z)
{
    const double *xd = D(x);
    double *zd = D(z);
    FOR4(zd[i] = 1.0 / xd[i]);
}

static void v_addconst(N_Vector x, sunrealtype b, N_Vector z)
{
    const double *xd = D(x);
    double *zd = D(z);
    FOR4(zd[i] = xd[i] + b);
}

static sunrealtype v_dotprod(N_Vector x, N_Vector y)
{
    const double *xd = D(x), *yd = D(y);
    return xd[0] * yd[0] + xd[1] * yd[1] + xd[2] * yd[2] + xd[3] * yd[3];
}

static sunrealtype v_maxnorm(N_Vector x)
{
    const double *xd = D(x);
    return fmax(fmax(fabs(xd[0]), fabs(xd[1])), fmax(fabs(xd[2]), fabs(xd[3])));
}

static sunrealtype v_wsqrsum(N_Vector x, N_Vector w)
{
    const double *xd = D(x), *wd = D(w);
    double s = 0.0;
    FOR4(s += (xd[i] * wd[i]) * (xd[i] * wd[i]));
    return s;
}

static sunrealtype v_wsqrsummask(N_Vector x, N_Vector w, N_Vector id)
{
    const double *xd = D(x), *wd = D(w), *idd = D(id);
    double s = 0.0;
    FOR4(if (idd[i] > 0.0) s += (xd[i] * wd[i]) * (xd[i] * wd[i]));
    return s;
}

static sunrealtype v_wrmsnorm(N_Vector x, N_Vector w) { return sqrt(v_wsqrsum(x, w) / 4.0); }

static sunrealtype v_wrmsnormmask(N_Vector x, N_Vector w, N_Vector id)
{
    return sqrt(v_wsqrsummask(x, w, id) / 4.0);
}

static sunrealtype v_min(N_Vector x)
{
    const double *xd = D(x);
    return fmin(fmin(xd[0], xd[1]), fmin(xd[2], xd[3]));
}

static sunrealtype v_wl2norm(N_Vector x, N_Vector w) { return sqrt(v_wsqrsum(x, w)); }

static sunrealtype v_l1norm(N_Vector x)
{
    const double *xd = D(x);
    return fabs(xd[0]) + fabs(xd[1]) + fabs(xd[2]) + fabs(xd[3]);
}

static void v_compare(sunrealtype c, N_Vector x, N_Vector z)
{
    const double *xd = D(x);
    double *zd = D(z);
    FOR4(zd[i] = fabs(xd[i]) >= c ? 1.0 : 0.0);
}

static sunbooleantype v_invtest(N_Vector x, N_Vector z)
{
    const double *xd = D(x);
    double *zd = D(z);
    sunbooleantype ok = SUNTRUE;
    FOR4(if (xd[i] == 0.0) ok = SUNFALSE; else zd[i] = 1.0 / xd[i]);
    return ok;
}

static sunbooleantype v_constrmask(N_Vector c, N_Vector x, N_Vector m)
{
    const double *cd = D(c), *xd = D(x);
    double *md = D(m);
    sunbooleantype ok = SUNTRUE;
    FOR4({
        md[i] = 0.0;
        if (cd[i] == 0.0)
            continue;
        int bad = (fabs(cd[i]) > 1.5 && xd[i] * cd[i] <= 0.0) ||
                  (fabs(cd[i]) > 0.5 && xd[i] * cd[i] < 0.0);
        if (bad) {
            md[i] = 1.0;
            ok = SUNFALSE;
        }
    });
    return ok;
}

static sunrealtype v_minquotient(N_Vector num, N_Vector denom)
{
    const double *nd = D(num), *dd = D(denom);
    double q = 1e300; /* BIG_REAL of SUNDIALS */
    int any = 0;
    FOR4(if (dd[i] != 0.0) { double v = nd[i] / dd[i]; q = any ? fmin(q, v) : v; any = 1; });
    return any ? q : DBL_MAX;
}

static int v_linearcombination(int nv, sunrealtype *c, N_Vector *X, N_Vector z)
{
    double acc[4];
    const double *x0 = D(X[0]);
    FOR4(acc[i] = c[0] * x0[i]);
    for (int k = 1; k < nv; k++) {
        const double *xk = D(X[k]);
        const double ck = c[k];
        FOR4(acc[i] += ck * xk[i]);
    }
    double *zd = D(z);
    FOR4(zd[i] = acc[i]);
    return 0;
}

static int v_scaleaddmulti(int nv, sunrealtype *a, N_Vector x, N_Vector *Y, N_Vector *Z)
{
    const double *xd = D(x);
    for (int k = 0; k < nv; k++) {
        const double *yd = D(Y[k]);
        double *zd = D(Z[k]);
        const double ak = a[k];
        FOR4(zd[i] = ak * xd[i] + yd[i]);
    }
    return 0;
}

static int v_dotprodmulti(int nv, N_Vector x, N_Vector *Y, sunrealtype *d)
{
    for (int k = 0; k < nv; k++)
        d[k] = v_dotprod(x, Y[k]);
    return 0;
}

static int v_linearsumvectorarray(int nv, sunrealtype a, N_Vector *X, sunrealtype b, N_Vector *Y,
                                  N_Vector *Z)
{
    for (int k = 0; k < nv; k++)
        v_linearsum(a, X[k], b, Y[k], Z[k]);
    return 0;
}

static int v_scalevectorarray(int nv, sunrealtype *c, N_Vector *X, N_Vector *Z)
{
    for (int k = 0; k < nv; k++)
        v_scale(c[k], X[k], Z[k]);
    return 0;
}

static int v_constvectorarray(int nv, sunrealtype c, N_Vector *Z)
{
    for (int k = 0; k < nv; k++)
        v_const(c, Z[k]);
    return 0;
}

static int v_wrmsnormvectorarray(int nv, N_Vector *X, N_Vector *W, sunrealtype *nrm)
{
    for (int k = 0; k < nv; k++)
        nrm[k] = v_wrmsnorm(X[k], W[k]);
    return 0;
}

/* Point the ops of a serial vector of length 4 at the kernels above. Returns 0, or -1 (and
 * leaves the vector alone) if it is not a serial vector of length 4. */
int lms_nvec_speedup(N_Vector v)
{
    if (!v || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL || NV_LENGTH_S(v) != 4)
        return -1;
    N_Vector_Ops o = v->ops;
    o->nvlinearsum = v_linearsum;
    o->nvconst = v_const;
    o->nvprod = v_prod;
    o->nvdiv = v_div;
    o->nvscale = v_scale;
    o->nvabs = v_abs;
    o->nvinv = v_inv;
    o->nvaddconst = v_addconst;
    o->nvdotprod = v_dotprod;
    o->nvmaxnorm = v_maxnorm;
    o->nvwrmsnorm = v_wrmsnorm;
    o->nvwrmsnormmask = v_wrmsnormmask;
    o->nvmin = v_min;
    o->nvwl2norm = v_wl2norm;
    o->nvl1norm = v_l1norm;
    o->nvcompare = v_compare;
    o->nvinvtest = v_invtest;
    o->nvconstrmask = v_constrmask;
    o->nvminquotient = v_minquotient;
    o->nvlinearcombination = v_linearcombination;
    o->nvscaleaddmulti = v_scaleaddmulti;
    o->nvdotprodmulti = v_dotprodmulti;
    o->nvlinearsumvectorarray = v_linearsumvectorarray;
    o->nvscalevectorarray = v_scalevectorarray;
    o->nvconstvectorarray = v_constvectorarray;
    o->nvwrmsnormvectorarray = v_wrmsnormvectorarray;
    o->nvdotprodlocal = v_dotprod;
    o->nvmaxnormlocal = v_maxnorm;
    o->nvminlocal = v_min;
    o->nvl1normlocal = v_l1norm;
    o->nvinvtestlocal = v_invtest;
    o->nvconstrmasklocal = v_constrmask;
    o->nvminquotientlocal = v_minquotient;
    o->nvwsqrsumlocal = v_wsqrsum;
    o->nvwsqrsummasklocal = v_wsqrsummask;
    return 0;
}
