/* test_matching.c — the design over members in regions (shares, counts, gauges) and the
 * critical-load matching of eq. 24: the spec's Table 4 verdict for the Table 5 design
 * (0.739 vs 0.743, −0.6 %, within 1 %), count-weighted means by hand, every input error. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "aems/pipeline.h"
#include "aems/column.h"
#include "aems/lms.h"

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

/* The targets of the Table 4 case from the LMS stage (F̄p,1 200.740 kN, F̄p,2 149.147 kN). */
static void set_table4_targets(aems_column_input *in)
{
    aems_lms_case c;
    aems_lms_tuning t;
    aems_lms_case_validation(&c);
    assert_int_equal(aems_lms_tune(&c, &t, NULL), AEMS_OK);
    in->fp_N[0] = t.spring[0].fp_N;
    in->fp_N[1] = t.spring[1].fp_N;
}

static aems_column_result result; /* large: static */

/* Table 5 design against the Table 4 LMS case: 0.73858 vs 0.742989, −0.593 %, pass at 1 %. */
static void test_table4_verdict(void **state)
{
    (void)state;
    aems_column_input in;
    aems_column_input_table5(&in);
    set_table4_targets(&in);
    aems_error err;
    assert_int_equal(aems_column_design(&in, &result, &err), AEMS_OK);
    assert_int_equal(result.n_members, 4);
    const double pcr[4] = {1.29495e5, 1.03596e5, 0.86078e5, 0.86078e5};
    for (int i = 0; i < 4; i++) {
        assert_false(result.members[i].sized);
        assert_rel(result.members[i].pcr_N, pcr[i], 5e-6);
        assert_rel(result.members[i].pcr_snapped_N, result.members[i].pcr_N, 0.0);
        assert_true(result.members[i].intermediate);
    }
    const aems_matching_result *m = &result.matching;
    assert_rel(m->fp2_over_fp1, 0.742989, 1e-6);
    assert_rel(m->exact.pcr2_over_pcr1, 0.73858, 5e-6);
    assert_abs(m->exact.pcr2_over_pcr1, 0.739, 5e-4);   /* the paper's 0.739 */
    assert_abs(m->fp2_over_fp1, 0.743, 5e-4);           /* the paper's 0.743 */
    assert_abs(100.0 * m->exact.deviation, -0.6, 0.05); /* −0.6 % */
    assert_abs(m->exact.deviation, 0.73858237 / 0.74298851 - 1.0, 1e-6);
    /* Ā*2/Ā*1 = 480/648 and t̄2/t̄1 = 1.0/1.35 (Table 5) */
    assert_rel(m->exact.a2_over_a1, 480.0 / 648.0, 1e-12);
    assert_rel(m->exact.t2_over_t1, 1.0 / 1.35, 1e-12);
    assert_true(m->exact.pass);
    assert_true(m->pass);
    assert_true(m->equal_counts);
    assert_true(result.pass);
    assert_int_equal(aems_column_verdict(&result, &err), AEMS_OK);

    /* The same design fails a 0.5 % tolerance, with the deviation in the message. */
    in.tolerance = 0.005;
    assert_int_equal(aems_column_design(&in, &result, &err), AEMS_OK);
    assert_false(result.matching.pass);
    assert_false(result.pass);
    assert_int_equal(aems_column_verdict(&result, &err), AEMS_EDESIGN);
    assert_contains(err.message, "-0.59 %");
    assert_contains(err.message, "0.50 %");
}

/* The weak axis gives ratio 0.73607 (spec). */
static void test_table5_weak_ratio(void **state)
{
    (void)state;
    aems_column_input in;
    aems_column_input_table5(&in);
    set_table4_targets(&in);
    for (size_t i = 0; i < in.n_members; i++)
        in.members[i].axis = AEMS_AXIS_WEAK;
    assert_int_equal(aems_column_design(&in, &result, NULL), AEMS_OK);
    assert_rel(result.matching.exact.pcr2_over_pcr1, 0.73607, 5e-6);
}

/* Sizing: every member carries share F̄p,j / n, each region's Σ n P̄cr = F̄p,j, and so the
 * exact walls match eq. 24 exactly when both regions hold as many columns. */
