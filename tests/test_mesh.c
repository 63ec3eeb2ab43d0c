/* test_mesh.c — the layouts and the structured shell mesher: counts and areas by closed form,
 * closed watertight tubes, exact interface rings, aspect ratio, contiguous numbering, the
 * mass balance (paper Table 3 bookkeeping: total FE mass = m1 + m2) and layout errors. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "aems/pipeline.h"
#include "aems/layout.h"
#include "aems/mesh.h"

/* err as the one line aems prints ("FILE:LINE: error: MESSAGE" when it names a file) */
static const char *errtext(const aems_error *e)
{
    static char text[8192];
    aems_error_format(e, text, sizeof text);
    return text;
}


static void assert_rel(double got, double want, double rel)
{
    if (!(fabs(got - want) <= rel * fabs(want)))
        fail_msg("got %.12g, want %.12g (rel tol %g)", got, want, rel);
}

static aems_mesh *build(const char *layout_name, double size)
{
    aems_fe_input in;
    aems_layout l;
    aems_error err;
    aems_fe_input_default(&in);
    in.element_size_m = size;
    assert_int_equal(aems_layout_builtin(layout_name, &l, &err), AEMS_OK);
    if (!strcmp(layout_name, "single-column"))
        in.n_members = 1; /* k1p is member 0 */
    if (!strcmp(layout_name, "front-half-mirrored"))
        for (size_t i = 0; i < in.n_members; i++)
            in.member[i].count = 2;
    aems_mesh *m = NULL;
    if (aems_mesh_build(&in, &l, &m, &err))
        fail_msg("%s", err.message);
    return m;
}

/* Default model at 10 mm: per tube nb = ceil((b - tmax)/s), nh = ceil((h - tmax)/s),
 * rows = l/s; lower tube tmax 1.5 mm: 88.5 -> 9, 148.5 -> 15; upper 1.2 mm: 9, 15.
 * Bumper 130 x 590 mm -> 13 x 59. */
static void test_counts_closed_form(void **state)
{
    (void)state;
    aems_mesh *m = build("front-half", 0.01);
    assert_int_equal(aems_mesh_part_count(m), 5);
    const aems_mesh_part *k2p = aems_mesh_part_get(m, 0), *k1p = aems_mesh_part_get(m, 1);
    assert_string_equal(k2p->name, "k2p");
    assert_string_equal(k1p->name, "k1p");
    assert_string_equal(aems_mesh_part_get(m, 2)->name, "k2pp");
    assert_string_equal(aems_mesh_part_get(m, 3)->name, "k1ppp");
    assert_string_equal(aems_mesh_part_get(m, 4)->name, "bumper");
    assert_int_equal(k2p->nb, 9);
    assert_int_equal(k2p->nh, 15);
    assert_int_equal(k2p->n_circ, 48);
    assert_int_equal(k2p->n_rows, 75);
    assert_int_equal(k1p->n_rows, 35);
    assert_int_equal(k2p->node_count, 76 * 48); /* owns ring 0 */
    assert_int_equal(k1p->node_count, 36 * 48); /* its own ring at the engine mount too */
    long shells = 2 * 48 * (75 + 35) + 13 * 59;
    long nodes = 2 * 48 * (76 + 36) + 14 * 60;
    assert_int_equal(aems_mesh_element_count(m), shells);
    assert_int_equal(aems_mesh_shell_node_count(m), nodes);
    assert_int_equal(aems_mesh_node_count(m), nodes + 3); /* engine, body, bumper refs */
    /* contiguous ids per part, in part order */
    long nf = 1, ef = 1;
    for (size_t i = 0; i < aems_mesh_part_count(m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        assert_int_equal(p->id, (int)i + 1);
        assert_int_equal(p->node_first, nf);
        assert_int_equal(p->elem_first, ef);
        nf += p->node_count;
        ef += p->elem_count;
    }
    aems_mesh_free(m);
}

static double quad_area(const aems_mesh *m, const long n[4], double *aspect)
{
    double p[4][3];
    for (int k = 0; k < 4; k++)
        assert_int_equal(aems_mesh_node_xyz(m, n[k], p[k]), AEMS_OK);
    double d1[3], d2[3], c[3], emin = INFINITY, emax = 0;
    for (int k = 0; k < 3; k++)
        d1[k] = p[2][k] - p[0][k], d2[k] = p[3][k] - p[1][k];
    c[0] = d1[1] * d2[2] - d1[2] * d2[1];
    c[1] = d1[2] * d2[0] - d1[0] * d2[2];
    c[2] = d1[0] * d2[1] - d1[1] * d2[0];
    for (int e = 0; e < 4; e++) {
        const double *a = p[e], *b = p[(e + 1) % 4];
        double len = sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                          (a[2] - b[2]) * (a[2] - b[2]));
        emin = fmin(emin, len), emax = fmax(emax, len);
    }
    *aspect = emax / emin;
    return 0.5 * sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
}

