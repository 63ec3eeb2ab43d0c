/* fuzz_design.c — libFuzzer harness for the design-file loader (include/aems/design.h):
 * arbitrary bytes → aems_design_load_memory → either a validated design or a list of
 * FILE:LINE: error: messages. Besides the sanitizers' checks (memory errors, leaks, undefined
 * behaviour), it traps when the loader breaks its contract:
 *   - a status other than OK / EPARSE / EINVAL / EDESIGN / ENOMEM;
 *   - a failure with no diagnostic, a diagnostic count over the list's size, an unterminated
 *     message, or an err message not of the form "fuzz.xml:LINE: error: ...";
 *   - a success whose design fails aems_design_check, holds a non-finite number, or sweep
 *     axes / members / gauges beyond their array sizes.
 * Built with -DAEMS_FUZZ_NO_MAIN the entry point is aems_fuzz_design(), which the suite's
 * tests/test_fuzz_regressions.c calls on every file of fuzz/corpus/design/ and
 * fuzz/regressions/design/. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aems/design.h"

#define FUZZ_NAME "fuzz.xml"

/* Stop here: libFuzzer records the input as a crash. */
#undef FUZZ_REQUIRE
#define FUZZ_REQUIRE(cond)                                                                     \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            fprintf(stderr, "fuzz_design: contract broken: %s (%s:%d)\n", #cond, __FILE__,    \
                    __LINE__);                                                                 \
            abort();                                                                           \
        }                                                                                      \
    } while (0)

static int terminated(const char *s, size_t cap)
{
    return memchr(s, '\0', cap) != NULL;
}

