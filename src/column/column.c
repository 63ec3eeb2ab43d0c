/* column.c — the column law of one member: section properties, the forward critical load
 * (paper eq. 17 with eqs. 21–23) and its inverse (eqs. 18–20), as in docs/column-design.md. */
#include "aems/column.h"

#include <math.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define INVERSE_RTOL 1e-12
#define INVERSE_MAX_ITER 100

/* Member name for messages (never empty). */
static const char *mname(const aems_member_input *m)
{
    return (m->name[0] && memchr(m->name, '\0', sizeof m->name)) ? m->name : "(unnamed)";
}

/* A* and I of the spec's two section models. The two principal second moments are computed
 * and the axis picks the smaller (weak) or the larger (strong), so `weak` stays the
 * conservative choice whichever of b and h is larger; with h ≥ b these are the spec's
 * formulas (strong: I = t h²(h/6 + b/2) thin, [b h³ − (b−2t)(h−2t)³]/12 exact). */
void aems_section_properties(aems_section_model model, aems_axis axis, double b, double h,
                             double t, double *area_m2, double *inertia_m4)
{
    double a, i_h, i_b; /* i_h: bending that stretches h (about the axis parallel to b) */
    if (model == AEMS_SECTION_THIN) {
        a = 2.0 * t * (b + h);
        i_h = t * h * h * (h / 6.0 + b / 2.0);
        i_b = t * b * b * (b / 6.0 + h / 2.0);
    } else {
        double bi = b - 2.0 * t, hi = h - 2.0 * t;
        a = b * h - bi * hi;
        i_h = (b * h * h * h - bi * hi * hi * hi) / 12.0;
        i_b = (h * b * b * b - hi * bi * bi * bi) / 12.0;
    }
    if (area_m2)
        *area_m2 = a;
    if (inertia_m4)
        *inertia_m4 = axis == AEMS_AXIS_STRONG ? fmax(i_h, i_b) : fmin(i_h, i_b);
}

/* Eq. 22: the slenderness at which the parabola of eq. 16 meets Euler's eq. 21 (Pcr/A = Sy/2). */
double aems_slenderness_limit(const aems_material *mat, double c_end)
{
    return sqrt(2.0 * M_PI * M_PI * c_end * mat->e_Pa / mat->sy_Pa);
}

/* Eq. 17 for a given A* and ε (no checks). */
static double pcr_of(const aems_member_input *m, const aems_material *mat, double area,
                     double radius)
{
    double x = mat->sy_Pa * m->l_m / (2.0 * M_PI * radius);
    return area / m->eta * (mat->sy_Pa - x * x / (m->c_end * mat->e_Pa));
}

/* The forward law without argument checks (t may reach min(b,h)/2), with l/ε1 given. */
static void forward_at(const aems_member_input *m, aems_section_model model,
                       const aems_material *mat, double slenderness_limit, double t,
                       aems_column_props *p)
{
    double area, inertia;
    aems_section_properties(model, m->axis, m->b_m, m->h_m, t, &area, &inertia);
    p->t_m = t;
    p->area_m2 = area;
    p->inertia_m4 = inertia;
    p->radius_m = sqrt(inertia / area);
    p->slenderness = m->l_m / p->radius_m;
    p->slenderness_limit = slenderness_limit;
    p->intermediate = p->slenderness <= p->slenderness_limit;
    p->pcr_N = pcr_of(m, mat, area, p->radius_m);
}

/* forward_at with the member's own l/ε1. */
static void forward_raw(const aems_member_input *m, aems_section_model model,
                        const aems_material *mat, double t, aems_column_props *p)
{
    forward_at(m, model, mat, aems_slenderness_limit(mat, m->c_end), t, p);
}

static int pos_finite(double v)
{
    return isfinite(v) && v > 0.0;
}

