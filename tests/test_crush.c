/* test_crush.c — the crush stage (issue 13): the spec's check values (A&J 1986 C9, D3, E9, E10,
 * A9, B2 to their printed 4 digits), the paper's Table 5 members (static Pm, the rate factor,
 * the region sums), the ends of the mode rule, V = 0, the flow-stress choices, bad input. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <cjson/cJSON.h>

#include "aems/pipeline.h"
#include "aems/column.h"
#include "aems/crush.h"
#include "aems/crush_report.h"
#include "aems/design.h"
#include "aems/lms.h"
#include "aems/filter.h"
#include "aems/sweep.h"
#include "crush_law.h"

static void assert_abs(double got, double want, double tol)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("got %.10g, want %.10g (abs tol %g)", got, want, tol);
}

static void assert_rel(double got, double want, double rel)
{
    if (!(fabs(got - want) <= rel * fabs(want)))
        fail_msg("got %.15g, want %.15g (rel tol %g)", got, want, rel);
}

static void assert_contains(const char *text, const char *part)
{
    if (!strstr(text, part))
        fail_msg("message '%s' does not contain '%s'", text, part);
}

/* A square tube of side c, wall t, ultimate stress su (A&J's σ0). */
static aems_crush_member square(double c_m, double t_m, double su_Pa)
{
    aems_crush_member m;
    aems_crush_member_init(&m);
    m.b_m = m.h_m = c_m;
    m.t_m = t_m;
    m.su_Pa = su_Pa;
    return m;
}

/* The paper's Table 5 member: 90 x 150 mm, σy 180 MPa, σu 300 MPa, E 210 GPa. */
static aems_crush_member table5(double t_m, double l_m)
{
    aems_crush_member m;
    aems_crush_member_init(&m);
    m.b_m = 0.09;
    m.h_m = 0.15;
    m.t_m = t_m;
    m.l_m = l_m;
    m.sy_Pa = 180e6;
    m.su_Pa = 300e6;
    m.e_Pa = 210e9;
    return m;
}

/* crush_law (the crush tuning's root solve, issue 13 item 5): one law evaluated at many
 * walls gives aems_crush_compute's Pm,dyn bit for bit, for every mode option, flow stress and
 * speed, with walls alternating across the mode rule's C/t (each mode's rate factor is kept
 * apart); a wall or member the checks refuse gives aems_crush_compute's error. */
static void test_crush_law(void **state)
{
    (void)state;
    const aems_flow_stress flows[] = {AEMS_FLOW_ULTIMATE, AEMS_FLOW_MEAN, AEMS_FLOW_YIELD};
    const double speeds[] = {0.0, 10.0, 30.0};
    /* C/t 60, 8, 120, 10, 30, 5, 10.8, 150: both sides of AEMS_CRUSH_CT_EXTENSIONAL_MAX */
    const double ct[] = {60, 8, 120, 10, 30, 5, 10.8, 150};
    int n = 0, n_ext = 0;
    for (int mode = 0; mode < 4; mode++)
        for (size_t f = 0; f < 3; f++)
            for (size_t k = 0; k < 3; k++) {
                aems_crush_options opt = {(aems_crush_mode)mode, flows[f]};
                aems_crush_member m = table5(0.0, 0.35);
                m.rate_d_per_s = 40.4;
                m.rate_q = 5.0;
                crush_law law;
                crush_law_init(&law, &m, &opt, speeds[k]);
                for (size_t i = 0; i < sizeof ct / sizeof ct[0]; i++) {
                    double pm = -1.0;
                    m.t_m = 0.12 / ct[i];
                    aems_crush_result r;
                    assert_int_equal(aems_crush_compute(&m, &opt, speeds[k], &r, NULL), AEMS_OK);
                    assert_int_equal(crush_law_pm_dynamic(&law, m.t_m, &pm, NULL), AEMS_OK);
                    if (!(pm == r.pm_dynamic_N))
                        fail_msg("mode %d flow %zu V %g C/t %g: %a != %a", mode, f, speeds[k],
                                 ct[i], pm, r.pm_dynamic_N);
                    n_ext += r.mode == AEMS_CRUSH_EXTENSIONAL;
                    n++;
                }
            }
    assert_int_equal(n, 4 * 3 * 3 * 8);
    assert_true(n_ext > 0 && n_ext < n);
    /* refused walls and members: aems_crush_compute's error */
    aems_crush_member m = table5(0.0, 0.35);
    const double bad_t[] = {0.045, 0.05, 0.0, -1e-3, NAN, INFINITY};
    for (int pass = 0; pass < 2; pass++) {
        crush_law law;
        crush_law_init(&law, &m, NULL, 10.0);
        for (size_t i = 0; i < sizeof bad_t / sizeof bad_t[0] + pass; i++) {
            double t = i < sizeof bad_t / sizeof bad_t[0] ? bad_t[i] : 1.5e-3, pm;
            aems_crush_member mt = m;
            mt.t_m = t;
            aems_crush_result r;
            aems_error e1, e2;
            aems_error_clear(&e1);
            aems_error_clear(&e2);
            int rc1 = aems_crush_compute(&mt, NULL, 10.0, &r, &e1);
            int rc2 = crush_law_pm_dynamic(&law, t, &pm, &e2);
            assert_int_equal(rc1, rc2);
            assert_string_equal(e1.message, e2.message);
            assert_int_equal(rc1, AEMS_EINVAL); /* every wall of pass 0, every member of pass 1 */
        }
        m.su_Pa = 100e6; /* second pass: σu < σy, refused at every wall */
    }
}

static void test_check_values(void **state)
{
    (void)state;
    static const struct {
        const char *name;
        double c_mm, t_mm, s0_MPa;
        aems_crush_mode mode;
        double pm_kN;
    } cases[] = {
        {"C9", 17.09, 1.00, 414.2, AEMS_CRUSH_SYMMETRIC, 13.93},
        {"D3", 18.18, 0.91, 413.3, AEMS_CRUSH_SYMMETRIC, 12.12},
        {"E9", 36.45, 1.65, 315.6, AEMS_CRUSH_SYMMETRIC, 31.47},
        {"E10", 36.45, 1.63, 315.6, AEMS_CRUSH_SYMMETRIC, 30.84},
        {"A9", 8.76, 1.25, 502.9, AEMS_CRUSH_EXTENSIONAL, 18.58},
        {"B2", 11.46, 1.28, 426.8, AEMS_CRUSH_EXTENSIONAL, 18.50},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        aems_crush_member m = square(cases[i].c_mm * 1e-3, cases[i].t_mm * 1e-3,
                                     cases[i].s0_MPa * 1e6);
        aems_crush_result r;
        aems_error err;
        /* forced mode: the mode A&J printed */
        aems_crush_options opt = {cases[i].mode, AEMS_FLOW_ULTIMATE};
        assert_int_equal(aems_crush_compute(&m, &opt, 0.0, &r, &err), AEMS_OK);
        if (!(fabs(r.pm_static_N / 1e3 - cases[i].pm_kN) < 0.005))
            fail_msg("%s: Pm %.4f kN, printed %.2f kN", cases[i].name, r.pm_static_N / 1e3,
                     cases[i].pm_kN);
        /* the automatic rule chooses the same mode for every one of them */
        assert_int_equal(aems_crush_compute(&m, NULL, 0.0, &r, &err), AEMS_OK);
        if (r.mode != cases[i].mode)
            fail_msg("%s: auto mode %s at C/t %.3f, A&J %s", cases[i].name,
                     aems_crush_mode_name(r.mode), r.c_over_t, aems_crush_mode_name(cases[i].mode));
        if (!(fabs(r.pm_static_N / 1e3 - cases[i].pm_kN) < 0.005))
            fail_msg("%s auto: Pm %.4f kN", cases[i].name, r.pm_static_N / 1e3);
        assert_false(r.extrapolated);
    }
}

