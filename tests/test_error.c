/* test_error.c — structured errors (issue 11 item 5): aems_error carries the file, the line
 * and the subject as fields; aems_error_format is the one rendering of FILE:LINE: error:
 * and escapes control characters of the file name (issue 12 F20); the design loader and the
 * pipeline fill the fields, so that no caller parses a message. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "aems/design.h"
#include "aems/error.h"
#include "aems/pipeline.h"

static void test_format_forms(void **state)
{
    (void)state;
    char buf[256];
    aems_error e;
    aems_error_clear(&e);
    aems_error_at(&e, AEMS_EPARSE, "a.xml", 12, "element '%s': bad", "m1");
    assert_string_equal(e.message, "element 'm1': bad");
    assert_string_equal(e.file, "a.xml");
    assert_int_equal(e.line, 12);
    assert_int_equal(aems_error_format(&e, buf, sizeof buf), strlen("a.xml:12: error: element 'm1': bad"));
    assert_string_equal(buf, "a.xml:12: error: element 'm1': bad");
    aems_error_locate(&e, NULL, 0);
    aems_error_format(&e, buf, sizeof buf);
    assert_string_equal(buf, "a.xml: error: element 'm1': bad");
    /* aems_error_set clears where the previous error pointed */
    aems_error_set(&e, AEMS_EINVAL, "t_end = %g", 2.0);
    assert_string_equal(e.file, "");
    assert_int_equal(e.line, 0);
    assert_int_equal(e.subject_kind, AEMS_SUBJECT_NONE);
    aems_error_format(&e, buf, sizeof buf);
    assert_string_equal(buf, "t_end = 2");
    /* re-wrapping its own message is allowed */
    aems_error_set(&e, AEMS_EINVAL, "CFC filter: %s", e.message);
    assert_string_equal(e.message, "CFC filter: t_end = 2");
    /* truncation keeps a terminated prefix and returns the whole length */
    aems_error_at(&e, AEMS_EPARSE, "a.xml", 3, "0123456789");
    assert_int_equal(aems_error_format(&e, buf, 8), strlen("a.xml:3: error: 0123456789"));
    assert_string_equal(buf, "a.xml:3");
}

static void test_format_escapes_control_characters(void **state)
{
    (void)state;
    char buf[512];
    /* a newline or ESC in a file name neither splits the line nor reaches the terminal */
    aems_error_format_parts("/tmp/bad\nname.xml", 9, "element 'm1': -0 kg must be > 0", buf,
                            sizeof buf);
    assert_string_equal(buf, "/tmp/bad\\nname.xml:9: error: element 'm1': -0 kg must be > 0");
    aems_error_format_parts("x\x1b[31mred\t\r\x7f.xml", 1, "m", buf, sizeof buf);
    assert_string_equal(buf, "x\\x1b[31mred\\t\\r\\x7f.xml:1: error: m");
    /* C1 controls (U+009B, CSI) and invalid UTF-8 bytes are escaped; ε and P̄ are kept */
    aems_error_format_parts("a\xc2\x9b" "b\xff.xml", 2, "l/ε = 3, P̄cr", buf, sizeof buf);
    assert_string_equal(buf, "a\\xc2\\x9bb\\xff.xml:2: error: l/ε = 3, P̄cr");
    /* the message is escaped too */
    aems_error_format_parts(NULL, 0, "two\nlines", buf, sizeof buf);
    assert_string_equal(buf, "two\\nlines");
}

/* A design file with the paper's case whose member k1p is too small to carry its load. */
static const char *design_text(const char *k1p_b)
{
    static char text[8192];
    FILE *fp = fopen("examples/paper-validation.xml", "rb");
    assert_non_null(fp);
    char in[8192];
    size_t n = fread(in, 1, sizeof in - 1, fp);
    fclose(fp);
    in[n] = '\0';
    const char *member = strstr(in, "<member name=\"k1p\"");
    assert_non_null(member);
    const char *b = strstr(member, "<b unit=\"mm\">");
    assert_non_null(b);
    b += strlen("<b unit=\"mm\">");
    const char *b_end = strchr(b, '<');
    snprintf(text, sizeof text, "%.*s%s%s", (int)(b - in), in, k1p_b, b_end);
    return text;
}

static int line_of(const char *text, const char *needle)
{
    const char *p = strstr(text, needle);
    assert_non_null(p);
    int line = 1;
    for (const char *c = text; c < p; c++)
        line += *c == '\n';
    return line;
}

static void test_loader_fills_fields(void **state)
{
    (void)state;
    const char *text = design_text("-90");
    static aems_design d;
    static aems_design_diags diags;
    aems_error e;
    int rc = aems_design_load_memory("m.xml", text, strlen(text), &d, &diags, &e);
    assert_int_equal(rc, AEMS_EPARSE);
    assert_string_equal(e.file, "m.xml");
    assert_int_equal(e.line, line_of(text, "<b unit=\"mm\">-90"));
    assert_int_equal(e.subject_kind, AEMS_SUBJECT_ELEMENT);
    assert_string_equal(e.subject, "b");
    assert_null(strstr(e.message, "m.xml")); /* the message alone: no FILE:LINE in it */
    assert_string_equal(e.message, diags.items[0].message);
    assert_string_equal(diags.items[0].subject, "b");
}

static void test_pipeline_locates_member_by_subject(void **state)
{
    (void)state;
    /* the corpus case whose k1p (10 x 10 mm) cannot carry its share: AEMS_EINVAL at the
     * column stage, at its <member> line (37) */
    const char *path = "tests/bad-input/section-cannot-carry.xml";
    static aems_design d;
    aems_error e;
    assert_int_equal(aems_design_load_file(path, &d, NULL, &e), AEMS_OK);
    FILE *fp = fopen(path, "rb");
    assert_non_null(fp);
    static char text[16384];
    text[fread(text, 1, sizeof text - 1, fp)] = '\0';
    fclose(fp);
    static aems_pipeline_result r;
    aems_pipeline_result_init(&r);
    int rc = aems_pipeline_compute(&d, &r, &e);
    assert_int_equal(rc, AEMS_EINVAL);
    assert_int_equal(e.subject_kind, AEMS_SUBJECT_MEMBER);
    assert_string_equal(e.subject, "k1p");
    assert_string_equal(e.file, path);
    int want = line_of(text, "<member name=\"k1p\"");
    assert_int_equal(e.line, want);
    assert_int_equal(r.error_line, want);
    assert_int_equal(strncmp(e.message, "member k1p: cannot carry", 24), 0);
    aems_pipeline_result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_format_forms),
        cmocka_unit_test(test_format_escapes_control_characters),
        cmocka_unit_test(test_loader_fills_fields),
        cmocka_unit_test(test_pipeline_locates_member_by_subject),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
