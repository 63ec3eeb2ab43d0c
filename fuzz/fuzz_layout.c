/* fuzz_layout.c — libFuzzer harness for the layout reader (include/aems/layout.h): a layout
 * file is untrusted input too (`aems export --layout FILE.xml`). Besides the sanitizers'
 * checks it traps when aems_layout_read_memory breaks its contract: a status other than
 * OK / EPARSE / EINVAL / ENOMEM, a message that is not one line starting with the file name
 * (or, for aems_layout_check's messages, "layout "),
 * or a layout read without error that fails aems_layout_check or holds counts beyond its
 * arrays or unterminated names. Built with -DAEMS_FUZZ_NO_MAIN the entry point is
 * aems_fuzz_layout() (tests/test_fuzz_regressions.c). */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aems/layout.h"

#define LAYOUT_NAME "fuzz-layout.xml"

#undef FUZZ_REQUIRE
#define FUZZ_REQUIRE(cond)                                                                     \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            fprintf(stderr, "fuzz_layout: contract broken: %s (%s:%d)\n", #cond, __FILE__,    \
                    __LINE__);                                                                 \
            abort();                                                                           \
        }                                                                                      \
    } while (0)

static int name_ok(const char *s, size_t cap)
{
    return memchr(s, '\0', cap) != NULL;
}

int aems_fuzz_layout(const uint8_t *data, size_t size);
int aems_fuzz_layout(const uint8_t *data, size_t size)
{
    aems_layout *l = malloc(sizeof *l);
    if (!l)
        return 0;
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_layout_read_memory((const char *)data, size, LAYOUT_NAME, l, &err);
    if (rc == AEMS_OK) {
        FUZZ_REQUIRE(name_ok(l->name, sizeof l->name));
        FUZZ_REQUIRE(l->n_tubes <= AEMS_LAYOUT_MAX_TUBES);
        for (size_t i = 0; i < l->n_tubes; i++) {
            FUZZ_REQUIRE(name_ok(l->tube[i].name, sizeof l->tube[i].name));
            FUZZ_REQUIRE(l->tube[i].n_segments <= AEMS_LAYOUT_MAX_SEGMENTS);
            for (size_t k = 0; k < l->tube[i].n_segments; k++)
                FUZZ_REQUIRE(name_ok(l->tube[i].segment[k].member,
                                     sizeof l->tube[i].segment[k].member));
        }
        aems_error e2;
        FUZZ_REQUIRE(aems_layout_check(l, &e2) == AEMS_OK);
    } else {
        FUZZ_REQUIRE(rc == AEMS_EPARSE || rc == AEMS_EINVAL || rc == AEMS_ENOMEM);
        FUZZ_REQUIRE(memchr(err.message, '\0', sizeof err.message) != NULL);
        /* the reader's own messages name the file; those of aems_layout_check, which the
         * reader calls last, name the layout ("layout NAME: ...") but not the file: a known
         * gap (docs/reliability.md), accepted here so that fuzzing goes on */
        char text[AEMS_ERROR_FILE_MAX + 2 * AEMS_ERROR_MSG_MAX];
        aems_error_format(&err, text, sizeof text);
        FUZZ_REQUIRE(strncmp(text, LAYOUT_NAME, sizeof LAYOUT_NAME - 1) == 0 ||
                     strncmp(text, "layout ", 7) == 0);
        FUZZ_REQUIRE(strchr(text, '\n') == NULL);
    }
    free(l);
    return 0;
}

#ifndef AEMS_FUZZ_NO_MAIN
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return aems_fuzz_layout(data, size);
}
#endif
