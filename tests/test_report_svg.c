/* test_report_svg.c — the SVG plots of the report (src/svg_plot.c): series and limit lines
 * counted, path coordinates checked against the hand-computed frame (640 x 360 px, margins
 * 72/16/32/52), map cells and the chosen mark placed where the grid says. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include <libxml/tree.h>

#include "svg_plot.h"

static int count(xmlNodePtr n, const char *name, const char *cls)
{
    int c = 0;
    for (; n; n = n->next) {
        if (n->type == XML_ELEMENT_NODE && !strcmp((const char *)n->name, name)) {
            xmlChar *v = xmlGetProp(n, (const xmlChar *)"class");
            c += v && !strcmp((const char *)v, cls);
            xmlFree(v);
        }
        c += count(n->children, name, cls);
    }
    return c;
}

static xmlNodePtr find(xmlNodePtr n, const char *name, const char *cls)
{
    for (; n; n = n->next) {
        if (n->type == XML_ELEMENT_NODE && !strcmp((const char *)n->name, name)) {
            xmlChar *v = xmlGetProp(n, (const xmlChar *)"class");
            int hit = v && !strcmp((const char *)v, cls);
            xmlFree(v);
            if (hit)
                return n;
        }
        xmlNodePtr f = find(n->children, name, cls);
        if (f)
            return f;
    }
    return NULL;
}

/* The attribute `name` of n is `want`. */
static void assert_prop(xmlNodePtr n, const char *name, const char *want)
{
    assert_non_null(n);
    xmlChar *v = xmlGetProp(n, (const xmlChar *)name);
    assert_non_null(v);
    assert_string_equal((const char *)v, want);
    xmlFree(v);
}

static void test_line_plot(void **state)
{
    (void)state;
    double x[11], y1[11], y2[11];
    for (int i = 0; i <= 10; i++) {
        x[i] = i;
        y1[i] = i;          /* 0 .. 10: the y range stays 0 .. 10 (nice ticks of 2) */
        y2[i] = 10 - i;
    }
    aems_plot p = {.id = "plot-t", .title = "T", .xlabel = "time t (ms)",
                   .ylabel = "deceleration (g)"};
    p.series[p.n_series++] = (aems_plot_series){"up", x, y1, 11, 0};
    p.series[p.n_series++] = (aems_plot_series){"flat", x, y1, 1, 0};
    p.hline[p.n_hlines++] = (aems_plot_hline){5.0, "5 g"};
    xmlNodePtr svg = aems_svg_line_plot(&p);
    assert_non_null(svg);
    assert_int_equal(count(svg, "path", "series"), 2);
    assert_int_equal(count(svg, "line", "limit"), 1);
    assert_int_equal(count(svg, "text", "axis-label"), 2);
    xmlNodePtr up = find(svg, "path", "series");
    xmlChar *d = xmlGetProp(up, (const xmlChar *)"d");
    /* x 0..10 -> 72..624 px, y 0..10 -> 308..32 px */
    assert_non_null(strstr((const char *)d, "M72.00 308.00"));
    assert_non_null(strstr((const char *)d, "L624.00 32.00"));
    assert_non_null(strstr((const char *)d, "L348.00 170.00")); /* the middle point (5, 5) */
    xmlFree(d);
    assert_prop(find(svg, "line", "limit"), "y1", "170.00");
    /* the top-left corner is free of the diagonal: the legend goes there, the range stays */
    assert_prop(find(svg, "rect", "legend-box"), "x", "76.00");
    xmlFreeNode(svg);

    /* an X of two diagonals and a limit line across the middle cover every corner: the axis
     * top is raised so that the legend sits above the curves (the top point below 32 px) */
    p.n_series = 0;
    p.series[p.n_series++] = (aems_plot_series){"up", x, y1, 11, 0};
    p.series[p.n_series++] = (aems_plot_series){"down", x, y2, 11, 1};
    svg = aems_svg_line_plot(&p);
    assert_non_null(svg);
    up = find(svg, "path", "series");
    d = xmlGetProp(up, (const xmlChar *)"d");
    assert_null(strstr((const char *)d, "L624.00 32.00"));
    assert_non_null(strstr((const char *)d, "M72.00 308.00"));
    xmlFree(d);
    xmlFreeNode(svg);
}

