/* test_lsascii.c — the LS-DYNA ASCII readers (aems_lsascii_read, include/aems/feresults.h)
 * on tests/data/lsdyna/, small files in the layouts LS-DYNA writes (the printf formats of
 * LSTC's LSDA-to-ASCII translator l2a.c, tests/data/lsdyna/README.md). Three output times
 * (0, 0.1, 0.2 ms) each; every value asserted is the one written in the file. */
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

#define DATA "tests/data/lsdyna"

static void assert_close(double got, double want, double tol)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("got %.10g, want %.10g (tol %g)", got, want, tol);
}

static double at(const aems_th *th, size_t row, long col)
{
    assert_true(col >= 0 && (size_t)col < th->n_cols && row < th->n_rows);
    return th->v[row * th->n_cols + (size_t)col];
}

static long global(const aems_th *th, const char *title)
{
    for (size_t c = 0; c < th->n_cols; c++)
        if (th->col[c].kind == AEMS_TH_GLOBAL && !strcmp(th->col[c].title, title))
            return (long)c;
    return -1;
}

static long part(const aems_th *th, long id, const char *var)
{
    for (size_t c = 0; c < th->n_cols; c++)
        if (th->col[c].kind == AEMS_TH_PART && th->col[c].id == id && !strcmp(th->col[c].var, var))
            return (long)c;
    return -1;
}

static void test_glstat(void **state)
{
    (void)state;
    aems_th th;
    aems_error err;
    assert_int_equal(aems_lsascii_read(DATA "/glstat", AEMS_LSASCII_GLSTAT, &th, &err), AEMS_OK);
    assert_string_equal(th.source, "glstat");
    assert_int_equal(th.n_rows, 3);
    /* time + 15 labelled lines after " time" */
    assert_int_equal(th.n_cols, 16);
    assert_close(at(&th, 2, 0), 0.2, 1e-12);
    assert_close(at(&th, 0, global(&th, "kinetic energy")), 51.25, 1e-9);
    assert_close(at(&th, 2, global(&th, "kinetic energy")), 31.25, 1e-9);
    assert_close(at(&th, 2, global(&th, "internal energy")), 19.0, 1e-9);
    assert_close(at(&th, 2, global(&th, "hourglass energy")), 0.02, 1e-12);
    assert_close(at(&th, 1, global(&th, "stonewall energy wall# 1")), 0.25, 1e-12);
    assert_close(at(&th, 1, global(&th, "total energy / initial energy")), 0.99922, 1e-9);
    assert_close(at(&th, 1, global(&th, "global x velocity")), -9.0, 1e-12);
    assert_close(at(&th, 0, global(&th, "time per zone cycle.(nanosec)")), 250, 0);
    assert_close(at(&th, 0, global(&th, "time step")), 1e-3, 1e-15);
    aems_th_free(&th);
}

static void test_matsum(void **state)
{
    (void)state;
    aems_th th;
    aems_error err;
    assert_int_equal(aems_lsascii_read(DATA "/matsum", AEMS_LSASCII_MATSUM, &th, &err), AEMS_OK);
    assert_int_equal(th.n_rows, 3);
    /* 2 parts x (IE KE XMOM YMOM ZMOM XRBV YRBV ZRBV HE MASS) */
    assert_int_equal(th.n_cols, 21);
    assert_close(at(&th, 2, part(&th, 1, "IE")), 8.0, 1e-9);
    assert_close(at(&th, 2, part(&th, 2, "IE")), 3.0, 1e-9);
    assert_close(at(&th, 1, part(&th, 2, "KE")), 0.04, 1e-12);
    assert_close(at(&th, 1, part(&th, 1, "XMOM")), -0.023, 1e-12);
    assert_close(at(&th, 2, part(&th, 1, "HE")), 0.004, 1e-12);
    assert_close(at(&th, 0, part(&th, 1, "MASS")), 0.0028, 1e-12);
    assert_close(at(&th, 0, part(&th, 2, "MASS")), 0.0018, 1e-12);
    assert_int_equal(part(&th, 3, "IE"), -1);
    aems_th_free(&th);
}

