/* test_export_lsdyna.c — the LS-DYNA keyword deck read back by column (fixed-width fields:
 * 10-character cards, *NODE I8,3E16, *ELEMENT_SHELL I8), every card of the spec present, the
 * mass on the deck equal to m1 + m2, set ids unique across set types, byte-identical reruns,
 * and a golden file of the single-column model. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "aems/export.h"
#include "aems/layout.h"
#include "aems/pipeline.h"
#include "aems/version.h"
#include "export_common.h"
#include "fe_testutil.h"


/* Field [col, col + w) of a line parsed as a number: the whole field must be a number. */
static double fnum(const char *line, int col, int w)
{
    char buf[64];
    int len = (int)strcspn(line, "\n");
    if (col + w > len)
        fail_msg("line '%.*s' shorter than column %d", len, line, col + w);
    memcpy(buf, line + col, (size_t)w);
    buf[w] = '\0';
    char *end;
    double v = strtod(buf, &end);
    if (end == buf || *end != '\0')
        fail_msg("field [%d,%d) of '%.*s' is not a right-aligned number: '%s'", col, col + w,
                 len, line, buf);
    return v;
}

/* The first data line (not a $ comment) after the n-th occurrence of keyword line `kw`. */
static const char *data_line(const char *deck, const char *kw, int nth, int skip)
{
    const char *p = deck;
    size_t kl = strlen(kw);
    for (;;) {
        p = strstr(p, kw);
        if (!p)
            return NULL;
        if ((p == deck || p[-1] == '\n') && p[kl] == '\n' && nth-- == 0)
            break;
        p += kl;
    }
    p = strchr(p, '\n') + 1;
    for (;; p = strchr(p, '\n') + 1) {
        if (*p == '$')
            continue;
        if (skip-- == 0)
            return p;
    }
}

static int line_len(const char *p)
{
    return (int)strcspn(p, "\n");
}

typedef struct fixture {
    char *dir, path[512];
    aems_mesh *m;
    char *deck;
} fixture;

static int setup(void **state)
{
    fixture *f = calloc(1, sizeof *f);
    f->dir = fe_test_tmpdir();
    f->m = fe_test_mesh("front-half", 0.02);
    snprintf(f->path, sizeof f->path, "%s/a.k", f->dir);
    aems_error err;
    if (aems_export_lsdyna(f->m, f->path, NULL, &err))
        fail_msg("%s", err.message);
    f->deck = fe_test_slurp(f->path, NULL);
    *state = f;
    return f->deck ? 0 : -1;
}

static int teardown(void **state)
{
    fixture *f = *state;
    free(f->deck);
    aems_mesh_free(f->m);
    fe_test_rmdir(f->dir);
    free(f->dir);
    free(f);
    return 0;
}

