/* test_feresults.c — the OpenRadioss readers (include/aems/feresults.h) on the real run of
 * tests/data/fe/validation-h20 (copied from ../shared/fe-results/validation-h20). Every
 * value asserted was read by hand from the th_to_csv file aems_crashT01.csv of that run
 * (columns: 80 DX of node 3265 the engine, 95 DX of node 3266 the body, 23/41 IE of k2p/k2pp,
 * 32/50 IE of k1p/k1ppp, 74 FNX of the rigid wall; deck units mm, ms, kg, kN, J):
 *   region 1 crush max = max(DX3265 - DX3266) = 561.1146 mm at 199.80 ms (CSV, 7 digits);
 *   region 2 crush max = -min(DX3265) - gap 1 mm = 734.9074 - 1 = 733.9074 mm;
 *   energies at the end: region 1 4544.808 + 6681.715 = 11226.523 J, region 2 16613.31 +
 *   16562.26 = 33175.57 J; wall force peak -FNX = 7669.474 kN at 158.4001 ms; the body node
 *   is 1.027 mm from the wall at 158.2002 ms and 0.284 mm at 158.4001 ms (1 mm reached at
 *   158.2075 ms); (IE + KE) / KE0 at the end = (44402.09 + 989.2975) / 51250 = 0.885686.
 * The listings: Starter 0 errors, 5 warnings (ids 1084 x2, 1167, 343, 446), 4.43 s; Engine
 * NORMAL TERMINATION, 162625 cycles, 1856.00 s, energy error -0.5 % at the last cycle. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "aems/feresults.h"

#define DATA "tests/data/fe/validation-h20"

static void assert_close(double got, double want, double tol)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("got %.10g, want %.10g (tol %g)", got, want, tol);
}

static void test_t01_layout(void **state)
{
    (void)state;
    aems_th th;
    aems_error err;
    assert_int_equal(aems_th_read_t01(DATA "/aems_crashT01", DATA "/aems_crashT01_TITLES", &th,
                                      &err), AEMS_OK);
    assert_int_equal(th.n_rows, 1000);
    assert_int_equal(th.n_cols, 110);
    assert_string_equal(th.source, "T01");
    assert_non_null(strstr(th.banner, "OpenRadioss"));
    assert_int_equal(th.col[1].kind, AEMS_TH_GLOBAL);
    assert_string_equal(th.col[1].title, "INTERNAL ENERGY");
    assert_string_equal(th.col[22].title, "OUTLET ENERGY");
    assert_int_equal(th.col[23].kind, AEMS_TH_PART);
    assert_int_equal(th.col[23].id, 1);
    assert_string_equal(th.col[23].title, "k2p (member k2p, region 2, t 1 mm)");
    assert_string_equal(th.col[23].var, "IE");
    assert_string_equal(th.col[30].var, "ERODED");
    assert_int_equal(aems_th_find_group(&th, "TH-RWALL", 1, "FNX"), 74);
    assert_int_equal(aems_th_find_group(&th, "DATABASE_HISTORY_NODE", 3265, "DX"), 80);
    assert_int_equal(aems_th_find_group(&th, "database_history_node", 3266, "ARZ"), 109);
    assert_int_equal(aems_th_find_group(&th, "TH-RWALL", 2, "FNX"), -1);
    /* last sample: 199.8008 ms; the body DX -1097.199 mm (CSV) */
    assert_close(th.v[999 * 110 + 0], 199.8008, 1e-4);
    assert_close(th.v[999 * 110 + 95], -1097.199, 1e-3);
    aems_th_free(&th);
}

/* The T01 reader gives what th_to_csv wrote (the wall and contact forces as the central
 * difference of the stored impulses included), to the CSV's 7 digits. */
