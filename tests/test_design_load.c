/* test_design_load.c — the design-file loader: the examples against the built-in case, unit
 * conversion, and the error messages of bad files (all errors at once, FILE:LINE, element and
 * attribute named, DOCTYPE and entities refused). Run from the repository root. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "aems/design.h"
#include "aems/pipeline.h"

/* err as the one line aems prints ("FILE:LINE: error: MESSAGE" when it names a file) */
static const char *errtext(const aems_error *e)
{
    static char text[8192];
    aems_error_format(e, text, sizeof text);
    return text;
}


/* A complete small design with one placeholder %s inside <columns> for extra members and
 * one %s at the end of the root for extra sections; used to build bad variants. */
static const char *base_head =
    "<?xml version=\"1.0\"?>\n"
    "<aems-design version=\"1\">\n"                                   /* 2 */
    "  <vehicle><m1 unit=\"kg\">820</m1><rho>0.25</rho>\n"            /* 3 */
    "    <v0 unit=\"km/h\">36</v0></vehicle>\n"                       /* 4 */
    "  <springs>\n"                                                   /* 5 */
    "    <k1><lc unit=\"mm\">350</lc><p>0.01</p><q>0.015</q><s>3</s></k1>\n" /* 6 */
    "    <k2><lc unit=\"m\">0.75</lc><p>0.02</p><q>0.025</q><s>3</s></k2>\n" /* 7 */
    "  </springs>\n"                                                  /* 8 */
    "  <energy><r>1.6</r><gamma>1.2</gamma></energy>\n"               /* 9 */
    "  <columns>\n"                                                   /* 10 */
    "    <material><yield unit=\"MPa\">180</yield><modulus unit=\"GPa\">210</modulus></material>\n"
    "    <member name=\"k1p\" region=\"1\"><b unit=\"mm\">90</b><h unit=\"mm\">150</h></member>\n"
    "    <member name=\"k2p\" region=\"2\"><b unit=\"mm\">90</b><h unit=\"mm\">150</h></member>\n";
static const char *base_tail = "  </columns>\n</aems-design>\n";

static int load_text(const char *text, aems_design *d, aems_design_diags *g, aems_error *e)
{
    return aems_design_load_memory("t.xml", text, strlen(text), d, g, e);
}

/* the base with `members` inserted before </columns> */
static char *with_members(const char *members)
{
    size_t n = strlen(base_head) + strlen(members) + strlen(base_tail) + 1;
    char *s = malloc(n);
    assert_non_null(s);
    snprintf(s, n, "%s%s%s", base_head, members, base_tail);
    return s;
}

/* assert that some diagnostic has this line and contains `part` */
static void assert_diag(const aems_design_diags *g, int line, const char *part)
{
    for (size_t i = 0; i < g->n; i++)
        if (g->items[i].line == line && strstr(g->items[i].message, part))
            return;
    for (size_t i = 0; i < g->n; i++)
        print_message("  diag %d: %s\n", g->items[i].line, g->items[i].message);
    fail_msg("no diagnostic at line %d containing '%s'", line, part);
}

/* the base (no extra members) with the first `from` replaced by `to`, and `tail` (whole
 * sections, in schema order after <columns>) before </aems-design> */
static char *variant(const char *from, const char *to, const char *tail)
{
    char *b = with_members("");
    size_t n = strlen(b) + strlen(to) + strlen(tail) + 1;
    char *s = malloc(n);
    assert_non_null(s);
    const char *at = from ? strstr(b, from) : NULL;
    if (from)
        assert_non_null(at);
    size_t head = at ? (size_t)(at - b) : strlen(b) - strlen("</aems-design>\n");
    size_t skip = at ? strlen(from) : 0;
    if (at) {
        /* replace, then put `tail` before </aems-design> */
        char *mid = malloc(n);
        assert_non_null(mid);
        snprintf(mid, n, "%.*s%s%s", (int)head, b, to, at + skip);
        size_t end = strlen(mid) - strlen("</aems-design>\n");
        snprintf(s, n, "%.*s%s</aems-design>\n", (int)end, mid, tail);
        free(mid);
    } else {
        snprintf(s, n, "%.*s%s</aems-design>\n", (int)head, b, tail);
    }
    free(b);
    return s;
}

/* the diagnostics are in line order and there are exactly `n` of them */
static void assert_sorted_count(const aems_design_diags *g, size_t n)
{
    for (size_t i = 0; i < g->n; i++)
        print_message("  diag %d: %s\n", g->items[i].line, g->items[i].message);
    assert_int_equal(g->n, n);
    for (size_t i = 1; i < g->n; i++)
        assert_true(g->items[i - 1].line <= g->items[i].line);
}

/* Schema errors do not hide the value and cross-field errors of elements that parsed:
 * rho = "abc" (schema) and m1 = -820 (value); an unknown unit (schema) and q < p (cross-field);
 * each once, in line order, and nothing about the values the schema refused. */