static void test_every_card(void **state)
{
    fixture *f = *state;
    static const char *const cards[] = {
        "*KEYWORD", "*TITLE", "*CONTROL_UNITS", "*CONTROL_TERMINATION", "*CONTROL_TIMESTEP",
        "*CONTROL_HOURGLASS", "*CONTROL_ENERGY", "*CONTROL_CONTACT", "*CONTROL_SHELL", "*DATABASE_GLSTAT",
        "*DATABASE_MATSUM", "*DATABASE_RWFORC", "*DATABASE_NODOUT", "*DATABASE_HISTORY_NODE",
        "*DATABASE_BINARY_D3PLOT", "*PART", "*SECTION_SHELL", "*MAT_PIECEWISE_LINEAR_PLASTICITY",
        "*MAT_ELASTIC", "*NODE", "*ELEMENT_SHELL", "*SET_NODE_LIST", "*SET_PART_LIST",
        "*CONSTRAINED_NODAL_RIGID_BODY_SPC_INERTIA", "*CONSTRAINED_NODAL_RIGID_BODY_SPC",
        "*INITIAL_VELOCITY", "*RIGIDWALL_PLANAR_ID", "*CONTACT_AUTOMATIC_SINGLE_SURFACE_ID",
        "*DATABASE_SECFORC", "*DATABASE_RBDOUT", "*DATABASE_RCFORC",
        "*DATABASE_CROSS_SECTION_PLANE_ID", "*END"};
    for (size_t i = 0; i < sizeof cards / sizeof cards[0]; i++)
        if (!data_line(f->deck, cards[i], 0, 0) && strcmp(cards[i], "*END"))
            fail_msg("card %s missing", cards[i]);
    assert_non_null(strstr(f->deck, "\n*END\n"));
    assert_int_equal(strncmp(f->deck, "*KEYWORD\n", 9), 0);
    /* units stated in the $ header and in *CONTROL_UNITS */
    assert_non_null(strstr(f->deck, "$ Units: mm-ms-kg (length mm, time ms, mass kg, force kN"));
    const char *u = data_line(f->deck, "*CONTROL_UNITS", 0, 0);
    assert_int_equal(strncmp(u, "        mm        ms        kg", 30), 0);
    /* control cards by column */
    const char *l = data_line(f->deck, "*CONTROL_TERMINATION", 0, 0);
    assert_true(fnum(l, 0, 10) == 200.0); /* the built-in t_end 0.2 s = 200 ms */
    l = data_line(f->deck, "*CONTROL_ENERGY", 0, 0);
    assert_true(fnum(l, 0, 10) == 2 && fnum(l, 10, 10) == 2 && fnum(l, 20, 10) == 2);
    l = data_line(f->deck, "*CONTROL_CONTACT", 0, 0);
    assert_true(fnum(l, 10, 10) == 1.0); /* RWPNAL: rigid-body nodes meet the wall */
    l = data_line(f->deck, "*INITIAL_VELOCITY", 0, 1);
    assert_true(fnum(l, 0, 10) == -10.0); /* 10 m/s = 10 mm/ms towards the wall */
    l = data_line(f->deck, "*RIGIDWALL_PLANAR_ID", 0, 1);
    assert_true(fnum(l, 0, 10) == 6); /* the WALL node set */
    l = data_line(f->deck, "*RIGIDWALL_PLANAR_ID", 0, 2);
    assert_true(fnum(l, 0, 10) == 0 && fnum(l, 30, 10) == 1.0); /* x = 0, normal +x */
    assert_true(fnum(l, 60, 10) == 0.2); /* FRIC, as the Abaqus deck's wall friction */
    /* no *MAT_RIGID, *CONSTRAINED_EXTRA_NODES or *ELEMENT_MASS any more */
    assert_null(strstr(f->deck, "*MAT_RIGID"));
    assert_null(strstr(f->deck, "*CONSTRAINED_EXTRA_NODES"));
    assert_null(strstr(f->deck, "*ELEMENT_MASS"));
    l = data_line(f->deck, "*MAT_PIECEWISE_LINEAR_PLASTICITY", 0, 0);
    assert_true(fabs(fnum(l, 10, 10) - 7.85e-6) < 1e-15);
    assert_true(fnum(l, 20, 10) == 210.0 && fnum(l, 30, 10) == 0.3 && fnum(l, 40, 10) == 0.18);
    l = data_line(f->deck, "*DATABASE_HISTORY_NODE", 0, 0);
    assert_true(fnum(l, 0, 10) == aems_mesh_ref_node(f->m, AEMS_REF_ENGINE, NULL));
    assert_true(fnum(l, 10, 10) == aems_mesh_ref_node(f->m, AEMS_REF_BODY, NULL));
    /* the bumper reference node is the third history node (aems fe reads the bumper's travel
     * from it) and the main node (PNODE) of the bumper's nodal rigid body (set 4): no orphan
     * node */
    long bump = aems_mesh_ref_node(f->m, AEMS_REF_BUMPER, NULL);
    assert_true(bump > 0);
    assert_true(fnum(l, 20, 10) == bump);
    l = data_line(f->deck, "*CONSTRAINED_NODAL_RIGID_BODY_SPC", 0, 0);
    assert_true(fnum(l, 0, 10) == 8 && fnum(l, 20, 10) == 4 && fnum(l, 30, 10) == bump);
    /* the aems version in the header */
    assert_non_null(strstr(f->deck, "$ aems " AEMS_VERSION_STRING " -- LS-DYNA"));
}

/* History output every t_end / 1000 but at most every 0.1 ms: at t_end 0.2 s (the
 * validation run of ../shared/fe-results, written with 0.2 ms) the interval is 0.1 ms,
 * at 0.05 s it is 0.05 ms; D3PLOT stays t_end / 50. */
