/* test_column.c — the column law of one member: Table 5 forward (thin + strong, thin + weak)
 * against the spec's reference values, hand-checked section properties, the inverse
 * round trip over a grid, the exact-section iteration, every error case, gauge snapping. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "aems/pipeline.h"
#include "aems/column.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static void assert_abs(double got, double want, double tol)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("got %.10g, want %.10g (abs tol %g)", got, want, tol);
}

static void assert_rel(double got, double want, double rel)
{
    if (!(fabs(got - want) <= rel * fabs(want)))
        fail_msg("got %.12g, want %.12g (rel tol %g)", got, want, rel);
}

static void assert_contains(const char *text, const char *part)
{
    if (!strstr(text, part))
        fail_msg("message '%s' does not contain '%s'", text, part);
}

/* The paper's member: b 0.09, h 0.15, C 1, η 1, with length l and axis. */
static aems_member_input member(const char *name, double l_m, aems_axis axis)
{
    aems_member_input m;
    memset(&m, 0, sizeof m);
    strcpy(m.name, name);
    m.region = 1;
    m.b_m = 0.09;
    m.h_m = 0.15;
    m.l_m = l_m;
    m.c_end = 1.0;
    m.eta = 1.0;
    m.axis = axis;
    m.count = 1;
    return m;
}

static aems_material steel(void)
{
    aems_material mat;
    aems_material_paper_steel(&mat);
    return mat;
}

/* Table 5, thin + strong: the spec's A*, l/ε, P̄cr to 6 significant digits, l/ε1 151.753. */
static void test_table5_thin_strong(void **state)
{
    (void)state;
    aems_material mat = steel();
    const struct { const char *name; double t, l, area, lr, pcr; } row[] = {
        {"k1p", 1.5e-3, 0.35, 7.20e-4, 6.110, 1.29495e5},
        {"k1ppp", 1.2e-3, 0.35, 5.76e-4, 6.110, 1.03596e5},
        {"k2p", 1.0e-3, 0.75, 4.80e-4, 13.093, 0.86078e5},
        {"k2pp", 1.0e-3, 0.75, 4.80e-4, 13.093, 0.86078e5},
    };
    for (size_t i = 0; i < 4; i++) {
        aems_member_input m = member(row[i].name, row[i].l, AEMS_AXIS_STRONG);
        aems_column_props p;
        assert_int_equal(aems_column_forward(&m, AEMS_SECTION_THIN, &mat, row[i].t, &p, NULL),
                         AEMS_OK);
        assert_rel(p.area_m2, row[i].area, 1e-12);
        assert_abs(p.slenderness, row[i].lr, 5e-4);
        assert_rel(p.pcr_N, row[i].pcr, 5e-6); /* 6 significant digits */
        assert_abs(p.slenderness_limit, 151.753, 5e-4);
        assert_true(p.intermediate);
    }
    /* ε for the thin strong axis by hand: I/A* = h²(h/6 + b/2)/(2(b + h)) = 0.0225·0.07/0.48 */
    aems_member_input m = member("k1p", 0.35, AEMS_AXIS_STRONG);
    aems_column_props p;
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_THIN, &mat, 1.5e-3, &p, NULL), AEMS_OK);
    assert_rel(p.radius_m, sqrt(0.0225 * 0.07 / 0.48), 1e-12);
    assert_rel(p.inertia_m4, 1.5e-3 * 0.0225 * 0.07, 1e-12);
}

/* Table 5, thin + weak: 1.29373, 1.03498, 0.85705 ×10⁵ N (spec). */
static void test_table5_thin_weak(void **state)
{
    (void)state;
    aems_material mat = steel();
    const double t[3] = {1.5e-3, 1.2e-3, 1.0e-3}, l[3] = {0.35, 0.35, 0.75};
    const double want[3] = {1.29373e5, 1.03498e5, 0.85705e5};
    for (int i = 0; i < 3; i++) {
        aems_member_input m = member("k", l[i], AEMS_AXIS_WEAK);
        aems_column_props p;
        assert_int_equal(aems_column_forward(&m, AEMS_SECTION_THIN, &mat, t[i], &p, NULL), AEMS_OK);
        assert_rel(p.pcr_N, want[i], 5e-6);
        /* weak thin I = t b²(b/6 + h/2) */
        assert_rel(p.inertia_m4, t[i] * 0.0081 * (0.015 + 0.075), 1e-12);
    }
}