static void test_sizing_targets(void **state)
{
    (void)state;
    for (int model = 0; model < 2; model++) {
        aems_column_input in;
        aems_column_input_validation(&in);
        set_table4_targets(&in);
        in.section = (aems_section_model)model;
        in.members[0].count = 2; /* k1p stands for left and right rails */
        in.members[2].count = 2;
        aems_error err;
        assert_int_equal(aems_column_design(&in, &result, &err), AEMS_OK);
        for (int i = 0; i < 4; i++) {
            const aems_member_result *m = &result.members[i];
            assert_true(m->sized);
            double want = in.members[i].share * in.fp_N[m->region - 1] / (double)m->count;
            assert_rel(m->target_pcr_N, want, 1e-12);
            assert_rel(m->pcr_N, want, 1e-9);
            assert_rel(m->fp_share, in.members[i].share, 1e-9);
            if (model == AEMS_SECTION_THIN)
                assert_int_equal(m->iterations, 0);
            else
                assert_true(m->iterations >= 1 && m->iterations <= 8);
        }
        const aems_matching_values *v = &result.matching.exact;
        assert_rel(v->pcr_total_N[0], in.fp_N[0], 1e-9);
        assert_rel(v->pcr_total_N[1], in.fp_N[1], 1e-9);
        assert_true(result.matching.equal_counts);
        assert_abs(v->deviation, 0.0, 1e-9);
        assert_true(result.pass);
    }
}

/* Count-weighted means of eq. 24 by hand, and the equal-counts flag. */
static void test_matching_means(void **state)
{
    (void)state;
    aems_member_result m[3];
    memset(m, 0, sizeof m);
    const struct { const char *name; int region; long n; double p, a, t; } d[3] = {
        {"a", 1, 2, 100.0, 4.0, 1.0}, {"b", 1, 1, 200.0, 7.0, 4.0}, {"c", 2, 3, 90.0, 3.0, 0.5},
    };
    for (int i = 0; i < 3; i++) {
        strcpy(m[i].name, d[i].name);
        m[i].region = d[i].region;
        m[i].count = d[i].n;
        m[i].pcr_N = d[i].p;
        m[i].pcr_snapped_N = d[i].p * 1.1;
        m[i].area_m2 = m[i].area_snapped_m2 = d[i].a;
        m[i].t_m = m[i].t_snapped_m = d[i].t;
    }
    const double fp[2] = {400.0, 270.0}; /* F̄p2/F̄p1 = 0.675 */
    aems_matching_result r;
    assert_int_equal(aems_matching_compute(m, 3, fp, 0.01, &r, NULL), AEMS_OK);
    /* region 1: (2·100 + 200)/3 = 133.33; region 2: 90 → 0.675 */
    assert_rel(r.exact.pcr_mean_N[0], 400.0 / 3.0, 1e-12);
    assert_rel(r.exact.pcr_mean_N[1], 90.0, 1e-12);
    assert_rel(r.exact.pcr2_over_pcr1, 0.675, 1e-12);
    assert_abs(r.exact.deviation, 0.0, 1e-12);
    assert_rel(r.exact.a2_over_a1, 3.0 / 5.0, 1e-12);  /* (2·4 + 7)/3 = 5 */
    assert_rel(r.exact.t2_over_t1, 0.5 / 2.0, 1e-12);  /* (2·1 + 4)/3 = 2 */
    assert_rel(r.exact.pcr_total_N[0], 400.0, 1e-12);
    assert_true(r.equal_counts);
    assert_true(r.exact.pass);
    /* snapped loads all ×1.1: the ratio is unchanged */
    assert_rel(r.snapped.pcr2_over_pcr1, 0.675, 1e-12);
    /* a tolerance boundary: 0.675 vs 0.7 is −3.57 % */
    const double fp2[2] = {400.0, 280.0};
    assert_int_equal(aems_matching_compute(m, 3, fp2, 0.03, &r, NULL), AEMS_OK);
    assert_rel(r.exact.deviation, 0.675 / 0.7 - 1.0, 1e-12);
    assert_false(r.pass);
    assert_int_equal(aems_matching_compute(m, 3, fp2, 0.04, &r, NULL), AEMS_OK);
    assert_true(r.pass);
    /* unequal counts are flagged */
    m[2].count = 1;
    assert_int_equal(aems_matching_compute(m, 3, fp, 0.01, &r, NULL), AEMS_OK);
    assert_false(r.equal_counts);
    /* errors: a region with no member, targets not finite */
    aems_error err;
    assert_int_equal(aems_matching_compute(m, 2, fp, 0.01, &r, &err), AEMS_EINVAL);
    assert_contains(err.message, "region 2");
    const double bad[2] = {NAN, 1.0};
    assert_int_equal(aems_matching_compute(m, 3, bad, 0.01, &r, &err), AEMS_EINVAL);
}

