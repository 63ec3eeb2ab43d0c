/* olc.c — the occupant load criterion of a vehicle pulse (Euro NCAP TB 027): a virtual
 * occupant in free flight for 65 mm of travel relative to the vehicle, then a uniform
 * deceleration that brings it to the vehicle's speed after 235 mm more. */
#include "aems/filter.h"
#include "aems/lms.h"
#include "aems/pulse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* One trapezoid step of the vehicle's speed v and of the free occupant's relative travel
 * S = ∫ (v0 − v) dt, for a pulse in g: from (v, s) at sample k - 1 to sample k, with the
 * decelerations a_prev, a_k at both ends (S exact for that piecewise-linear speed). */
static void integrate_step(double a_prev, double a_k, double dt, double v0, double v_prev,
                           double s_prev, double *v, double *s)
{
    *v = v_prev - 0.5 * (a_prev + a_k) * AEMS_G_M_PER_S2 * dt;
    *s = s_prev + (v0 - 0.5 * (v_prev + *v)) * dt;
}

/* Speed and travel at time t inside a sample interval from (vk, sk) to speed vk1, u of the
 * way (0 <= u <= 1). */
static void at(double vk, double vk1, double sk, double v0, double u, double dt, double *vt,
               double *st)
{
    double dv = vk1 - vk;
    *vt = vk + u * dv;
    *st = sk + (v0 - vk) * u * dt - 0.5 * dv * u * u * dt;
}

/* The relative travel in the restraint phase if the occupant meets the vehicle at t2:
 * D(t2) = S(t2) − S(t1) − (v0 − v(t2)) (t2 − t1) / 2 (its deceleration is uniform). */
static double restraint_travel(double s2, double s1, double v0, double v2, double t2, double t1)
{
    return s2 - s1 - 0.5 * (v0 - v2) * (t2 - t1);
}

/* One sample interval k of the integrated pulse, from (vk, sk) to vk1, and for the restraint
 * phase the occupant's t1 and S(t1). */
typedef struct olc_interval {
    double vk, vk1, sk, v0, dt, t1, s1;
    size_t k;
} olc_interval;

/* f(u) of the bisection: the free travel (restraint == 0) or the restraint travel at u. */
static double interval_fn(const olc_interval *x, double u, int restraint)
{
    double vt, st;
    at(x->vk, x->vk1, x->sk, x->v0, u, x->dt, &vt, &st);
    if (!restraint)
        return st;
    return restraint_travel(st, x->s1, x->v0, vt, ((double)x->k + u) * x->dt, x->t1);
}

/* D(t_j) < 235 mm for the occupant meeting the vehicle at sample j (speed v, travel s).
 * While the vehicle is no faster than v0 the term subtracted from S(t_j) − S(t1) is >= 0
 * (t_j >= t1), so D(t_j) <= S(t_j) − S(t1) as computed too: below 235 mm that decides
 * without the rest. */
static int below_restraint(double s, double s1, double v0, double v, size_t j, double dt,
                           double t1)
{
    if (s - s1 < AEMS_OLC_RESTRAINT_TRAVEL_M && v <= v0)
        return 1;
    return restraint_travel(s, s1, v0, v, (double)j * dt, t1) < AEMS_OLC_RESTRAINT_TRAVEL_M;
}