/* Exact hollow rectangle, hand-computed: A* = 0.0135 − 0.087·0.147 = 7.11e-4 m²,
 * I_strong = (0.09·0.15³ − 0.087·0.147³)/12 = 2.28270825e-6 m⁴,
 * I_weak = (0.15·0.09³ − 0.147·0.087³)/12 = 1.04583825e-6 m⁴; and A*_exact = A*_thin − 4t². */
static void test_exact_section(void **state)
{
    (void)state;
    double a, i_s, i_w, a_thin;
    aems_section_properties(AEMS_SECTION_EXACT, AEMS_AXIS_STRONG, 0.09, 0.15, 1.5e-3, &a, &i_s);
    aems_section_properties(AEMS_SECTION_EXACT, AEMS_AXIS_WEAK, 0.09, 0.15, 1.5e-3, NULL, &i_w);
    aems_section_properties(AEMS_SECTION_THIN, AEMS_AXIS_WEAK, 0.09, 0.15, 1.5e-3, &a_thin, NULL);
    assert_rel(a, 7.11e-4, 1e-12);
    assert_rel(i_s, 2.28270825e-6, 1e-10);
    assert_rel(i_w, 1.04583825e-6, 1e-10);
    assert_rel(a, a_thin - 4.0 * 1.5e-3 * 1.5e-3, 1e-12);
    /* The axis is chosen by magnitude: swapping b and h swaps nothing for weak/strong. */
    double i_s2, i_w2;
    aems_section_properties(AEMS_SECTION_EXACT, AEMS_AXIS_STRONG, 0.15, 0.09, 1.5e-3, NULL, &i_s2);
    aems_section_properties(AEMS_SECTION_EXACT, AEMS_AXIS_WEAK, 0.15, 0.09, 1.5e-3, NULL, &i_w2);
    assert_rel(i_s2, i_s, 1e-12);
    assert_rel(i_w2, i_w, 1e-12);
    /* eq. 22 closed form and the 1 − a Sy/E = 0 boundary 2π sqrt(C E/Sy) = 214.6 */
    aems_material mat = steel();
    assert_rel(aems_slenderness_limit(&mat, 1.0), 151.753342420769, 1e-12);
    assert_rel(aems_slenderness_limit(&mat, 2.0), 151.753342420769 * sqrt(2.0), 1e-12);
}

/* η divides the load (eq. 17), and a strain-hardened member needs a thicker wall. */
static void test_eta(void **state)
{
    (void)state;
    aems_material mat = steel();
    aems_member_input m = member("k1p", 0.35, AEMS_AXIS_STRONG);
    aems_column_props p1, p2;
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_THIN, &mat, 1.5e-3, &p1, NULL), AEMS_OK);
    m.eta = 1.25;
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_THIN, &mat, 1.5e-3, &p2, NULL), AEMS_OK);
    assert_rel(p2.pcr_N, p1.pcr_N / 1.25, 1e-12);
    double t;
    assert_int_equal(aems_column_inverse(&m, AEMS_SECTION_THIN, &mat, p1.pcr_N, &t, NULL, NULL),
                     AEMS_OK);
    assert_rel(t, 1.5e-3 * 1.25, 1e-12);
}