/* Gauges in the design: the snapped wall, its load (forward at the gauge) and its ratio. */
static void test_design_gauges(void **state)
{
    (void)state;
    aems_column_input in;
    aems_column_input_validation(&in);
    set_table4_targets(&in);
    in.gauge.kind = AEMS_GAUGE_STEP;
    in.gauge.step_m = 0.05e-3;
    aems_error err;
    assert_int_equal(aems_column_design(&in, &result, &err), AEMS_OK);
    /* k1p: 5/9 · 200.740 kN → 1.29181 mm → 1.30 mm; k2p: 74.574 kN → 0.86635 mm → 0.85 mm */
    assert_rel(result.members[0].t_m, 1.29181e-3, 5e-6);
    assert_rel(result.members[0].t_snapped_m, 1.30e-3, 1e-12);
    assert_rel(result.members[2].t_snapped_m, 0.85e-3, 1e-12);
    for (int i = 0; i < 4; i++) {
        const aems_member_result *m = &result.members[i];
        /* thin: P̄cr ∝ t at fixed ε */
        assert_rel(m->pcr_snapped_N, m->pcr_N * m->t_snapped_m / m->t_m, 1e-12);
    }
    /* snapped ratio (0.85/1.0)·74.574 / ((1.30 + 1.05)/2 ·86.33/1) → −2.92 % */
    assert_abs(result.matching.exact.deviation, 0.0, 1e-9);
    assert_abs(100.0 * result.matching.snapped.deviation, -2.92, 0.01);
    assert_false(result.matching.pass);
    assert_int_equal(aems_column_verdict(&result, &err), AEMS_EDESIGN);
    assert_contains(err.message, "-2.92 %");
    assert_contains(err.message, "gauge");
    /* mass of the tube at its gauge: ρ (bh − (b−2t)(h−2t)) l */
    double t = 1.30e-3;
    assert_rel(result.members[0].mass_kg, 7850.0 * (0.0135 - (0.09 - 2 * t) * (0.15 - 2 * t)) * 0.35,
               1e-12);
}

/* A slender member (l/ε > l/ε1) is a failed verdict naming the member, l/ε and l/ε1. */
static void test_slender_verdict(void **state)
{
    (void)state;
    aems_column_input in;
    aems_column_input_validation(&in);
    set_table4_targets(&in);
    in.members[2].l_m = 10.0; /* k2p: l/ε = 174.6 */
    aems_error err;
    assert_int_equal(aems_column_design(&in, &result, &err), AEMS_OK);
    assert_false(result.members[2].intermediate);
    assert_true(result.members[3].intermediate);
    assert_false(result.all_intermediate);
    assert_false(result.pass);
    assert_int_equal(aems_column_verdict(&result, &err), AEMS_EDESIGN);
    assert_contains(err.message, "member k2p");
    assert_contains(err.message, "174.6");
    assert_contains(err.message, "151.753");
    assert_contains(err.message, "8.693 m"); /* 151.753 · ε: the longest intermediate column */
}

/* The η rule: t/b > 0.08 with η = 1 warns; with η > 1 it does not. */
static void test_thick_wall_warning(void **state)
{
    (void)state;
    aems_column_input in;
    aems_column_input_table5(&in);
    set_table4_targets(&in);
    in.members[0].b_m = 0.015; /* t/b = 1.5/15 = 0.1 */
    assert_int_equal(aems_column_design(&in, &result, NULL), AEMS_OK);
    assert_true(result.members[0].warnings & AEMS_WARN_THICK_ETA1);
    assert_false(result.members[1].warnings & AEMS_WARN_THICK_ETA1);
    in.members[0].eta = 1.2;
    assert_int_equal(aems_column_design(&in, &result, NULL), AEMS_OK);
    assert_false(result.members[0].warnings & AEMS_WARN_THICK_ETA1);
}

