/* test_export_abaqus.c — the Abaqus/Explicit deck and its mesh include read back: one *NODE
 * block with every node, S4R elements per part, sections with the design thickness, every
 * keyword the spec asks for, no point mass in the mesh file, deck mass = m1 + m2, identical
 * reruns and a golden file of the single-column model. */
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
#include "fe_testutil.h"

static int count(const char *s, const char *needle)
{
    int n = 0;
    for (const char *p = s; (p = strstr(p, needle)); p += strlen(needle))
        n++;
    return n;
}

static void export_to(const char *dir, const char *layout, double size, char **deck,
                      char **mesh, aems_mesh **mo)
{
    char p[600], q[600];
    aems_mesh *m = fe_test_mesh(layout, size);
    assert_non_null(m);
    snprintf(p, sizeof p, "%s/%s", dir, AEMS_EXPORT_ABAQUS);
    snprintf(q, sizeof q, "%s/%s", dir, AEMS_EXPORT_ABAQUS_MESH);
    aems_error err;
    if (aems_export_abaqus(m, p, AEMS_EXPORT_ABAQUS_MESH, NULL, &err))
        fail_msg("%s", err.message);
    *deck = fe_test_slurp(p, NULL);
    *mesh = fe_test_slurp(q, NULL);
    assert_non_null(*deck);
    assert_non_null(*mesh);
    *mo = m;
}