static void test_schema_errors_do_not_hide_value_errors(void **state)
{
    (void)state;
    char *s = with_members("");
    char *t = strstr(s, "<m1 unit=\"kg\">820</m1><rho>0.25</rho>");
    assert_non_null(t);
    memcpy(t, "<m1 unit=\"kg\">-82</m1><rho>abcd</rho>", strlen("<m1 unit=\"kg\">820</m1><rho>0.25</rho>"));
    char *u = strstr(s, "km/h");
    memcpy(u, "km/y", 4);
    char *q = strstr(s, "<p>0.01</p>");
    memcpy(q, "<p>0.02</p>", 11);
    aems_design d;
    aems_design_diags g;
    aems_error e;
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_EPARSE);
    free(s);
    assert_diag(&g, 3, "Element 'rho': the value 'abcd' is not a finite number");
    assert_diag(&g, 3, "element 'm1': -82 kg must be > 0");
    assert_diag(&g, 4, "Element 'v0', attribute 'unit'");
    assert_diag(&g, 6, "element 'k1', element 'q': q = 0.015 must be greater than p = 0.02");
    /* no repeat of the schema's rho and unit errors, no follow-up from the unusable values */
    assert_sorted_count(&g, 4);
    assert_non_null(strstr(errtext(&e), "t.xml:3: error: "));
}

/* A missing child the schema reports is not reported again; a member list the schema cut
 * short gives no "region has no member" or share-sum follow-ups. */
static void test_schema_missing_not_repeated(void **state)
{
    (void)state;
    char *s = variant("<material><yield unit=\"MPa\">180</yield><modulus unit=\"GPa\">210</modulus></material>",
                      "<section>thin</section>", "");
    aems_design d;
    aems_design_diags g;
    aems_error e;
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_EPARSE);
    free(s);
    assert_diag(&g, 11, "Element 'section': This element is not expected");
    assert_sorted_count(&g, 1);
}

/* Sizes that would run for ever are refused by the loader at their element's line: the
 * history samples (t-end / history-interval > 1e7, 10 kHz record t-end / 1e-4 s > 1e7),
 * the sweep's points (> 1e7), and the shell size (< 0.1 mm). */
static void test_size_limits_at_their_line(void **state)
{
    (void)state;
    aems_design d;
    aems_design_diags g;
    aems_error e;
    /* 0.1 s / 1e-9 s = 1e8 history samples; history-interval on line 15 */
    char *s = variant(NULL, "", "  <output><history-interval unit=\"s\">1e-9</history-interval></output>\n");
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_EPARSE);
    free(s);
    assert_diag(&g, 15, "element 'history-interval': 1e-9 s gives 1e+08 samples over t-end = 0.1 s");
    assert_diag(&g, 15, "at least 1e-08 s");
    assert_sorted_count(&g, 1);
    /* t-end 2000 s: past the 1000 s a time may have (it would mean 2e7 samples at 10 kHz) */
    s = variant("  <energy><r>1.6</r><gamma>1.2</gamma></energy>\n",
                "  <energy><r>1.6</r><gamma>1.2</gamma></energy>\n"
                "  <simulation><t-end unit=\"s\">2000</t-end></simulation>\n", "");
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_EPARSE);
    free(s);
    assert_diag(&g, 10, "element 't-end': 2000 s is too large: a time may be at most 1000 s");
    assert_sorted_count(&g, 1);
    /* 1000 r x 1000 gamma x 11 rho = 1.1e7 points; <sweep> on line 10 */
    s = variant("  <energy><r>1.6</r><gamma>1.2</gamma></energy>\n",
                "  <sweep><r from=\"0.001\" to=\"1\" step=\"0.001\"/>"
                "<gamma from=\"0.001\" to=\"1\" step=\"0.001\"/>"
                "<rho from=\"0.2\" to=\"0.3\" step=\"0.01\"/></sweep>\n", "");
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_EPARSE);
    free(s);
    assert_diag(&g, 9, "element 'sweep': 1000 x 1000 x 11 x 1 = 1.1e+07 points");
    assert_sorted_count(&g, 1);
    /* 0.05 mm shells */
    s = variant(NULL, "", "  <export><element-size unit=\"mm\">0.05</element-size></export>\n");
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_EPARSE);
    free(s);
    assert_diag(&g, 15, "element 'element-size': 0.05 mm must be at least 0.1 mm");
    assert_sorted_count(&g, 1);
    /* exactly at the limits: accepted */
    s = variant(NULL, "", "  <export><element-size unit=\"mm\">0.1</element-size></export>\n"
                          "  <output><history-interval unit=\"s\">1e-8</history-interval></output>\n");
    if (load_text(s, &d, &g, &e) != AEMS_OK)
        fail_msg("%s", e.message);
    free(s);
}

/* Members that one tube of the layout joins must share b and h: the loader says so at the
 * line of the member behind the first one of the tube (front-half: tube 'lower' runs k2p,
 * then k1p, front to rear). */