/* Spec §1: 37.97 / 26.18 / 19.32 kN for t = 1.5 / 1.2 / 1.0 mm, x1.244 at V = 10 m/s; region
 * sums 79.8 kN (k1p 1.5 + k1ppp 1.2 mm) and 48.1 kN (k2p, k2pp 1.0 mm). */
static void test_table5_members(void **state)
{
    (void)state;
    const double t_mm[4] = {1.5, 1.2, 1.0, 1.0}, want_kN[4] = {37.97, 26.18, 19.32, 19.32};
    const double l_m[4] = {0.35, 0.35, 0.75, 0.75};
    double dyn[4];
    for (int i = 0; i < 4; i++) {
        aems_crush_member m = table5(t_mm[i] * 1e-3, l_m[i]);
        aems_crush_result r;
        aems_error err;
        assert_int_equal(aems_crush_compute(&m, NULL, 10.0, &r, &err), AEMS_OK);
        assert_int_equal(r.mode, AEMS_CRUSH_SYMMETRIC);
        assert_true(r.extrapolated); /* C/t 80..120 */
        assert_abs(r.pm_static_N / 1e3, want_kN[i], 0.005);
        assert_abs(r.rate_factor, 1.244, 0.0005);
        assert_rel(r.strain_rate_per_s, 0.33 * 10.0 / 0.12, 1e-15);
        assert_rel(r.pm_dynamic_N, r.pm_static_N * r.rate_factor, 1e-15);
        assert_rel(r.usable_stroke_m, 0.73 * l_m[i], 1e-15);
        assert_rel(r.fold_half_wavelength_m, 0.99 * cbrt(t_mm[i] * 1e-3) * cbrt(0.12 * 0.12),
                   1e-15);
        assert_rel(r.fold_stroke_m, 0.73 * 2.0 * r.fold_half_wavelength_m, 1e-15);
        dyn[i] = r.pm_dynamic_N;
    }
    assert_abs((dyn[0] + dyn[1]) / 1e3, 79.8, 0.05);
    assert_abs((dyn[2] + dyn[3]) / 1e3, 48.1, 0.05);
    /* H of the 1.5 mm wall: 0.99 (1.5)^(1/3) (120)^(2/3) = 27.57 mm */
    aems_crush_member m = table5(1.5e-3, 0.35);
    aems_crush_result r;
    assert_int_equal(aems_crush_compute(&m, NULL, 0.0, &r, NULL), AEMS_OK);
    assert_abs(r.fold_half_wavelength_m * 1e3, 27.57, 0.005);
}

/* The rule's switch lies where the extensional and symmetric forces are equal, so the static
 * force is continuous; just below it the mode is extensional, at and above it symmetric. */
static void test_mode_rule_ends(void **state)
{
    (void)state;
    const double x = AEMS_CRUSH_CT_EXTENSIONAL_MAX;
    assert_rel(aems_crush_pm_extensional_N(300e6, 1e-3, x * 1e-3),
               aems_crush_pm_symmetric_N(300e6, 1e-3, x * 1e-3), 1e-13);
    assert_int_equal(aems_crush_mode_auto(x * (1 - 1e-9)), AEMS_CRUSH_EXTENSIONAL);
    assert_int_equal(aems_crush_mode_auto(x), AEMS_CRUSH_SYMMETRIC);
    assert_int_equal(aems_crush_mode_auto(x * (1 + 1e-9)), AEMS_CRUSH_SYMMETRIC);
    /* extensional below the switch is the lower of the two, symmetric above it */
    assert_true(aems_crush_pm_extensional_N(300e6, 1e-3, 9e-3) <
                aems_crush_pm_symmetric_N(300e6, 1e-3, 9e-3));
    assert_true(aems_crush_pm_symmetric_N(300e6, 1e-3, 12e-3) <
                aems_crush_pm_extensional_N(300e6, 1e-3, 12e-3));
    /* through compute, on both sides of the switch (square tube, t 1 mm) */
    aems_crush_result lo, hi;
    aems_crush_member m = square(x * 1e-3 * (1 - 1e-12), 1e-3, 300e6);
    assert_int_equal(aems_crush_compute(&m, NULL, 0.0, &lo, NULL), AEMS_OK);
    m = square(x * 1e-3 * (1 + 1e-12), 1e-3, 300e6);
    assert_int_equal(aems_crush_compute(&m, NULL, 0.0, &hi, NULL), AEMS_OK);
    assert_int_equal(lo.mode, AEMS_CRUSH_EXTENSIONAL);
    assert_int_equal(hi.mode, AEMS_CRUSH_SYMMETRIC);
    assert_rel(lo.pm_static_N, hi.pm_static_N, 1e-9);
    assert_rel(lo.effective_crush_ratio, 0.77, 1e-15);
    assert_rel(hi.effective_crush_ratio, 0.73, 1e-15);
    /* the symmetric and mixed forces are equal at C/t = 40.78 (x = 3.442): mixed is the
     * lower below, symmetric above (A&J 1984) */
    assert_true(aems_crush_pm_mixed_N(300e6, 1e-3, 30e-3) <
                aems_crush_pm_symmetric_N(300e6, 1e-3, 30e-3));
    assert_true(aems_crush_pm_mixed_N(300e6, 1e-3, 50e-3) >
                aems_crush_pm_symmetric_N(300e6, 1e-3, 50e-3));
    /* the tested range: extrapolated outside 7..32 */
    m = square(6.9e-3, 1e-3, 300e6);
    assert_int_equal(aems_crush_compute(&m, NULL, 0.0, &lo, NULL), AEMS_OK);
    assert_true(lo.extrapolated);
    m = square(32e-3, 1e-3, 300e6);
    assert_int_equal(aems_crush_compute(&m, NULL, 0.0, &lo, NULL), AEMS_OK);
    assert_false(lo.extrapolated);
    m = square(32.1e-3, 1e-3, 300e6);
    assert_int_equal(aems_crush_compute(&m, NULL, 0.0, &lo, NULL), AEMS_OK);
    assert_true(lo.extrapolated);
}

static void test_static_speed(void **state)
{
    (void)state;
    for (int mode = 1; mode <= 3; mode++) {
        aems_crush_member m = table5(1.2e-3, 0.35);
        aems_crush_options opt = {(aems_crush_mode)mode, AEMS_FLOW_ULTIMATE};
        aems_crush_result r;
        assert_int_equal(aems_crush_compute(&m, &opt, 0.0, &r, NULL), AEMS_OK);
        assert_true(r.strain_rate_per_s == 0.0);
        assert_true(r.rate_factor == 1.0);
        assert_true(r.pm_dynamic_N == r.pm_static_N);
        assert_true(r.mode_forced);
        assert_int_equal(r.mode, mode);
    }
    /* the strain-rate constants of each mode and the Cowper–Symonds factor by hand */
    assert_rel(aems_crush_strain_rate_per_s(AEMS_CRUSH_MIXED, 10.0, 0.1), 39.0, 1e-15);
    assert_rel(aems_crush_strain_rate_per_s(AEMS_CRUSH_EXTENSIONAL, 10.0, 0.1), 25.0, 1e-15);
    assert_rel(aems_crush_rate_factor(40.4, 40.4, 5.0), 2.0, 1e-15);
    assert_rel(aems_crush_rate_factor(6844.0 / 32.0, 6844.0, 5.0), 1.5, 1e-15);
}