static void test_t01_equals_csv(void **state)
{
    (void)state;
    aems_th a, b;
    aems_error err;
    assert_int_equal(aems_th_read_t01(DATA "/aems_crashT01", DATA "/aems_crashT01_TITLES", &a,
                                      &err), AEMS_OK);
    assert_int_equal(aems_th_read_csv(DATA "/aems_crashT01_head100.csv", &b, &err), AEMS_OK);
    assert_int_equal(b.n_rows, 100);
    assert_int_equal(b.n_cols, a.n_cols);
    for (size_t c = 0; c < a.n_cols; c++) {
        assert_int_equal(a.col[c].kind, b.col[c].kind);
        assert_string_equal(a.col[c].var, b.col[c].var);
        if (a.col[c].kind == AEMS_TH_GROUP) {
            assert_string_equal(a.col[c].group, b.col[c].group);
            assert_int_equal(a.col[c].id, b.col[c].id);
        }
        double scale = 0;
        for (size_t j = 0; j < 100; j++)
            scale = fmax(scale, fabs(b.v[j * b.n_cols + c]));
        for (size_t j = 0; j < 100; j++)
            assert_close(a.v[j * a.n_cols + c], b.v[j * b.n_cols + c], 2e-6 * scale + 1e-30);
    }
    /* row 99 (19.80137 ms): wall FNX -47.96908 kN, engine DX -185.1975 mm */
    assert_close(b.v[99 * b.n_cols + 74], -47.96908, 1e-5);
    assert_close(a.v[99 * a.n_cols + 74], -47.96908, 1e-3);
    assert_close(a.v[99 * a.n_cols + 80], -185.1975, 1e-4);
    aems_th_free(&a);
    aems_th_free(&b);
}

static char *slurp(const char *path, size_t *n)
{
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    fseek(fp, 0, SEEK_END);
    long len = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    char *buf = malloc((size_t)len + 1);
    assert_non_null(buf);
    assert_int_equal(fread(buf, 1, (size_t)len, fp), (size_t)len);
    buf[len] = '\0';
    fclose(fp);
    *n = (size_t)len;
    return buf;
}

static void spit(const char *path, const char *buf, size_t n)
{
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    assert_int_equal(fwrite(buf, 1, n, fp), n);
    fclose(fp);
}

/* A T01 cut inside its last sample (a run still writing) loses that sample only; one cut in
 * its header is a parse error naming the file and byte. */
static void test_t01_truncated(void **state)
{
    (void)state;
    size_t n;
    char *buf = slurp(DATA "/aems_crashT01", &n);
    char tmp[] = "/tmp/aems-t01-XXXXXX";
    int fd = mkstemp(tmp);
    assert_true(fd >= 0);
    close(fd);
    spit(tmp, buf, n - 100);
    aems_th th;
    aems_error err;
    assert_int_equal(aems_th_read_t01(tmp, NULL, &th, &err), AEMS_OK);
    assert_int_equal(th.n_rows, 999);
    /* without _TITLES the built-in names of node and wall groups apply */
    assert_int_equal(aems_th_find_group(&th, "TH-RWALL", 1, "FNX"), 74);
    assert_int_equal(aems_th_find_group(&th, "DATABASE_HISTORY_NODE", 3266, "VX"), 98);
    aems_th_free(&th);
    spit(tmp, buf, 500);
    assert_int_equal(aems_th_read_t01(tmp, NULL, &th, &err), AEMS_EPARSE);
    assert_non_null(strstr(err.message, tmp));
    assert_non_null(strstr(err.message, "byte"));
    spit(tmp, "not a T01 file at all", 21);
    assert_int_equal(aems_th_read_t01(tmp, NULL, &th, &err), AEMS_EPARSE);
    unlink(tmp);
    free(buf);
}