/* Bisection on u in [0, 1] of sample interval k for f(u) = target, f increasing there. */
static double solve_interval(const olc_interval *x, int restraint, double target)
{
    double lo = 0, hi = 1;
    for (int i = 0; i < 200 && hi - lo > 1e-15; i++) {
        double mid = 0.5 * (lo + hi);
        if (interval_fn(x, mid, restraint) < target)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* AEMS_EINVAL naming the first non-finite sample of x[0..n), else AEMS_OK. */
static int nonfinite_error(const double *x, size_t n, aems_error *err)
{
    if (aems_all_finite(x, n))
        return AEMS_OK;
    size_t k = 0;
    while (isfinite(x[k]))
        k++;
    return aems_error_set(err, AEMS_EINVAL, "OLC: sample %zu of the pulse is not finite", k);
}

/* The pulse is integrated only as far as the searches go (t2 lies well inside a crash
 * record), sample after sample as the whole-record integration did, so the same bits. */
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
    double *buf = NULL;
    const double *a = decel_g;
    if (cfc_hz > 0) {
        if (!(buf = malloc(n * sizeof *buf)))
            return aems_error_set(err, AEMS_ENOMEM, "OLC: out of memory for %zu samples", n);
        int rc = aems_cfc_filter(cfc_hz, dt_s, decel_g, buf, n, err);
        if (rc != AEMS_OK) {
            free(buf);
            int e = nonfinite_error(decel_g, n, err); /* the error reported first before */
            return e != AEMS_OK ? e : rc;
        }
        a = buf;
    }
    /* NaN and infinities never turn finite in the filter's products and sums, and each
     * output of the backward pass depends on all the samples: a finite a[0] after the
     * filter means a finite pulse, with nothing to look for */
    if (!(cfc_hz > 0 && isfinite(a[0]))) {
        int rc = nonfinite_error(decel_g, n, err);
        if (rc != AEMS_OK) {
            free(buf);
            return rc;
        }
    }
    /* t1: the first time the free occupant has moved 65 mm forward in the vehicle: interval
     * k from (vk, sk) at sample k to (vn, sn) at k + 1 */
    size_t k = 0;
    double vk = v0, sk = 0, vn, sn;
    for (;;) {
        if (k + 1 >= n) {
            free(buf);
            return AEMS_OK;
        }
        integrate_step(a[k], a[k + 1], dt_s, v0, vk, sk, &vn, &sn);
        if (!(sn < AEMS_OLC_FREE_TRAVEL_M))
            break;
        k++;
        vk = vn;
        sk = sn;
    }
    olc_interval c = {vk, vn, sk, v0, dt_s, 0, 0, k};
    double u = solve_interval(&c, 0, AEMS_OLC_FREE_TRAVEL_M);
    double v1, s1;
    at(vk, vn, sk, v0, u, dt_s, &v1, &s1);
    double t1 = ((double)k + u) * dt_s;
    /* t2: the first time after t1 the restraint phase has taken 235 mm */
    for (;;) {
        if (!below_restraint(sn, s1, v0, vn, k + 1, dt_s, t1))
            break;
        /* two samples a turn: (vk, sk) -> (vn, sn) -> (vm, sm) */
        if (k + 2 >= n) {
            free(buf);
            return AEMS_OK;
        }
        double vm, sm;
        integrate_step(a[k + 1], a[k + 2], dt_s, v0, vn, sn, &vm, &sm);
        if (!below_restraint(sm, s1, v0, vm, k + 2, dt_s, t1)) {
            k++, vk = vn, sk = sn, vn = vm, sn = sm;
            break;
        }
        k += 2;
        vk = vm;
        sk = sm;
        if (k + 1 >= n) {
            free(buf);
            return AEMS_OK;
        }
        integrate_step(a[k], a[k + 1], dt_s, v0, vk, sk, &vn, &sn);
    }
    c = (olc_interval){vk, vn, sk, v0, dt_s, t1, s1, k};
    u = solve_interval(&c, 1, AEMS_OLC_RESTRAINT_TRAVEL_M);
    double v2, s2;
    at(vk, vn, sk, v0, u, dt_s, &v2, &s2);
    out->found = 1;
    out->t1_s = t1;
    out->t2_s = ((double)k + u) * dt_s;
    out->v_t2_m_per_s = v2;
    out->olc_g = (v0 - v2) / (out->t2_s - out->t1_s) / AEMS_G_M_PER_S2;
    free(buf);
    return AEMS_OK;
}