static void test_flow_stress(void **state)
{
    (void)state;
    aems_crush_member m = table5(1.0e-3, 0.75);
    aems_crush_result r;
    aems_crush_options opt = {AEMS_CRUSH_AUTO, AEMS_FLOW_MEAN};
    assert_int_equal(aems_crush_compute(&m, &opt, 0.0, &r, NULL), AEMS_OK);
    assert_rel(r.flow_stress_Pa, 240e6, 1e-15);
    assert_abs(r.pm_static_N / 1e3, 19.32 * 0.8, 0.005);
    opt.flow = AEMS_FLOW_YIELD;
    assert_int_equal(aems_crush_compute(&m, &opt, 0.0, &r, NULL), AEMS_OK);
    assert_rel(r.flow_stress_Pa, 180e6, 1e-15);
    assert_rel(r.m0_N, 180e6 * 1e-6 / 4, 1e-15);
    /* names round-trip */
    for (int k = 0; k < 4; k++) {
        aems_crush_mode md;
        assert_int_equal(aems_crush_mode_parse(aems_crush_mode_name(k), &md), AEMS_OK);
        assert_int_equal(md, k);
    }
    for (int k = 0; k < 3; k++) {
        aems_flow_stress f;
        assert_int_equal(aems_flow_stress_parse(aems_flow_stress_name(k), &f), AEMS_OK);
        assert_int_equal(f, k);
    }
    aems_crush_mode md;
    assert_int_equal(aems_crush_mode_parse("diamond", &md), AEMS_EINVAL);
    assert_int_equal(aems_crush_mode_parse(NULL, &md), AEMS_EINVAL);
    assert_null(aems_crush_mode_name(4));
}

static void expect_error(aems_crush_member m, aems_crush_options opt, double v, const char *part)
{
    aems_crush_result r;
    aems_error err;
    assert_int_equal(aems_crush_compute(&m, &opt, v, &r, &err), AEMS_EINVAL);
    assert_int_equal(err.code, AEMS_EINVAL);
    assert_contains(err.message, part);
}

static void test_bad_input(void **state)
{
    (void)state;
    const aems_crush_options opt = {AEMS_CRUSH_AUTO, AEMS_FLOW_ULTIMATE};
    aems_crush_member m = table5(1e-3, 0.35);
    aems_crush_member b = m;
    b.t_m = 0.045; /* = b/2 */
    expect_error(b, opt, 0.0, "t: 0.045 m must be below min(b, h)/2 = 0.045 m");
    b.t_m = 0.05;
    expect_error(b, opt, 0.0, "t: ");
    b = m;
    b.b_m = -0.09;
    expect_error(b, opt, 0.0, "b: -0.09 must be a finite number > 0");
    b = m;
    b.h_m = NAN;
    expect_error(b, opt, 0.0, "h: ");
    b = m;
    b.t_m = 0;
    expect_error(b, opt, 0.0, "t: 0 must be");
    b = m;
    b.su_Pa = 150e6; /* below sy 180 MPa */
    expect_error(b, opt, 0.0, "su: 1.5e+08 Pa is below sy = 1.8e+08 Pa");
    b = m;
    b.sy_Pa = -1;
    expect_error(b, opt, 0.0, "sy: -1 must be a finite number >= 0");
    b = m;
    b.l_m = INFINITY;
    expect_error(b, opt, 0.0, "l: ");
    b = m;
    b.rate_d_per_s = 0;
    expect_error(b, opt, 0.0, "rate D: ");
    b = m;
    b.rate_q = NAN;
    expect_error(b, opt, 0.0, "rate q: ");
    expect_error(m, opt, -1.0, "v: -1 must be a finite number >= 0");
    expect_error(m, opt, NAN, "v: ");
    aems_crush_options bad = {(aems_crush_mode)7, AEMS_FLOW_ULTIMATE};
    expect_error(m, bad, 0.0, "mode: 7 is not auto, symmetric, mixed or extensional");
    bad = (aems_crush_options){AEMS_CRUSH_AUTO, (aems_flow_stress)3};
    expect_error(m, bad, 0.0, "flow: ");
    b = m;
    b.sy_Pa = 0;
    bad = (aems_crush_options){AEMS_CRUSH_AUTO, AEMS_FLOW_MEAN};
    expect_error(b, bad, 0.0, "sy: flow stress 'mean' needs the yield stress");
    /* a failed compute leaves a zeroed result */
    aems_crush_result r;
    memset(&r, 0x55, sizeof r);
    assert_int_equal(aems_crush_compute(&b, &bad, 0.0, &r, NULL), AEMS_EINVAL);
    assert_true(r.pm_static_N == 0.0);
}


/* The paper's Table 4/5 case under the paper tuning: the region sums of the spec against
 * F̄s = F̄p/3, and the warnings (region 1 exceeds its F̄s by 19 %; both Lc exceed 0.73 l). */
/* The validation case (paper tuning) and its Table 5 columns sized for it. */
static void table5_case(aems_lms_case *c, aems_lms_tuning *t, aems_column_input *ci,
                        aems_column_result *cr)
{
    aems_lms_case_validation(c);
    assert_int_equal(aems_lms_tune(c, t, NULL), AEMS_OK);
    aems_column_input_table5(ci);
    ci->fp_N[0] = t->spring[0].fp_N;
    ci->fp_N[1] = t->spring[1].fp_N;
    assert_int_equal(aems_column_design(ci, cr, NULL), AEMS_OK);
}

/* The crush check of the Table 4/5 case at V = 10 m/s in both regions, default options. */
static void table5_default_check(aems_crush_design_check *k)
{
    aems_lms_case c;
    aems_lms_tuning t;
    static aems_column_input ci;
    static aems_column_result cr;
    table5_case(&c, &t, &ci, &cr);
    const double v[2] = {10.0, 10.0};
    aems_error err;
    assert_int_equal(aems_crush_check_design(&ci, &cr, &c, &t, v, NULL, k, &err), AEMS_OK);
}

static void test_design_check_table5(void **state)
{
    (void)state;
    static aems_crush_design_check k;
    table5_default_check(&k);
    assert_int_equal(k.n_members, 4);
    assert_abs(k.members[0].crush.pm_static_N / 1e3, 37.97, 0.005);
    assert_abs(k.members[1].crush.pm_static_N / 1e3, 26.18, 0.005);
    assert_abs(k.members[2].crush.pm_static_N / 1e3, 19.32, 0.005);
    assert_abs(k.region[0].sum_pm_dynamic_N / 1e3, 79.8, 0.05);
    assert_abs(k.region[1].sum_pm_dynamic_N / 1e3, 48.1, 0.05);
    assert_abs(k.region[0].fs_N / 1e3, 66.9, 0.05);
    assert_abs(k.region[1].fs_N / 1e3, 49.7, 0.05);
    assert_false(k.region[0].force_ok); /* +19 % */
    assert_true(k.region[1].force_ok);  /* -3 % */
    assert_rel(k.region[0].implied_s, k.region[0].fp_N / k.region[0].sum_pm_dynamic_N, 1e-15);
    assert_rel(k.region[0].usable_stroke_m, 0.73 * 0.35, 1e-15);
    assert_false(k.region[0].stroke_ok);
    assert_false(k.region[1].stroke_ok);
    assert_rel(k.members[0].pcr_over_pm, k.members[0].pcr_N / k.members[0].crush.pm_dynamic_N,
               1e-15);
    assert_true(k.any_extrapolated);
    assert_int_equal(k.n_warnings, 4);
    assert_contains(k.warnings[0], "region 1: tubes' Pm,dyn 79.79 kN above F̄s,1 66.91 kN by 19.2 % (tol. 10 %)");
    assert_contains(k.warnings[1], "region 1: Lc1 350.0 mm exceeds the tubes' usable stroke 255.5");
    /* the tubes' envelope energy, eq. 9 rearranged with their own forces */
    const aems_crush_region_check *g = &k.region[1];
    assert_rel(g->e_tubes_J,
               0.5 * g->lc_m * (g->q * (g->sum_pcr_N - g->sum_pm_dynamic_N) +
                                (2 - g->p) * g->sum_pm_dynamic_N), 1e-15);
}