/* The checks every single-member call shares: geometry, factors and material usable. */
static int check_member_law(const aems_member_input *m, aems_section_model model,
                            const aems_material *mat, aems_error *err)
{
    if (model != AEMS_SECTION_EXACT && model != AEMS_SECTION_THIN)
        return aems_error_set(err, AEMS_EINVAL, "member %s: section model %d is not thin|exact",
                              mname(m), (int)model);
    if (m->axis != AEMS_AXIS_WEAK && m->axis != AEMS_AXIS_STRONG)
        return aems_error_set(err, AEMS_EINVAL, "member %s: axis %d is not weak|strong",
                              mname(m), (int)m->axis);
    const struct { const char *name; double v; } f[] = {
        {"b_m", m->b_m}, {"h_m", m->h_m}, {"l_m", m->l_m}, {"c_end", m->c_end}, {"eta", m->eta},
    };
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        if (!pos_finite(f[i].v))
            return aems_error_set(err, AEMS_EINVAL, "member %s: %s = %g: must be a finite number > 0",
                                  mname(m), f[i].name, f[i].v);
    if (!pos_finite(mat->sy_Pa) || !pos_finite(mat->e_Pa))
        return aems_error_set(err, AEMS_EINVAL,
                              "material: sy_Pa = %g, e_Pa = %g: both must be finite and > 0",
                              mat->sy_Pa, mat->e_Pa);
    return AEMS_OK;
}

/* A member beyond l/ε = 2π√(C E/Sy), where eq. 17 gives no load at all (P̄cr ≤ 0): a
 * slender member (global buckling, eq. 23), reported like the verdict's slenderness message
 * with l/ε, l/ε1 and the longest l that passes, so that the engineer can act on the member
 * instead of on a region's negative mean load. AEMS_EDESIGN: the design verdict fails. */
static int slender_error(const aems_member_input *m, const aems_column_props *p,
                         aems_error *err)
{
    return aems_error_set(err, AEMS_EDESIGN,
                          "member %s: slenderness l/ε = %.4g exceeds the limit l/ε1 = %.6g "
                          "(eq. 23), and beyond l/ε = 2π√(CE/Sy) = %.6g eq. 17 gives no load "
                          "(P̄cr = %.6g N at t = %.4g mm): the column would buckle globally; "
                          "shorten l to at most %.4g m or enlarge b, h",
                          mname(m), p->slenderness, p->slenderness_limit,
                          sqrt(2.0) * p->slenderness_limit, p->pcr_N, p->t_m * 1e3,
                          p->slenderness_limit * p->radius_m);
}

int aems_column_forward(const aems_member_input *m, aems_section_model model,
                        const aems_material *mat, double t_m, aems_column_props *props,
                        aems_error *err)
{
    aems_column_law law;
    int rc = aems_column_law_init(&law, m, model, mat, err);
    return rc != AEMS_OK ? rc : aems_column_law_forward(&law, t_m, props, err);
}

int aems_column_law_forward(const aems_column_law *law, double t_m, aems_column_props *props,
                            aems_error *err)
{
    const aems_member_input *m = law->m;
    double t_lim = law->t_lim_m;
    if (!pos_finite(t_m))
        return aems_error_set(err, AEMS_EINVAL, "member %s: t = %g m: must be a finite number > 0",
                              mname(m), t_m);
    if (t_m >= t_lim)
        return aems_error_set(err, AEMS_EINVAL,
                              "member %s: t = %g mm is not below min(b, h)/2 = %g mm (the tube "
                              "would be solid): use a thinner wall",
                              mname(m), t_m * 1e3, t_lim * 1e3);
    forward_at(m, law->model, law->mat, law->slenderness_limit, t_m, props);
    if (!(props->pcr_N > 0.0))
        return slender_error(m, props, err);
    return AEMS_OK;
}

/* Largest eq.-17 load over t in (0, min(b,h)/2]: a coarse scan, then golden-section search
 * around the best sample (P̄cr(t) is smooth and unimodal in practice; the scan guards the
 * rest). */
double aems_column_max_load(const aems_member_input *m, aems_section_model model,
                            const aems_material *mat, double *t_at_max_m)
{
    const int n = 256;
    double t_lim = 0.5 * fmin(m->b_m, m->h_m), lim = aems_slenderness_limit(mat, m->c_end);
    aems_column_props p;
    double best_t = t_lim, best = -INFINITY;
    for (int i = 1; i <= n; i++) {
        double t = t_lim * i / n;
        forward_at(m, model, mat, lim, t, &p);
        if (p.pcr_N > best) {
            best = p.pcr_N;
            best_t = t;
        }
    }
    double lo = fmax(best_t - t_lim / n, t_lim * 1e-9), hi = fmin(best_t + t_lim / n, t_lim);
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    for (int k = 0; k < 80 && hi - lo > 1e-15 * t_lim; k++) {
        double t1 = hi - g * (hi - lo), t2 = lo + g * (hi - lo);
        aems_column_props p1, p2;
        forward_at(m, model, mat, lim, t1, &p1);
        forward_at(m, model, mat, lim, t2, &p2);
        if (p1.pcr_N < p2.pcr_N)
            lo = t1;
        else
            hi = t2;
    }
    forward_at(m, model, mat, lim, 0.5 * (lo + hi), &p);
    if (p.pcr_N > best) {
        best = p.pcr_N;
        best_t = 0.5 * (lo + hi);
    }
    if (t_at_max_m)
        *t_at_max_m = best_t;
    return best;
}

