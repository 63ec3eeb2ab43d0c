/* test_template.c — the deck template engine: values and blocks, literal braces, and the
 * errors an analyst meets (unknown placeholder, malformed one, missing template) naming the
 * template file and line; an edited template directory is used instead of the embedded one. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "aems/export.h"
#include "aems/template.h"
#include "fe_testutil.h"

/* err as the one line aems prints ("FILE:LINE: error: MESSAGE" when it names a file) */
static const char *errtext(const aems_error *e)
{
    static char text[8192];
    aems_error_format(e, text, sizeof text);
    return text;
}


static int blk(FILE *out, void *user, aems_error *err)
{
    (void)err;
    fprintf(out, "[block %d]", *(int *)user);
    return AEMS_OK;
}

/* Render a template held in memory and return the output (malloc'd). */
static char *render(const char *text, aems_template_vars *v, int *rc, aems_error *err)
{
    aems_template t = {strdup("mem.k"), strdup(text), strlen(text)};
    char *buf = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&buf, &n);
    *rc = aems_template_render(&t, v, f, err);
    fclose(f);
    aems_template_release(&t);
    return buf;
}

static void test_values_blocks_literals(void **state)
{
    (void)state;
    aems_template_vars *v = aems_template_vars_new();
    int seven = 7, rc;
    aems_error err;
    assert_int_equal(aems_template_set(v, "t_end", "     100.0"), AEMS_OK);
    assert_int_equal(aems_template_setf(v, "n.id", "%d", 42), AEMS_OK);
    assert_int_equal(aems_template_set_block(v, "mesh", blk, &seven), AEMS_OK);
    assert_int_equal(aems_template_set(v, "bad name", "x"), AEMS_EINVAL);
    char *out = render("*A\n{{t_end}}|{{n.id}}\n{{mesh}} {{{{literal}}\n", v, &rc, &err);
    assert_int_equal(rc, AEMS_OK);
    assert_string_equal(out, "*A\n     100.0|42\n[block 7] {{literal}}\n");
    free(out);
    assert_int_equal(aems_template_set(v, "t_end", "1"), AEMS_OK); /* replace */
    out = render("{{t_end}}", v, &rc, &err);
    assert_string_equal(out, "1");
    free(out);
    aems_template_vars_free(v);
}

static void test_unknown_and_malformed(void **state)
{
    (void)state;
    aems_template_vars *v = aems_template_vars_new();
    aems_error err;
    int rc;
    aems_template_set(v, "a", "x");
    char *out = render("$ one\n$ two\n{{a}} {{endtim}}\n", v, &rc, &err);
    assert_int_equal(rc, AEMS_ENOTFOUND);
    assert_string_equal(out, ""); /* checked before anything is written */
    assert_non_null(strstr(errtext(&err), "mem.k:3: error: unknown placeholder {{endtim}}"));
    free(out);
    out = render("x\n{{a\n", v, &rc, &err);
    assert_int_equal(rc, AEMS_EPARSE);
    assert_non_null(strstr(errtext(&err), "mem.k:2: error: malformed placeholder"));
    free(out);
    out = render("{{}}", v, &rc, &err);
    assert_int_equal(rc, AEMS_EPARSE);
    free(out);
    aems_template_vars_free(v);
}

static void test_missing_template(void **state)
{
    (void)state;
    aems_template t;
    aems_error err;
    assert_int_equal(aems_template_load(NULL, "lsdyna/nope.k", &t, &err), AEMS_ENOTFOUND);
    assert_non_null(strstr(errtext(&err), "templates/lsdyna/nope.k: error: "));
    assert_int_equal(aems_template_load("/nonexistent-dir", "lsdyna/main.k", &t, &err),
                     AEMS_ENOTFOUND);
    assert_non_null(strstr(errtext(&err), "/nonexistent-dir/lsdyna/main.k: error: "));
    assert_int_equal(aems_template_load(NULL, "lsdyna/main.k", &t, &err), AEMS_OK);
    assert_non_null(strstr(t.text, "*CONTROL_TERMINATION"));
    aems_template_release(&t);
}

/* An analyst's template folder: an edited control card is used; a typo in a placeholder
 * stops the export with file:line and leaves no deck behind. */
static void test_templates_dir(void **state)
{
    (void)state;
    char *dir = fe_test_tmpdir(), path[512], deck[512];
    assert_non_null(dir);
    snprintf(path, sizeof path, "%s/lsdyna", dir);
    assert_int_equal(mkdir(path, 0777), 0);
    snprintf(path, sizeof path, "%s/lsdyna/main.k", dir);
    aems_template t;
    aems_error err;
    assert_int_equal(aems_template_load(NULL, "lsdyna/main.k", &t, &err), AEMS_OK);
    char *edited = malloc(t.size + 64), *at = strstr(t.text, "         4       0.1");
    assert_non_null(at);
    snprintf(edited, t.size + 64, "%.*s         6      0.05%s", (int)(at - t.text), t.text,
             at + 20);
    assert_int_equal(fe_test_write(path, edited), 0);
    aems_mesh *m = fe_test_mesh("single-column", 0.05);
    assert_non_null(m);
    aems_export_options o = {.templates_dir = dir};
    snprintf(deck, sizeof deck, "%s/out.k", dir);
    assert_int_equal(aems_export_lsdyna(m, deck, &o, &err), AEMS_OK);
    char *k = fe_test_slurp(deck, NULL);
    assert_non_null(strstr(k, "*CONTROL_HOURGLASS\n$#     ihq        qh\n         6      0.05\n"));
    free(k);
    unlink(deck);
    /* a typo: {{t_edn}} on the termination card */
    char *typo = strstr(edited, "{{t_end}}");
    assert_non_null(typo);
    memcpy(typo, "{{t_edn}}", 9);
    assert_int_equal(fe_test_write(path, edited), 0);
    assert_int_equal(aems_export_lsdyna(m, deck, &o, &err), AEMS_ENOTFOUND);
    assert_non_null(strstr(errtext(&err), "lsdyna/main.k:13: error: unknown placeholder {{t_edn}}"));
    assert_null(fe_test_slurp(deck, NULL));
    free(edited);
    aems_template_release(&t);
    aems_mesh_free(m);
    snprintf(path, sizeof path, "%s/lsdyna", dir);
    fe_test_rmdir(path);
    fe_test_rmdir(dir);
    free(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_values_blocks_literals),
        cmocka_unit_test(test_unknown_and_malformed),
        cmocka_unit_test(test_missing_template),
        cmocka_unit_test(test_templates_dir),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