static void test_tube_section_mismatch(void **state)
{
    (void)state;
    char *s = variant("<member name=\"k2p\" region=\"2\"><b unit=\"mm\">90</b>",
                      "<member name=\"k2p\" region=\"2\"><b unit=\"mm\">80</b>", "");
    aems_design d;
    aems_design_diags g;
    aems_error e;
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_EPARSE);
    free(s);
    assert_diag(&g, 12, "member 'k1p' is 90 x 150 mm but 'k2p' (line 13) is 80 x 150 mm, and "
                        "tube 'lower' of layout 'front-half' joins them: the members of one "
                        "tube must share b and h");
    assert_sorted_count(&g, 1);
}

/* The design's solver options are the LMS stage's defaults (rtol 1e-10), in a file without
 * <rtol> and in the built-in case alike (examples/paper-validation.xml gives 1e-10 too). */
static void test_lms_options_follow_lms_default(void **state)
{
    (void)state;
    aems_lms_options o;
    aems_lms_options_default(&o);
    assert_true(o.rtol == 1e-10);
    aems_design d;
    aems_design_init(&d);
    assert_true(d.lms_options.rtol == o.rtol);
    assert_true(d.lms_options.atol_scale == o.atol_scale);
    assert_int_equal(d.lms_options.max_steps, o.max_steps);
    assert_int_equal(d.lms_options.method, o.method);
    aems_design_default(&d);
    assert_true(d.lms_options.rtol == o.rtol);
    char *s = with_members("");
    aems_design_diags g;
    aems_error e;
    if (load_text(s, &d, &g, &e) != AEMS_OK)
        fail_msg("%s", e.message);
    free(s);
    assert_true(d.lms_options.rtol == o.rtol);
}

static void test_base_loads_and_converts(void **state)
{
    (void)state;
    char *s = with_members("");
    aems_design d;
    aems_design_diags g;
    aems_error e;
    int rc = load_text(s, &d, &g, &e);
    if (rc != AEMS_OK)
        fail_msg("%s", e.message);
    free(s);
    assert_true(d.lms.v0_m_per_s == 10.0);        /* 36 km/h */
    assert_true(d.lms.spring[0].lc_m == 0.35);    /* 350 mm, exactly the literal */
    assert_true(d.lms.m1_kg == 820.0);
    assert_true(d.columns.material.sy_Pa == 180e6);
    assert_true(d.columns.material.e_Pa == 210e9);
    assert_true(d.columns.members[0].b_m == 0.09);
    assert_true(d.columns.members[0].l_m == 0.35); /* default: Lc of region 1 */
    assert_true(d.columns.members[1].l_m == 0.75);
    assert_true(d.columns.members[0].share == 1.0);
    assert_int_equal(d.swept, 0);
    /* defaults of a file that leaves them out */
    assert_true(d.lms.t_end_s == 0.1);
    assert_true(d.lms.e_restitution == 0.5);
    assert_int_equal(d.columns.section, AEMS_SECTION_EXACT);
    assert_int_equal(d.columns.axis, AEMS_AXIS_WEAK);
    assert_true(d.columns.matching_tolerance == 0.01);
    assert_int_equal(d.export_.formats, AEMS_FORMAT_ALL);
}

/* One vocabulary (issue 11 item 6): the deck unit system is an enum from load time on (an
 * alias reads as its system), and a member name of 40 characters reaches the column design
 * whole (the column layer's names were cut at 31 characters, the design's at 63). */
static void test_one_vocabulary(void **state)
{
    (void)state;
    static const char long_name[] = "k1p_a_member_name_of_forty_characters_xx";
    assert_int_equal(strlen(long_name), 40);
    char to[64];
    snprintf(to, sizeof to, "name=\"%s\"", long_name);
    char *s = variant("name=\"k1p\"", to, "  <export><units>mm-s-t-N-MPa</units></export>\n");
    static aems_design d;
    aems_design_diags g;
    aems_error e;
    int rc = load_text(s, &d, &g, &e);
    free(s);
    if (rc != AEMS_OK)
        fail_msg("%s", g.n ? g.items[0].message : e.message);
    assert_int_equal(d.export_.units, AEMS_UNITS_MM_S_TONNE);
    assert_string_equal(aems_units_name(d.export_.units), "mm-s-tonne");
    assert_string_equal(d.columns.members[0].name, long_name);
    aems_lms_tuning t;
    memset(&t, 0, sizeof t);
    static aems_column_input in;
    aems_pipeline_column_input(&d, &t, &in);
    assert_string_equal(in.members[0].name, long_name);
    assert_int_equal(in.section, d.columns.section);
    assert_string_equal(aems_section_model_name(in.section), "exact");
    assert_string_equal(aems_axis_name(in.members[0].axis), "weak");
    assert_string_equal(aems_gauge_round_name(AEMS_ROUND_UP), "up");
    assert_string_equal(aems_gauge_kind_name(AEMS_GAUGE_LIST), "list");
    assert_string_equal(aems_axis_name(7), "?");
}

