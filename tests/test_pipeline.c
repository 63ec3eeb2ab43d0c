/* test_pipeline.c — aems_pipeline_compute and aems_pipeline_write in C (issue 11 item 7):
 * the built-in case end to end, and a design that cannot be realised. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "aems/pipeline.h"

static aems_design design;
static aems_pipeline_result res;

/* The built-in case: every stage done but verify (skipped), PASS, Table 4's peak forces. */
static void test_compute_builtin(void **state)
{
    (void)state;
    aems_error err;
    assert_int_equal(aems_pipeline_load(NULL, &design, NULL, &err), AEMS_OK);
    aems_pipeline_result_init(&res);
    int rc = aems_pipeline_compute(&design, &res, &err);
    if (rc != AEMS_OK)
        fail_msg("%s", err.message);
    assert_int_equal(res.stage[AEMS_STAGE_SWEEP].state, AEMS_STAGE_SKIPPED);
    for (int s = AEMS_STAGE_TUNE; s <= AEMS_STAGE_DECKS; s++)
        assert_int_equal(res.stage[s].state, AEMS_STAGE_DONE);
    assert_true(res.verdict_pass);
    assert_string_equal(res.verdict, "PASS");
    /* F̄p,1 200.740 kN, F̄p,2 149.147 kN (Table 4 case, docs/column-design.md) */
    assert_true(fabs(res.tuning.spring[0].fp_N - 200740.0) < 1.0);
    assert_true(fabs(res.tuning.spring[1].fp_N - 149147.0) < 1.0);
    assert_true(res.mesh != NULL && res.mesh_nodes > 0);
    assert_true(fabs(res.mass.total_kg - 1025.0) < 1e-6); /* m1 + m2 = 820 + 205 kg */
}

static void test_write_builtin(void **state)
{
    (void)state;
    char dir[] = "/tmp/aems-test-pipeline-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char out[256];
    snprintf(out, sizeof out, "%s/out", dir);
    aems_pipeline_files files;
    aems_error err;
    int rc = aems_pipeline_write(&res, out, &files, &err);
    if (rc != AEMS_OK)
        fail_msg("%s", err.message);
    assert_true(files.n >= 10);
    const char *want[] = {"summary.json", "design.json", "lms_history.csv", "aems_crash.k",
                          "report.html"};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        char p[512];
        struct stat st;
        snprintf(p, sizeof p, "%s/%s", out, want[i]);
        if (stat(p, &st) != 0 || st.st_size == 0)
            fail_msg("%s missing or empty", p);
    }
    aems_pipeline_result_free(&res);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

/* A slender member (eq. 23): AEMS_EDESIGN naming the member, no mesh, nothing to write. */
static void test_compute_failing_design(void **state)
{
    (void)state;
    aems_error err;
    aems_design_default(&design);
    design.columns.members[2].b_m = design.columns.members[2].h_m = 0.02; /* k2p: 20 mm */
    design.columns.members[2].t_m = 0.5e-3;
    aems_pipeline_result_init(&res);
    int rc = aems_pipeline_compute(&design, &res, &err);
    assert_true(rc == AEMS_EDESIGN || rc == AEMS_EINVAL);
    assert_false(res.verdict_pass);
    assert_null(res.mesh);
    assert_non_null(strstr(err.message, "k2p"));
    aems_pipeline_result_free(&res);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_compute_builtin),
        cmocka_unit_test(test_write_builtin),
        cmocka_unit_test(test_compute_failing_design),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