static void test_map(void **state)
{
    (void)state;
    double xs[3] = {1.0, 2.0, 3.0}, ys[2] = {0.5, 1.5};
    double v[6] = {0, 1, 2, 1, 2, 3};
    static const char *const cats[] = {"a", "b", "c", "d"};
    aems_plot_map m = {.id = "map-t", .title = "M", .xlabel = "r (—)", .ylabel = "γ (—)",
                       .nx = 3, .ny = 2, .x = xs, .y = ys, .value = v, .value_label = "v",
                       .n_categories = 4, .category_label = cats, .mark_ix = 2, .mark_iy = 1};
    xmlNodePtr svg = aems_svg_map(&m);
    assert_non_null(svg);
    assert_int_equal(count(svg, "rect", "cell"), 6);
    assert_int_equal(count(svg, "circle", "chosen"), 1);
    assert_int_equal(count(svg, "rect", "legend"), 4);
    /* x cells span 0.5 .. 3.5 over 72 .. 494 px: x = 3 at 72 + 2.5/3 * 422 = 423.67 */
    xmlNodePtr c = find(svg, "circle", "chosen");
    xmlChar *cx = xmlGetProp(c, (const xmlChar *)"cx");
    xmlChar *cy = xmlGetProp(c, (const xmlChar *)"cy");
    assert_string_equal((const char *)cx, "423.67");
    /* y cells span 0 .. 2 over 308 .. 32 px: y = 1.5 at 308 - 0.75 * 276 = 101 */
    assert_string_equal((const char *)cy, "101.00");
    xmlFree(cx);
    xmlFree(cy);
    xmlFreeNode(svg);
}

/* The serialized svg holds no "nan" or "inf" (a coordinate of a degenerate frame) and at
 * most `max_ticks` tick labels. */
static void assert_drawable(xmlNodePtr svg, int max_ticks, const char *what)
{
    assert_non_null(svg);
    xmlBufferPtr b = xmlBufferCreate();
    assert_non_null(b);
    xmlNodeDump(b, NULL, svg, 0, 0);
    const char *t = (const char *)xmlBufferContent(b);
    if (strstr(t, "nan") || strstr(t, "inf"))
        fail_msg("%s: a coordinate is not finite", what);
    int n = count(svg, "text", "tick");
    if (n < 2 || n > max_ticks)
        fail_msg("%s: %d tick labels", what, n);
    xmlBufferFree(b);
}

/* F05 (issue 12): one point at r = 1e17 looped for ever in the tick code (v += step below
 * the spacing of doubles); any finite range, degenerate, huge, tiny or with NaN, gives a
 * bounded number of ticks and finite coordinates. A hang fails by the alarm. */
static void test_extreme_ranges(void **state)
{
    (void)state;
    alarm(30);
    const double cases[][2] = {{1e17, 1e17},       {1e300, 1e300},   {-1e17, -1e17},
                               {1.7e308, 1.7e308}, {-1.7e308, 1.7e308}, {1e-300, 1e-300},
                               {1e-300, 2e-300},   {0, 0},           {1e17, 1e17 + 64},
                               {5e-324, 1e-323},   {NAN, NAN},       {1.0, 1.0 + 1e-15}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char what[80];
        snprintf(what, sizeof what, "range %g .. %g", cases[k][0], cases[k][1]);
        double x[2] = {cases[k][0], cases[k][1]}, y[2] = {cases[k][1], cases[k][0]};
        aems_plot p = {.id = "p", .title = "T", .xlabel = "x", .ylabel = "y", .n_series = 1};
        p.series[0] = (aems_plot_series){.label = "s", .x = x, .y = y, .n = 2};
        xmlNodePtr svg = aems_svg_line_plot(&p);
        assert_drawable(svg, 2 * 24, what);
        xmlFreeNode(svg);
        double v[4] = {1, 2, 3, 4};
        for (size_t n = 1; n <= 2; n++) {
            aems_plot_map m = {.id = "m", .title = "M", .xlabel = "r", .ylabel = "g",
                               .nx = n, .ny = n, .x = x, .y = x, .value = v,
                               .value_label = "v", .mark_ix = 0, .mark_iy = 0};
            svg = aems_svg_map(&m);
            assert_drawable(svg, 2 * 24, what);
            xmlFreeNode(svg);
        }
    }
    alarm(0);
}

/* sRGB "#rrggbb" to CIE L* (D65): linearise each channel, Y = 0.2126 R + 0.7152 G + 0.0722 B,
 * L* = 116 Y^(1/3) - 16 (Y > 0.008856). */
static double lightness(const char *hex)
{
    unsigned c[3];
    assert_int_equal(sscanf(hex, "#%2x%2x%2x", &c[0], &c[1], &c[2]), 3);
    double lin[3];
    for (int i = 0; i < 3; i++) {
        double v = c[i] / 255.0;
        lin[i] = v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
    }
    double y = 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2];
    return y > 0.008856 ? 116.0 * cbrt(y) - 16.0 : 903.3 * y;
}

/* The maps' colour scale has no false ridge: its lightness rises strictly from t = 0 to 1
 * (viridis: #440154, L* 15.6, to #fde725, L* 91.2); the old blue-yellow-red ramp peaked at
 * its middle (L* 89 at #fee08b against 51 at its red end) and fails this. */