/* The error of every "this section cannot carry the load" case, with the largest load. */
static int cannot_carry(const aems_member_input *m, aems_section_model model,
                        const aems_material *mat, double pcr_N, const char *why,
                        aems_error *err)
{
    double t_max;
    double p_max = aems_column_max_load(m, model, mat, &t_max);
    if (p_max <= 0.0) {
        /* a slender member (the verdict fails, AEMS_EDESIGN), not an unusable section */
        aems_column_props p;
        forward_raw(m, model, mat, t_max, &p);
        return aems_error_set(err, AEMS_EDESIGN,
                              "member %s: cannot carry P̄cr = %.6g N (%s): slenderness l/ε = "
                              "%.4g exceeds the limit l/ε1 = %.6g (eq. 23) and at l = %g m this "
                              "section carries no load at any thickness (eq. 17 ≤ 0): the "
                              "column would buckle globally; shorten l to at most %.4g m or "
                              "enlarge b, h",
                              mname(m), pcr_N, why, p.slenderness, p.slenderness_limit, m->l_m,
                              p.slenderness_limit * p.radius_m);
    }
    /* the section is too small for its load: unusable input (AEMS_EINVAL, exit 2) */
    return aems_error_set(err, AEMS_EINVAL,
                          "member %s: cannot carry P̄cr = %.6g N (%s): the largest load this "
                          "section (b %g m, h %g m, l %g m, %s, %s axis) carries is %.6g N "
                          "(at t = %.4g mm); enlarge b or h, or lower its share",
                          mname(m), pcr_N, why, m->b_m, m->h_m, m->l_m,
                          aems_section_model_name(model), aems_axis_name(m->axis), p_max,
                          t_max * 1e3);
}

/* 1 − a Sy/E of eq. 18 at radius of gyration ε. */
static double eq18_d(const aems_member_input *m, const aems_material *mat, double radius)
{
    double lr = m->l_m / radius;
    double a = lr * lr / m->c_end / (4.0 * M_PI * M_PI); /* a = ζ/(4π²), ζ = (l/ε)²/C */
    return 1.0 - a * mat->sy_Pa / mat->e_Pa;
}

/* Eq. 18: A* for the target load with d = 1 − a Sy/E; returns 0 if d ≤ 0. */
static int area_for_load_d(const aems_member_input *m, const aems_material *mat, double pcr_N,
                           double d, double *area)
{
    if (!(d > 0.0))
        return 0;
    *area = m->eta * pcr_N / (mat->sy_Pa * d);
    return 1;
}

/* Eq. 18 at radius of gyration ε. */
static int area_for_load(const aems_member_input *m, const aems_material *mat, double pcr_N,
                         double radius, double *area)
{
    return area_for_load_d(m, mat, pcr_N, eq18_d(m, mat, radius), area);
}

/* One step of the exact-section fixed point: t_out = smaller root of eq. 19 with A* from
 * eq. 18 at ε(t). Returns NULL, or why the section cannot carry the load. */
static const char *exact_step(const aems_member_input *m, const aems_material *mat,
                              double pcr_N, double t, double t_lim, double *t_out)
{
    double area, inertia;
    aems_section_properties(AEMS_SECTION_EXACT, m->axis, m->b_m, m->h_m, t, &area, &inertia);
    if (!area_for_load(m, mat, pcr_N, sqrt(inertia / area), &area))
        return "1 − a Sy/E ≤ 0 in eq. 18";
    double half = 0.5 * (m->b_m + m->h_m); /* −α of eq. 20 */
    double disc = half * half - area;      /* α² − 4β */
    if (disc < 0.0)
        return "no real root of eq. 19";
    /* Smaller root: t = 2β / (−α + sqrt(α² − 4β)), free of cancellation. */
    *t_out = 0.5 * area / (half + sqrt(disc));
    if (*t_out >= t_lim)
        return "t ≥ min(b, h)/2";
    return NULL;
}