static void test_deck(void **state)
{
    (void)state;
    char *dir = fe_test_tmpdir(), *deck, *mesh;
    aems_mesh *m;
    export_to(dir, "front-half", 0.02, &deck, &mesh, &m);
    static const char *const kw[] = {
        "*HEADING\n", "*INCLUDE, INPUT=" AEMS_EXPORT_ABAQUS_MESH "\n", "*MATERIAL, NAME=STEEL\n",
        "*DENSITY\n7.85e-09,\n", "*ELASTIC\n210000., 0.3\n", "*PLASTIC\n180., 0.\n300., 0.2\n",
        "*RIGID BODY, REF NODE=ENGINE_REF, TIE NSET=ENGINE_TIE\n",
        "*RIGID BODY, REF NODE=BODY_REF, TIE NSET=BODY_TIE\n",
        "*RIGID BODY, REF NODE=BUMPER_REF, ELSET=bumper, TIE NSET=BUMPER_TIE\n",
        "*ELEMENT, TYPE=MASS, ELSET=ENGINE_MASS\n", "*MASS, ELSET=BODY_MASS\n",
        "*INITIAL CONDITIONS, TYPE=VELOCITY\nALL_NODES, 1, -10000.\n",
        "*SURFACE, TYPE=CYLINDER, NAME=WALL\n", "*RIGID BODY, ANALYTICAL SURFACE=WALL",
        "*DYNAMIC, EXPLICIT\n, 0.2\n", "*CONTACT\n", "*CONTACT PAIR", "*ENERGY OUTPUT\nALLKE",
        "*END STEP\n",
        /* issue 16: rotary inertia of the lumped masses, axial motion, the engine and body
         * stopped by the wall, its friction as in the LS-DYNA deck, the wall force */
        "*ELEMENT, TYPE=ROTARYI, ELSET=ENGINE_INERTIA\n", "*ROTARY INERTIA, ELSET=BODY_INERTIA\n",
        "*BOUNDARY\nENGINE_REF, 2, 6\nBODY_REF, 2, 6\nBUMPER_REF, 2, 6\n",
        "*SURFACE, TYPE=NODE, NAME=RIGID_BODY_STOPS\nENGINE_REF,\nBODY_REF,\n",
        "RIGID_BODY_STOPS, WALL\n", "*FRICTION\n0.2\n",
        "*SURFACE, TYPE=ELEMENT, NAME=VEHICLE_FRONT\nbumper,\nMEMBERS,\n",
        "*NODE OUTPUT, NSET=WALL_REF\nRF1\n"};
    for (size_t i = 0; i < sizeof kw / sizeof kw[0]; i++)
        if (!strstr(deck, kw[i]))
            fail_msg("deck lacks '%s'", kw[i]);
    /* mesh file: one *NODE block holding every node, no mass elements */
    assert_int_equal(count(mesh, "*NODE\n"), 1);
    assert_null(strstr(mesh, "MASS"));
    const char *p = strstr(mesh, "*NODE\n") + 6;
    long n = 0;
    for (; *p != '*'; p = strchr(p, '\n') + 1) {
        long id;
        double x[3], want[3];
        assert_int_equal(sscanf(p, "%ld, %lf, %lf, %lf", &id, &x[0], &x[1], &x[2]), 4);
        assert_int_equal(id, ++n);
        aems_mesh_node_xyz(m, id, want);
        for (int c = 0; c < 3; c++)
            assert_true(fabs(x[c] - want[c] * 1e3) < 1e-6);
    }
    assert_int_equal(n, aems_mesh_node_count(m));
    /* elements and sections per part; deck mass from sections + *MASS = m1 + m2 */
    double kg = 0;
    for (size_t i = 0; i < aems_mesh_part_count(m); i++) {
        const aems_mesh_part *pt = aems_mesh_part_get(m, i);
        char hdr[2 * AEMS_NAME_MAX + 64];
        snprintf(hdr, sizeof hdr, "*ELEMENT, TYPE=S4R, ELSET=%s\n", pt->label);
        const char *e = strstr(mesh, hdr);
        assert_non_null(e);
        e += strlen(hdr);
        long ne = 0;
        for (; *e != '*'; e = strchr(e, '\n') + 1)
            ne++;
        assert_int_equal(ne, pt->elem_count);
        snprintf(hdr, sizeof hdr, "*SHELL SECTION, ELSET=%s, MATERIAL=STEEL\n", pt->label);
        const char *s = strstr(deck, hdr);
        assert_non_null(s);
        double t = strtod(s + strlen(hdr), NULL);
        assert_true(fabs(t - pt->thickness_m * 1e3) < 1e-12);
    }
    aems_fe_mass_balance b;
    assert_int_equal(aems_fe_mass_balance_compute(m, &b, NULL), AEMS_OK);
    const char *ms = strstr(deck, "*MASS, ELSET=ENGINE_MASS\n");
    kg += strtod(ms + 25, NULL) * 1e3;
    ms = strstr(deck, "*MASS, ELSET=BODY_MASS\n");
    kg += strtod(ms + 23, NULL) * 1e3;
    assert_true(fabs(kg + b.structure_kg - 1025.0) < 1e-6);
    /* the engine's box inertia in tonne mm^2: 197.588815 kg (0.7^2 + 0.6^2) m^2 / 12 =
     * 13.99587 kg m^2 = 13995.87 t mm^2; I22 with (0.6^2 + 0.6^2): 11855.33 */
    ms = strstr(deck, "*ROTARY INERTIA, ELSET=ENGINE_INERTIA\n");
    assert_non_null(ms);
    double i11, i22, i33;
    assert_int_equal(sscanf(ms + 37, "%lf, %lf, %lf", &i11, &i22, &i33), 3);
    assert_true(fabs(i11 - 13995.8744) < 1e-3 && fabs(i22 - 11855.3289) < 1e-3 &&
                fabs(i33 - i11) < 1e-9);
    /* determinism */
    char *dir2 = fe_test_tmpdir(), *deck2, *mesh2;
    aems_mesh *m2;
    export_to(dir2, "front-half", 0.02, &deck2, &mesh2, &m2);
    assert_string_equal(deck, deck2);
    assert_string_equal(mesh, mesh2);
    free(deck2), free(mesh2), aems_mesh_free(m2), fe_test_rmdir(dir2), free(dir2);
    free(deck), free(mesh), aems_mesh_free(m), fe_test_rmdir(dir), free(dir);
}

/* The one-part block for the CalculiX decks: the part's nodes (shared ring included), its
 * elements, its end rings. */