static void test_colour_scale_monotone(void **state)
{
    (void)state;
    char c[16];
    aems_svg_colour(0.0, c, sizeof c);
    assert_string_equal(c, "#440154");
    aems_svg_colour(1.0, c, sizeof c);
    assert_string_equal(c, "#fde725");
    aems_svg_colour(0.5, c, sizeof c);
    assert_string_equal(c, "#21918c");
    double prev = -1;
    for (int k = 0; k <= 100; k++) {
        aems_svg_colour(k / 100.0, c, sizeof c);
        double l = lightness(c);
        if (!(l > prev))
            fail_msg("lightness falls at t = %.2f: %.2f after %.2f (%s)", k / 100.0, l, prev, c);
        prev = l;
    }
}

/* Colour-bar ticks, by hand: [11, 26.4] g: half-range 7.7, /2.5 = 3.08 -> step 2 -> 12, 14,
 * .. 26 (8 ticks; 10 and 28 fall outside); [0, 1]: step 0.2 -> 0, 0.2, .. 1; one value: one
 * tick; a NaN range: none. */
static void test_colorbar_ticks(void **state)
{
    (void)state;
    double v[32];
    size_t n = aems_svg_colorbar_ticks(11.0, 26.4, v, 32);
    assert_int_equal(n, 8);
    for (size_t k = 0; k < n; k++)
        assert_true(fabs(v[k] - (12.0 + 2.0 * (double)k)) < 1e-12);
    n = aems_svg_colorbar_ticks(0.0, 1.0, v, 32);
    assert_int_equal(n, 6);
    assert_true(fabs(v[3] - 0.6) < 1e-12);
    assert_int_equal(aems_svg_colorbar_ticks(5.0, 5.0, v, 32), 1);
    assert_true(v[0] == 5.0);
    assert_int_equal(aems_svg_colorbar_ticks(NAN, 1.0, v, 32), 0);
}

/* A continuous map: a failed point is a grey "nodata" cell with the "no value" swatch, the
 * runner-up a square, the colour bar's tick labels the hand-worked values, the lowest value
 * the scale's start, a rule's limit across the bar where it lies. */
static void test_map_colour_bar(void **state)
{
    (void)state;
    double xs[3] = {1.0, 2.0, 3.0}, ys[2] = {0.5, 1.5};
    double v[6] = {11.0, 14.0, NAN, 20.0, 26.4, 18.0};
    aems_plot_map m = {.id = "map-c", .title = "C", .xlabel = "r", .ylabel = "g", .nx = 3,
                       .ny = 2, .x = xs, .y = ys, .value = v, .value_label = "peak (g)",
                       .mark_ix = 0, .mark_iy = 0, .has_mark2 = 1, .mark2_ix = 1,
                       .mark2_iy = 0};
    xmlNodePtr svg = aems_svg_map(&m);
    assert_non_null(svg);
    assert_int_equal(count(svg, "rect", "cell"), 5);
    assert_int_equal(count(svg, "rect", "cell nodata"), 1);
    assert_int_equal(count(svg, "rect", "legend nodata"), 1);
    assert_int_equal(count(svg, "circle", "chosen"), 1);
    assert_int_equal(count(svg, "rect", "runner-up"), 1);
    assert_int_equal(count(svg, "rect", "cbar"), 32);
    assert_int_equal(count(svg, "line", "cbar-tick"), 8);
    assert_prop(find(svg, "text", "cbar-label"), "data-value", "12");
    /* the lowest cell (11 g) is the scale's start */
    assert_prop(find(svg, "rect", "cell"), "fill", "#440154");
    xmlFreeNode(svg);
    /* a limit inside the range is drawn across the bar, one outside is not */
    m.has_limit = 1;
    m.limit = 20.0;
    svg = aems_svg_map(&m);
    assert_int_equal(count(svg, "line", "cbar-limit"), 1);
    /* 20 g on the bar from 11 (y 228) to 26.4 (y 52): 52 + 176 * 6.4 / 15.4 = 125.14 */
    assert_prop(find(svg, "line", "cbar-limit"), "y1", "125.14");
    xmlFreeNode(svg);
    m.limit = 30.0;
    svg = aems_svg_map(&m);
    assert_int_equal(count(svg, "line", "cbar-limit"), 0);
    xmlFreeNode(svg);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_line_plot),
        cmocka_unit_test(test_map),
        cmocka_unit_test(test_extreme_ranges),
        cmocka_unit_test(test_colour_scale_monotone),
        cmocka_unit_test(test_colorbar_ticks),
        cmocka_unit_test(test_map_colour_bar),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