/* The crush tuning of the validation case: every region's envelope, with F̄p,j = Σ n P̄cr and
 * F̄s,j = Σ n Pm,dyn of its own tubes, absorbs E_j (the identity to 1e-9), the LMS tuning of
 * the tuned case has exactly these forces, and the closing speeds settle. */
static void test_crush_tuning_identity(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_case_validation(&c);
    static aems_column_input ci;
    aems_column_input_validation(&ci);
    aems_lms_options lo;
    aems_lms_options_default(&lo);
    static aems_crush_tuned tu;
    aems_error err;
    if (aems_crush_tune(&c, &ci, NULL, &lo, &tu, &err) != AEMS_OK)
        fail_msg("%s", err.message);
    assert_true(tu.converged);
    assert_true(tu.iterations >= 2 && tu.iterations < AEMS_CRUSH_TUNE_MAX_ITERATIONS);
    aems_lms_tuning base;
    assert_int_equal(aems_lms_tune(&c, &base, NULL), AEMS_OK);
    for (int j = 0; j < 2; j++) {
        const aems_spring_tuning *s = &tu.tuning.spring[j];
        const aems_spring_params *p = &tu.lms.spring[j];
        double e = 0.5 * p->lc_m * (p->q * (s->fp_N - s->fs_N) + (2 - p->p) * s->fs_N);
        assert_rel(e, base.spring[j].e_J, 1e-9);
        assert_true(tu.energy_residual_rel[j] <= 1e-9);
        /* the spring is the tubes' envelope: Σ n P̄cr and Σ n Pm,dyn at the solved walls */
        double sp = 0, sm = 0;
        for (size_t i = 0; i < tu.columns.n_members; i++) {
            const aems_member_input *m = &tu.columns.members[i];
            if (m->region != j + 1)
                continue;
            aems_column_props props;
            assert_int_equal(aems_column_forward(m, tu.columns.section, &tu.columns.material,
                                                 tu.t_m[i], &props, NULL), AEMS_OK);
            aems_crush_member cm;
            aems_crush_member_init(&cm);
            cm.b_m = m->b_m;
            cm.h_m = m->h_m;
            cm.t_m = tu.t_m[i];
            cm.l_m = m->l_m;
            cm.sy_Pa = tu.columns.material.sy_Pa;
            cm.su_Pa = tu.columns.material.su_Pa;
            aems_crush_result r;
            assert_int_equal(aems_crush_compute(&cm, NULL, tu.v_m_per_s[j], &r, NULL), AEMS_OK);
            sp += (double)m->count * props.pcr_N;
            sm += (double)m->count * r.pm_dynamic_N;
        }
        assert_rel(s->fp_N, sp, 1e-9);
        assert_rel(s->fs_N, sm, 1e-9);
        assert_rel(tu.lms.spring[j].s, sp / sm, 1e-12);
        assert_rel(tu.columns.fp_N[j], sp, 1e-15);
    }
    /* k2 yields before it crushes, k1 later at a lower closing speed */
    assert_true(tu.v_m_per_s[1] < 10.0 && tu.v_m_per_s[1] > 8.0);
    assert_true(tu.v_m_per_s[0] < tu.v_m_per_s[1]);
    /* the settled speeds reproduce themselves: one more solve at them changes nothing */
    static aems_crush_tuned again;
    assert_int_equal(aems_crush_tune_springs(&c, &ci, NULL, tu.v_m_per_s, &again, NULL), AEMS_OK);
    assert_rel(again.lms.spring[0].s, tu.lms.spring[0].s, 1e-15);
    assert_rel(again.lms.spring[1].s, tu.lms.spring[1].s, 1e-15);
}

/* A region whose tubes cannot absorb E_j at any wall is a design error naming the region. */
static void test_crush_tuning_impossible(void **state)
{
    (void)state;
    aems_lms_case c;
    aems_lms_case_validation(&c);
    c.v0_m_per_s = 60.0; /* 36x the energy */
    static aems_column_input ci;
    aems_column_input_validation(&ci);
    for (size_t i = 0; i < ci.n_members; i++)
        ci.members[i].b_m = ci.members[i].h_m = 0.03;
    static aems_crush_tuned tu;
    const double v[2] = {60.0, 60.0};
    aems_error err;
    assert_int_equal(aems_crush_tune_springs(&c, &ci, NULL, v, &tu, &err), AEMS_EDESIGN);
    assert_contains(err.message, "crush tuning: region 1's tubes absorb at most");
}

/* <springs tuning="paper|crush"> (schema/aems-design.xsd): default paper, crush read, any
 * other value a schema error at the <springs> line. Run from the repository root. */
static char *example_with(const char *springs_tag)
{
    FILE *f = fopen("examples/paper-validation.xml", "rb");
    assert_non_null(f);
    static char buf[1 << 16];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    char *at = strstr(buf, "<springs>");
    assert_non_null(at);
    size_t len = n + strlen(springs_tag) + 1;
    char *out = malloc(len);
    assert_non_null(out);
    snprintf(out, len, "%.*s%s%s", (int)(at - buf), buf, springs_tag, at + strlen("<springs>"));
    return out;
}

static void test_design_file_tuning(void **state)
{
    (void)state;
    static aems_design d;
    static aems_design_diags g;
    aems_error e;
    const char *tags[3] = {"<springs>", "<springs tuning=\"paper\">", "<springs tuning=\"crush\">"};
    const int want[3] = {AEMS_DESIGN_TUNING_PAPER, AEMS_DESIGN_TUNING_PAPER,
                         AEMS_DESIGN_TUNING_CRUSH};
    for (int k = 0; k < 3; k++) {
        char *x = example_with(tags[k]);
        if (aems_design_load_memory("t.xml", x, strlen(x), &d, &g, &e) != AEMS_OK)
            fail_msg("%s: %s", tags[k], e.message);
        assert_int_equal(d.spring_tuning, want[k]);
        free(x);
    }
    char *x = example_with("<springs tuning=\"fast\">");
    assert_int_equal(aems_design_load_memory("t.xml", x, strlen(x), &d, &g, &e), AEMS_EPARSE);
    assert_contains(e.message, "attribute 'tuning'");
    assert_contains(e.message, "'fast'");
    free(x);
}

/* The global-bending screen (crush.h, docs/crush-model.md "Global bending"), against hand
 * values: the paper's k2p tube (90 x 150 x 1.0 mm, 750 mm, Sy 180 MPa, E 210 GPa, ν 0.3):
 * σcr = 4π²E/(12(1 − ν²)) (1/149)² = 34.197 MPa, σf = √(σcr σy) = 78.456 MPa, A = 476 mm²,
 * P_fold = 37.345 kN; weak-axis ε = 38.558 mm, λ = 19.451, Euler 2607.5 kN: folds
 * (l_cr = ε π √(E/σf) = 6.267 m). A thick 30 x 30 x 3 mm tube 2 m long: σcr ≥ σy, so
 * σf = σy, P_fold = 58.32 kN, λ = 180.33, Euler 20.649 kN: bends (l_cr 1.190 m). */
