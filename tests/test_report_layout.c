/* test_report_layout.c — the report's FE layout (issue 14 item 5) on the built-in case: the
 * part extents of the picture against the hand-computed mid-surface boxes, three views of
 * every part in its legend colour, and the PID -> member -> t -> mass table: each member
 * part's mass is the Members table's (one source: the column design, ρ (2t(b + h) - 4t²) l)
 * and the member parts add up to the mesh's shells of the mass balance. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/tree.h>

#include "aems/pipeline.h"
#include "report_internal.h"
#include "svg_plot.h"

static aems_design design;
static aems_pipeline_result res;

static int setup(void **state)
{
    (void)state;
    aems_error err;
    if (aems_pipeline_load(NULL, &design, NULL, &err) != AEMS_OK)
        return -1;
    aems_pipeline_result_init(&res);
    return aems_pipeline_compute(&design, &res, &err) == AEMS_OK && res.mesh ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    aems_pipeline_result_free(&res);
    return 0;
}

static void assert_close(double got, double want, double tol)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("got %.12g, want %.12g (tol %g)", got, want, tol);
}

/* k2p (part 1, region 2, the front member of the lower rail): 90 x 150 mm, t 1.0 mm, behind
 * the bumper plane at the 1 mm gap and the rigid bumper spacer of 3 + 1 = 4 mm (the plate's
 * thickness and the thickest first member, docs/fe-model.md), over Lc2 = 750 mm: its
 * mid-surface spans x 5 .. 755 mm,
 * y ±(90 - 1)/2 = ±44.5 mm, z about its centre ±(150 - 1)/2 = ±74.5 mm. */
static void test_part_extent(void **state)
{
    (void)state;
    const aems_mesh_part *p = aems_mesh_part_get(res.mesh, 0);
    assert_string_equal(p->name, "k2p");
    double lo[3], hi[3];
    aems_svg_part_extent(res.mesh, p, lo, hi);
    assert_close(lo[0], 0.005, 1e-12);
    assert_close(hi[0], 0.755, 1e-12);
    assert_close(hi[1] - lo[1], 0.089, 1e-12);
    assert_close(hi[2] - lo[2], 0.149, 1e-12);
    assert_close((hi[1] + lo[1]) / 2, p->yc_m, 1e-12);
    assert_close((hi[2] + lo[2]) / 2, p->zc_m, 1e-12);
}

/* Every element with class c (and, when pid >= 0, data-pid pid) under n. */
static int count(xmlNodePtr n, const char *name, const char *cls, const char *view)
{
    int k = 0;
    for (; n; n = n->next) {
        if (n->type == XML_ELEMENT_NODE && !strcmp((const char *)n->name, name)) {
            xmlChar *c = xmlGetProp(n, (const xmlChar *)"class");
            xmlChar *v = xmlGetProp(n, (const xmlChar *)"data-view");
            k += c && !strcmp((const char *)c, cls) &&
                 (!view || (v && !strcmp((const char *)v, view)));
            xmlFree(c);
            xmlFree(v);
        }
        k += count(n->children, name, cls, view);
    }
    return k;
}

static void test_three_views(void **state)
{
    (void)state;
    xmlNodePtr svg = aems_svg_fe_layout(res.mesh, "fe-layout");
    assert_non_null(svg);
    assert_int_equal(aems_mesh_part_count(res.mesh), 5);
    assert_int_equal(count(svg, "g", "part", NULL), 15);
    assert_int_equal(count(svg, "g", "part", "top"), 5);
    assert_int_equal(count(svg, "g", "part", "side"), 5);
    assert_int_equal(count(svg, "g", "part", "front"), 5);
    assert_int_equal(count(svg, "g", "axes", NULL), 3);
    assert_int_equal(count(svg, "rect", "legend", NULL), 5);
    /* the end view holds the nodes of each member's section: 4 members x n_circ */
    int nodes = 0;
    for (size_t i = 0; i < 4; i++)
        nodes += aems_mesh_part_get(res.mesh, i)->n_circ;
    assert_int_equal(count(svg, "circle", "node", NULL), nodes);
    xmlFreeNode(svg);
    assert_string_equal(aems_svg_part_colour(1), "#1f77b4");
    assert_string_equal(aems_svg_part_colour(13), "#1f77b4"); /* the palette of 12 repeats */
}

/* The table: hand-worked masses (7850 kg/m³): k2p 2(1)(240) - 4 = 476 mm² x 750 mm =
 * 2.80245 kg; k1p 2(1.5)(240) - 9 = 711 mm² x 350 mm = 1.95347 kg; the sum of the member
 * parts is the mass balance's shells, each part the column design's member mass. */
static void test_parts_table(void **state)
{
    (void)state;
    rpt_table *t = calloc(RPT_COUNT, sizeof *t);
    assert_non_null(t);
    aems_report_tables(&res, t);
    const rpt_table *l = &t[RPT_LAYOUT];
    assert_int_equal(l->n_cols, 7);
    assert_int_equal(l->n_rows, 6);
    assert_string_equal(l->cell[0][2], "k2p");
    assert_string_equal(l->cell[0][4], "1.00");
    assert_string_equal(l->cell[0][6], "2.802");
    assert_string_equal(l->cell[1][2], "k1p");
    assert_string_equal(l->cell[1][6], "1.953");
    assert_string_equal(l->cell[4][2], "bumper (rigid)");
    assert_string_equal(l->cell[5][0], "all");
    char want[64];
    snprintf(want, sizeof want, "%.3f (structure %.3f)", res.mass.structure_kg,
             res.mass.structure_kg);
    assert_string_equal(l->cell[5][6], want);
    free(t);
    double sum = 0;
    for (size_t i = 0; i < aems_mesh_part_count(res.mesh); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(res.mesh, i);
        if (p->kind != AEMS_PART_MEMBER)
            continue;
        const aems_member_result *c = NULL;
        for (size_t k = 0; k < res.columns.n_members; k++)
            if (!strcmp(res.columns.members[k].name, p->name))
                c = &res.columns.members[k];
        assert_non_null(c);
        aems_member_info info;
        assert_int_equal(aems_mesh_member_info(res.mesh, p->member, &info), AEMS_OK);
        assert_close(c->mass_kg / (double)c->count, info.mass_kg, 1e-12);
        sum += c->mass_kg / (double)c->count;
    }
    assert_close(sum, res.mass.shells_region1_kg + res.mass.shells_region2_kg, 1e-12);
    assert_close(res.columns.members[0].mass_kg, 7850.0 * 711e-6 * 0.35, 1e-9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_part_extent),
        cmocka_unit_test(test_three_views),
        cmocka_unit_test(test_parts_table),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