/* The built-in default case is the paper-validation example, field for field. */
static void test_validation_example_is_default(void **state)
{
    (void)state;
    aems_design a, b;
    aems_error e;
    int rc = aems_design_load_file("examples/paper-validation.xml", &a, NULL, &e);
    if (rc != AEMS_OK)
        fail_msg("%s", e.message);
    aems_design_default(&b);
    assert_string_equal(a.title, b.title);
    assert_memory_equal(&a.lms, &b.lms, sizeof a.lms);
    assert_memory_equal(&a.lms_options, &b.lms_options, sizeof a.lms_options);
    assert_memory_equal(&a.sweep, &b.sweep, sizeof a.sweep);
    assert_int_equal(a.swept, b.swept);
    assert_int_equal(a.columns.n_members, 4);
    for (size_t i = 0; i < 4; i++)
        a.columns.members[i].line = 0; /* the file's lines; the built-in has none */
    assert_memory_equal(&a.columns, &b.columns, sizeof a.columns);
    assert_memory_equal(&a.export_, &b.export_, sizeof a.export_);
    assert_memory_equal(&a.output, &b.output, sizeof a.output);
    assert_true(a.columns.members[0].t_m == 1.5e-3);
    assert_true(a.columns.gauge.step_m == 0.05e-3);
}

/* Table 2 grid: r 0.3..3.0 step 0.1 (28 points), gamma 0.6..1.6 step 0.1 (11 points). */
static void test_preliminary_example_sweeps(void **state)
{
    (void)state;
    aems_design d;
    aems_error e;
    int rc = aems_design_load_file("examples/paper-preliminary.xml", &d, NULL, &e);
    if (rc != AEMS_OK)
        fail_msg("%s", e.message);
    assert_int_equal(d.swept, 1);
    assert_int_equal(d.sweep.r.n, 28);
    assert_int_equal(d.sweep.gamma.n, 11);
    assert_true(d.sweep.r.values[13] == 1.6);  /* 0.3 + 13 * 0.1, rounded to the decimal */
    assert_true(d.sweep.r.values[27] == 3.0);
    assert_true(d.sweep.gamma.values[6] == 1.2);
    assert_int_equal(d.sweep.rho.n, 1);
    assert_true(d.lms.spring[0].lc_m == 0.25 && d.lms.spring[1].lc_m == 0.25);
    assert_true(d.lms.t_end_s == 0.1);
    assert_true(d.sweep.criteria.max_decel_filtered_g == 30.0);
}

/* Several errors in one file are all reported, each with its line and names. */
static void test_all_errors_at_once(void **state)
{
    (void)state;
    char *s = with_members(
        "    <member name=\"k1x\" region=\"1\"><b unit=\"inch\">3</b><h unit=\"mm\">1o0</h></member>\n" /* 14 */
        "    <member name=\"k2x\" region=\"2\" colour=\"red\"><b unit=\"mm\">90</b><h unit=\"mm\">150</h></member>\n" /* 15 */
        "    <widget/>\n"); /* 16 */
    aems_design d;
    aems_design_diags g;
    aems_error e;
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_EPARSE);
    free(s);
    assert_true(g.n >= 4);
    assert_diag(&g, 14, "Element 'b', attribute 'unit'");
    assert_diag(&g, 14, "'inch'");
    assert_diag(&g, 14, "Element 'h': the value '1o0' is not a finite number");
    assert_diag(&g, 15, "attribute 'colour'");
    assert_diag(&g, 16, "Element 'widget'");
    assert_non_null(strstr(errtext(&e), "t.xml:14: error: "));
}

