/* olc.c — the occupant load criterion of a vehicle pulse (Euro NCAP TB 027): a virtual
 * occupant in free flight for 65 mm of travel relative to the vehicle, then a uniform
 * deceleration that brings it to the vehicle's speed after 235 mm more. */
#include "aems/filter.h"
#include "aems/lms.h"
#include "aems/pulse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The vehicle's speed v and the free occupant's relative travel S = ∫ (v0 − v) dt at the
 * samples, for a pulse in g: v from the trapezoid rule, S exactly for that piecewise-linear
 * speed. */
static void integrate(const double *decel_g, size_t n, double dt, double v0, double *v,
                      double *s)
{
    v[0] = v0;
    s[0] = 0;
    for (size_t k = 1; k < n; k++) {
        v[k] = v[k - 1] - 0.5 * (decel_g[k - 1] + decel_g[k]) * AEMS_G_M_PER_S2 * dt;
        s[k] = s[k - 1] + (v0 - 0.5 * (v[k - 1] + v[k])) * dt;
    }
}

/* Speed and travel at time t inside sample interval k (0 <= u <= 1 of the way). */
static void at(const double *v, const double *s, double v0, size_t k, double u, double dt,
               double *vt, double *st)
{
    double dv = v[k + 1] - v[k];
    *vt = v[k] + u * dv;
    *st = s[k] + (v0 - v[k]) * u * dt - 0.5 * dv * u * u * dt;
}

/* The relative travel in the restraint phase if the occupant meets the vehicle at t2:
 * D(t2) = S(t2) − S(t1) − (v0 − v(t2)) (t2 − t1) / 2 (its deceleration is uniform). */
static double restraint_travel(double s2, double s1, double v0, double v2, double t2, double t1)
{
    return s2 - s1 - 0.5 * (v0 - v2) * (t2 - t1);
}

/* Bisection on u in [0, 1] of sample interval k for f(u) = target, f increasing there. */
typedef double (*interval_fn)(double u, const void *ctx);
static double solve_interval(interval_fn f, const void *ctx, double target)
{
    double lo = 0, hi = 1;
    for (int i = 0; i < 200 && hi - lo > 1e-15; i++) {
        double mid = 0.5 * (lo + hi);
        if (f(mid, ctx) < target)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

typedef struct olc_ctx {
    const double *v, *s;
    double v0, dt, t1, s1;
    size_t k;
} olc_ctx;

static double travel_fn(double u, const void *c)
{
    const olc_ctx *x = c;
    double vt, st;
    at(x->v, x->s, x->v0, x->k, u, x->dt, &vt, &st);
    return st;
}

static double restraint_fn(double u, const void *c)
{
    const olc_ctx *x = c;
    double vt, st;
    at(x->v, x->s, x->v0, x->k, u, x->dt, &vt, &st);
    return restraint_travel(st, x->s1, x->v0, vt, ((double)x->k + u) * x->dt, x->t1);
}

int aems_olc_compute(const double *decel_g, size_t n, double dt_s, double v0, double cfc_hz,
                     aems_olc_result *out, aems_error *err)
{
    memset(out, 0, sizeof *out);
    out->olc_g = out->t1_s = out->t2_s = out->v_t2_m_per_s = NAN;
    out->cfc_hz = cfc_hz > 0 ? cfc_hz : 0;
    if (n < 2 || !(dt_s > 0) || !isfinite(dt_s) || !(v0 > 0) || !isfinite(v0) ||
        !(cfc_hz >= 0))
        return aems_error_set(err, AEMS_EINVAL, "OLC: need 2 or more samples, dt > 0, "
                              "v0 > 0 and CFC >= 0 (n %zu, dt %g s, v0 %g m/s, CFC %g)", n,
                              dt_s, v0, cfc_hz);
    for (size_t k = 0; k < n; k++)
        if (!isfinite(decel_g[k]))
            return aems_error_set(err, AEMS_EINVAL, "OLC: sample %zu of the pulse is not "
                                  "finite", k);
    double *buf = malloc(3 * n * sizeof *buf);
    if (!buf)
        return aems_error_set(err, AEMS_ENOMEM, "OLC: out of memory for %zu samples", n);
    double *a = buf, *v = buf + n, *s = buf + 2 * n;
    memcpy(a, decel_g, n * sizeof *a);
    if (cfc_hz > 0) {
        int rc = aems_cfc_filter(cfc_hz, dt_s, a, a, n, err);
        if (rc != AEMS_OK) {
            free(buf);
            return rc;
        }
    }
    integrate(a, n, dt_s, v0, v, s);
    olc_ctx c = {v, s, v0, dt_s, 0, 0, 0};
    /* t1: the first time the free occupant has moved 65 mm forward in the vehicle */
    size_t k = 0;
    while (k + 1 < n && s[k + 1] < AEMS_OLC_FREE_TRAVEL_M)
        k++;
    if (k + 1 >= n) {
        free(buf);
        return AEMS_OK;
    }
    c.k = k;
    double u = solve_interval(travel_fn, &c, AEMS_OLC_FREE_TRAVEL_M);
    double v1;
    at(v, s, v0, k, u, dt_s, &v1, &c.s1);
    c.t1 = ((double)k + u) * dt_s;
    /* t2: the first time after t1 the restraint phase has taken 235 mm */
    size_t j = k;
    while (j + 1 < n && restraint_travel(s[j + 1], c.s1, v0, v[j + 1], (double)(j + 1) * dt_s,
                                         c.t1) < AEMS_OLC_RESTRAINT_TRAVEL_M)
        j++;
    if (j + 1 >= n) {
        free(buf);
        return AEMS_OK;
    }
    c.k = j;
    u = solve_interval(restraint_fn, &c, AEMS_OLC_RESTRAINT_TRAVEL_M);
    double v2, s2;
    at(v, s, v0, j, u, dt_s, &v2, &s2);
    out->found = 1;
    out->t1_s = c.t1;
    out->t2_s = ((double)j + u) * dt_s;
    out->v_t2_m_per_s = v2;
    out->olc_g = (v0 - v2) / (out->t2_s - out->t1_s) / AEMS_G_M_PER_S2;
    free(buf);
    return AEMS_OK;
}