static void test_bending_screen(void **state)
{
    (void)state;
    aems_member_input m = {.b_m = 0.09, .h_m = 0.15, .l_m = 0.75, .c_end = 1.0, .eta = 1.0,
                           .count = 1};
    aems_material mat = {.sy_Pa = 180e6, .su_Pa = 300e6, .e_Pa = 210e9, .nu = 0.3};
    aems_crush_bending b;
    aems_error err;
    assert_int_equal(aems_crush_bending_screen(&m, &mat, 1.0e-3, &b, &err), AEMS_OK);
    assert_rel(b.plate_buckling_Pa, 34.19667305730982e6, 1e-12);
    assert_rel(b.fold_stress_Pa, 78.4563646259229e6, 1e-12);
    assert_rel(b.p_fold_N, 37345.22956193936, 1e-12);
    assert_rel(b.slenderness, 19.45121292186153, 1e-12);
    assert_rel(b.p_global_N, 2607549.833687078, 1e-12);
    assert_rel(b.ratio, 69.82283585544162, 1e-12);
    assert_rel(b.critical_length_m, 6.267004481304119, 1e-12);
    assert_false(b.bending_likely);
    aems_member_input thick = {.b_m = 0.03, .h_m = 0.03, .l_m = 2.0, .c_end = 1.0,
                               .eta = 1.0, .count = 1};
    assert_int_equal(aems_crush_bending_screen(&thick, &mat, 3e-3, &b, &err), AEMS_OK);
    assert_true(b.fold_stress_Pa == 180e6); /* σcr 9.37 GPa ≥ σy */
    assert_rel(b.p_fold_N, 58320.0, 1e-12);
    assert_rel(b.slenderness, 180.33392693348648, 1e-12);
    assert_rel(b.p_global_N, 20649.48241609118, 1e-12);
    assert_rel(b.critical_length_m, 1.1900790862612125, 1e-12);
    assert_true(b.bending_likely);
    /* exactly at l_cr the two loads are equal: not flagged just below, flagged just above */
    thick.l_m = 1.19;
    assert_int_equal(aems_crush_bending_screen(&thick, &mat, 3e-3, &b, NULL), AEMS_OK);
    assert_false(b.bending_likely);
    thick.l_m = 1.1901;
    assert_int_equal(aems_crush_bending_screen(&thick, &mat, 3e-3, &b, NULL), AEMS_OK);
    assert_true(b.bending_likely);
    /* bad input names the field */
    mat.nu = 0.5;
    assert_int_equal(aems_crush_bending_screen(&m, &mat, 1e-3, &b, &err), AEMS_EINVAL);
    assert_contains(err.message, "nu: 0.5");
    mat.nu = 0.3;
    assert_int_equal(aems_crush_bending_screen(&m, &mat, 0.045, &b, &err), AEMS_EINVAL);
    assert_contains(err.message, "t: 0.045 m must be below min(b, h)/2");
    m.l_m = NAN;
    assert_int_equal(aems_crush_bending_screen(&m, &mat, 1e-3, &b, &err), AEMS_EINVAL);
    assert_contains(err.message, "l: nan");
}

/* examples/paper-validation.xml with `crush` (a <crush> element) before </aems-design>. */
static char *example_crush(const char *crush)
{
    char *x = example_with("<springs>");
    char *at = strstr(x, "</aems-design>");
    assert_non_null(at);
    size_t len = strlen(x) + strlen(crush) + 1;
    char *out = malloc(len);
    assert_non_null(out);
    snprintf(out, len, "%.*s%s%s", (int)(at - x), x, crush, at);
    free(x);
    return out;
}

/* One serialiser of a crush result (issue 11 item 4): every member object of the design
 * check's JSON (design.json, summary.json) carries the same result keys as `aems crush
 * --json`, with the member's own values, and a result without a length has null stroke and
 * folds. */
static void test_crush_result_one_serialiser(void **state)
{
    (void)state;
    static aems_crush_design_check k;
    table5_default_check(&k);
    cJSON *alone = cJSON_CreateObject();
    assert_int_equal(aems_crush_result_add_json(alone, &k.members[0].crush, 1), 0);
    cJSON *check = aems_crush_check_to_json(&k);
    assert_non_null(check);
    cJSON *m0 = cJSON_GetArrayItem(cJSON_GetObjectItem(check, "members"), 0);
    assert_non_null(m0);
    int n = 0;
    for (cJSON *it = alone->child; it; it = it->next, n++) {
        cJSON *same = cJSON_GetObjectItemCaseSensitive(m0, it->string);
        if (!same)
            fail_msg("design check member lacks key %s", it->string);
        assert_true(cJSON_Compare(it, same, 1));
    }
    assert_int_equal(n, 20);
    /* hand values of k1p (90 x 150 x 1.5 mm, σu 300 MPa, V 10 m/s): Pm 37.97 kN, ε̇ 27.5 1/s */
    assert_abs(cJSON_GetObjectItem(m0, "pm_static_N")->valuedouble / 1e3, 37.97, 0.005);
    assert_abs(cJSON_GetObjectItem(m0, "strain_rate_per_s")->valuedouble, 27.5, 1e-9);
    assert_abs(cJSON_GetObjectItem(m0, "closing_speed_m_per_s")->valuedouble, 10.0, 0.0);
    cJSON *nolen = cJSON_CreateObject();
    assert_int_equal(aems_crush_result_add_json(nolen, &k.members[0].crush, 0), 0);
    assert_true(cJSON_IsNull(cJSON_GetObjectItem(nolen, "usable_stroke_m")));
    assert_true(cJSON_IsNull(cJSON_GetObjectItem(nolen, "folds")));
    assert_int_equal(aems_crush_result_add_json(NULL, &k.members[0].crush, 1), -1);
    cJSON_Delete(nolen);
    cJSON_Delete(check);
    cJSON_Delete(alone);
}

/* The Table 4/5 case's crush check with design d's <crush> settings. */
static void table5_check(const aems_design *d, aems_crush_design_check *k)
{
    aems_lms_case c;
    aems_lms_tuning t;
    static aems_column_input ci;
    static aems_column_result cr;
    table5_case(&c, &t, &ci, &cr);
    const double v[2] = {10.0, 10.0};
    aems_error err;
    if (aems_pipeline_crush_check(d, &ci, &cr, &c, &t, v, k, &err) != AEMS_OK)
        fail_msg("%s", err.message);
}

/* <crush> of the design file: the defaults (warn, 10 %, D 6844 1/s, q 3.91) when absent;
 * D and q read and used by the dynamic mean force (hand value: k1p 90 x 150 x 1.5 mm, σu
 * 300 MPa, V 10 m/s: Pm = 52.22 (σu t²/4)(120/1.5)^(1/3) = 37.970 kN, ε̇ = 0.33 V/C =
 * 27.5 1/s, with D 40.4 1/s and q 5: 1 + (27.5/40.4)^(1/5) = 1.925956, Pm,dyn = 73.129 kN);
 * the verdict switch and the tolerance. */