/* Value errors after the schema: ranges, p < q, shares, member length, mixed thickness. */
static void test_value_errors(void **state)
{
    (void)state;
    const char *bad =
        "<?xml version=\"1.0\"?>\n"
        "<aems-design version=\"1\">\n"
        "  <vehicle><m1 unit=\"kg\">-820</m1><rho>0.25</rho><v0 unit=\"m/s\">10</v0></vehicle>\n" /* 3 */
        "  <springs>\n"
        "    <k1><lc unit=\"m\">0.35</lc><p>0.02</p><q>0.015</q><s>1</s></k1>\n"              /* 5 */
        "    <k2><lc unit=\"m\">0.75</lc><p>0.02</p><q>0.025</q><s>3</s></k2>\n"
        "  </springs>\n"
        "  <energy><r>1.6</r><gamma>1.2</gamma></energy>\n"
        "  <columns>\n"
        "    <material><yield unit=\"MPa\">180</yield><modulus unit=\"GPa\">210</modulus></material>\n"
        "    <member name=\"k1p\" region=\"1\"><b unit=\"mm\">90</b><h unit=\"mm\">150</h><share>0.5</share></member>\n" /* 11 */
        "    <member name=\"k1q\" region=\"1\"><b unit=\"mm\">90</b><h unit=\"mm\">150</h><share>0.4</share></member>\n"
        "    <member name=\"k2p\" region=\"2\"><b unit=\"mm\">90</b><h unit=\"mm\">150</h><l unit=\"m\">0.8</l></member>\n" /* 13 */
        "  </columns>\n"
        "</aems-design>\n";
    aems_design d;
    aems_design_diags g;
    assert_int_equal(load_text(bad, &d, &g, NULL), AEMS_EPARSE);
    assert_diag(&g, 3, "element 'm1': -820 kg must be > 0");
    assert_diag(&g, 5, "element 'k1', element 's': 1 must be > 1");
    assert_diag(&g, 5, "element 'k1', element 'q': q = 0.015 must be greater than p = 0.02");
    /* cross-field rules run only once the values are clean */
    const char *bad2 =
        "<?xml version=\"1.0\"?>\n"
        "<aems-design version=\"1\">\n"
        "  <vehicle><m1 unit=\"kg\">820</m1><rho>0.25</rho><v0 unit=\"m/s\">10</v0></vehicle>\n"
        "  <springs>\n"
        "    <k1><lc unit=\"m\">0.35</lc><p>0.01</p><q>0.015</q><s>3</s></k1>\n"
        "    <k2><lc unit=\"m\">0.75</lc><p>0.02</p><q>0.025</q><s>3</s></k2>\n"
        "  </springs>\n"
        "  <energy><r>1.6</r><gamma>1.2</gamma></energy>\n"
        "  <columns>\n"
        "    <material><yield unit=\"MPa\">180</yield><modulus unit=\"GPa\">210</modulus></material>\n"
        "    <member name=\"k1p\" region=\"1\"><b unit=\"mm\">90</b><h unit=\"mm\">150</h><share>0.5</share></member>\n" /* 11 */
        "    <member name=\"k1q\" region=\"1\"><b unit=\"mm\">90</b><h unit=\"mm\">150</h><share>0.4</share></member>\n"
        "    <member name=\"k2p\" region=\"2\"><b unit=\"mm\">90</b><h unit=\"mm\">150</h><l unit=\"m\">0.8</l></member>\n" /* 13 */
        "  </columns>\n"
        "</aems-design>\n";
    assert_int_equal(load_text(bad2, &d, &g, NULL), AEMS_EPARSE);
    assert_int_equal(g.n, 2);
    assert_diag(&g, 11, "shares of region 1 sum to 0.9, not 1");
    assert_diag(&g, 13, "member 'k2p' is 0.8 m long, longer than the crushable length Lc2 = "
                        "0.75 m");
}

/* Issue 16: <export><motion> is axial by default, free when asked; another word is an error at
 * its line naming the element (the schema's enumeration), exit 2 in the CLI. */
static void test_motion(void **state)
{
    (void)state;
    aems_design d;
    aems_design_diags g;
    aems_error e;
    char *s = variant(NULL, "", "");
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_OK);
    assert_int_equal(d.export_.motion, 0);
    assert_int_equal(d.export_.trigger, 0);
    free(s);
    s = variant(NULL, "", "  <export><motion>free</motion></export>\n");
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_OK);
    assert_int_equal(d.export_.motion, 1);
    free(s);
    s = variant(NULL, "", "  <export><motion>axial</motion></export>\n");
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_OK);
    assert_int_equal(d.export_.motion, 0);
    free(s);
    /* and the trigger (issue 16): none by default, dents when asked, another word refused */
    s = variant(NULL, "", "  <export><trigger>dents</trigger></export>\n");
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_OK);
    assert_int_equal(d.export_.trigger, 1);
    free(s);
    s = variant(NULL, "", "  <export><trigger>notch</trigger></export>\n");
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_EPARSE);
    assert_true(g.n >= 1 && strstr(g.items[0].message, "trigger"));
    free(s);
    s = variant(NULL, "", "  <export><motion>sideways</motion></export>\n");
    int line = 1;
    for (const char *c = s; c < strstr(s, "<export>"); c++)
        line += *c == '\n';
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_EPARSE);
    assert_diag(&g, line, "motion");
    free(s);
}

/* Issue 16: <material> gives the FE decks' flow curve (pairs plastic strain, stress in the
 * unit given) and Cowper–Symonds constants; not given: none (the pipeline's 3-point curve
 * and mild steel's D 40.4, q 5). Errors at the element's line: an odd count, a first point
 * other than (0, yield), a strain that does not rise or a stress that falls. */