static void test_only_part(void **state)
{
    (void)state;
    aems_mesh *m = fe_test_mesh("front-half", 0.05);
    char *buf = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&buf, &n);
    aems_inp_mesh_options o = {1e3, "S4", 0, 2}; /* k1p: rear member of the lower tube */
    assert_int_equal(aems_inp_write_mesh(f, m, &o, NULL), AEMS_OK);
    fclose(f);
    const aems_mesh_part *k1p = aems_mesh_part_get(m, 1);
    assert_non_null(strstr(buf, "*ELEMENT, TYPE=S4, ELSET=k1p\n"));
    assert_null(strstr(buf, "ELSET=k2p"));
    assert_non_null(strstr(buf, "*NSET, NSET=k1p_FRONT\n"));
    const char *p = strstr(buf, "*NODE\n") + 6;
    long nodes = 0;
    for (; *p != '*'; p = strchr(p, '\n') + 1)
        nodes++;
    assert_int_equal(nodes, (long)(k1p->n_rows + 1) * k1p->n_circ);
    free(buf);
    aems_mesh_free(m);
}

static void test_golden(void **state)
{
    (void)state;
    char *dir = fe_test_tmpdir(), *deck, *mesh;
    aems_mesh *m;
    export_to(dir, "single-column", 0.05, &deck, &mesh, &m);
    static const char *const g[2] = {"tests/golden/abaqus_single_column.inp",
                                     "tests/golden/abaqus_single_column_mesh.inp"};
    char *got[2] = {deck, mesh};
    for (int i = 0; i < 2; i++) {
        if (getenv("AEMS_UPDATE_GOLDEN"))
            assert_int_equal(fe_test_write(g[i], got[i]), 0);
        char *want = fe_test_slurp(g[i], NULL);
        assert_non_null(want);
        assert_string_equal(got[i], want);
        free(want);
    }
    free(deck), free(mesh), aems_mesh_free(m), fe_test_rmdir(dir), free(dir);
}

/* Abaqus input syntax over both files: keyword lines "*NAME[, KEY[=VALUE]]...", data lines
 * of *NODE four numbers, of *ELEMENT TYPE=S4R five whole numbers, set lines at most 16
 * entries; no line longer than 256 characters. */
static void check_syntax(const char *text)
{
    const char *p = text;
    char kw[128] = "";
    while (*p) {
        int len = (int)strcspn(p, "\n");
        assert_true(len <= 256);
        if (!strncmp(p, "**", 2)) {
            /* comment */
        } else if (*p == '*') {
            assert_true(len < (int)sizeof kw);
            memcpy(kw, p, (size_t)len);
            kw[len] = '\0';
            for (int i = 1; i < len; i++) {
                char c = p[i];
                if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == ' ' ||
                      c == ',' || c == '=' || c == '_' || c == '.' || (c >= 'a' && c <= 'z')))
                    fail_msg("keyword line '%.*s': character '%c'", len, p, c);
                if (c == ',')
                    assert_true(p[i + 1] == ' ');
            }
        } else if (!strcmp(kw, "*NODE")) {
            double a, b, c;
            long id;
            char tail;
            if (sscanf(p, "%ld, %lf, %lf, %lf%c", &id, &a, &b, &c, &tail) != 5 || tail != '\n')
                fail_msg("node line '%.*s'", len, p);
        } else if (!strncmp(kw, "*ELEMENT, TYPE=S4R", 18)) {
            long v[5];
            if (sscanf(p, "%ld, %ld, %ld, %ld, %ld", &v[0], &v[1], &v[2], &v[3], &v[4]) != 5)
                fail_msg("element line '%.*s'", len, p);
        } else if (!strncmp(kw, "*NSET", 5) || !strncmp(kw, "*ELSET", 6)) {
            int commas = 0;
            for (int i = 0; i < len; i++)
                commas += p[i] == ',';
            assert_true(commas <= 15);
        }
        p += len + (p[len] == '\n');
    }
}

static void test_syntax(void **state)
{
    (void)state;
    char *dir = fe_test_tmpdir(), *deck, *mesh;
    aems_mesh *m;
    export_to(dir, "front-half-mirrored", 0.03, &deck, &mesh, &m);
    check_syntax(deck);
    check_syntax(mesh);
    assert_non_null(strstr(mesh, "*ELEMENT, TYPE=S4R, ELSET=k1ppp_left\n"));
    assert_non_null(strstr(mesh, "*NSET, NSET=k2p_right_REAR\n"));
    free(deck), free(mesh), aems_mesh_free(m), fe_test_rmdir(dir), free(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_deck),
        cmocka_unit_test(test_only_part),
        cmocka_unit_test(test_golden),
        cmocka_unit_test(test_syntax),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