static void test_listings(void **state)
{
    (void)state;
    aems_fe_listing l;
    aems_fe_listing_init(&l);
    size_t n;
    char *s = slurp(DATA "/aems_crash_0000.out", &n);
    aems_fe_listing_parse_starter(s, n, &l);
    free(s);
    s = slurp(DATA "/aems_crash_0001.out", &n);
    aems_fe_listing_parse_engine(s, n, &l);
    free(s);
    assert_int_equal(l.starter_errors, 0);
    assert_int_equal(l.starter_warnings, 5);
    assert_int_equal(l.n_warnings, 4);
    assert_int_equal(l.warnings[0].id, 1084);
    assert_int_equal(l.warnings[0].count, 2);
    assert_string_equal(l.warnings[0].text, "** WARNING IN MATERIAL LAW1");
    assert_int_equal(l.warnings[2].id, 343);
    assert_string_equal(l.warnings[2].text, "** WARNING: INITIAL PENETRATIONS IN INTERFACE");
    assert_int_equal(l.warnings[3].id, 446);
    assert_close(l.starter_wall_s, 4.43, 1e-12);
    assert_true(l.completed);
    assert_int_equal(l.cycles, 162625);
    assert_close(l.engine_wall_s, 1856.0, 1e-12);
    assert_close(l.t_last, 200.0, 1e-12);
    assert_close(l.energy_error_last, -0.005, 1e-12);
    /* a Starter that failed */
    const char *bad = "ERROR ID :     55\n** ERROR IN INPUT FORMAT\n\n"
                      "              2 ERROR(S)            \n              0 WARNING(S)\n";
    aems_fe_listing_init(&l);
    aems_fe_listing_parse_starter(bad, strlen(bad), &l);
    assert_int_equal(l.starter_errors, 2);
    assert_int_equal(l.starter_warnings, 0);
    assert_int_equal(l.n_errors, 1);
    assert_int_equal(l.errors[0].id, 55);
    assert_false(l.completed);
}

/* The whole reader on the run's folder (no LMS files there): the figures of the README. */
static void test_read_dir(void **state)
{
    (void)state;
    aems_fe_results *r = malloc(sizeof *r);
    assert_non_null(r);
    aems_error err;
    assert_int_equal(aems_fe_read_dir(DATA, r, &err), AEMS_OK);
    assert_string_equal(r->solver_name, "OpenRadioss");
    assert_string_equal(r->units, "mm ms kg");
    assert_int_equal(r->node_engine, 3265);
    assert_int_equal(r->node_body, 3266);
    assert_int_equal(r->node_bumper, -1);
    assert_close(r->gap_m, 1e-3, 1e-12);
    assert_close(r->x0_engine_m, 0.751, 1e-12);
    assert_close(r->x0_body_m, 1.101, 1e-12);
    assert_int_equal(r->fe.n, 1000);
    assert_close(r->region[0].crush_max_m_fe, 0.5611146, 1e-6);
    assert_close(r->region[0].t_crush_max_s_fe, 0.1998008, 1e-7);
    assert_close(r->region[1].crush_max_m_fe, 0.7339074, 1e-6);
    assert_close(r->region[0].energy_J_fe, 11226.523, 5e-3);
    assert_close(r->region[1].energy_J_fe, 33175.57, 5e-2);
    assert_close(r->energy_share2_fe, 33175.57 / (33175.57 + 11226.523), 1e-6);
    assert_close(r->region[1].mean_force_N_fe, 33175.57 / 0.7339074, 0.5);
    assert_true(r->body_reached_wall_fe);
    assert_close(r->t_body_wall_s_fe, 0.1582075, 2e-7);
    assert_close(r->wall_force_peak_N_fe, 7669.474e3, 1.0);
    assert_close(r->t_wall_force_peak_s_fe, 0.1584001, 1e-7);
    assert_close(r->energy_ratio_end_fe, 0.885686, 1e-6);
    assert_int_equal(r->n_members, 4);
    assert_string_equal(r->member[0].name, "k2p");
    assert_int_equal(r->member[0].region, 2);
    assert_close(r->member[1].energy_J_fe, 4544.808, 5e-3);
    assert_false(r->has_lms);
    assert_true(isnan(r->region[0].crush_max_m_lms));
    assert_true(r->listing.completed);
    assert_int_equal(r->listing.starter_errors, 0);
    assert_non_null(strstr(r->note, "bumper"));
    aems_fe_results_free(r);
    free(r);
}

/* A deck with the bumper reference as third history node (what aems writes since the deck
 * fixes): region 2 crush is the engine's travel minus the bumper's, not minus the gap. A
 * hand-made th_to_csv file: engine at x 751 mm, body 1101 mm, bumper 1 mm; at t = 1 ms the
 * engine moved 12 mm, the body 15 mm, the bumper 2 mm (so the bumper is 1 mm past the
 * plane x = 0: region 2 crush 10 mm, not 11 mm); at 2 ms 30, 40, 1.5 mm. */