static void test_flow_curve(void **state)
{
    (void)state;
    aems_design d;
    aems_design_diags g;
    aems_error e;
    const char *mod = "<modulus unit=\"GPa\">210</modulus>";
    char *s = variant(NULL, "", "");
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_OK);
    assert_int_equal(d.columns.material.n_flow, 0);
    assert_true(d.columns.material.fe_rate_d_per_s == 0 && d.columns.material.fe_rate_q == 0);
    free(s);
    s = variant(mod, "<modulus unit=\"GPa\">210</modulus><flow-curve unit=\"GPa\">0 0.18 "
                "0.05 0.24 0.5 0.3</flow-curve><rate-d unit=\"1/s\">6844</rate-d>"
                "<rate-q>3.91</rate-q>", "");
    assert_int_equal(load_text(s, &d, &g, &e), AEMS_OK);
    const aems_design_material *m = &d.columns.material;
    assert_int_equal(m->n_flow, 3);
    assert_true(m->flow_eps[1] == 0.05 && m->flow_eps[2] == 0.5);
    assert_true(m->flow_sig_Pa[0] == 180e6 && fabs(m->flow_sig_Pa[1] - 240e6) < 1e-3 &&
                fabs(m->flow_sig_Pa[2] - 300e6) < 1e-3);
    assert_true(m->fe_rate_d_per_s == 6844 && m->fe_rate_q == 3.91);
    free(s);
    static const char *const bad[][2] = {
        {"0 180 0.1", "need 2 to 8 pairs"},
        {"0 200 0.1 300", "the first point must be (0, the yield strength 180 MPa)"},
        {"0 180 0.2 300 0.1 310", "point 3 (0.1, 310 MPa) must have a larger strain"},
        {"0 180 0.2 300 0.3 290", "point 3 (0.3, 290 MPa) must have a larger strain and no "
                                  "smaller stress"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char to[200];
        snprintf(to, sizeof to, "%s<flow-curve unit=\"MPa\">%s</flow-curve>", mod, bad[i][0]);
        s = variant(mod, to, "");
        int line = 1;
        for (const char *c = s; c < strstr(s, "<flow-curve"); c++)
            line += *c == '\n';
        assert_int_equal(load_text(s, &d, &g, &e), AEMS_EPARSE);
        assert_diag(&g, line, bad[i][1]);
        free(s);
    }
}

/* A DOCTYPE is refused before any entity is read; no file outside is opened. */
static void test_doctype_and_entities_refused(void **state)
{
    (void)state;
    const char *xxe =
        "<?xml version=\"1.0\"?>\n"
        "<!DOCTYPE aems-design [ <!ENTITY x SYSTEM \"file:///etc/passwd\"> ]>\n"
        "<aems-design version=\"1\"><title>&x;</title></aems-design>\n";
    aems_design d;
    aems_design_diags g;
    aems_error e;
    assert_int_equal(load_text(xxe, &d, &g, &e), AEMS_EPARSE);
    assert_diag(&g, 2, "DOCTYPE");
    assert_null(strstr(d.title, "root"));
    const char *bomb =
        "<?xml version=\"1.0\"?>\n<!DOCTYPE a [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b "
        "\"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\">]>\n<aems-design version=\"1\">&b;</aems-design>\n";
    assert_int_equal(load_text(bomb, &d, &g, &e), AEMS_EPARSE);
    assert_diag(&g, 2, "DOCTYPE");
    /* an undeclared entity without a DOCTYPE is a well-formedness error */
    const char *undeclared = "<?xml version=\"1.0\"?>\n<aems-design version=\"1\">\n"
                             "<title>&x;</title></aems-design>\n";
    assert_int_equal(load_text(undeclared, &d, &g, &e), AEMS_EPARSE);
    assert_diag(&g, 3, "Entity 'x' not defined");
}

static void test_malformed_and_wrong_root(void **state)
{
    (void)state;
    aems_design d;
    aems_design_diags g;
    aems_error e;
    const char *broken = "<?xml version=\"1.0\"?>\n<aems-design version=\"1\">\n<vehicle>\n"
                         "</aems-design>\n";
    assert_int_equal(load_text(broken, &d, &g, &e), AEMS_EPARSE);
    assert_diag(&g, 4, "mismatch");
    assert_non_null(strstr(errtext(&e), "t.xml:4: error: "));
    const char *root = "<?xml version=\"1.0\"?>\n<design version=\"1\"/>\n";
    assert_int_equal(load_text(root, &d, &g, &e), AEMS_EPARSE);
    assert_diag(&g, 2, "Element 'design'");
    assert_int_equal(load_text("", &d, &g, &e), AEMS_EPARSE);
    assert_true(g.n >= 1);
}