/* Inverse(forward(t)) = t to 1e-9 over a grid of b, h, l, t, both models and both axes. */
static void test_inverse_round_trip(void **state)
{
    (void)state;
    aems_material mat = steel();
    const double bs[] = {0.04, 0.09, 0.2}, hs[] = {0.05, 0.15, 0.3}, ls[] = {0.2, 0.75, 2.0};
    const double tf[] = {0.005, 0.02, 0.08, 0.2, 0.45}; /* t as a fraction of min(b, h)/2 */
    int n = 0;
    for (int model = 0; model < 2; model++)
        for (int axis = 0; axis < 2; axis++)
            for (size_t ib = 0; ib < 3; ib++)
                for (size_t ih = 0; ih < 3; ih++)
                    for (size_t il = 0; il < 3; il++)
                        for (size_t it = 0; it < 5; it++) {
                            aems_member_input m = member("grid", ls[il], (aems_axis)axis);
                            m.b_m = bs[ib];
                            m.h_m = hs[ih];
                            double t = tf[it] * 0.5 * fmin(m.b_m, m.h_m);
                            aems_column_props p, q;
                            aems_error err;
                            assert_int_equal(aems_column_forward(&m, (aems_section_model)model,
                                                                 &mat, t, &p, &err), AEMS_OK);
                            assert_true(p.pcr_N > 0.0);
                            double t2;
                            int iters = -1;
                            int rc = aems_column_inverse(&m, (aems_section_model)model, &mat,
                                                         p.pcr_N, &t2, &iters, &err);
                            if (rc != AEMS_OK)
                                fail_msg("model %d axis %d b %g h %g l %g t %g: %s", model,
                                         axis, m.b_m, m.h_m, m.l_m, t, err.message);
                            assert_rel(t2, t, 1e-9);
                            assert_int_equal(aems_column_forward(&m, (aems_section_model)model,
                                                                 &mat, t2, &q, NULL), AEMS_OK);
                            assert_rel(q.pcr_N, p.pcr_N, 1e-9);
                            if (model == AEMS_SECTION_THIN)
                                assert_int_equal(iters, 0);
                            else
                                assert_true(iters >= 1 && iters <= 30);
                            n++;
                        }
    assert_int_equal(n, 2 * 2 * 3 * 3 * 3 * 5);
}

/* The exact-section fixed point converges in a few iterations (spec: about 4) to the
 * smaller root of eq. 19, and the result satisfies eq. 18 at its own ε. */
static void test_exact_iteration(void **state)
{
    (void)state;
    aems_material mat = steel();
    aems_member_input m = member("k1p", 0.35, AEMS_AXIS_WEAK);
    double t;
    int iters = 0;
    assert_int_equal(aems_column_inverse(&m, AEMS_SECTION_EXACT, &mat, 1.2e5, &t, &iters, NULL),
                     AEMS_OK);
    assert_true(iters >= 2 && iters <= 8);
    assert_true(t > 0.0 && t < 0.25 * (m.b_m + m.h_m)); /* the smaller root */
    aems_column_props p;
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_EXACT, &mat, t, &p, NULL), AEMS_OK);
    /* eq. 18 at ε(t): A* (1 − a Sy/E) Sy = η P̄cr, with a = (l/ε)²/(4π² C) */
    double a = p.slenderness * p.slenderness / (4.0 * M_PI * M_PI);
    assert_rel(p.area_m2 * mat.sy_Pa * (1.0 - a * mat.sy_Pa / mat.e_Pa), 1.2e5, 1e-11);
    /* eq. 19: t² − ((b + h)/2) t + A* /4 = 0 */
    assert_abs(t * t - 0.5 * (m.b_m + m.h_m) * t + 0.25 * p.area_m2, 0.0, 1e-18);
}

/* No real root and t ≥ min(b,h)/2: AEMS_EINVAL (unusable input) naming the member and the
 * largest load the section carries; beyond 2π√(CE/Sy), where no thickness carries any
 * load: AEMS_EDESIGN, a slender member (the verdict fails). */
