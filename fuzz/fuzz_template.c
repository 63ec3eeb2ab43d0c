/* fuzz_template.c — libFuzzer harness for the deck template engine (include/aems/template.h).
 * The input is a template text; its first byte chooses which of a fixed set of placeholders
 * are set (so that both "every placeholder known" and "unknown placeholder" paths run), and
 * whether the block writer fails. Besides the sanitizers' checks it traps when the engine
 * breaks its contract:
 *   - check and render disagree (check OK but render fails with no block failure, or check
 *     fails and render succeeds);
 *   - a template with no "{{" does not come out byte for byte;
 *   - an error is not AEMS_EINVAL / EPARSE / ENOTFOUND / the block's own status, or its
 *     message does not start with the template's name and a line: "[template ]fuzz.tpl:LINE".
 * It also feeds the tail of the input to aems_template_set as a name and a value: a name
 * outside [A-Za-z0-9_.] must be refused with AEMS_EINVAL, never crash.
 * Built with -DAEMS_FUZZ_NO_MAIN the entry point is aems_fuzz_template() (run on the seed
 * and regression files by tests/test_fuzz_regressions.c). */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE /* memmem */
#endif
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aems/template.h"

#define TPL_NAME "fuzz.tpl"

#undef FUZZ_REQUIRE
#define FUZZ_REQUIRE(cond)                                                                     \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            fprintf(stderr, "fuzz_template: contract broken: %s (%s:%d)\n", #cond, __FILE__,  \
                    __LINE__);                                                                 \
            abort();                                                                           \
        }                                                                                      \
    } while (0)

#define BLOCK_FAIL (-99)

static const char *const names[] = {"title", "units", "n_nodes", "part.id", "t_end_s",
                                    "a", "x_1", "mesh.nodes"};
#define N_NAMES (sizeof names / sizeof names[0])

/* A block writer: writes a few lines, or fails with a status of its own. */
static int block_fn(FILE *out, void *user, aems_error *err)
{
    int fail = *(int *)user;
    if (fail)
        return aems_error_set(err, BLOCK_FAIL, "block writer failed on purpose");
    return fputs("       1       0.0       0.0       0.0\n", out) >= 0 ? AEMS_OK : AEMS_EIO;
}

/* The message names the template and a line: "[template ]fuzz.tpl:LINE..." */
static void check_message(const aems_error *err)
{
    FUZZ_REQUIRE(memchr(err->message, '\0', sizeof err->message) != NULL);
    char text[AEMS_ERROR_FILE_MAX + 2 * AEMS_ERROR_MSG_MAX];
    aems_error_format(err, text, sizeof text);
    const char *m = text;
    FUZZ_REQUIRE(strchr(m, '\n') == NULL);
    if (strncmp(m, "template ", 9) == 0)
        m += 9;
    FUZZ_REQUIRE(strncmp(m, TPL_NAME ":", sizeof TPL_NAME) == 0);
    m += sizeof TPL_NAME;
    FUZZ_REQUIRE(*m >= '0' && *m <= '9');
}

/* Only [A-Za-z0-9_.], not empty: the names the engine documents. */
static int valid_name(const char *s)
{
    if (!*s)
        return 0;
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_' || c == '.'))
            return 0;
    }
    return 1;
}

int aems_fuzz_template(const uint8_t *data, size_t size);
int aems_fuzz_template(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    unsigned sel = data[0];
    data++;
    size--;
    /* The tail after the last 0x00 byte is "name=value" for aems_template_set. */
    const uint8_t *nul = size ? memchr(data, 0, size) : NULL;
    size_t tsize = nul ? (size_t)(nul - data) : size;

    aems_template_vars *v = aems_template_vars_new();
    if (!v)
        return 0;
    int fail_block = (sel & 0x80) != 0;
    for (size_t i = 0; i < N_NAMES - 1; i++)
        if (sel & (1u << i))
            FUZZ_REQUIRE(aems_template_setf(v, names[i], "%zu", i * 1000) == AEMS_OK);
    FUZZ_REQUIRE(aems_template_set_block(v, names[N_NAMES - 1], block_fn, &fail_block) ==
                 AEMS_OK);
    if (nul) {
        size_t rest = size - tsize - 1;
        char *kv = malloc(rest + 1);
        if (kv) {
            memcpy(kv, nul + 1, rest);
            kv[rest] = '\0';
            char *eq = strchr(kv, '=');
            const char *value = "v";
            if (eq) {
                *eq = '\0';
                value = eq + 1;
            }
            int rc = aems_template_set(v, kv, value);
            if (valid_name(kv))
                FUZZ_REQUIRE(rc == AEMS_OK);
            else
                FUZZ_REQUIRE(rc == AEMS_EINVAL);
            free(kv);
        }
    }

    aems_template t;
    t.name = (char *)TPL_NAME;
    t.text = malloc(tsize + 1);
    t.size = tsize;
    if (!t.text) {
        aems_template_vars_free(v);
        return 0;
    }
    memcpy(t.text, data, tsize);
    t.text[tsize] = '\0';

    aems_error err;
    aems_error_clear(&err);
    int rc_check = aems_template_check(&t, v, &err);
    if (rc_check != AEMS_OK) {
        FUZZ_REQUIRE(rc_check == AEMS_EINVAL || rc_check == AEMS_EPARSE ||
                     rc_check == AEMS_ENOTFOUND);
        check_message(&err);
    }

    char *buf = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&buf, &len);
    if (out) {
        aems_error_clear(&err);
        int rc = aems_template_render(&t, v, out, &err);
        FUZZ_REQUIRE(fclose(out) == 0);
        if (rc_check == AEMS_OK) {
            /* a check that passed means only the block writer can make render fail */
            FUZZ_REQUIRE(rc == AEMS_OK || (fail_block && rc == BLOCK_FAIL));
            if (rc == AEMS_OK && !memmem(t.text, tsize, "{{", 2))
                FUZZ_REQUIRE(len == tsize && memcmp(buf, t.text, tsize) == 0);
        } else {
            FUZZ_REQUIRE(rc != AEMS_OK);
            if (rc != BLOCK_FAIL) {
                FUZZ_REQUIRE(rc == rc_check);
                check_message(&err);
            }
        }
        free(buf);
    }
    free(t.text);
    aems_template_vars_free(v);
    return 0;
}

#ifndef AEMS_FUZZ_NO_MAIN
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return aems_fuzz_template(data, size);
}
#endif