int aems_column_law_init(aems_column_law *law, const aems_member_input *m,
                         aems_section_model model, const aems_material *mat, aems_error *err)
{
    int rc = check_member_law(m, model, mat, err);
    if (rc != AEMS_OK)
        return rc;
    double area, inertia;
    law->m = m;
    law->mat = mat;
    law->model = model;
    law->t_lim_m = 0.5 * fmin(m->b_m, m->h_m);
    law->slenderness_limit = aems_slenderness_limit(mat, m->c_end);
    aems_section_properties(AEMS_SECTION_THIN, m->axis, m->b_m, m->h_m, 1.0, &area, &inertia);
    law->thin_d = eq18_d(m, mat, sqrt(inertia / area)); /* ε of the thin model */
    return AEMS_OK;
}

int aems_column_inverse(const aems_member_input *m, aems_section_model model,
                        const aems_material *mat, double pcr_N, double *t_m, int *iterations,
                        aems_error *err)
{
    aems_column_law law;
    int rc = aems_column_law_init(&law, m, model, mat, err);
    return rc != AEMS_OK ? rc : aems_column_law_inverse(&law, pcr_N, t_m, iterations, err);
}

int aems_column_law_inverse(const aems_column_law *law, double pcr_N, double *t_m,
                            int *iterations, aems_error *err)
{
    const aems_member_input *m = law->m;
    const aems_material *mat = law->mat;
    aems_section_model model = law->model;
    if (!pos_finite(pcr_N))
        return aems_error_set(err, AEMS_EINVAL,
                              "member %s: target P̄cr = %g N: must be a finite load > 0",
                              mname(m), pcr_N);
    if (iterations)
        *iterations = 0;
    double b = m->b_m, h = m->h_m, t_lim = law->t_lim_m;
    double area;

    /* Thin model: ε is independent of t (A* and I both ∝ t), so eq. 18 is explicit. */
    if (!area_for_load_d(m, mat, pcr_N, law->thin_d, &area)) {
        if (model == AEMS_SECTION_THIN)
            return cannot_carry(m, model, mat, pcr_N, "1 − a Sy/E ≤ 0 in eq. 18", err);
        area = 0.0; /* exact: ε(t) differs, start from a thin wall instead */
    }
    double t = area / (2.0 * (b + h));
    if (model == AEMS_SECTION_THIN) {
        if (t >= t_lim)
            return cannot_carry(m, model, mat, pcr_N, "t ≥ min(b, h)/2", err);
        *t_m = t;
        return AEMS_OK;
    }

    /* Exact model: t ← g(t) = smaller root of eq. 19 at ε(t), a fixed point. Each pair of
     * plain steps is followed by an Aitken Δ² extrapolation (Steffensen): thick, slender walls
     * contract slowly (factor ~0.5 near l/ε1) and would otherwise need tens of steps. */
    if (!(t > 0.0) || t >= t_lim)
        t = 0.01 * t_lim;
    int evals = 0, extrapolated = 0;
    double t_plain = t; /* the last plain iterate, to fall back on */
    while (evals < INVERSE_MAX_ITER) {
        double t1 = 0.0, t2 = 0.0;
        evals++;
        const char *why = exact_step(m, mat, pcr_N, t, t_lim, &t1);
        if (!why && fabs(t1 - t) < INVERSE_RTOL * t1) {
            t = t1;
            goto done;
        }
        if (!why) {
            evals++;
            why = exact_step(m, mat, pcr_N, t1, t_lim, &t2);
            if (!why && fabs(t2 - t1) < INVERSE_RTOL * t2) {
                t = t2;
                goto done;
            }
        }
        if (why && extrapolated) { /* the extrapolation overshot: plain steps from here */
            t = t_plain;
            extrapolated = -1;
            continue;
        }
        if (why)
            return cannot_carry(m, model, mat, pcr_N, why, err);
        t_plain = t2;
        double d = t2 - 2.0 * t1 + t;
        double ta = d != 0.0 ? t2 - (t2 - t1) * (t2 - t1) / d : t2;
        if (extrapolated >= 0 && isfinite(ta) && ta > 0.0 && ta < t_lim) {
            t = ta;
            extrapolated = 1;
        } else {
            t = t2;
        }
    }
    return aems_error_set(err, AEMS_EDESIGN,
                          "member %s: the exact-section iteration on ε did not converge in %d "
                          "iterations for P̄cr = %.6g N (last t = %.6g mm); try section thin",
                          mname(m), INVERSE_MAX_ITER, pcr_N, t * 1e3);
done:
    if (iterations)
        *iterations = evals;
    *t_m = t;
    return AEMS_OK;
}