static void test_inverse_errors(void **state)
{
    (void)state;
    aems_material mat = steel();
    aems_member_input m = member("k1p", 0.35, AEMS_AXIS_STRONG);
    aems_error err;
    double t;
    /* Largest load of the exact section: the solid limit t = 45 mm, A* = bh = 0.0135 m²,
     * I = b h³/12 → ε² = h²/12 = 1.875e-3 m². */
    double x = mat.sy_Pa * 0.35 / (2.0 * M_PI * sqrt(1.875e-3));
    double p_solid = 0.0135 * (mat.sy_Pa - x * x / mat.e_Pa);
    double t_max;
    assert_rel(aems_column_max_load(&m, AEMS_SECTION_EXACT, &mat, &t_max), p_solid, 1e-9);
    assert_rel(t_max, 0.045, 1e-6);
    assert_rel(p_solid, 2.42655e6, 5e-6);

    /* No real root: A* > (b + h)²/4 = 0.0144 m² */
    assert_int_equal(aems_column_inverse(&m, AEMS_SECTION_EXACT, &mat, 1e7, &t, NULL, &err),
                     AEMS_EINVAL);
    assert_contains(err.message, "member k1p");
    assert_contains(err.message, "no real root");
    assert_contains(err.message, "2.42655e+06 N");
    /* Between bh and (b + h)²/4: a real root, but t ≥ min(b, h)/2 */
    assert_int_equal(aems_column_inverse(&m, AEMS_SECTION_EXACT, &mat, 2.5e6, &t, NULL, &err),
                     AEMS_EINVAL);
    assert_contains(err.message, "t ≥ min(b, h)/2");
    assert_contains(err.message, "2.42655e+06 N");
    /* Thin model: t = A* /(2(b + h)) beyond 45 mm; largest load at t = 45 mm is linear in t */
    aems_column_props p;
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_THIN, &mat, 1.5e-3, &p, NULL), AEMS_OK);
    assert_rel(aems_column_max_load(&m, AEMS_SECTION_THIN, &mat, NULL), p.pcr_N * 30.0, 1e-9);
    assert_int_equal(aems_column_inverse(&m, AEMS_SECTION_THIN, &mat, 5e6, &t, NULL, &err),
                     AEMS_EINVAL);
    assert_contains(err.message, "member k1p");
    assert_contains(err.message, "t ≥ min(b, h)/2");
    assert_contains(err.message, "3.88485e+06 N");
    /* l/ε beyond 2π sqrt(C E/Sy) = 214.6: l = 15 m, l/ε = 261.9: no thickness carries load */
    m.l_m = 15.0;
    assert_true(aems_column_max_load(&m, AEMS_SECTION_THIN, &mat, NULL) < 0.0);
    assert_int_equal(aems_column_inverse(&m, AEMS_SECTION_THIN, &mat, 1e5, &t, NULL, &err),
                     AEMS_EDESIGN);
    assert_contains(err.message, "member k1p");
    assert_contains(err.message, "no load at any thickness");
    /* non-positive / non-finite targets and inputs */
    m.l_m = 0.35;
    assert_int_equal(aems_column_inverse(&m, AEMS_SECTION_THIN, &mat, -1.0, &t, NULL, &err),
                     AEMS_EINVAL);
    assert_contains(err.message, "target");
    assert_int_equal(aems_column_inverse(&m, AEMS_SECTION_THIN, &mat, NAN, &t, NULL, &err),
                     AEMS_EINVAL);
    m.h_m = INFINITY;
    assert_int_equal(aems_column_inverse(&m, AEMS_SECTION_THIN, &mat, 1e5, &t, NULL, &err),
                     AEMS_EINVAL);
    assert_contains(err.message, "h_m");
}

static void test_forward_errors(void **state)
{
    (void)state;
    aems_material mat = steel();
    aems_member_input m = member("k2p", 0.75, AEMS_AXIS_STRONG);
    aems_column_props p;
    aems_error err;
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_THIN, &mat, 0.045, &p, &err), AEMS_EINVAL);
    assert_contains(err.message, "member k2p");
    assert_contains(err.message, "min(b, h)/2 = 45 mm");
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_EXACT, &mat, 0.0, &p, &err), AEMS_EINVAL);
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_EXACT, &mat, NAN, &p, &err), AEMS_EINVAL);
    m.b_m = -0.09;
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_EXACT, &mat, 1e-3, &p, &err), AEMS_EINVAL);
    assert_contains(err.message, "b_m = -0.09");
    m.b_m = 0.09;
    m.c_end = 0.0;
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_EXACT, &mat, 1e-3, &p, &err), AEMS_EINVAL);
    assert_contains(err.message, "c_end");
    m.c_end = 1.0;
    mat.e_Pa = NAN;
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_EXACT, &mat, 1e-3, &p, &err), AEMS_EINVAL);
    assert_contains(err.message, "e_Pa");
}

/* props a and b equal bit for bit (== on every field). */
static void assert_props_same(const aems_column_props *a, const aems_column_props *b)
{
    const double x[] = {a->t_m, a->area_m2, a->inertia_m4, a->radius_m, a->slenderness,
                        a->slenderness_limit, a->pcr_N};
    const double y[] = {b->t_m, b->area_m2, b->inertia_m4, b->radius_m, b->slenderness,
                        b->slenderness_limit, b->pcr_N};
    for (size_t i = 0; i < sizeof x / sizeof x[0]; i++)
        if (!(x[i] == y[i]))
            fail_msg("field %zu: %a != %a", i, x[i], y[i]);
    assert_int_equal(a->intermediate, b->intermediate);
}