static void test_design_crush_settings(void **state)
{
    (void)state;
    static aems_design d;
    static aems_design_diags g;
    static aems_crush_design_check k;
    aems_error e, v;
    char *x = example_crush("");
    assert_int_equal(aems_design_load_memory("t.xml", x, strlen(x), &d, &g, &e), AEMS_OK);
    free(x);
    assert_int_equal(d.crush.verdict, AEMS_CRUSH_VERDICT_WARN);
    assert_true(d.crush.tolerance == 0.10);
    assert_true(d.crush.rate_d_per_s == 6844.0);
    assert_true(d.crush.rate_q == 3.91);
    static aems_design builtin;
    aems_design_default(&builtin);
    assert_true(builtin.crush.rate_d_per_s == 6844.0 && builtin.crush.tolerance == 0.10);
    table5_check(&d, &k);
    assert_abs(k.region[0].sum_pm_dynamic_N / 1e3, 79.79, 0.005); /* as with the defaults */
    assert_int_equal(aems_pipeline_crush_verdict(&d, &k, &v), AEMS_OK); /* warn: never fails */

    x = example_crush("<crush><verdict>force</verdict><rate-d unit=\"1/s\">40.4</rate-d>"
                      "<rate-q>5</rate-q></crush>");
    assert_int_equal(aems_design_load_memory("t.xml", x, strlen(x), &d, &g, &e), AEMS_OK);
    free(x);
    assert_int_equal(d.crush.verdict, AEMS_CRUSH_VERDICT_FORCE);
    assert_true(d.crush.rate_d_per_s == 40.4 && d.crush.rate_q == 5.0);
    /* the sweep of the design in crush tuning uses them too (its options were all zero) */
    aems_sweep_config cfg;
    assert_int_equal(aems_pipeline_sweep_config(&d, &cfg, &e), AEMS_OK);
    assert_true(cfg.crush.rate_d_per_s == 40.4 && cfg.crush.rate_q == 5.0);
    assert_true(cfg.crush.tolerance == 0.10 && cfg.crush.crush.mode == AEMS_CRUSH_AUTO);
    aems_sweep_config_free(&cfg);
    table5_check(&d, &k);
    assert_rel(k.members[0].crush.pm_static_N, 37970.29558579442, 1e-12);
    assert_rel(k.members[0].crush.rate_factor, 1.9259558199985012, 1e-12);
    assert_rel(k.members[0].crush.pm_dynamic_N, 73129.11177052416, 1e-12);

    /* force: region 1 misses F̄s,1 by 19.2 % > 10 % with the A&J constants */
    x = example_crush("<crush><verdict>force</verdict></crush>");
    assert_int_equal(aems_design_load_memory("t.xml", x, strlen(x), &d, &g, &e), AEMS_OK);
    free(x);
    table5_check(&d, &k);
    assert_int_equal(aems_pipeline_crush_verdict(&d, &k, &v), AEMS_EDESIGN);
    assert_contains(v.message, "crush check: region 1's tubes give Σ n Pm,dyn = 79.79 kN, "
                               "19.2 % above F̄s,1 = 66.91 kN (tolerance 10 %)");
    /* a 25 % tolerance passes the force check; `all` then fails on the stroke */
    x = example_crush("<crush><verdict>force</verdict><tolerance unit=\"%\">25</tolerance>"
                      "</crush>");
    assert_int_equal(aems_design_load_memory("t.xml", x, strlen(x), &d, &g, &e), AEMS_OK);
    free(x);
    assert_true(d.crush.tolerance == 0.25);
    table5_check(&d, &k);
    assert_true(k.region[0].force_ok && k.region[1].force_ok);
    assert_int_equal(aems_pipeline_crush_verdict(&d, &k, &v), AEMS_OK);
    d.crush.verdict = AEMS_CRUSH_VERDICT_ALL;
    assert_int_equal(aems_pipeline_crush_verdict(&d, &k, &v), AEMS_EDESIGN);
    assert_contains(v.message, "region 1: Lc1 = 350.0 mm exceeds the tubes' usable stroke 255.5");
}