static void test_rwforc(void **state)
{
    (void)state;
    aems_th th;
    aems_error err;
    assert_int_equal(aems_lsascii_read(DATA "/rwforc", AEMS_LSASCII_RWFORC, &th, &err), AEMS_OK);
    assert_int_equal(th.n_rows, 3);
    assert_int_equal(th.n_cols, 5);
    long fn = aems_th_find_group(&th, "RWFORC", 1, "FN");
    assert_close(at(&th, 1, fn), 149.1, 1e-9);
    assert_close(at(&th, 2, fn), 98.25, 1e-9);
    assert_close(at(&th, 2, aems_th_find_group(&th, "RWFORC", 1, "FZ")), -3e-3, 1e-12);
    assert_close(at(&th, 1, 0), 0.1, 1e-12);
    aems_th_free(&th);
}

static void test_nodout(void **state)
{
    (void)state;
    aems_th th;
    aems_error err;
    assert_int_equal(aems_lsascii_read(DATA "/nodout", AEMS_LSASCII_NODOUT, &th, &err), AEMS_OK);
    assert_int_equal(th.n_rows, 3);
    /* 2 nodes x (12 translational + 9 rotational) */
    assert_int_equal(th.n_cols, 43);
    assert_close(at(&th, 2, aems_th_find_group(&th, "NODOUT", 3265, "DX")), -1.98, 1e-9);
    assert_close(at(&th, 2, aems_th_find_group(&th, "NODOUT", 3266, "DX")), -2.0, 1e-9);
    assert_close(at(&th, 1, aems_th_find_group(&th, "NODOUT", 3265, "VX")), -9.5, 1e-9);
    assert_close(at(&th, 1, aems_th_find_group(&th, "NODOUT", 3266, "AX")), 0.01, 1e-12);
    assert_close(at(&th, 0, aems_th_find_group(&th, "NODOUT", 3266, "X")), 1101.0, 1e-9);
    assert_close(at(&th, 2, aems_th_find_group(&th, "NODOUT", 3266, "Z")), 150.0, 1e-9);
    assert_close(at(&th, 2, aems_th_find_group(&th, "NODOUT", 3265, "RY")), 2e-4, 1e-12);
    aems_th_free(&th);
}

static void test_secforc(void **state)
{
    (void)state;
    aems_th th;
    aems_error err;
    assert_int_equal(aems_lsascii_read(DATA "/secforc", AEMS_LSASCII_SECFORC, &th, &err),
                     AEMS_OK);
    assert_int_equal(th.n_rows, 3);
    assert_int_equal(th.n_cols, 25);
    assert_close(at(&th, 1, aems_th_find_group(&th, "SECFORC", 1, "FX")), -42.5, 1e-9);
    assert_close(at(&th, 2, aems_th_find_group(&th, "SECFORC", 2, "FX")), -12.5, 1e-9);
    assert_close(at(&th, 1, aems_th_find_group(&th, "SECFORC", 2, "FMAG")), 61.252, 1e-9);
    assert_close(at(&th, 2, aems_th_find_group(&th, "SECFORC", 1, "MY")), 25.0, 1e-9);
    assert_close(at(&th, 0, aems_th_find_group(&th, "SECFORC", 2, "CX")), 926.0, 1e-9);
    assert_close(at(&th, 0, aems_th_find_group(&th, "SECFORC", 1, "AREA")), 474.0, 1e-9);
    aems_th_free(&th);
}

static void test_rbdout(void **state)
{
    (void)state;
    aems_th th;
    aems_error err;
    assert_int_equal(aems_lsascii_read(DATA "/rbdout", AEMS_LSASCII_RBDOUT, &th, &err), AEMS_OK);
    assert_int_equal(th.n_rows, 3);
    /* 2 bodies x (3 coordinates + 3 x 6 global + 3 x 6 local) */
    assert_int_equal(th.n_cols, 79);
    assert_close(at(&th, 2, aems_th_find_group(&th, "RBDOUT", 6, "DX")), -1.98, 1e-9);
    assert_close(at(&th, 2, aems_th_find_group(&th, "RBDOUT", 7, "X")), 1099.0, 1e-9);
    assert_close(at(&th, 1, aems_th_find_group(&th, "RBDOUT", 7, "VX")), -9.9, 1e-9);
    assert_close(at(&th, 2, aems_th_find_group(&th, "RBDOUT", 6, "RDY")), 2e-4, 1e-12);
    assert_close(at(&th, 2, aems_th_find_group(&th, "RBDOUT", 6, "LRDY")), 2e-4, 1e-12);
    assert_close(at(&th, 2, aems_th_find_group(&th, "RBDOUT", 6, "AX")), 0.1, 1e-12);
    aems_th_free(&th);
}