/* aems_column_law (the crush tuning's root solve, issue 13 item 5): its t-independent terms
 * against hand values (k2p 90 x 150, l 0.75 m, thin + weak: ε² = b²(b/6 + h/2)/(2(b + h)) =
 * 0.0081 * 0.09 / 0.48 m², a = (l/ε)²/(4π² C) = 9.381591, 1 − a Sy/E = 0.99195864, l/ε1
 * 151.753342); the thin inverse is eq. 18 written out here, bit for bit; one law evaluated
 * at many walls and loads gives what a fresh aems_column_forward/inverse gives for each (the
 * law keeps no state between calls), results bit for bit and the same errors, over a grid
 * of members, both models, both axes. */
static void test_column_law(void **state)
{
    (void)state;
    aems_material mat = steel();
    aems_member_input k2p = member("k2p", 0.75, AEMS_AXIS_WEAK);
    aems_column_law law;
    assert_int_equal(aems_column_law_init(&law, &k2p, AEMS_SECTION_THIN, &mat, NULL), AEMS_OK);
    assert_rel(law.thin_d, 0.991958636218862, 1e-12);
    assert_rel(law.slenderness_limit, 151.753342420769, 1e-12);
    assert_abs(law.t_lim_m, 0.045, 1e-15);
    {
        double area, inertia, t;
        aems_section_properties(AEMS_SECTION_THIN, AEMS_AXIS_WEAK, 0.09, 0.15, 1.0, &area,
                                &inertia);
        double lr = 0.75 / sqrt(inertia / area);
        double a = lr * lr / 1.0 / (4.0 * M_PI * M_PI);
        double d = 1.0 - a * mat.sy_Pa / mat.e_Pa;
        assert_int_equal(aems_column_law_inverse(&law, 8.6e4, &t, NULL, NULL), AEMS_OK);
        double want = 1.0 * 8.6e4 / (mat.sy_Pa * d) / (2.0 * (0.09 + 0.15));
        if (!(t == want))
            fail_msg("thin inverse %a, eq. 18 %a", t, want);
    }
    const double bs[] = {0.04, 0.09}, hs[] = {0.05, 0.15}, ls[] = {0.2, 0.75, 2.5};
    const double tf[] = {0.005, 0.05, 0.3, 0.9, 1.0, 1.2}; /* t / (min(b, h)/2) */
    int n_ok = 0, n_err = 0;
    for (int k = 0; k < 2 * 2 * 2 * 2 * 3; k++) { /* model, axis, b, h, l */
        aems_section_model sm = (aems_section_model)(k % 2);
        aems_member_input m = member("grid", ls[k / 16], (aems_axis)(k / 2 % 2));
        m.b_m = bs[k / 4 % 2];
        m.h_m = hs[k / 8 % 2];
        assert_int_equal(aems_column_law_init(&law, &m, sm, &mat, NULL), AEMS_OK);
        for (size_t it = 0; it < 6; it++) {
            double t = tf[it] * 0.5 * fmin(m.b_m, m.h_m), t1 = -1, t2 = -2;
            aems_column_props p, q;
            aems_error e1, e2;
            aems_error_clear(&e1);
            aems_error_clear(&e2);
            int rc1 = aems_column_forward(&m, sm, &mat, t, &p, &e1);
            int rc2 = aems_column_law_forward(&law, t, &q, &e2);
            assert_int_equal(rc1, rc2);
            assert_string_equal(e1.message, e2.message);
            if (rc1 == AEMS_OK)
                assert_props_same(&p, &q);
            /* loads around the section's: some beyond what it carries */
            double load = (rc1 == AEMS_OK ? p.pcr_N : 1e5) * (1.0 + 0.3 * it);
            int i1 = -1, i2 = -2;
            rc1 = aems_column_inverse(&m, sm, &mat, load, &t1, &i1, &e1);
            rc2 = aems_column_law_inverse(&law, load, &t2, &i2, &e2);
            assert_int_equal(rc1, rc2);
            assert_string_equal(e1.message, e2.message);
            if (rc1 == AEMS_OK) {
                if (!(t1 == t2))
                    fail_msg("inverse: %a != %a", t1, t2);
                assert_int_equal(i1, i2);
                n_ok++;
            } else {
                n_err++;
            }
        }
    }
    assert_true(n_ok > 100 && n_err > 10); /* both kinds of outcome were compared */
    /* the member checks: the same error as the plain calls */
    k2p.eta = 0.0;
    aems_error e1, e2;
    aems_column_props p;
    assert_int_equal(aems_column_law_init(&law, &k2p, AEMS_SECTION_THIN, &mat, &e1), AEMS_EINVAL);
    assert_int_equal(aems_column_forward(&k2p, AEMS_SECTION_THIN, &mat, 1e-3, &p, &e2),
                     AEMS_EINVAL);
    assert_string_equal(e1.message, e2.message);
    assert_contains(e1.message, "member k2p: eta = 0");
}