/* Bad <crush> values: one FILE:LINE: error: each, naming the element. */
static void test_design_crush_bad(void **state)
{
    (void)state;
    static aems_design d;
    static aems_design_diags g;
    aems_error e;
    const struct {
        const char *xml, *msg;
    } bad[] = {
        {"<crush><verdict>count</verdict></crush>", "Element 'verdict'"},
        {"<crush><tolerance unit=\"%\">0</tolerance></crush>", "element 'tolerance': 0 % must be > 0"},
        {"<crush><rate-d>6844</rate-d></crush>", "attribute 'unit'"},
        {"<crush><rate-d unit=\"Hz\">6844</rate-d></crush>", "'Hz'"},
        {"<crush><rate-d unit=\"1/s\">-1</rate-d></crush>", "element 'rate-d': -1 1/s must be > 0"},
        {"<crush><rate-q>0</rate-q></crush>", "element 'rate-q': 0 must be > 0"},
        {"<crush><rate-q>NaN</rate-q></crush>", "Element 'rate-q'"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char *x = example_crush(bad[i].xml);
        assert_int_equal(aems_design_load_memory("t.xml", x, strlen(x), &d, &g, &e),
                         AEMS_EPARSE);
        assert_contains(e.message, bad[i].msg);
        assert_true(e.line > 1);
        assert_int_equal(g.n, 1);
        free(x);
    }
}

/* The crush tuning as it was before issue 13 item 5 (the reference of the fast path): rounds
 * tune -> simulate (events, no a1) -> closing speeds from v_start or V0, to |dV| <= 1e-6 or
 * the cap of 30, every round run. */
static void reference_tune(aems_lms_solver *s, aems_lms_result *r, const double *v_start,
                           const aems_lms_case *c, const aems_column_input *ci,
                           const aems_crush_design_options *o, const aems_lms_options *lo,
                           aems_crush_tuned *out)
{
    double v[2] = {v_start ? v_start[0] : c->v0_m_per_s, v_start ? v_start[1] : c->v0_m_per_s};
    aems_lms_options opt = *lo;
    opt.record_history = 1;
    opt.output_dt_s = 0.0;
    opt.a1_dt_s = 0.0;
    for (int it = 1; it <= AEMS_CRUSH_TUNE_MAX_ITERATIONS; it++) {
        assert_int_equal(aems_crush_tune_springs(c, ci, o, v, out, NULL), AEMS_OK);
        out->iterations = it;
        assert_int_equal(aems_lms_solver_run(s, &out->lms, &opt, r, NULL), AEMS_OK);
        double vn[2] = {v[0], v[1]};
        aems_crush_closing_speeds(r, vn);
        double dv = fmax(fabs(vn[0] - v[0]), fabs(vn[1] - v[1]));
        v[0] = vn[0];
        v[1] = vn[1];
        if (dv <= 1e-6)
            break;
    }
}

/* The closing speeds n rounds give from v (n = 1: the run of the springs tuned at v, G(v);
 * n = 2: G(G(v)), ...). */
static void rounds_of(aems_lms_solver *s, aems_lms_result *r, const aems_lms_case *c,
                      const aems_column_input *ci, const aems_crush_design_options *o,
                      const aems_lms_options *lo, const double v[2], int n, double out[2])
{
    static aems_crush_tuned tu;
    aems_lms_options opt = *lo;
    opt.record_history = 1;
    opt.output_dt_s = 0.0;
    opt.a1_dt_s = 0.0;
    double x[2] = {v[0], v[1]};
    for (int k = 0; k < n; k++) {
        assert_int_equal(aems_crush_tune_springs(c, ci, o, x, &tu, NULL), AEMS_OK);
        assert_int_equal(aems_lms_solver_run(s, &tu.lms, &opt, r, NULL), AEMS_OK);
        aems_crush_closing_speeds(r, x);
    }
    out[0] = x[0];
    out[1] = x[1];
}

static double dist(const double *a, const double *b)
{
    return fmax(fabs(a[0] - b[0]), fabs(a[1] - b[1]));
}

/* Issue 13 item 5: the crush-tuned sweep against the reference, the crush tuning as it was
 * before the speed work: every point tuned alone from V0 with every round run (a cycle to
 * the cap), then run with the sweep's options; the rule-1 companion (Δr 0.05, off the grid)
 * from the point's settled speeds. Table 2 grid, 308 points, 23 of which never settle.
 * The sweep starts each point's rounds from the speeds extrapolated along its γ row and ends
 * a cycle of 2 to 8 rounds when its newest speeds repeat those one period before within the
 * iteration tolerance τ = 1e-6 m/s, so its speeds
 * differ from the reference's within what τ allows, not bit for bit. What is asserted:
 * 1. the crash mode, the mode at r + Δr, the settled / never-settled split and the chosen
 *    point are the reference's (identical);
 * 2. each point is, bit for bit, the run of the springs tuned at its own speeds v_s
 *    (p->v_close_m_per_s): only the speeds differ, nothing downstream of them;
 * 3. the speeds: both v_s and the reference's v_r are near-fixed points of F = G (one round)
 *    or, for a cycle of period p (the smallest p <= 8 with |G^p(v_r) − v_r| <= τ), F = G^p
 *    (a point that never settles and has no such p: v_s is v_r, bit for bit); for a contraction with constant L between them
 *    |v_s − v_r| <= (|F(v_s) − v_s| + |F(v_r) − v_r|) / (1 − L), L measured at the two
 *    points (|F(v_s) − F(v_r)| / |v_s − v_r|, must be < 1); a settled v_s has
 *    |G(v_s) − v_s| <= τ;
 * 4. the peak forces: F̄p,j moves with v_j only through the Cowper–Symonds factor
 *    1 + (ε̇/D)^(1/q) of Pm,dyn (ε̇ ∝ v_j), whose logarithmic slope is below 1/q, and the
 *    energy solve passes at most that on, so |ΔF̄p,j| / F̄p,j <= (1/q) |Δv_j| / v_j
 *    (+ 1e-12 for the root solve's 1e-14 stop). */
static void test_crush_sweep_identical(void **state)
{
    (void)state;
    static aems_column_input ci;
    aems_column_input_validation(&ci);
    aems_sweep_config cfg;
    aems_error err;
    assert_int_equal(aems_sweep_config_preliminary(&cfg, &err), AEMS_OK);
    cfg.crush_columns = &ci;
    cfg.threads = 2;
    cfg.rules.dr = 0.05; /* off the grid: every CM1 point has its companion run */
    aems_sweep_result res;
    aems_sweep_result_init(&res);
    if (aems_sweep_run(&cfg, &res, &err) != AEMS_OK)
        fail_msg("%s", err.message);
    assert_int_equal(res.n_points, 308);
    aems_lms_options main_o = cfg.lms, dr_o;
    main_o.record_history = 0;
    main_o.a1_dt_s = cfg.cfc_dt_s;
    dr_o = main_o;
    dr_o.a1_dt_s = 0.0;
    aems_cfc_coeffs cfc;
    assert_int_equal(aems_cfc_coeffs_compute(cfg.cfc_class, cfg.cfc_dt_s, &cfc, NULL), AEMS_OK);
    aems_lms_solver *s;
    assert_int_equal(aems_lms_solver_new(&s, NULL), AEMS_OK);
    aems_lms_result r;
    aems_lms_result_init(&r);
    static aems_crush_tuned tu;
    static double decel[1 << 14];
    /* the reference's points, for its choice (rules 1-5 on the reference's values) */
    aems_sweep_result ref;
    aems_sweep_result_init(&ref);
    assert_int_equal(aems_sweep_result_alloc(&ref, res.n_r, res.n_gamma, 1, 1, NULL), AEMS_OK);
    const double tau = AEMS_CRUSH_TUNE_TOL_M_PER_S;
    int unsettled = 0, companions = 0, warm = 0, periods[9] = {0};
    double max_dv = 0.0, max_dfp = 0.0, max_dx1 = 0.0;
    for (size_t i = 0; i < res.n_points; i++) {
        const aems_sweep_point *p = &res.points[i];
        aems_sweep_point *q_ref = &ref.points[i];
        aems_lms_case c = cfg.base;
        c.r = p->r;
        c.gamma = p->gamma;
        assert_int_equal(p->status, AEMS_OK);
        reference_tune(s, &r, NULL, &c, &ci, &cfg.crush, &dr_o, &tu);
        int cycle = tu.iterations == AEMS_CRUSH_TUNE_MAX_ITERATIONS;
        unsettled += cycle;
        int period = 1; /* of the rounds F = G^period whose near-fixed point v_r is */
        if (cycle) {
            double x[2] = {tu.v_m_per_s[0], tu.v_m_per_s[1]};
            for (period = 1; period <= 8; period++) {
                rounds_of(s, &r, &c, &ci, &cfg.crush, &dr_o, x, 1, x);
                if (period >= 2 && dist(x, tu.v_m_per_s) <= tau)
                    break;
            }
            if (period > 8)
                period = 0; /* no cycle: the sweep runs such a point to the cap too */
            periods[period < 8 ? period : 8]++;
        }
        warm += p->crush_warm;
        assert_int_equal(p->crush_rounds == AEMS_CRUSH_TUNE_MAX_ITERATIONS, cycle);
        double v_r[2] = {tu.v_m_per_s[0], tu.v_m_per_s[1]}, fp_r[2];
        assert_int_equal(aems_lms_solver_run(s, &tu.lms, &main_o, &r, NULL), AEMS_OK);
        fp_r[0] = r.tuning.spring[0].fp_N;
        fp_r[1] = r.tuning.spring[1].fp_N;
        /* the reference point for the choice */
        *q_ref = *p;
        q_ref->metrics = r.metrics;
        q_ref->k1_crush_frac = r.metrics.d_max_m[0] / tu.lms.spring[0].lc_m;
        q_ref->impact_loss_rel = r.metrics.impact_loss_J / r.tuning.ke0_J;
        q_ref->ke_end_rel = r.metrics.ke_end_J / r.tuning.ke0_J;
        assert_true(r.n_a1 <= sizeof decel / sizeof decel[0]);
        aems_decel_from_a1(r.a1_m_per_s2, r.n_a1, decel);
        aems_decel_measures(&cfc, decel, r.n_a1, cfg.cfc_dt_s, cfg.clip_duration_s,
                            &q_ref->cfc_peak_g, &q_ref->clip3ms_g);
        assert_int_equal(p->metrics.crash_mode, r.metrics.crash_mode); /* 1. */
        max_dx1 = fmax(max_dx1, fabs(p->metrics.x1_max_m - r.metrics.x1_max_m) / r.metrics.x1_max_m);
        if (r.metrics.crash_mode == 1) {
            aems_lms_case cd = c;
            cd.r += cfg.rules.dr;
            static aems_crush_tuned tu_dr;
            reference_tune(s, &r, v_r, &cd, &ci, &cfg.crush, &dr_o, &tu_dr);
            assert_int_equal(aems_lms_solver_run(s, &tu_dr.lms, &dr_o, &r, NULL), AEMS_OK);
            assert_int_equal(p->crash_mode_dr, r.metrics.crash_mode);
            q_ref->crash_mode_dr = r.metrics.crash_mode;
            companions++;
        } else {
            assert_int_equal(p->crash_mode_dr, 0);
        }
        /* 2. the point is the run of its own speeds' springs, bit for bit */
        const double *v_s = p->v_close_m_per_s;
        assert_int_equal(aems_crush_tune_springs(&c, &ci, &cfg.crush, v_s, &tu, NULL), AEMS_OK);
        assert_int_equal(aems_lms_solver_run(s, &tu.lms, &main_o, &r, NULL), AEMS_OK);
        const aems_lms_metrics *m = &r.metrics, *q = &p->metrics;
        if (!(q->x1_max_m == m->x1_max_m && q->peak_decel_g == m->peak_decel_g &&
              q->d_max_m[0] == m->d_max_m[0] && q->d_max_m[1] == m->d_max_m[1] &&
              q->ke_end_J == m->ke_end_J && q->impact_loss_J == m->impact_loss_J &&
              q->absorbed_J[0] == m->absorbed_J[0] && q->absorbed_J[1] == m->absorbed_J[1] &&
              q->energy_balance_rel == m->energy_balance_rel &&
              q->crash_mode == m->crash_mode && p->stats.steps == r.stats.steps &&
              p->stats.events == r.stats.events &&
              p->fp_N[0] == r.tuning.spring[0].fp_N && p->fp_N[1] == r.tuning.spring[1].fp_N))
            fail_msg("point %zu (r %g, gamma %g): x1_max %.17g vs %.17g, peak %.17g vs %.17g",
                     i, p->r, p->gamma, q->x1_max_m, m->x1_max_m, q->peak_decel_g,
                     m->peak_decel_g);
        for (int j = 0; j < 2; j++)
            if (!((isnan(q->t_yield_s[j]) && isnan(m->t_yield_s[j])) ||
                  q->t_yield_s[j] == m->t_yield_s[j]))
                fail_msg("point %zu: t_yield %d", i, j);
        for (size_t k = 0; k < r.n_a1; k++)
            decel[k] = isfinite(r.a1_m_per_s2[k]) ? -r.a1_m_per_s2[k] / AEMS_G_M_PER_S2 : 0.0;
        aems_cfc_pass(&cfc, decel, decel, r.n_a1, 0);
        aems_cfc_pass(&cfc, decel, decel, r.n_a1, 1);
        double peak = -INFINITY;
        for (size_t k = 0; k < r.n_a1; k++)
            peak = fmax(peak, decel[k]);
        if (!(p->cfc_peak_g == peak))
            fail_msg("point %zu: CFC peak %.17g vs %.17g", i, p->cfc_peak_g, peak);
        /* 3. the speeds within what the tolerance allows */
        double d = dist(v_s, v_r);
        max_dv = fmax(max_dv, d);
        if (period == 0 && d > 0.0)
            fail_msg("point %zu (r %g, gamma %g): no cycle, but not the cap's speeds", i, p->r,
                     p->gamma);
        if (d > 0.0) {
            double f_s[2], f_r[2];
            rounds_of(s, &r, &c, &ci, &cfg.crush, &dr_o, v_s, period, f_s);
            rounds_of(s, &r, &c, &ci, &cfg.crush, &dr_o, v_r, period, f_r);
            double lip = dist(f_s, f_r) / d;
            if (!cycle && !(dist(f_s, v_s) <= tau))
                fail_msg("point %zu: not settled, |G(v) - v| = %g", i, dist(f_s, v_s));
            if (!(lip < 1.0 && d <= (dist(f_s, v_s) + dist(f_r, v_r)) / (1.0 - lip)))
                fail_msg("point %zu (r %g, gamma %g%s): |v_s - v_r| = %g, L %g, residuals %g %g",
                         i, p->r, p->gamma, cycle ? ", a cycle" : "", d, lip, dist(f_s, v_s),
                         dist(f_r, v_r));
        }
        /* 4. the peak forces */
        for (int j = 0; j < 2; j++) {
            double rel = fabs(p->fp_N[j] - fp_r[j]) / fp_r[j];
            max_dfp = fmax(max_dfp, rel);
            double bound = fabs(v_s[j] - v_r[j]) / (cfg.crush.rate_q * fmin(v_s[j], v_r[j])) + 1e-12;
            if (!(rel <= bound))
                fail_msg("point %zu: F̄p,%d differs by %g relative, bound %g", i, j + 1, rel,
                         bound);
        }
    }
    assert_int_equal(unsettled, 23); /* the cycles */
    print_message("never settled: %d (period 2: %d, 3: %d, 4: %d, 5-8: %d, none: %d)\n",
                  unsettled, periods[2], periods[3], periods[4],
                  periods[5] + periods[6] + periods[7] + periods[8], periods[0]);
    assert_true(companions > 0);
    assert_true(warm > 240);         /* the warm start does the work (measured: 263 of 308) */
    /* 1. the choice */
    assert_int_equal(aems_sweep_select(&ref, &cfg.rules, NULL), AEMS_OK);
    assert_true(res.chosen >= 0);
    assert_int_equal(res.chosen, ref.chosen);
    assert_int_equal(res.n_feasible, ref.n_feasible);
    print_message("crush sweep vs reference: %d warm starts, max |dV| %.3g m/s, max dFp/Fp "
                  "%.3g, max dx1_max/x1_max %.3g\n", warm, max_dv, max_dfp, max_dx1);
    aems_sweep_result_free(&ref);
    aems_lms_result_free(&r);
    aems_lms_solver_free(s);
    aems_sweep_result_free(&res);
    aems_sweep_config_free(&cfg);
}

/* aems_crush_tune_on ends a cycle of the closing speeds (2 to 8 rounds) when it repeats bit
 * for bit, with the cap's result: on the Table 2 grid every point's result (speeds, rounds,
 * springs, walls) is the reference's, which runs every round to the cap, bit for bit, and
 * the cycles of every period found there are among the points. */
static void test_crush_tune_on_cap(void **state)
{
    (void)state;
    static aems_column_input ci;
    aems_column_input_validation(&ci);
    aems_sweep_config cfg;
    assert_int_equal(aems_sweep_config_preliminary(&cfg, NULL), AEMS_OK);
    aems_lms_options o = cfg.lms;
    o.record_history = 0;
    o.a1_dt_s = 0.0;
    aems_lms_solver *s;
    assert_int_equal(aems_lms_solver_new(&s, NULL), AEMS_OK);
    aems_lms_result r;
    aems_lms_result_init(&r);
    static aems_crush_tuned tu, ref;
    int cycles = 0, longer = 0;
    for (size_t ig = 0; ig < cfg.gamma.n; ig++)
        for (size_t ir = 0; ir < cfg.r.n; ir++) {
            aems_lms_case c = cfg.base;
            c.r = cfg.r.v[ir];
            c.gamma = cfg.gamma.v[ig];
            reference_tune(s, &r, NULL, &c, &ci, &cfg.crush, &o, &ref);
            assert_int_equal(aems_crush_tune_on(s, &r, NULL, &c, &ci, &cfg.crush, &o, &tu, NULL),
                             AEMS_OK);
            assert_int_equal(tu.iterations, ref.iterations);
            if (!(tu.v_m_per_s[0] == ref.v_m_per_s[0] && tu.v_m_per_s[1] == ref.v_m_per_s[1]))
                fail_msg("r %g gamma %g: speeds %.17g %.17g vs the cap's %.17g %.17g", c.r,
                         c.gamma, tu.v_m_per_s[0], tu.v_m_per_s[1], ref.v_m_per_s[0],
                         ref.v_m_per_s[1]);
            for (int j = 0; j < 2; j++) {
                assert_true(tu.tuning.spring[j].fp_N == ref.tuning.spring[j].fp_N);
                assert_true(tu.tuning.spring[j].fs_N == ref.tuning.spring[j].fs_N);
                assert_true(tu.lms.spring[j].s == ref.lms.spring[j].s);
            }
            for (size_t i = 0; i < ci.n_members; i++)
                assert_true(tu.t_m[i] == ref.t_m[i]);
            if (ref.iterations == AEMS_CRUSH_TUNE_MAX_ITERATIONS) {
                cycles++;
                /* a cycle longer than 2: G(G(v)) is not v */
                double x[2];
                rounds_of(s, &r, &c, &ci, &cfg.crush, &o, ref.v_m_per_s, 2, x);
                longer += !(x[0] == ref.v_m_per_s[0] && x[1] == ref.v_m_per_s[1]);
            }
        }
    assert_int_equal(cycles, 23);
    assert_true(longer >= 3); /* the grid has cycles of 3, 4 and 5-8 rounds */
    aems_lms_result_free(&r);
    aems_lms_solver_free(s);
    aems_sweep_config_free(&cfg);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_check_values),   cmocka_unit_test(test_table5_members),
        cmocka_unit_test(test_crush_law),
        cmocka_unit_test(test_mode_rule_ends), cmocka_unit_test(test_static_speed),
        cmocka_unit_test(test_flow_stress),    cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_design_check_table5),
        cmocka_unit_test(test_crush_tuning_identity),
        cmocka_unit_test(test_crush_tuning_impossible),
        cmocka_unit_test(test_design_file_tuning),
        cmocka_unit_test(test_bending_screen),
        cmocka_unit_test(test_design_crush_settings),
        cmocka_unit_test(test_design_crush_bad),
        cmocka_unit_test(test_crush_sweep_identical),
        cmocka_unit_test(test_crush_tune_on_cap),
        cmocka_unit_test(test_crush_result_one_serialiser),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