/* Every unusable input: AEMS_EINVAL, a message naming member and field, a zeroed result. */
static void test_input_errors(void **state)
{
    (void)state;
    const struct { const char *what; int member; const char *expect; } cases[] = {
        {"b0", 0, "member k1p: b_m = 0"},
        {"hnan", 1, "member k1ppp: h_m = nan"},
        {"lneg", 2, "member k2p: l_m = -1"},
        {"cinf", 3, "member k2pp: c_end = inf"},
        {"eta_low", 0, "eta = 0.5"},
        {"eta_high", 0, "Su/Sy = 1.66667"},
        {"count0", 1, "member k1ppp: count = 0"},
        {"share_neg", 2, "member k2p: share = -0.1"},
        {"share_sum", 0, "shares of region 1 sum to 1.04444"},
        {"share_partial", 2, "shares of region 2"},
        {"tgiven_thick", 3, "member k2pp: given t = 45 mm"},
        {"tgiven_nan", 3, "member k2pp: given t = nan"},
        {"region3", 1, "member k1ppp: region = 3"},
        {"dup", 1, "member k1p: the name is used twice"},
        {"noname", 1, "member 2: name is empty"},
        {"region_empty", 0, "region 2 has no member"},
        {"fp_nan", 0, "fp1_N = nan"},
        {"fp2_neg", 0, "fp2_N = -5"},
        {"sy0", 0, "material: sy_Pa = 0"},
        {"su_low", 0, "su_Pa = 1e+08 is below sy_Pa"},
        {"nu", 0, "nu = 0.7"},
        {"tol", 0, "tolerance = -0.01"},
        {"gauge", 0, "gauge: step = 0"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        aems_column_input in;
        aems_column_input_validation(&in);
        set_table4_targets(&in);
        aems_member_input *m = &in.members[cases[k].member];
        const char *w = cases[k].what;
        if (!strcmp(w, "b0")) m->b_m = 0.0;
        else if (!strcmp(w, "hnan")) m->h_m = NAN;
        else if (!strcmp(w, "lneg")) m->l_m = -1.0;
        else if (!strcmp(w, "cinf")) m->c_end = INFINITY;
        else if (!strcmp(w, "eta_low")) m->eta = 0.5;
        else if (!strcmp(w, "eta_high")) m->eta = 1.7;
        else if (!strcmp(w, "count0")) m->count = 0;
        else if (!strcmp(w, "share_neg")) m->share = -0.1;
        else if (!strcmp(w, "share_sum")) m->share = 0.6;
        else if (!strcmp(w, "share_partial")) m->share = 0.0;
        else if (!strcmp(w, "tgiven_thick")) m->t_given_m = 0.045;
        else if (!strcmp(w, "tgiven_nan")) m->t_given_m = NAN;
        else if (!strcmp(w, "region3")) m->region = 3;
        else if (!strcmp(w, "dup")) strcpy(m->name, "k1p");
        else if (!strcmp(w, "noname")) m->name[0] = '\0';
        else if (!strcmp(w, "region_empty")) in.n_members = 2;
        else if (!strcmp(w, "fp_nan")) in.fp_N[0] = NAN;
        else if (!strcmp(w, "fp2_neg")) in.fp_N[1] = -5.0;
        else if (!strcmp(w, "sy0")) in.material.sy_Pa = 0.0;
        else if (!strcmp(w, "su_low")) in.material.su_Pa = 100e6;
        else if (!strcmp(w, "nu")) in.material.nu = 0.7;
        else if (!strcmp(w, "tol")) in.tolerance = -0.01;
        else if (!strcmp(w, "gauge")) in.gauge.kind = AEMS_GAUGE_STEP;
        aems_error err;
        result.n_members = 99;
        int rc = aems_column_design(&in, &result, &err);
        if (rc != AEMS_EINVAL)
            fail_msg("case %s: rc %d, want AEMS_EINVAL", w, rc);
        if (!strstr(err.message, cases[k].expect))
            fail_msg("case %s: message '%s' lacks '%s'", w, err.message, cases[k].expect);
        assert_int_equal(result.n_members, 0);
    }
}

/* A member that cannot carry its target: AEMS_EINVAL naming it and its largest load. */
static void test_cannot_carry(void **state)
{
    (void)state;
    aems_column_input in;
    aems_column_input_validation(&in);
    in.fp_N[0] = 2e7; /* k1p asked for 11.1 MN */
    in.fp_N[1] = 1e5;
    aems_error err;
    assert_int_equal(aems_column_design(&in, &result, &err), AEMS_EINVAL);
    assert_contains(err.message, "member k1p");
    assert_contains(err.message, "largest load");
    assert_contains(err.message, "3.88485e+06 N");
    assert_int_equal(result.n_members, 0);
}

/* Given and sized members mix: k1p given, the others sized. */
static void test_mixed_modes(void **state)
{
    (void)state;
    aems_column_input in;
    aems_column_input_validation(&in);
    set_table4_targets(&in);
    assert_int_equal(aems_column_find_member(&in, "k1ppp"), 1);
    assert_int_equal(aems_column_find_member(&in, "k3"), -1);
    in.members[0].t_given_m = 1.5e-3;
    assert_int_equal(aems_column_design(&in, &result, NULL), AEMS_OK);
    assert_false(result.members[0].sized);
    assert_rel(result.members[0].pcr_N, 1.29495e5, 5e-6);
    assert_true(result.members[1].sized);
    assert_rel(result.members[1].pcr_N, in.fp_N[0] * 4.0 / 9.0, 1e-9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table4_verdict),    cmocka_unit_test(test_table5_weak_ratio),
        cmocka_unit_test(test_sizing_targets),    cmocka_unit_test(test_matching_means),
        cmocka_unit_test(test_design_gauges),     cmocka_unit_test(test_slender_verdict),
        cmocka_unit_test(test_thick_wall_warning), cmocka_unit_test(test_input_errors),
        cmocka_unit_test(test_cannot_carry),      cmocka_unit_test(test_mixed_modes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