static int all_finite(const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

static void check_axis(const aems_design_axis *a)
{
    FUZZ_REQUIRE(a->n >= 1 && a->n <= AEMS_DESIGN_MAX_VALUES);
    FUZZ_REQUIRE(all_finite(a->values, a->n));
}

/* The contract of a successful load. */
static void check_design(const aems_design *d)
{
    aems_error err;
    FUZZ_REQUIRE(terminated(d->title, sizeof d->title));
    FUZZ_REQUIRE(terminated(d->source, sizeof d->source));
    FUZZ_REQUIRE(aems_design_check(d, &err) == AEMS_OK);
    FUZZ_REQUIRE(aems_lms_case_check(&d->lms, &err) == AEMS_OK);
    const aems_lms_case *c = &d->lms;
    const double lms[] = {c->v0_m_per_s, c->m1_kg, c->rho, c->gamma, c->r, c->e_restitution,
                          c->v_lock_m_per_s, c->t_end_s, d->lms_options.rtol,
                          d->lms_options.atol_scale, d->lms_options.output_dt_s,
                          d->output.history_dt_s, d->export_.element_size_m,
                          d->export_.wall_gap_m};
    FUZZ_REQUIRE(all_finite(lms, sizeof lms / sizeof lms[0]));
    if (d->swept) {
        check_axis(&d->sweep.r);
        check_axis(&d->sweep.gamma);
        check_axis(&d->sweep.rho);
        check_axis(&d->sweep.v0_m_per_s);
    }
    const aems_design_columns *col = &d->columns;
    FUZZ_REQUIRE(col->n_members >= 1 && col->n_members <= AEMS_DESIGN_MAX_MEMBERS);
    FUZZ_REQUIRE(col->gauge.n_list <= AEMS_DESIGN_MAX_GAUGES);
    FUZZ_REQUIRE(all_finite(col->gauge.list_m, col->gauge.n_list));
    const double mat[] = {col->material.sy_Pa, col->material.su_Pa, col->material.e_Pa,
                          col->material.nu, col->material.density_kg_per_m3,
                          col->end_condition_c, col->eta, col->matching_tolerance};
    FUZZ_REQUIRE(all_finite(mat, sizeof mat / sizeof mat[0]));
    for (size_t i = 0; i < col->n_members; i++) {
        const aems_design_member *m = &col->members[i];
        FUZZ_REQUIRE(terminated(m->name, sizeof m->name));
        FUZZ_REQUIRE(m->region == 1 || m->region == 2);
        FUZZ_REQUIRE(m->count >= 1);
        const double g[] = {m->b_m, m->h_m, m->l_m, m->share, m->t_m};
        FUZZ_REQUIRE(all_finite(g, sizeof g / sizeof g[0]));
        FUZZ_REQUIRE(m->b_m > 0 && m->h_m > 0 && m->l_m > 0 && m->share > 0 && m->t_m >= 0);
    }
    FUZZ_REQUIRE(terminated(d->export_.layout, sizeof d->export_.layout));
    FUZZ_REQUIRE(aems_units_name(d->export_.units) != NULL);
    FUZZ_REQUIRE(d->export_.element_size_m > 0);
}

/* The contract of a failed load. */
static void check_failure(int rc, const aems_design_diags *diags, const aems_error *err)
{
    FUZZ_REQUIRE(rc == AEMS_EPARSE || rc == AEMS_EINVAL || rc == AEMS_EDESIGN ||
                 rc == AEMS_ENOMEM);
    FUZZ_REQUIRE(err->code == rc);
    FUZZ_REQUIRE(terminated(err->message, sizeof err->message));
    FUZZ_REQUIRE(diags->n >= 1);
    FUZZ_REQUIRE(diags->n <= sizeof diags->items / sizeof diags->items[0]);
    FUZZ_REQUIRE(diags->n_total >= diags->n);
    for (size_t i = 0; i < diags->n; i++) {
        FUZZ_REQUIRE(terminated(diags->items[i].message, sizeof diags->items[i].message));
        FUZZ_REQUIRE(diags->items[i].message[0] != '\0');
        FUZZ_REQUIRE(diags->items[i].line >= 0);
        FUZZ_REQUIRE(strchr(diags->items[i].message, '\n') == NULL);
    }
    /* the error names the file; rendered, it is one "fuzz.xml[:LINE]: error: MESSAGE" line */
    FUZZ_REQUIRE(strcmp(err->file, FUZZ_NAME) == 0);
    FUZZ_REQUIRE(err->line >= 0);
    char text[AEMS_ERROR_FILE_MAX + 2 * AEMS_ERROR_MSG_MAX];
    aems_error_format(err, text, sizeof text);
    const char *m = text;
    size_t n = strlen(FUZZ_NAME);
    FUZZ_REQUIRE(strncmp(m, FUZZ_NAME, n) == 0);
    m += n;
    if (err->line > 0) {
        FUZZ_REQUIRE(*m++ == ':');
        FUZZ_REQUIRE(*m >= '1' && *m <= '9');
        while (*m >= '0' && *m <= '9')
            m++;
    }
    FUZZ_REQUIRE(strncmp(m, ": error: ", 9) == 0);
    FUZZ_REQUIRE(strchr(text, '\n') == NULL);
}

/* One input. Returns 0 (libFuzzer's convention). */
int aems_fuzz_design(const uint8_t *data, size_t size);
int aems_fuzz_design(const uint8_t *data, size_t size)
{
    static FILE *devnull;
    if (!devnull)
        devnull = fopen("/dev/null", "w");
    aems_design *d = malloc(sizeof *d);
    aems_design_diags *diags = malloc(sizeof *diags);
    if (!d || !diags) {
        free(d);
        free(diags);
        return 0;
    }
    memset(diags, 0xA5, sizeof *diags); /* the loader must set what it reports */
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_design_load_memory(FUZZ_NAME, (const char *)data, size, d, diags, &err);
    if (rc == AEMS_OK) {
        check_design(d);
    } else {
        check_failure(rc, diags, &err);
        if (devnull)
            aems_design_diags_print(diags, FUZZ_NAME, devnull);
    }
    /* The same bytes again give the same answer (no hidden state in the loader); checked on
     * one input size in eight, as a load costs a schema parse. */
    if (size % 8 != 0) {
        free(d);
        free(diags);
        return 0;
    }
    aems_error err2;
    aems_error_clear(&err2);
    int rc2 = aems_design_load_memory(FUZZ_NAME, (const char *)data, size, d, NULL, &err2);
    FUZZ_REQUIRE(rc2 == rc);
    FUZZ_REQUIRE(strcmp(err.message, err2.message) == 0);
    free(d);
    free(diags);
    return 0;
}

#ifndef AEMS_FUZZ_NO_MAIN
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return aems_fuzz_design(data, size);
}
#endif