/* Sum of element areas = mid-surface area 2 (b - t + h - t) l, for every member: each lies on
 * its own mid-surface from end ring to end ring. */
static void test_areas_and_aspect(void **state)
{
    (void)state;
    aems_mesh *m = build("front-half", 0.01);
    for (size_t i = 0; i < aems_mesh_part_count(m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        double area = 0, worst = 0, asp;
        long id, n[4];
        for (long k = 0; k < p->elem_count; k++) {
            aems_mesh_part_element(m, p, k, &id, n);
            assert_int_equal(id, p->elem_first + k);
            for (int c = 0; c < 4; c++)
                assert_true(n[c] >= 1 && n[c] <= aems_mesh_shell_node_count(m));
            area += quad_area(m, n, &asp);
            worst = fmax(worst, asp);
        }
        assert_true(worst <= 2.0);
        if (p->kind == AEMS_PART_BUMPER) {
            assert_rel(area, 0.13 * 0.59, 1e-12);
            continue;
        }
        aems_member_info info;
        assert_int_equal(aems_mesh_member_info(m, p->member, &info), AEMS_OK);
        assert_rel(area, info.shell_area_m2, 1e-12);
    }
    aems_mesh_free(m);
}

/* At the engine mount both members end in their own ring, each on its own mid-surface,
 * exactly at x = gap + Lc2; the engine holds both rings, the body the rear ring, the bumper
 * the front ring. */
static void test_interface_rings(void **state)
{
    (void)state;
    aems_mesh *m = build("front-half", 0.01);
    const aems_mesh_part *k2p = aems_mesh_part_get(m, 0), *k1p = aems_mesh_part_get(m, 1);
    assert_int_equal(aems_mesh_tie_ring(m, k2p, AEMS_REF_ENGINE), k2p->n_rows);
    assert_int_equal(aems_mesh_tie_ring(m, k1p, AEMS_REF_ENGINE), 0);
    assert_int_equal(aems_mesh_tie_ring(m, k1p, AEMS_REF_BODY), k1p->n_rows);
    assert_int_equal(aems_mesh_tie_ring(m, k2p, AEMS_REF_BODY), -1);
    assert_int_equal(aems_mesh_tie_ring(m, k2p, AEMS_REF_BUMPER), 0);
    assert_int_equal(aems_mesh_tie_ring(m, k1p, AEMS_REF_BUMPER), -1);
    assert_int_equal(aems_mesh_tie_ring(m, aems_mesh_part_get(m, 4), AEMS_REF_ENGINE), -1);
    for (int j = 0; j < k2p->n_circ; j++) {
        long a = aems_mesh_ring_node(m, k2p, k2p->n_rows, j);
        long b = aems_mesh_ring_node(m, k1p, 0, j);
        assert_true(a != b);
        assert_int_equal(b, k1p->node_first + j);
        double xa[3], xb[3];
        aems_mesh_node_xyz(m, a, xa);
        aems_mesh_node_xyz(m, b, xb);
        /* the rigid spacers (issue 16): the tubes start 3 + 1 = 4 mm behind the bumper plate
         * at gap 1 mm, and k1p 1.0 + 1.5 = 2.5 mm behind k2p's rear ring */
        assert_rel(xa[0], 0.001 + 0.004 + 0.75, 1e-15);
        assert_rel(xb[0], 0.001 + 0.004 + 0.75 + 0.0025, 1e-15);
        aems_mesh_node_xyz(m, aems_mesh_ring_node(m, k1p, k1p->n_rows, j), xb);
        assert_true(xb[0] == k1p->x1_m);
    }
    double c[3]; /* corner j = 0: (y-, z-) of each member's own mid-surface */
    aems_mesh_node_xyz(m, aems_mesh_ring_node(m, k2p, k2p->n_rows, 0), c);
    assert_rel(c[1], -(0.09 - 0.001) / 2, 1e-12);
    aems_mesh_node_xyz(m, aems_mesh_ring_node(m, k1p, 0, 0), c);
    assert_rel(c[1], -(0.09 - 0.0015) / 2, 1e-12);
    assert_rel(c[2], 0.35 - (0.15 - 0.0015) / 2, 1e-12);
    assert_rel(k1p->x1_m, 0.001 + 0.004 + 0.75 + 0.0025 + 0.35, 1e-15);
    assert_rel(k2p->x0_m, 0.005, 1e-15);
    assert_true(aems_mesh_part_get(m, 4)->x0_m == 0.001); /* the bumper plate at gap */
    double cg[3];
    assert_true(aems_mesh_ref_node(m, AEMS_REF_ENGINE, cg) > 0);
    assert_rel(cg[0], 0.755 + 0.00125, 1e-12); /* the middle of the engine-mount spacer */
    assert_rel(cg[2], 0.55, 1e-12); /* mean of the tube heights 0.35 and 0.75 */
    aems_mesh_free(m);
}

/* Issue 16's optional trigger: off by default (no ring); on, k2p's ring nearest H/2 =
 * 12.05 mm behind its front at 5 mm rows (750 mm / 150) is ring 2; its face nodes move by
 * t = 1 mm, inwards on the y sides, outwards on the z sides, corners stay; k1p (not a front
 * member) has none; every other ring is where it was. */
static void test_trigger(void **state)
{
    (void)state;
    aems_mesh *off = build("front-half", 0.005);
    const aems_mesh_part *k2p0 = aems_mesh_part_get(off, 0);
    assert_int_equal(aems_mesh_trigger_ring(off, k2p0), -1);
    aems_fe_input in = *aems_mesh_input(off);
    in.trigger = 1;
    aems_layout l;
    assert_int_equal(aems_layout_builtin("front-half", &l, NULL), AEMS_OK);
    aems_mesh *m = NULL;
    assert_int_equal(aems_mesh_build(&in, &l, &m, NULL), AEMS_OK);
    const aems_mesh_part *k2p = aems_mesh_part_get(m, 0), *k1p = aems_mesh_part_get(m, 1);
    assert_int_equal(k2p->n_rows, 150);
    assert_int_equal(aems_mesh_trigger_ring(m, k2p), 2);
    assert_int_equal(aems_mesh_trigger_ring(m, k1p), -1);
    assert_int_equal(aems_mesh_trigger_ring(m, aems_mesh_part_get(m, 2)), 2); /* k2pp */
    int nb = k2p->nb, nh = k2p->nh, moved = 0;
    for (int r = 0; r <= k2p->n_rows; r++)
        for (int j = 0; j < k2p->n_circ; j++) {
            double a[3], b[3];
            aems_mesh_node_xyz(off, aems_mesh_ring_node(off, k2p0, r, j), a);
            aems_mesh_node_xyz(m, aems_mesh_ring_node(m, k2p, r, j), b);
            double dy = b[1] - a[1], dz = b[2] - a[2];
            assert_true(a[0] == b[0]);
            if (r != 2 || j == 0 || j == nb || j == nb + nh || j == 2 * nb + nh) {
                assert_true(dy == 0 && dz == 0);
                continue;
            }
            moved++;
            int yside = (j > nb && j < nb + nh) || j > 2 * nb + nh;
            if (yside) /* inwards: towards the axis y = yc */
                assert_true(fabs(fabs(dy) - 0.001) < 1e-15 && dz == 0 &&
                            (a[1] - k2p->yc_m) * dy < 0);
            else /* outwards */
                assert_true(fabs(fabs(dz) - 0.001) < 1e-15 && dy == 0 &&
                            (a[2] - k2p->zc_m) * dz > 0);
        }
    assert_int_equal(moved, k2p->n_circ - 4);
    aems_mesh_free(m);
    aems_mesh_free(off);
}

static int cmp_edge(const void *a, const void *b)
{
    const long *x = a, *y = b;
    return x[0] != y[0] ? (x[0] > y[0]) - (x[0] < y[0]) : (x[1] > y[1]) - (x[1] < y[1]);
}

/* A closed, watertight tube: every edge is shared by two elements except the two end rings'
 * edges (2 n_circ of them); corner lines carry shared nodes, so there are no free seams. */
static void test_watertight(void **state)
{
    (void)state;
    aems_mesh *m = build("single-column", 0.02);
    const aems_mesh_part *p = aems_mesh_part_get(m, 0);
    long ne = p->elem_count, (*e)[2] = malloc(sizeof *e * 4 * (size_t)ne), id, n[4];
    assert_non_null(e);
    for (long k = 0; k < ne; k++) {
        aems_mesh_part_element(m, p, k, &id, n);
        for (int c = 0; c < 4; c++) {
            long a = n[c], b = n[(c + 1) % 4];
            e[4 * k + c][0] = a < b ? a : b;
            e[4 * k + c][1] = a < b ? b : a;
        }
    }
    qsort(e, 4 * (size_t)ne, sizeof *e, cmp_edge);
    long single = 0;
    for (long i = 0; i < 4 * ne;) {
        long j = i;
        while (j < 4 * ne && !cmp_edge(e[i], e[j]))
            j++;
        assert_true(j - i <= 2);
        single += j - i == 1;
        i = j;
    }
    assert_int_equal(single, 2 * p->n_circ);
    assert_int_equal(aems_mesh_part_count(m), 1); /* no bumper */
    free(e);
    aems_mesh_free(m);
}

/* Table 3 bookkeeping: total FE mass = m1 + m2; the body's lumped mass is m1 minus the
 * region-1 shells (rho A l with A = 2t(b + h) - 4t^2). */
static void test_mass_balance(void **state)
{
    (void)state;
    aems_mesh *m = build("front-half", 0.01);
    aems_fe_mass_balance b;
    aems_error err;
    assert_int_equal(aems_fe_mass_balance_compute(m, &b, &err), AEMS_OK);
    double a1 = 2 * 1.5e-3 * 0.24 - 4 * 1.5e-3 * 1.5e-3;  /* k1p: 7.11e-4 m2 */
    double a3 = 2 * 1.2e-3 * 0.24 - 4 * 1.2e-3 * 1.2e-3;  /* k1ppp: 5.7024e-4 m2 */
    double a2 = 2 * 1.0e-3 * 0.24 - 4 * 1.0e-3 * 1.0e-3;  /* k2p, k2pp: 4.76e-4 m2 */
    assert_rel(b.shells_region1_kg, 7850 * 0.35 * (a1 + a3), 1e-12);
    assert_rel(b.shells_region1_kg, 3.5202069, 1e-7);
    assert_rel(b.shells_region2_kg, 7850 * 0.75 * 2 * a2, 1e-12);
    assert_rel(b.bumper_kg, 7850 * 0.003 * 0.13 * 0.59, 1e-12);
    assert_rel(b.body_lumped_kg, 820 - b.shells_region1_kg, 1e-14);
    assert_rel(b.engine_lumped_kg, 205 - b.shells_region2_kg - b.bumper_kg, 1e-14);
    assert_rel(b.total_kg, 1025.0, 1e-14);
    aems_mesh_free(m);

    m = build("front-half-mirrored", 0.02); /* n = 2: twice the shells */
    assert_int_equal(aems_mesh_part_count(m), 9);
    assert_string_equal(aems_mesh_part_get(m, 0)->label, "k2p_right");
    assert_string_equal(aems_mesh_part_get(m, 2)->label, "k2p_left");
    assert_int_equal(aems_fe_mass_balance_compute(m, &b, &err), AEMS_OK);
    assert_rel(b.shells_region1_kg, 2 * 7850 * 0.35 * (a1 + a3), 1e-12);
    assert_rel(b.total_kg, 1025.0, 1e-14);
    aems_mesh_free(m);
}

/* A structure heavier than the engine's LMS mass cannot be balanced: a clear error. */
static void test_mass_excess(void **state)
{
    (void)state;
    aems_fe_input in;
    aems_layout l;
    aems_error err;
    aems_mesh *m;
    aems_fe_input_default(&in);
    in.m2_kg = 5.0; /* region-2 shells alone weigh 5.6 kg */
    assert_int_equal(aems_layout_builtin("front-half", &l, &err), AEMS_OK);
    assert_int_equal(aems_mesh_build(&in, &l, &m, &err), AEMS_OK);
    aems_fe_mass_balance b;
    assert_int_equal(aems_fe_mass_balance_compute(m, &b, &err), AEMS_EDESIGN);
    assert_non_null(strstr(errtext(&err), "engine lumped mass"));
    aems_mesh_free(m);
}

static void test_design_layout_mismatch(void **state)
{
    (void)state;
    aems_fe_input in;
    aems_layout l;
    aems_error err;
    aems_mesh *m;
    aems_fe_input_default(&in);
    assert_int_equal(aems_layout_builtin("front-half-mirrored", &l, &err), AEMS_OK);
    /* count 1 vs 2: unusable input (issue 12 F12: exit 2), naming the member as subject */
    assert_int_equal(aems_mesh_build(&in, &l, &m, &err), AEMS_EINVAL);
    assert_non_null(strstr(errtext(&err), "count n = 1"));
    assert_int_equal(err.subject_kind, AEMS_SUBJECT_MEMBER);
    assert_string_equal(err.subject, "k1p");
    assert_int_equal(aems_layout_builtin("front-half", &l, &err), AEMS_OK);
    in.member[3].region = 1; /* k2pp moved to region 1 */
    assert_int_equal(aems_mesh_build(&in, &l, &m, &err), AEMS_EDESIGN);
    assert_non_null(strstr(errtext(&err), "k2pp"));
    aems_fe_input_default(&in);
    in.element_size_m = 1e-4; /* 0.1 mm on 0.5 m x 0.5 m tubes: about 4.4e8 shells */
    for (int i = 0; i < 4; i++)
        in.member[i].b_m = in.member[i].h_m = 0.5;
    assert_int_equal(aems_mesh_build(&in, &l, &m, &err), AEMS_EINVAL);
    assert_non_null(strstr(errtext(&err), "larger element size"));
    assert_int_equal(err.subject_kind, AEMS_SUBJECT_ELEMENT); /* located at <element-size> */
    assert_string_equal(err.subject, "element-size");
    in.element_size_m = 1e-5;
    assert_int_equal(aems_mesh_build(&in, &l, &m, &err), AEMS_EINVAL);
    assert_non_null(strstr(errtext(&err), "element size 1e-05 m: must be at least 1e-4 m"));
    assert_string_equal(err.subject, "element-size");
    aems_fe_input_default(&in);
    in.member[0].t_m = 0.05; /* thicker than half the section */
    assert_int_equal(aems_mesh_build(&in, &l, &m, &err), AEMS_EINVAL);
    assert_non_null(strstr(errtext(&err), "k1p"));
}

/* F16 (issue 12): a member of 1e-12 m sets a tube's element size and asked for 8.85e10
 * divisions across the section, cast to int (UBSan float-cast-overflow, a broken mesh):
 * refused in double, naming the member. */
static void test_tiny_member_refused(void **state)
{
    (void)state;
    aems_fe_input in;
    aems_layout l;
    aems_error err;
    aems_mesh *m = NULL;
    aems_fe_input_default(&in);
    assert_int_equal(aems_layout_builtin("front-half", &l, &err), AEMS_OK);
    in.member[0].l_m = 1e-12;
    assert_int_equal(aems_mesh_build(&in, &l, &m, &err), AEMS_EINVAL);
    assert_null(m);
    if (strncmp(err.message, "member k1p: l = 1e-12 m is the shortest of tube", 47) != 0)
        fail_msg("message: %s", err.message);
    assert_int_equal(err.subject_kind, AEMS_SUBJECT_MEMBER); /* the pipeline finds its line */
    assert_string_equal(err.subject, "k1p");
    in.member[0].l_m = 1e-300;
    assert_int_equal(aems_mesh_build(&in, &l, &m, &err), AEMS_EINVAL);
    assert_non_null(strstr(err.message, "8.85e+298"));
}

static int parse(const char *xml, aems_layout *l, aems_error *err)
{
    return aems_layout_read_memory(xml, strlen(xml), "t.xml", l, err);
}

/* Layout XML: the safe parser refuses DOCTYPEs (and so entities), names file:line. */
static void test_layout_xml(void **state)
{
    (void)state;
    aems_layout l;
    aems_error err;
    assert_int_equal(parse("<aems-layout name=\"a\"><tube name=\"t\" y=\"0\" z=\"0.3\">"
                           "<member name=\"k1p\" region=\"1\"/></tube></aems-layout>", &l, &err),
                     AEMS_OK);
    assert_int_equal(l.n_tubes, 1);
    assert_true(isnan(l.engine_cg_m[0]));
    assert_int_equal(parse("<?xml version=\"1.0\"?>\n<!DOCTYPE x [<!ENTITY e \"boom\">]>\n"
                           "<aems-layout name=\"&e;\"/>", &l, &err), AEMS_EPARSE);
    assert_non_null(strstr(errtext(&err), "DOCTYPE"));
    assert_int_equal(parse("<aems-layout name=\"a\">\n<tube name=\"t\" y=\"0\" z=\"x\"/>\n"
                           "</aems-layout>", &l, &err), AEMS_EPARSE);
    assert_non_null(strstr(errtext(&err), "t.xml:2"));
    assert_int_equal(parse("<aems-layout name=\"a\">\n\n<tube name=\"t\" y=\"0\" z=\"0\" "
                           "colour=\"red\"/></aems-layout>", &l, &err), AEMS_EPARSE);
    assert_non_null(strstr(errtext(&err), "t.xml:3: error: <tube>: unknown attribute colour"));
    assert_int_equal(parse("<aems-layout name=\"a\">\n<tube>\n</aems-layout>", &l, &err),
                     AEMS_EPARSE);
    assert_non_null(strstr(errtext(&err), "t.xml:3"));
    /* the consistency checks name the file and the line of the element too */
    static const struct {
        const char *xml, *want;
    } bad[] = {
        {"<aems-layout name=\"a\">\n<tube name=\"t\" y=\"0\" z=\"0\"><member name=\"k1p\" "
         "region=\"1\"/></tube>\n<tube name=\"t\" y=\"0.5\" z=\"0\"><member name=\"k2p\" "
         "region=\"2\"/></tube></aems-layout>", "t.xml:3: error: tube name t given twice"},
        {"<aems-layout name=\"a\">\n\n<tube name=\"t\" y=\"0\" z=\"0\" mirror=\"true\">"
         "<member name=\"k1p\" region=\"1\"/></tube></aems-layout>",
         "t.xml:3: error: tube t: a mirrored tube needs y != 0"},
        {"<aems-layout name=\"a\">\n<tube name=\"t\" y=\"0\" z=\"0\"/></aems-layout>",
         "t.xml:2: error: tube t holds no <member>"},
        {"<aems-layout name=\"a\">\n<tube name=\"t\" y=\"0\" z=\"0\"><member name=\"k1p\" "
         "region=\"1\"/></tube>\n<bumper thickness=\"0\"/></aems-layout>",
         "t.xml:3: error: <bumper>: thickness 0 m must be > 0, margin 0 m >= 0"},
        {"<aems-layout name=\"a\">\n</aems-layout>", "t.xml:1: error: <aems-layout> holds no <tube>"},
        /* names become deck labels and set names: a newline or a leading '*' would start
         * a keyword line, a comma split an Abaqus parameter (issue 12) */
        {"<aems-layout name=\"a\">\n<tube name=\"t&#10;*END\" y=\"0\" z=\"0\"><member "
         "name=\"k1p\" region=\"1\"/></tube></aems-layout>",
         "t.xml:2: error: <tube name>: character 2 is not allowed in a name"},
        {"<aems-layout name=\"a\">\n<tube name=\"t\" y=\"0\" z=\"0\">\n<member "
         "name=\"*END\" region=\"1\"/></tube></aems-layout>",
         "t.xml:3: error: <member name>: character 1 is not allowed in a name"},
        {"<aems-layout name=\"a,b\">\n<tube name=\"t\" y=\"0\" z=\"0\"><member "
         "name=\"k1p\" region=\"1\"/></tube></aems-layout>",
         "t.xml:1: error: <aems-layout name>: character 2 is not allowed in a name"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_int_equal(parse(bad[i].xml, &l, &err), AEMS_EPARSE);
        if (!strstr(errtext(&err), bad[i].want))
            fail_msg("layout %zu: got \"%s\", want \"%s\"", i, err.message, bad[i].want);
    }
    assert_int_equal(aems_layout_builtin("nope", &l, &err), AEMS_ENOTFOUND);
    assert_int_equal(aems_layout_builtin("single-column", &l, &err), AEMS_OK);
    assert_int_equal(l.has_bumper, 0);
}

/* A 10^6-shell model builds in O(1) memory: the mesh handle does not grow with elements. */
static void test_million_elements(void **state)
{
    (void)state;
    aems_mesh *m = build("front-half", 0.001);
    assert_true(aems_mesh_element_count(m) >= 1000000);
    double xyz[3];
    assert_int_equal(aems_mesh_node_xyz(m, aems_mesh_shell_node_count(m), xyz), AEMS_OK);
    assert_int_equal(aems_mesh_node_xyz(m, aems_mesh_node_count(m) + 1, xyz), AEMS_EINVAL);
    aems_mesh_free(m);
}

static void test_units(void **state)
{
    (void)state;
    aems_unit_scale u = aems_units_scale(AEMS_UNITS_MM_MS_KG);
    assert_rel(u.density * 7850, 7.85e-6, 1e-12);
    assert_rel(u.stress * 210e9, 210.0, 1e-12);
    assert_rel(u.velocity * 10, 10.0, 1e-12);
    assert_rel(u.force, 1e-3, 1e-12);
    u = aems_units_scale(AEMS_UNITS_MM_S_TONNE);
    assert_rel(u.density * 7850, 7.85e-9, 1e-12);
    assert_rel(u.stress * 180e6, 180.0, 1e-12);
    assert_rel(u.force, 1.0, 1e-12);
    aems_unit_system s;
    aems_error err;
    assert_int_equal(aems_units_parse("mm-s-tonne-N-MPa", &s, &err), AEMS_OK);
    assert_int_equal(s, AEMS_UNITS_MM_S_TONNE);
    assert_int_equal(aems_units_parse("furlong", &s, &err), AEMS_EINVAL);
    assert_non_null(strstr(errtext(&err), "furlong"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_counts_closed_form), cmocka_unit_test(test_areas_and_aspect),
        cmocka_unit_test(test_interface_rings), cmocka_unit_test(test_trigger),    cmocka_unit_test(test_watertight),
        cmocka_unit_test(test_mass_balance),       cmocka_unit_test(test_mass_excess),
        cmocka_unit_test(test_design_layout_mismatch), cmocka_unit_test(test_layout_xml),
        cmocka_unit_test(test_million_elements),   cmocka_unit_test(test_units),
        cmocka_unit_test(test_tiny_member_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