static void test_history_interval(void **state)
{
    fixture *f = *state;
    const double t_end[] = {0.2, 0.05, 1.0};
    const double want_ms[] = {0.1, 0.05, 0.1};
    for (int k = 0; k < 3; k++) {
        aems_fe_input in;
        aems_layout lay;
        aems_fe_input_default(&in);
        in.element_size_m = 0.03;
        in.t_end_s = t_end[k];
        assert_int_equal(aems_layout_builtin("front-half", &lay, NULL), AEMS_OK);
        aems_mesh *m = NULL;
        assert_int_equal(aems_mesh_build(&in, &lay, &m, NULL), AEMS_OK);
        char path[600];
        snprintf(path, sizeof path, "%s/h%d.k", f->dir, k);
        aems_error err;
        assert_int_equal(aems_export_lsdyna(m, path, NULL, &err), AEMS_OK);
        char *deck = fe_test_slurp(path, NULL);
        for (int c = 0; c < 4; c++) {
            static const char *const kw[] = {"*DATABASE_GLSTAT", "*DATABASE_MATSUM",
                                             "*DATABASE_RWFORC", "*DATABASE_NODOUT"};
            const char *l = data_line(deck, kw[c], 0, 0);
            if (fabs(fnum(l, 0, 10) - want_ms[k]) > 1e-12)
                fail_msg("t_end %g s: %s dt %g ms, want %g", t_end[k], kw[c], fnum(l, 0, 10),
                         want_ms[k]);
        }
        assert_true(fabs(fnum(data_line(deck, "*DATABASE_BINARY_D3PLOT", 0, 0), 0, 10) -
                         t_end[k] * 1e3 / 50) < 1e-9);
        free(deck);
        aems_mesh_free(m);
    }
}