static void test_sweep_without_energy(void **state)
{
    (void)state;
    const char *s =
        "<?xml version=\"1.0\"?>\n"
        "<aems-design version=\"1\">\n"
        "  <vehicle><m1 unit=\"t\">0.82</m1><rho>25</rho><v0 unit=\"mm/ms\">10</v0></vehicle>\n"
        "  <springs>\n"
        "    <k1><lc unit=\"cm\">35</lc><p>1 </p><q>1.5</q><s>3</s></k1>\n"
        "    <k2><lc unit=\"m\">0.75</lc><p>0.02</p><q>0.025</q><s>3</s></k2>\n"
        "  </springs>\n"
        "  <sweep><r values=\"1.2 1.6\"/><gamma from=\"1\" to=\"1.2\" step=\"0.1\"/>\n" /* 8 */
        "    <v0 unit=\"km/h\" values=\"18 36\"/></sweep>\n"
        "  <columns>\n"
        "    <material><yield unit=\"N/mm2\">180</yield><modulus unit=\"GPa\">210</modulus></material>\n"
        "    <member name=\"k1p\" region=\"1\"><b unit=\"mm\">90</b><h unit=\"mm\">150</h></member>\n"
        "    <member name=\"k2p\" region=\"2\"><b unit=\"mm\">90</b><h unit=\"mm\">150</h></member>\n"
        "  </columns>\n"
        "</aems-design>\n";
    aems_design d;
    aems_design_diags g;
    /* p = 1 and q = 1.5 lie outside (0, 1) */
    assert_int_equal(load_text(s, &d, &g, NULL), AEMS_EPARSE);
    assert_diag(&g, 5, "element 'k1', element 'p': 1 must lie strictly between 0 and 1");
    assert_diag(&g, 5, "element 'k1', element 'q': 1.5 must lie strictly between 0 and 1");
    char fixed[4096];
    snprintf(fixed, sizeof fixed, "%s", s);
    char *p = strstr(fixed, "<p>1 </p><q>1.5</q>");
    memcpy(p, "<p>.1</p><q>.15</q>", strlen("<p>.1</p><q>.15</q>"));
    aems_error e;
    int rc = load_text(fixed, &d, &g, &e);
    if (rc != AEMS_OK)
        fail_msg("%s", e.message);
    assert_int_equal(d.swept, 1);
    assert_int_equal(d.sweep.r.n, 2);
    assert_int_equal(d.sweep.gamma.n, 3);
    assert_true(d.sweep.gamma.values[2] == 1.2);
    assert_int_equal(d.sweep.v0_m_per_s.n, 2);
    assert_true(d.sweep.v0_m_per_s.values[1] == 10.0);
    assert_true(d.lms.m1_kg == 820.0);
    assert_true(d.lms.r == 1.2 && d.lms.gamma == 1.0);
}

/* A missing r (no <energy>, no sweep) names what to add. */
static void test_missing_r(void **state)
{
    (void)state;
    char *s = with_members("");
    char *e9 = strstr(s, "<energy>");
    memcpy(e9, "<!--", 4);
    char *end = strstr(e9, "</energy>");
    memcpy(end + 6, "-->", 3);
    aems_design d;
    aems_design_diags g;
    assert_int_equal(load_text(s, &d, &g, NULL), AEMS_EPARSE);
    free(s);
    assert_diag(&g, 2, "r is missing: give <energy><r> or a range in <sweep><r>");
    assert_diag(&g, 2, "gamma is missing");
}

static void test_file_errors(void **state)
{
    (void)state;
    aems_design d;
    aems_design_diags g;
    aems_error e;
    assert_int_equal(aems_design_load_file("tests/no-such-design.xml", &d, &g, &e), AEMS_EIO);
    assert_non_null(strstr(errtext(&e), "tests/no-such-design.xml: error: cannot open"));
    /* too large: refused before parsing */
    size_t n = AEMS_DESIGN_FILE_MAX + 10;
    char *big = malloc(n);
    assert_non_null(big);
    memset(big, ' ', n);
    assert_int_equal(aems_design_load_memory("big.xml", big, n, &d, &g, &e), AEMS_EPARSE);
    free(big);
    assert_diag(&g, 1, "more than the 4194304 a design file may hold");
}


/* The paper's file with `from` replaced by `to` (the first occurrence). */
static char *example_with(const char *from, const char *to)
{
    FILE *fp = fopen("examples/paper-validation.xml", "rb");
    assert_non_null(fp);
    static char in[16384];
    size_t n = fread(in, 1, sizeof in - 1, fp);
    fclose(fp);
    in[n] = '\0';
    const char *at = strstr(in, from);
    assert_non_null(at);
    size_t len = n - strlen(from) + strlen(to) + 1;
    char *out = malloc(len);
    assert_non_null(out);
    snprintf(out, len, "%.*s%s%s", (int)(at - in), in, to, at + strlen(from));
    return out;
}

/* "V000...0" with `zeros` zeros after the text v (a longer spelling of the same number). */
static char *padded(const char *v, size_t zeros)
{
    char *s = malloc(strlen(v) + zeros + 1);
    assert_non_null(s);
    strcpy(s, v);
    memset(s + strlen(v), '0', zeros);
    s[strlen(v) + zeros] = '\0';
    return s;
}

/* Issue 12 F03, F04, F19: long number text is read whole, never cut (3.5 m was read as
 * 0.35 m at 128 characters, r from 1.6 as 0.16 at 64, a values list lost its tail at 8192,
 * count "0...01" was 0 at 32). */