static void test_bumper_node(void **state)
{
    (void)state;
    char dir[] = "/tmp/aems-febump-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char path[128];
    snprintf(path, sizeof path, "%s/aems_crash.k", dir);
    const char *deck = "*KEYWORD\n*CONTROL_UNITS\n        mm        ms        kg         K\n"
                       "*DATABASE_HISTORY_NODE\n$#     id1       id2       id3\n"
                       "        11        12        13\n*NODE\n"
                       "      11   751.000000000     0.000000000   550.000000000\n"
                       "      12  1101.000000000     0.000000000   550.000000000\n"
                       "      13     1.000000000     0.000000000   550.000000000\n*END\n";
    spit(path, deck, strlen(deck));
    snprintf(path, sizeof path, "%s/aems_crashT01.csv", dir);
    char csv[4096] = "\"time\"";
    const long ids[] = {11, 12, 13};
    const char *vars[] = {"DX", "VX"};
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 2; k++) {
            char col[200];
            snprintf(col, sizeof col, ",\"%-40s %ld %-40s %-10s \"", "DATABASE_HISTORY_NODE",
                     ids[i], "", vars[k]);
            strcat(csv, col);
        }
    strcat(csv, "\n0,0,-10,0,-10,0,-10\n1,-12,-10,-15,-10,-2,-10\n2,-30,-9,-40,-10,-1.5,0\n");
    spit(path, csv, strlen(csv));
    aems_fe_results *r = malloc(sizeof *r);
    aems_error err;
    assert_int_equal(aems_fe_read_dir(dir, r, &err), AEMS_OK);
    assert_int_equal(r->node_bumper, 13);
    assert_int_equal(r->fe.n, 3);
    assert_close(r->fe.crush2[1], 0.010, 1e-12);
    assert_close(r->fe.crush2[2], 0.0285, 1e-12);
    assert_close(r->fe.crush1[2], 0.010, 1e-12);
    assert_string_equal(r->note, "");
    aems_fe_results_free(r);
    free(r);
    snprintf(path, sizeof path, "%s/aems_crashT01.csv", dir);
    unlink(path);
    snprintf(path, sizeof path, "%s/aems_crash.k", dir);
    unlink(path);
    rmdir(dir);
}

static void test_missing_folder(void **state)
{
    (void)state;
    aems_fe_results *r = malloc(sizeof *r);
    aems_error err;
    assert_int_equal(aems_fe_read_dir("/nonexistent-aems-dir", r, &err), AEMS_ENOTFOUND);
    assert_non_null(strstr(err.message, "aems_crash.k"));
    free(r);
}

static void test_find_refuses(void **state)
{
    (void)state;
    aems_openradioss o;
    aems_error err;
    assert_int_equal(aems_openradioss_find("/nonexistent-openradioss", &o, &err), AEMS_ENOTFOUND);
    assert_non_null(strstr(err.message, "exec/"));
    char *path = getenv("PATH") ? strdup(getenv("PATH")) : NULL;
    char *env = getenv("AEMS_OPENRADIOSS") ? strdup(getenv("AEMS_OPENRADIOSS")) : NULL;
    setenv("PATH", "/nonexistent-bin", 1);
    unsetenv("AEMS_OPENRADIOSS");
    assert_int_equal(aems_openradioss_find(NULL, &o, &err), AEMS_ENOTFOUND);
    assert_non_null(strstr(err.message, "starter_linux64_gf"));
    setenv("AEMS_OPENRADIOSS", "/nonexistent-openradioss", 1);
    assert_int_equal(aems_openradioss_find(NULL, &o, &err), AEMS_ENOTFOUND);
    assert_non_null(strstr(err.message, "AEMS_OPENRADIOSS"));
    if (path)
        setenv("PATH", path, 1);
    if (env)
        setenv("AEMS_OPENRADIOSS", env, 1);
    else
        unsetenv("AEMS_OPENRADIOSS");
    free(path);
    free(env);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_t01_layout),     cmocka_unit_test(test_t01_equals_csv),
        cmocka_unit_test(test_t01_truncated),  cmocka_unit_test(test_listings),
        cmocka_unit_test(test_read_dir),       cmocka_unit_test(test_missing_folder),
        cmocka_unit_test(test_find_refuses),   cmocka_unit_test(test_bumper_node),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