/* Parts and sections: one of each per shell part, thickness from the design in mm. */
static void test_parts_sections(void **state)
{
    fixture *f = *state;
    for (size_t i = 0; i < aems_mesh_part_count(f->m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(f->m, i);
        const char *l = data_line(f->deck, "*PART", (int)i, 1);
        assert_true(fnum(l, 0, 10) == p->id && fnum(l, 10, 10) == p->id);
        assert_true(fnum(l, 20, 10) == (p->kind == AEMS_PART_MEMBER ? 1 : 2));
        l = data_line(f->deck, "*SECTION_SHELL", (int)i, 0);
        /* NIP 5 for the members, 1 for the rigid bumper (OpenRadioss warning 1084) */
        assert_true(fnum(l, 0, 10) == p->id && fnum(l, 10, 10) == 2 &&
                    fnum(l, 30, 10) == (p->kind == AEMS_PART_MEMBER ? 5 : 1));
        l = data_line(f->deck, "*SECTION_SHELL", (int)i, 1);
        for (int c = 0; c < 4; c++)
            assert_true(fabs(fnum(l, 10 * c, 10) - p->thickness_m * 1e3) < 1e-12);
    }
}

/* The node ids of the n-th *SET_NODE_LIST (a 0-terminated array to free). */
static long *set_nodes(const char *deck, int nth)
{
    const char *l = data_line(deck, "*SET_NODE_LIST", nth, 1);
    size_t n = 0, cap = 64;
    long *v = malloc(cap * sizeof *v);
    for (; *l != '*'; l = strchr(l, '\n') + 1)
        for (int c = 0; c + 10 <= line_len(l); c += 10) {
            if (n + 2 > cap)
                v = realloc(v, (cap *= 2) * sizeof *v);
            v[n++] = (long)fnum(l, c, 10);
        }
    v[n] = 0;
    return v;
}

/* *NODE I8,3E16 and *ELEMENT_SHELL I8 read by column against the mesh; then the mass of
 * the deck as a solver counts it: every node's lumped shell mass (a quarter of each shell,
 * area from the deck's nodes x t x rho), less that of the engine and body rigid bodies'
 * nodes (sets 2 and 3), whose mass properties are given, plus their TM = m1 + m2. */
static void test_mesh_and_mass(void **state)
{
    fixture *f = *state;
    long nn = aems_mesh_node_count(f->m), ne = aems_mesh_element_count(f->m);
    double(*xyz)[3] = malloc(sizeof *xyz * (size_t)(nn + 1));
    const char *l = data_line(f->deck, "*NODE", 0, 0);
    for (long k = 1; k <= nn; k++, l = strchr(l, '\n') + 1) {
        assert_int_equal(line_len(l), 56);
        assert_true(fnum(l, 0, 8) == k);
        double want[3];
        aems_mesh_node_xyz(f->m, k, want);
        for (int c = 0; c < 3; c++) {
            xyz[k][c] = fnum(l, 8 + 16 * c, 16);
            assert_true(fabs(xyz[k][c] - want[c] * 1e3) < 1e-6);
        }
    }
    assert_true(*l == '*');
    double thick[16] = {0}, shells_kg = 0, *node_kg = calloc((size_t)nn + 1, sizeof *node_kg);
    for (size_t i = 0; i < aems_mesh_part_count(f->m); i++)
        thick[i + 1] = aems_mesh_part_get(f->m, i)->thickness_m * 1e3;
    l = data_line(f->deck, "*ELEMENT_SHELL", 0, 0);
    for (long k = 1; k <= ne; k++, l = strchr(l, '\n') + 1) {
        assert_int_equal(line_len(l), 48);
        assert_true(fnum(l, 0, 8) == k);
        int pid = (int)fnum(l, 8, 8);
        long n[4];
        for (int c = 0; c < 4; c++)
            n[c] = (long)fnum(l, 16 + 8 * c, 8);
        double d1[3], d2[3];
        for (int c = 0; c < 3; c++)
            d1[c] = xyz[n[2]][c] - xyz[n[0]][c], d2[c] = xyz[n[3]][c] - xyz[n[1]][c];
        double cx = d1[1] * d2[2] - d1[2] * d2[1], cy = d1[2] * d2[0] - d1[0] * d2[2],
               cz = d1[0] * d2[1] - d1[1] * d2[0];
        double kg = 0.5 * sqrt(cx * cx + cy * cy + cz * cz) * thick[pid] * 7.85e-6;
        shells_kg += kg;
        for (int c = 0; c < 4; c++)
            node_kg[n[c]] += kg / 4;
    }
    double held = 0, tm = 0;
    for (int s = 1; s <= 2; s++) { /* ENGINE, BODY: TM on the s-th inertia card */
        long *ids = set_nodes(f->deck, s);
        for (long *q = ids; *q; q++)
            held += node_kg[*q];
        free(ids);
        tm += fnum(data_line(f->deck, "*CONSTRAINED_NODAL_RIGID_BODY_SPC_INERTIA", s - 1, 2), 30,
                   10);
    }
    /* TM is written in 10 columns (8 significant digits here) */
    if (!(fabs(shells_kg - held + tm - 1025.0) < 1e-4))
        fail_msg("deck mass %.9g - %.9g + %.9g != 1025 kg", shells_kg, held, tm);
    free(node_kg);
    free(xyz);
}

/* Set ids unique across *SET_NODE_LIST and *SET_PART_LIST; the ENGINE set holds the engine
 * node and two full rings. */
static void test_set_ids(void **state)
{
    fixture *f = *state;
    long ids[16];
    int n = 0;
    for (int k = 0; k < 8; k++) {
        const char *l = data_line(f->deck, "*SET_NODE_LIST", k, 0);
        if (!l)
            break;
        ids[n++] = (long)fnum(l, 0, 10);
    }
    ids[n++] = (long)fnum(data_line(f->deck, "*SET_PART_LIST", 0, 0), 0, 10);
    assert_int_equal(n, 6);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < i; j++)
            assert_true(ids[i] != ids[j]);
    /* the ENGINE set: the rings alone (the CG node is the rigid body's PNODE) */
    const aems_mesh_part *k2p = aems_mesh_part_get(f->m, 0);
    const char *l = data_line(f->deck, "*SET_NODE_LIST", 1, 1);
    assert_true(fnum(l, 0, 10) == aems_mesh_ring_node(f->m, k2p, k2p->n_rows, 0));
}

/* Issue 16 item 1: one cross section per member part (CSID = part id, its own part set,
 * the plane x = the middle of the member's last element row, normal +x), SECFORC / RBDOUT /
 * RCFORC at the history interval, Cowper–Symonds C = 40.4 1/s = 0.0404 1/ms and P = 5 on the
 * flow curve, crash shell settings ISTUPD 1 and BWC 1. The fixture's 20 mm mesh: k2p from
 * x = 1 + 4 mm (gap + the bumper spacer), 750 mm long, ceil(750/20) = 38 rows: plane at
 * 755 - 750/76 = 745.132 mm; k1p 350 mm after the 2.5 mm engine spacer, 18 rows, ends at
 * 1107.5 mm: 1107.5 - 350/36 = 1097.778 mm. */