/* Beyond l/ε = 2π√(C E/Sy) (214.6 for Table 5's steel) eq. 17 gives a negative load: the
 * forward mode reports the member as slender (AEMS_EDESIGN) with l/ε, l/ε1 and the longest
 * l that passes, and the column design names it instead of a region's negative mean load. */
static void test_forward_beyond_zero_load(void **state)
{
    (void)state;
    aems_material mat = steel();
    /* thin, strong: ε² = h²(h/6 + b/2)/(2(b + h)) = 0.0225 * 0.07 / 0.48 m² */
    double radius = sqrt(0.0225 * 0.07 / 0.48);
    aems_member_input m = member("k2p", 14.0, AEMS_AXIS_STRONG);
    aems_column_props p;
    aems_error err;
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_THIN, &mat, 1e-3, &p, &err),
                     AEMS_EDESIGN);
    assert_rel(14.0 / radius, 244.404037, 1e-8);
    assert_contains(err.message, "member k2p: slenderness l/ε = 244.4 exceeds the limit "
                                 "l/ε1 = 151.753 (eq. 23)");
    assert_contains(err.message, "2π√(CE/Sy) = 214.612");
    /* the longest l that passes: l/ε1 · ε = 151.753 · 0.05727 m */
    assert_rel(aems_slenderness_limit(&mat, 1.0) * radius, 8.692765, 1e-6);
    assert_contains(err.message, "shorten l to at most 8.693 m");
    /* just inside 2π√(CE/Sy): still a load, the verdict (not the law) flags it */
    m.l_m = 214.0 * radius;
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_THIN, &mat, 1e-3, &p, NULL), AEMS_OK);
    assert_true(p.pcr_N > 0.0 && !p.intermediate);

    /* Table 5 evaluated with k2p 14 m long: the design names k2p, exit-1 class */
    aems_column_input in;
    aems_column_input_table5(&in);
    in.fp_N[0] = 200740.0;
    in.fp_N[1] = 149147.0;
    in.members[2].l_m = 14.0;
    static aems_column_result r;
    assert_int_equal(aems_column_design(&in, &r, &err), AEMS_EDESIGN);
    assert_contains(err.message, "member k2p: slenderness l/ε = 244.4");
    assert_null(strstr(err.message, "mean critical load"));
}

/* A slender member is not an error of the law: the props say so (eq. 23). */
static void test_slender_flag(void **state)
{
    (void)state;
    aems_material mat = steel();
    aems_member_input m = member("k2p", 10.0, AEMS_AXIS_STRONG);
    aems_column_props p;
    assert_int_equal(aems_column_forward(&m, AEMS_SECTION_THIN, &mat, 1e-3, &p, NULL), AEMS_OK);
    assert_abs(p.slenderness, 10.0 / sqrt(0.0225 * 0.07 / 0.48), 1e-9);
    assert_true(p.slenderness > p.slenderness_limit);
    assert_false(p.intermediate);
}