/* A file and its expected FILE:LINE message. */
static void expect_bad(const char *text, int kind, const char *want)
{
    char path[] = "/tmp/aems_lsascii_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *fp = fdopen(fd, "w");
    fputs(text, fp);
    fclose(fp);
    aems_th th;
    aems_error err;
    assert_int_equal(aems_lsascii_read(path, kind, &th, &err), AEMS_EPARSE);
    char full[1200];
    snprintf(full, sizeof full, "%s%s", path, want);
    if (strcmp(err.message, full))
        fail_msg("got '%s', want '%s'", err.message, full);
    assert_null(th.col);
    unlink(path);
}

#define HEAD " t\n                         ls-dyna (version R13)     date 12/16/2026\n"

static void test_bad_input(void **state)
{
    (void)state;
    expect_bad(" t\n not a solver listing\n", AEMS_LSASCII_GLSTAT,
               ":2: error: glstat: no 'ls-dyna (version ...)' line after the title: not an "
               "LS-DYNA ASCII output file");
    expect_bad(HEAD "    time  wall#\n 0.0 1 1.0 1.0 0.0\n", AEMS_LSASCII_RWFORC,
               ":4: error: rwforc: expected time, wall#, normal, x, y and z force");
    expect_bad(HEAD " time =   1.0E+00\n mat.#=    1   inten=   x\n", AEMS_LSASCII_MATSUM,
               ":4: error: matsum: no number after '='");
    /* the second state lists node 2 where the first listed node 1 */
    expect_bad(HEAD " n o d a l   p r i n t   o u t   f o r   t i m e  s t e p 1 ( at time "
               "0.0E+00 )\n nodal point  x-disp\n 1 0 0 0 0 0 0 0 0 0 0 0 0\n"
               " n o d a l   p r i n t   o u t   f o r   t i m e  s t e p 2 ( at time "
               "1.0E+00 )\n nodal point  x-disp\n 2 0 0 0 0 0 0 0 0 0 0 0 0\n",
               AEMS_LSASCII_NODOUT,
               ":8: error: nodout: this state lists other items than the first state");
    expect_bad(HEAD "           1    1.0E+00     1.0 0.0 0.0 1.0\n", AEMS_LSASCII_SECFORC,
               ":3: error: secforc: the last section ends before its moment and centroid lines");
    expect_bad(HEAD "\n time...........   1.0E+00\n kinetic energy....   2.0\n"
               " time...........   0.5E+00\n kinetic energy....   2.0\n", AEMS_LSASCII_GLSTAT,
               ":6: error: glstat: the time goes backwards");
    expect_bad(HEAD, AEMS_LSASCII_RBDOUT, ":2: error: rbdout: no output time in the file");
}

/* A last state cut short (a run still writing) is dropped. */
static void test_cut_short(void **state)
{
    (void)state;
    char path[] = "/tmp/aems_lsascii_XXXXXX";
    int fd = mkstemp(path);
    FILE *fp = fdopen(fd, "w");
    fputs(HEAD " time =   0.0E+00\n mat.#=    1   inten=   1.0     kinen=   2.0\n"
          " mat.#=    2   inten=   3.0     kinen=   4.0\n"
          " time =   1.0E-01\n mat.#=    1   inten=   5.0     kinen=   6.0\n", fp);
    fclose(fp);
    aems_th th;
    aems_error err;
    assert_int_equal(aems_lsascii_read(path, AEMS_LSASCII_MATSUM, &th, &err), AEMS_OK);
    assert_int_equal(th.n_rows, 1);
    assert_close(at(&th, 0, part(&th, 2, "KE")), 4.0, 0);
    aems_th_free(&th);
    unlink(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_glstat),  cmocka_unit_test(test_matsum),
        cmocka_unit_test(test_rwforc),  cmocka_unit_test(test_nodout),
        cmocka_unit_test(test_secforc), cmocka_unit_test(test_rbdout),
        cmocka_unit_test(test_bad_input), cmocka_unit_test(test_cut_short),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