static void test_crash_outputs(void **state)
{
    fixture *f = *state;
    long nmem = 0;
    for (size_t i = 0; i < aems_mesh_part_count(f->m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(f->m, i);
        if (p->kind != AEMS_PART_MEMBER)
            continue;
        const char *l = data_line(f->deck, "*DATABASE_CROSS_SECTION_PLANE_ID", (int)nmem, 0);
        assert_non_null(l);
        assert_true(fnum(l, 0, 10) == p->id);
        l = data_line(f->deck, "*DATABASE_CROSS_SECTION_PLANE_ID", (int)nmem, 1);
        long psid = (long)fnum(l, 0, 10);
        assert_int_equal(psid, 10 + p->id);
        double x = (p->x1_m - 0.5 * (p->x1_m - p->x0_m) / p->n_rows) * 1e3;
        assert_true(fabs(fnum(l, 10, 10) - x) < 1e-3); /* 10 columns */
        assert_true(fnum(l, 40, 10) > fnum(l, 10, 10));            /* normal +x */
        assert_true(fnum(l, 20, 10) == fnum(l, 50, 10) && fnum(l, 30, 10) == fnum(l, 60, 10));
        /* its part set holds the part alone: the 6th.. *SET_PART_LIST */
        l = data_line(f->deck, "*SET_PART_LIST", (int)(1 + nmem), 0);
        assert_int_equal((long)fnum(l, 0, 10), psid);
        l = data_line(f->deck, "*SET_PART_LIST", (int)(1 + nmem), 1);
        assert_true(fnum(l, 0, 10) == p->id);
        nmem++;
    }
    assert_int_equal(nmem, 4);
    assert_null(data_line(f->deck, "*DATABASE_CROSS_SECTION_PLANE_ID", 4, 0));
    const char *l = data_line(f->deck, "*DATABASE_CROSS_SECTION_PLANE_ID", 0, 1);
    assert_true(fabs(fnum(l, 10, 10) - 745.132) < 1e-3);
    l = data_line(f->deck, "*DATABASE_CROSS_SECTION_PLANE_ID", 1, 1);
    assert_true(fabs(fnum(l, 10, 10) - 1097.778) < 1e-3);
    static const char *const out[] = {"*DATABASE_SECFORC", "*DATABASE_RBDOUT",
                                      "*DATABASE_RCFORC"};
    for (int k = 0; k < 3; k++) {
        l = data_line(f->deck, out[k], 0, 0);
        assert_true(fnum(l, 0, 10) == 0.1 && fnum(l, 10, 10) == 1);
    }
    l = data_line(f->deck, "*MAT_PIECEWISE_LINEAR_PLASTICITY", 0, 1);
    assert_true(fabs(fnum(l, 0, 10) - 0.0404) < 1e-15 && fnum(l, 10, 10) == 5.0);
    l = data_line(f->deck, "*CONTROL_SHELL", 0, 0);
    assert_true(fnum(l, 30, 10) == 1 && fnum(l, 50, 10) == 1);
}

static void test_deterministic(void **state)
{
    fixture *f = *state;
    char p2[600];
    snprintf(p2, sizeof p2, "%s/b.k", f->dir);
    aems_mesh *m2 = fe_test_mesh("front-half", 0.02);
    assert_int_equal(aems_export_lsdyna(m2, p2, NULL, NULL), AEMS_OK);
    size_t n1 = strlen(f->deck), n2;
    char *d2 = fe_test_slurp(p2, &n2);
    assert_int_equal(n1, n2);
    assert_memory_equal(f->deck, d2, n1);
    free(d2);
    aems_mesh_free(m2);
}

/* The single-column model against tests/golden/lsdyna_single_column.k (regenerate with
 * AEMS_UPDATE_GOLDEN=1 after a deliberate change, and review the diff). */
static void test_golden(void **state)
{
    fixture *f = *state;
    char p[600];
    snprintf(p, sizeof p, "%s/golden.k", f->dir);
    aems_mesh *m = fe_test_mesh("single-column", 0.05);
    assert_int_equal(aems_export_lsdyna(m, p, NULL, NULL), AEMS_OK);
    char *got = fe_test_slurp(p, NULL);
    const char *golden = "tests/golden/lsdyna_single_column.k";
    if (getenv("AEMS_UPDATE_GOLDEN"))
        assert_int_equal(fe_test_write(golden, got), 0);
    char *want = fe_test_slurp(golden, NULL);
    assert_non_null(want);
    assert_string_equal(got, want);
    /* column check of the golden's node card: 1 + 4 rings x 10 ring nodes + 2 refs */
    const aems_mesh_part *p0 = aems_mesh_part_get(m, 0);
    assert_int_equal(p0->n_circ, 10); /* (88.5 / 50 -> 2) + (148.5 / 50 -> 3) = 5, x 2 */
    assert_int_equal(p0->n_rows, 7);  /* 350 / 50 */
    free(got);
    free(want);
    aems_mesh_free(m);
}

/* Every data line of every card is on the 10-column grid: each field right-aligned, nothing
 * straddling a boundary (read by column, not by whitespace). Title lines and the I8/E16
 * cards are checked with their own widths. */
static void test_column_grid(void **state)
{
    fixture *f = *state;
    const char *p = f->deck, *kw = "";
    int after_kw = 0, checked = 0;
    while (*p) {
        int len = line_len(p);
        if (*p == '*') {
            kw = p;
            after_kw = 0;
        } else if (*p != '$') {
            int title = (!strncmp(kw, "*TITLE\n", 7) ||
                         (!strncmp(kw, "*PART\n", 6) && after_kw == 0));
            int id_title = after_kw == 0 && (!strncmp(kw, "*RIGIDWALL_PLANAR_ID\n", 21) ||
                                             !strncmp(kw, "*CONTACT_AUTOMATIC_SINGLE", 25) ||
                                             !strncmp(kw, "*DATABASE_CROSS_SECTION", 23));
            int w8 = !strncmp(kw, "*NODE\n", 6) || !strncmp(kw, "*ELEMENT_SHELL\n", 15) ||
                     !strncmp(kw, "*ELEMENT_MASS\n", 14);
            if (title) {
                assert_true(len <= 80);
            } else {
                int col = 0;
                while (col < len) {
                    int w = w8 ? ((!strncmp(kw, "*NODE\n", 6) && col >= 8) ||
                                          (!strncmp(kw, "*ELEMENT_MASS\n", 14) && col == 16)
                                      ? 16
                                      : 8)
                               : 10;
                    if (id_title && col >= 10)
                        break; /* the heading text after the id */
                    if (col + w > len)
                        fail_msg("line '%.*s' (in %.*s): field at column %d is cut short", len,
                                 p, (int)strcspn(kw, "\n"), kw, col);
                    const char *fld = p + col;
                    int k = 0;
                    while (k < w && fld[k] == ' ')
                        k++;
                    if (k == w || fld[w - 1] == ' ')
                        fail_msg("line '%.*s': field [%d,%d) is blank or not right-aligned", len,
                                 p, col, col + w);
                    for (; k < w; k++)
                        if (fld[k] == ' ')
                            fail_msg("line '%.*s': field [%d,%d) holds two tokens", len, p, col,
                                     col + w);
                    col += w;
                    checked++;
                }
            }
            after_kw++;
        }
        p += len + (p[len] == '\n');
    }
    assert_true(checked > 1000);
}

/* Mirrored layout: the ENGINE set holds the eight engine-mount rings (two per tube
 * instance: the region-2 member's rear ring, the region-1 member's front ring). */
static void test_mirrored_sets(void **state)
{
    fixture *f = *state;
    char path[600];
    snprintf(path, sizeof path, "%s/mirrored.k", f->dir);
    aems_mesh *m = fe_test_mesh("front-half-mirrored", 0.03);
    assert_int_equal(aems_export_lsdyna(m, path, NULL, NULL), AEMS_OK);
    char *deck = fe_test_slurp(path, NULL);
    const char *l = data_line(deck, "*SET_NODE_LIST", 1, 1);
    long n = 0;
    for (; *l != '*'; l = strchr(l, '\n') + 1)
        n += line_len(l) / 10;
    assert_int_equal(n, 8 * aems_mesh_part_get(m, 0)->n_circ);
    assert_non_null(strstr(deck, "k2p_left (member k2p, region 2"));
    free(deck);
    aems_mesh_free(m);
}

/* Issue 16: the engine and body as *CONSTRAINED_NODAL_RIGID_BODY_SPC_INERTIA (axial, the
 * default) with PNODE = the CG node, CMO 1 / CON1 5 / CON2 7 (x translation free), the centre
 * at the CG node, TM = the lumped mass + the tied nodes' shell share, IXX = the box's
 * m (by^2 + bz^2)/12 (hand: engine 197.5888 kg x (0.7^2 + 0.6^2)/12 = 13.99588 kg m^2 =
 * 1.399588e7 kg mm^2) + the tied nodes as point masses (recomputed here from the deck's
 * shells), VTX = -V0; the wall's node set: no node of a rigid body, their three main nodes;
 * --motion free: _INERTIA without the SPC card and the bumper's plain nodal rigid body. */
static void test_rigid_bodies(void **state)
{
    fixture *f = *state;
    long nn = aems_mesh_node_count(f->m);
    double(*xyz)[3] = malloc(sizeof *xyz * (size_t)(nn + 1)), *node_kg = calloc((size_t)nn + 1,
                                                                                 sizeof *node_kg);
    for (long k = 1; k <= nn; k++)
        aems_mesh_node_xyz(f->m, k, xyz[k]);
    for (size_t i = 0; i < aems_mesh_part_count(f->m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(f->m, i);
        for (long k = 0; k < p->elem_count; k++) {
            long id, n[4];
            aems_mesh_part_element(f->m, p, k, &id, n);
            double d1[3], d2[3];
            for (int c = 0; c < 3; c++)
                d1[c] = xyz[n[2]][c] - xyz[n[0]][c], d2[c] = xyz[n[3]][c] - xyz[n[1]][c];
            double cx = d1[1] * d2[2] - d1[2] * d2[1], cy = d1[2] * d2[0] - d1[0] * d2[2],
                   cz = d1[0] * d2[1] - d1[1] * d2[0];
            double kg = 0.5 * sqrt(cx * cx + cy * cy + cz * cz) * p->thickness_m * 7850;
            for (int c = 0; c < 4; c++)
                node_kg[n[c]] += kg / 4;
        }
    }
    static const double box_kg_m2[2] = {197.5888 * (0.49 + 0.36) / 12, 0};
    for (int b = 0; b < 2; b++) {
        const char *kw = "*CONSTRAINED_NODAL_RIGID_BODY_SPC_INERTIA";
        long ref = aems_mesh_ref_node(f->m, b ? AEMS_REF_BODY : AEMS_REF_ENGINE, NULL);
        const char *l = data_line(f->deck, kw, b, 0);
        assert_true(fnum(l, 0, 10) == 6 + b && fnum(l, 20, 10) == 2 + b && fnum(l, 30, 10) == ref);
        l = data_line(f->deck, kw, b, 1);
        assert_true(fnum(l, 0, 10) == 1.0 && fnum(l, 10, 10) == 5 && fnum(l, 20, 10) == 7);
        l = data_line(f->deck, kw, b, 2);
        for (int c = 0; c < 3; c++)
            assert_true(fabs(fnum(l, 10 * c, 10) - xyz[ref][c] * 1e3) < 1e-6);
        assert_true(fnum(l, 40, 10) == 0 && fnum(l, 50, 10) == 0); /* IRCS, NODEID */
        long *ids = set_nodes(f->deck, 1 + b);
        double tied = 0, ixx = 0, iyy = 0;
        for (long *q = ids; *q; q++) {
            double dy = xyz[*q][1] - xyz[ref][1], dz = xyz[*q][2] - xyz[ref][2],
                   dx = xyz[*q][0] - xyz[ref][0];
            tied += node_kg[*q];
            ixx += node_kg[*q] * (dy * dy + dz * dz);
            iyy += node_kg[*q] * (dx * dx + dz * dz);
        }
        free(ids);
        double tm = fnum(l, 30, 10);
        l = data_line(f->deck, kw, b, 3);
        if (b == 0) {
            if (!(fabs(tm - (197.588815 + tied)) < 1e-4))
                fail_msg("engine TM %.9g, want 197.588815 + %.9g", tm, tied);
            if (!(fabs(fnum(l, 0, 10) - (box_kg_m2[0] + ixx) * 1e6) < 1.0))
                fail_msg("engine IXX %.9g kg mm^2, want (%.9g + %.9g) 1e6", fnum(l, 0, 10),
                         box_kg_m2[0], ixx);
        } else { /* body 816.4798 kg, 3.0 x 1.7 x 1.3 m: Iyy = m (9 + 1.69)/12 */
            double want = (816.4797931 * 10.69 / 12 + iyy) * 1e6;
            if (!(fabs(fnum(l, 30, 10) - want) < 1e-3 * want))
                fail_msg("body IYY %.9g kg mm^2, want %.9g", fnum(l, 30, 10), want);
        }
        l = data_line(f->deck, kw, b, 4);
        assert_true(fnum(l, 0, 10) == -10.0 && fnum(l, 30, 10) == 0.0);
    }
    /* the wall's set: the members' nodes outside the ENGINE, BODY, BUMPER sets + the 3 main
     * nodes */
    long *wall = set_nodes(f->deck, 4);
    char *in_rb = calloc((size_t)nn + 1, 1);
    for (int s = 1; s <= 3; s++) {
        long *ids = set_nodes(f->deck, s);
        for (long *q = ids; *q; q++)
            in_rb[*q] = 1;
        free(ids);
    }
    long n_wall = 0, n_ref = 0;
    for (long *q = wall; *q; q++, n_wall++) {
        assert_false(in_rb[*q]);
        n_ref += *q > aems_mesh_shell_node_count(f->m);
    }
    long n_rb = 0;
    for (long k = 1; k <= aems_mesh_shell_node_count(f->m); k++)
        n_rb += in_rb[k];
    assert_int_equal(n_ref, 3);
    assert_int_equal(n_wall, aems_mesh_shell_node_count(f->m) - n_rb + 3);
    free(wall);
    free(in_rb);
    free(node_kg);
    free(xyz);
    /* free motion */
    aems_fe_input in = *aems_mesh_input(f->m);
    in.motion = AEMS_FE_MOTION_FREE;
    aems_layout lay;
    assert_int_equal(aems_layout_builtin("front-half", &lay, NULL), AEMS_OK);
    aems_mesh *m = NULL;
    assert_int_equal(aems_mesh_build(&in, &lay, &m, NULL), AEMS_OK);
    char path[600];
    snprintf(path, sizeof path, "%s/free.k", f->dir);
    assert_int_equal(aems_export_lsdyna(m, path, NULL, NULL), AEMS_OK);
    char *deck = fe_test_slurp(path, NULL);
    assert_null(strstr(deck, "_SPC"));
    const char *l = data_line(deck, "*CONSTRAINED_NODAL_RIGID_BODY_INERTIA", 0, 1);
    assert_non_null(l);
    assert_true(fabs(fnum(l, 0, 10) - 756.25) < 1e-9); /* XC right after card 1 */
    assert_non_null(data_line(deck, "*CONSTRAINED_NODAL_RIGID_BODY", 0, 0));
    free(deck);
    aems_mesh_free(m);
}

/* Issue 16's deck header (fe_provenance): the design source, and aems run's verdict line
 * only when the options carry one; a long or unsafe text is cut to 80 columns and made safe
 * ("--" ends an XML comment, a newline would end the card); no options: no line (the golden
 * decks of the tests have none). */
static void test_provenance(void **state)
{
    (void)state;
    char text[512];
    fe_provenance(text, sizeof text, "$", NULL);
    assert_string_equal(text, "");
    aems_export_options o = {.design_source = "built-in"};
    fe_provenance(text, sizeof text, "$", &o);
    assert_string_equal(text, "$ aems-design: built-in\n");
    o.design_source = "cars/a--b\nc.xml";
    o.has_verdict = 1;
    o.verdict = "FAIL: region 1 matching off by 3.2 %";
    fe_provenance(text, sizeof text, "**", &o);
    assert_string_equal(text, "** aems-design: cars/a-_b c.xml\n"
                              "** aems-run: verdict: FAIL: region 1 matching off by 3.2 %\n");
    o.verdict = "";
    o.verdict_pass = 1;
    fe_provenance(text, sizeof text, "$", &o);
    assert_non_null(strstr(text, "$ aems-run: verdict: PASS\n"));
    char longname[300];
    memset(longname, 'x', sizeof longname - 1);
    longname[sizeof longname - 1] = 0;
    o.design_source = longname;
    o.has_verdict = 0;
    fe_provenance(text, sizeof text, "$", &o);
    assert_int_equal(strlen(text), 80 + 1); /* 80 columns and the newline */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_card),   cmocka_unit_test(test_parts_sections),
        cmocka_unit_test(test_mesh_and_mass), cmocka_unit_test(test_set_ids),
        cmocka_unit_test(test_deterministic), cmocka_unit_test(test_golden),
        cmocka_unit_test(test_column_grid),   cmocka_unit_test(test_mirrored_sets),
        cmocka_unit_test(test_history_interval), cmocka_unit_test(test_crash_outputs),
        cmocka_unit_test(test_rigid_bodies), cmocka_unit_test(test_provenance),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