static void test_gauge_snap(void **state)
{
    (void)state;
    aems_gauge_rule g;
    memset(&g, 0, sizeof g);
    int clamped = -1;
    assert_rel(aems_gauge_snap(&g, 1.2345e-3, &clamped), 1.2345e-3, 0.0); /* none */
    assert_int_equal(clamped, 0);
    g.kind = AEMS_GAUGE_STEP;
    g.step_m = 0.05e-3;
    assert_rel(aems_gauge_snap(&g, 1.26e-3, NULL), 1.25e-3, 1e-12);
    assert_rel(aems_gauge_snap(&g, 1.28e-3, NULL), 1.30e-3, 1e-12);
    assert_rel(aems_gauge_snap(&g, 1.2e-3, NULL), 1.2e-3, 1e-12);   /* already a gauge */
    assert_rel(aems_gauge_snap(&g, 0.01e-3, NULL), 0.05e-3, 1e-12); /* at least one step */
    g.round = AEMS_ROUND_UP;
    assert_rel(aems_gauge_snap(&g, 1.26e-3, NULL), 1.30e-3, 1e-12);
    assert_rel(aems_gauge_snap(&g, 1.2e-3, NULL), 1.2e-3, 1e-12); /* not bumped by rounding */
    assert_rel(aems_gauge_snap(&g, 1.5e-3, NULL), 1.5e-3, 1e-12);

    g.kind = AEMS_GAUGE_LIST;
    g.round = AEMS_ROUND_NEAREST;
    const double list[] = {2.0e-3, 1.0e-3, 1.5e-3, 0.75e-3}; /* unsorted on purpose */
    g.n_list = 4;
    memcpy(g.list_m, list, sizeof list);
    assert_rel(aems_gauge_snap(&g, 1.2e-3, NULL), 1.0e-3, 1e-12);
    assert_rel(aems_gauge_snap(&g, 1.3e-3, NULL), 1.5e-3, 1e-12);
    assert_rel(aems_gauge_snap(&g, 0.1e-3, NULL), 0.75e-3, 1e-12);
    assert_rel(aems_gauge_snap(&g, 1.75e-3, NULL), 2.0e-3, 1e-12); /* a tie goes thicker */
    assert_rel(aems_gauge_snap(&g, 2.5e-3, &clamped), 2.0e-3, 1e-12);
    assert_int_equal(clamped, 1);
    g.round = AEMS_ROUND_UP;
    assert_rel(aems_gauge_snap(&g, 1.01e-3, &clamped), 1.5e-3, 1e-12);
    assert_int_equal(clamped, 0);
    assert_rel(aems_gauge_snap(&g, 1.0e-3, NULL), 1.0e-3, 1e-12);
    assert_rel(aems_gauge_snap(&g, 3e-3, &clamped), 2.0e-3, 1e-12);
    assert_int_equal(clamped, 1);

    aems_error err;
    assert_int_equal(aems_gauge_check(&g, &err), AEMS_OK);
    g.list_m[2] = -1e-3;
    assert_int_equal(aems_gauge_check(&g, &err), AEMS_EINVAL);
    assert_contains(err.message, "entry 3");
    g.n_list = 0;
    assert_int_equal(aems_gauge_check(&g, &err), AEMS_EINVAL);
    g.kind = AEMS_GAUGE_STEP;
    g.step_m = 0.0;
    assert_int_equal(aems_gauge_check(&g, &err), AEMS_EINVAL);
    assert_contains(err.message, "step");
}

static void test_names(void **state)
{
    (void)state;
    aems_section_model s;
    aems_axis a;
    assert_int_equal(aems_section_model_parse("thin", &s), AEMS_OK);
    assert_int_equal(s, AEMS_SECTION_THIN);
    assert_int_equal(aems_section_model_parse("exact", &s), AEMS_OK);
    assert_int_equal(s, AEMS_SECTION_EXACT);
    assert_int_equal(aems_section_model_parse("Thin", &s), AEMS_EINVAL);
    assert_int_equal(aems_axis_parse("strong", &a), AEMS_OK);
    assert_int_equal(a, AEMS_AXIS_STRONG);
    assert_int_equal(aems_axis_parse("", &a), AEMS_EINVAL);
    assert_string_equal(aems_section_model_name(AEMS_SECTION_THIN), "thin");
    assert_string_equal(aems_axis_name(AEMS_AXIS_WEAK), "weak");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table5_thin_strong), cmocka_unit_test(test_table5_thin_weak),
        cmocka_unit_test(test_exact_section),      cmocka_unit_test(test_eta),
        cmocka_unit_test(test_inverse_round_trip), cmocka_unit_test(test_exact_iteration),
        cmocka_unit_test(test_inverse_errors),     cmocka_unit_test(test_forward_errors),
        cmocka_unit_test(test_slender_flag),       cmocka_unit_test(test_gauge_snap),
        cmocka_unit_test(test_names),
        cmocka_unit_test(test_forward_beyond_zero_load),
        cmocka_unit_test(test_column_law),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