static void test_long_numbers_read_whole(void **state)
{
    (void)state;
    static aems_design d;
    static aems_design_diags diags;
    char buf[2048];
    aems_error e;
    /* lc = 3.5000...0 m (200 characters) */
    char *num = padded("3.5", 197);
    snprintf(buf, sizeof buf, "<lc unit=\"m\">%s</lc>", num);
    char *x = example_with("<lc unit=\"m\">0.35</lc>", buf);
    assert_int_equal(aems_design_load_memory("lc.xml", x, strlen(x), &d, &diags, &e), AEMS_OK);
    assert_true(d.lms.spring[0].lc_m == 3.5);
    free(x);
    free(num);
    /* m1 = 0.82000...0 kg: the same 0.82 kg */
    num = padded("0.82", 300);
    snprintf(buf, sizeof buf, "<m1 unit=\"kg\">%s</m1>", num);
    x = example_with("<m1 unit=\"kg\">820</m1>", buf);
    assert_int_equal(aems_design_load_memory("m1.xml", x, strlen(x), &d, &diags, &e), AEMS_OK);
    assert_true(d.lms.m1_kg == 0.82);
    free(x);
    free(num);
    /* a sweep range whose from is 1.6 spelt with 100 characters, and a values list of 801
     * values (about 13 000 characters) */
    num = padded("1.6", 97);
    snprintf(buf, sizeof buf, "</energy><sweep><r from=\"%s\" to=\"1.7\" step=\"0.1\"/></sweep>",
             num);
    x = example_with("<r>1.6</r>", "");
    char *y = malloc(strlen(x) + 64000);
    assert_non_null(y);
    const char *cut = strstr(x, "</energy>");
    assert_non_null(cut);
    sprintf(y, "%.*s%s%s", (int)(cut - x), x, buf, cut + strlen("</energy>"));
    assert_int_equal(aems_design_load_memory("r.xml", y, strlen(y), &d, &diags, &e), AEMS_OK);
    assert_int_equal(d.sweep.r.n, 2);
    assert_true(d.sweep.r.values[0] == 1.6);
    free(num);
    char list[16384] = "";
    size_t used = 0;
    for (int i = 0; i < 801; i++)
        used += (size_t)snprintf(list + used, sizeof list - used, "%s%.15f", i ? " " : "",
                                 1.6 + i * 0.001125);
    assert_true(used > 8192 && used < sizeof list);
    snprintf(buf, sizeof buf, "%s", "");
    char *z = malloc(strlen(x) + sizeof list + 256);
    assert_non_null(z);
    sprintf(z, "%.*s</energy><sweep><r values=\"%s\"/></sweep>%s", (int)(cut - x), x, list,
            cut + strlen("</energy>"));
    assert_int_equal(aems_design_load_memory("v.xml", z, strlen(z), &d, &diags, &e), AEMS_OK);
    assert_int_equal(d.sweep.r.n, 801);
    assert_true(fabs(d.sweep.r.values[800] - (1.6 + 800 * 0.001125)) < 1e-12);
    free(z);
    free(y);
    free(x);
    /* count="0...01" (40 characters) is 1 */
    x = example_with("<member name=\"k1p\" region=\"1\">",
                     "<member name=\"k1p\" region=\"0000000000000000000000000000000000000001\" "
                     "count=\"0000000000000000000000000000000000000001\">");
    assert_int_equal(aems_design_load_memory("c.xml", x, strlen(x), &d, &diags, &e), AEMS_OK);
    assert_int_equal(d.columns.members[0].count, 1);
    assert_int_equal(d.columns.members[0].region, 1);
    free(x);
}

/* F02: CR-only line ends count as line ends (the error is on line 9, not 1); F19: UTF-32 is
 * named, not "Document is empty". */
static void test_cr_line_ends_and_utf32(void **state)
{
    (void)state;
    static aems_design d;
    aems_error e;
    char *x = example_with("<m1 unit=\"kg\">820</m1>", "<m1 unit=\"kg\">-1</m1>");
    for (char *c = x; *c; c++)
        if (*c == '\n')
            *c = '\r';
    assert_int_equal(aems_design_load_memory("cr.xml", x, strlen(x), &d, NULL, &e), AEMS_EPARSE);
    assert_int_equal(e.line, 9);
    free(x);
    const char utf32[] = {'\xff', '\xfe', 0, 0, '<', 0, 0, 0, 'a', 0, 0, 0};
    assert_int_equal(aems_design_load_memory("u.xml", utf32, sizeof utf32, &d, NULL, &e),
                     AEMS_EPARSE);
    assert_non_null(strstr(e.message, "UTF-32"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_long_numbers_read_whole),
        cmocka_unit_test(test_cr_line_ends_and_utf32),
        cmocka_unit_test(test_base_loads_and_converts),
        cmocka_unit_test(test_one_vocabulary),
        cmocka_unit_test(test_validation_example_is_default),
        cmocka_unit_test(test_preliminary_example_sweeps),
        cmocka_unit_test(test_all_errors_at_once),
        cmocka_unit_test(test_value_errors), cmocka_unit_test(test_motion),
        cmocka_unit_test(test_flow_curve),
        cmocka_unit_test(test_doctype_and_entities_refused),
        cmocka_unit_test(test_malformed_and_wrong_root),
        cmocka_unit_test(test_sweep_without_energy),
        cmocka_unit_test(test_missing_r),
        cmocka_unit_test(test_file_errors),
        cmocka_unit_test(test_schema_errors_do_not_hide_value_errors),
        cmocka_unit_test(test_schema_missing_not_repeated),
        cmocka_unit_test(test_size_limits_at_their_line),
        cmocka_unit_test(test_tube_section_mismatch),
        cmocka_unit_test(test_lms_options_follow_lms_default),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
