/* cli_design.c — `aems design`: tune the LMS case (eqs. 5–10), size or evaluate the
 * columns (eqs. 16–23) and check the critical-load matching (eq. 24). Only parsing, calls
 * and printing live here; the physics is in src/column.c and src/matching.c.
 * Exit: 0 design passes; 1 the design exists but its verdict fails (a slender member, or
 * matching outside the tolerance); 2 unusable input, including a member that cannot carry
 * its target at all (no real root, t >= min(b,h)/2); 3 internal error. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aems/column.h"
#include "aems/column_report.h"
#include "aems/crush.h"
#include "aems/crush_report.h"
#include "aems/design.h"
#include "aems/lms.h"
#include "aems/pipeline.h"
#include "cli.h"

enum {
    OPT_R = 1, OPT_GAMMA, OPT_V0, OPT_M1, OPT_RHO, OPT_SECTION, OPT_AXIS, OPT_THICKNESS,
    OPT_SIZE, OPT_SHARES, OPT_COUNT, OPT_WIDTH, OPT_HEIGHT, OPT_LENGTH, OPT_GAUGE_STEP,
    OPT_GAUGE_LIST, OPT_GAUGE_ROUND, OPT_TOLERANCE, OPT_TUNING, OPT_JSON
};

static const cli_option options[] = {
    {NULL, 0, 0, NULL, "LMS case:"},
    {"r", OPT_R, 0, "R", "absorbable-energy ratio E2/E1"},
    {"gamma", OPT_GAMMA, 0, "G", "adjustment factor"},
    {"v0", OPT_V0, 0, "M_PER_S", "impact speed"},
    {"m1", OPT_M1, 0, "KG", "payload mass"},
    {"rho", OPT_RHO, 0, "RHO", "engine-to-payload mass ratio"},
    {NULL, 0, 0, NULL, "columns:"},
    {"section", OPT_SECTION, 0, "thin|exact", "section model (built-in case: thin)"},
    {"axis", OPT_AXIS, 0, "weak|strong", "bending axis of every member (built-in: strong)"},
    {"thickness", OPT_THICKNESS, 0, "k1p=1.5e-3,...", "evaluate these walls (m)"},
    {"size", OPT_SIZE, 0, NULL,
     "size every member from its share of F̄p\n"
     "(without DESIGN: Table 5's geometry, shares\n"
     "5/9, 4/9 and 1/2, 1/2, no gauge)"},
    {"shares", OPT_SHARES, 0, "k1p=0.6,...|equal", "share of the region's F̄p"},
    {"count", OPT_COUNT, 0, "k1p=2,...", "identical members per entry"},
    {"width", OPT_WIDTH, 0, "k2p=0.1,...", "outer b of members (m)"},
    {"height", OPT_HEIGHT, 0, "k2p=0.1,...", "outer h of members (m)"},
    {"length", OPT_LENGTH, 0, "k2p=0.1,...", "length l of members (m)"},
    {NULL, 0, 0, NULL, "gauges:"},
    {"gauge-step", OPT_GAUGE_STEP, 0, "M", "snap walls to multiples of M"},
    {"gauge-list", OPT_GAUGE_LIST, 0, "M,M,...", "snap walls to these gauges"},
    {"gauge-round", OPT_GAUGE_ROUND, 0, "nearest|up", "rounding to the gauge"},
    {NULL, 0, 0, NULL, "matching:"},
    {"tolerance", OPT_TOLERANCE, 0, "REL", "eq. 24 tolerance (default 0.01 = 1 %)"},
    {NULL, 0, 0, NULL, "springs:"},
    {"tuning", OPT_TUNING, 0, "paper|crush",
     "paper: F̄s = F̄p/s, s from the case (default);\n"
     "crush: each spring is its tubes' envelope\n"
     "(docs/crush-model.md)"},
    {NULL, 0, 0, NULL, "output:"},
    {"json", OPT_JSON, 0, NULL, "one JSON object instead of the table"},
    {0},
};

static const cli_command command = {
    "design", "[DESIGN] [OPTIONS]",
    "Size the energy-absorbing columns from the LMS peak forces (eqs. 16-23) and\n"
    "check the critical-load matching (eq. 24). DESIGN: an XML design file (the options\n"
    "below override it); without it the built-in validation case of `aems run`\n"
    "(examples/paper-validation.xml: Table 5's walls, 0.05 mm gauge). SI units (m, N).\n\n",
    options,
    "exit status: 0 pass, 1 verdict failed (slender member, matching outside tolerance),\n"
    "             2 unusable input (bad option, a member that cannot carry its load),\n"
    "             3 internal (the same codes as aems run)\n",
};

/* Call fn(name, value) for each "name=value" of a comma-separated list. */
static int for_each_pair(const char *opt, const char *list,
                         int (*fn)(const char *opt, const char *name, const char *val, void *ctx),
                         void *ctx)
{
    if (!list || !*list) {
        fprintf(stderr, "aems design: %s: missing value (NAME=VALUE,...)\n", opt);
        return -1;
    }
    char *copy = strdup(list);
    if (!copy) {
        fprintf(stderr, "aems design: out of memory\n");
        return -1;
    }
    int rc = 0;
    char *save = NULL;
    for (char *tok = strtok_r(copy, ",", &save); tok && !rc; tok = strtok_r(NULL, ",", &save)) {
        char *eq = strchr(tok, '=');
        if (!eq || eq == tok) {
            fprintf(stderr, "aems design: %s: '%s' is not NAME=VALUE\n", opt, tok);
            rc = -1;
            break;
        }
        *eq = '\0';
        rc = fn(opt, tok, eq + 1, ctx);
    }
    free(copy);
    return rc;
}

/* The member called name, or a message listing the members. */
static aems_member_input *member_named(aems_column_input *in, const char *opt, const char *name)
{
    int i = aems_column_find_member(in, name);
    if (i >= 0)
        return &in->members[i];
    fprintf(stderr, "aems design: %s: no member '%s' (members:", opt, name);
    for (size_t k = 0; k < in->n_members; k++)
        fprintf(stderr, " %s", in->members[k].name);
    fprintf(stderr, ")\n");
    return NULL;
}

/* --thickness/--shares/--width/--height/--length NAME=VALUE: which field of the member the
 * value goes to (the walls and the shares must be > 0). */
typedef enum member_field { F_WIDTH, F_HEIGHT, F_LENGTH, F_THICKNESS, F_SHARE } member_field;
typedef struct field_ctx {
    aems_column_input *in;
    member_field field;
} field_ctx;

static int set_member_value(const char *opt, const char *name, const char *val, void *ctx)
{
    const field_ctx *f = ctx;
    aems_member_input *m = member_named(f->in, opt, name);
    double x;
    if (!m || cli_parse_double(opt, val, &x))
        return -1;
    int wall = f->field == F_THICKNESS;
    if ((wall || f->field == F_SHARE) && !(x > 0.0)) {
        fprintf(stderr, "aems design: %s: member %s: %s%g%s must be > 0\n", opt, name,
                wall ? "t = " : "share ", x, wall ? " m" : "");
        return -1;
    }
    double *dst[] = {&m->b_m, &m->h_m, &m->l_m, &m->t_given_m, &m->share};
    *dst[f->field] = x;
    return 0;
}

static int set_count(const char *opt, const char *name, const char *val, void *ctx)
{
    aems_member_input *m = member_named(ctx, opt, name);
    long n;
    if (!m || cli_parse_long(opt, val, 1, 1000, &n))
        return -1;
    m->count = n;
    return 0;
}

static int parse_gauge_list(const char *opt, const char *list, aems_gauge_rule *g)
{
    if (!list || !*list) {
        fprintf(stderr, "aems design: %s: missing value (M,M,...)\n", opt);
        return -1;
    }
    char *copy = strdup(list), *save = NULL;
    if (!copy)
        return -1;
    g->kind = AEMS_GAUGE_LIST;
    g->n_list = 0;
    int rc = 0;
    for (char *tok = strtok_r(copy, ",", &save); tok && !rc; tok = strtok_r(NULL, ",", &save)) {
        if (g->n_list >= AEMS_GAUGE_LIST_MAX) {
            fprintf(stderr, "aems design: %s: more than %d gauges\n", opt, AEMS_GAUGE_LIST_MAX);
            rc = -1;
        } else {
            rc = cli_parse_double(opt, tok, &g->list_m[g->n_list++]);
        }
    }
    free(copy);
    return rc;
}

/* The LMS case and the column stage of a design file as this stage's inputs: the same
 * mapping as aems run (aems_pipeline_column_input), after checking what it cannot hold. */
static int from_design(const aems_design *d, const char *file, aems_lms_case *c,
                       aems_column_input *in)
{
    const aems_design_columns *dc = &d->columns;
    *c = d->lms;
    if (dc->n_members > AEMS_COLUMN_MAX_MEMBERS) {
        fprintf(stderr, "aems design: %s: %zu members: at most %d\n", file, dc->n_members,
                AEMS_COLUMN_MAX_MEMBERS);
        return -1;
    }
    for (size_t i = 0; i < dc->n_members; i++) {
        const aems_design_member *dm = &dc->members[i];
        if (strlen(dm->name) >= sizeof in->members[i].name) {
            fprintf(stderr, "aems design: %s:%d: member '%s': name longer than %zu characters\n",
                    file, dm->line, dm->name, sizeof in->members[i].name - 1);
            return -1;
        }
    }
    aems_pipeline_column_input(d, NULL, in);
    cli_note_swept("design", d);
    return 0;
}

/* Apply one option (key, value v, documented name a); returns 0, or -1 after a message. */
static int apply_option(int key, const char *a, const char *v, aems_lms_case *c,
                        aems_column_input *in, int *json, int *tuning)
{
    switch (key) {
    case OPT_TUNING: return cli_parse_tuning(a, v, tuning);
    case OPT_JSON:
        *json = 1;
        return 0;
    case OPT_SIZE:
        for (size_t k = 0; k < in->n_members; k++)
            in->members[k].t_given_m = 0.0;
        return 0;
    case OPT_R: return cli_parse_double(a, v, &c->r);
    case OPT_GAMMA: return cli_parse_double(a, v, &c->gamma);
    case OPT_V0: return cli_parse_double(a, v, &c->v0_m_per_s);
    case OPT_M1: return cli_parse_double(a, v, &c->m1_kg);
    case OPT_RHO: return cli_parse_double(a, v, &c->rho);
    case OPT_SECTION:
        if (aems_section_model_parse(v, &in->section) == AEMS_OK)
            return 0;
        fprintf(stderr, "aems design: %s: '%s' is not thin|exact\n", a, v);
        return -1;
    case OPT_AXIS: {
        aems_axis axis;
        if (aems_axis_parse(v, &axis) != AEMS_OK) {
            fprintf(stderr, "aems design: %s: '%s' is not weak|strong\n", a, v);
            return -1;
        }
        for (size_t k = 0; k < in->n_members; k++)
            in->members[k].axis = axis;
        return 0;
    }
    case OPT_THICKNESS: {
        field_ctx f = {in, F_THICKNESS};
        return for_each_pair(a, v, set_member_value, &f);
    }
    case OPT_SHARES: {
        if (!strcmp(v, "equal")) {
            for (size_t k = 0; k < in->n_members; k++)
                in->members[k].share = 0.0;
            return 0;
        }
        field_ctx f = {in, F_SHARE};
        return for_each_pair(a, v, set_member_value, &f);
    }
    case OPT_WIDTH:
    case OPT_HEIGHT:
    case OPT_LENGTH: {
        field_ctx f = {in, key == OPT_WIDTH ? F_WIDTH : key == OPT_HEIGHT ? F_HEIGHT : F_LENGTH};
        return for_each_pair(a, v, set_member_value, &f);
    }
    case OPT_COUNT: return for_each_pair(a, v, set_count, in);
    case OPT_GAUGE_STEP:
        in->gauge.kind = AEMS_GAUGE_STEP;
        return cli_parse_double(a, v, &in->gauge.step_m);
    case OPT_GAUGE_LIST: return parse_gauge_list(a, v, &in->gauge);
    case OPT_GAUGE_ROUND:
        if (!strcmp(v, "nearest"))
            in->gauge.round = AEMS_ROUND_NEAREST;
        else if (!strcmp(v, "up"))
            in->gauge.round = AEMS_ROUND_UP;
        else {
            fprintf(stderr, "aems design: %s: '%s' is not nearest|up\n", a, v);
            return -1;
        }
        return 0;
    case OPT_TOLERANCE: return cli_parse_double(a, v, &in->tolerance);
    default: return 0;
    }
}

/* Point a column-design error about a member (its subject) at the member's <member> line. */
static void locate_member(const aems_design *d, const char *file, aems_error *e)
{
    for (size_t i = 0; e->subject_kind == AEMS_SUBJECT_MEMBER && i < d->columns.n_members; i++)
        if (d->columns.members[i].line > 0 && !strcmp(d->columns.members[i].name, e->subject))
            aems_error_locate(e, file, d->columns.members[i].line);
}

int aems_cli_design(int argc, char **argv)
{
    aems_lms_case c;
    aems_column_input in;
    const char *file = NULL;
    int size_builtin = 0, json = 0, tuning = AEMS_TUNING_PAPER;
    cli_args a;
    static aems_design d; /* large; one per process */
    int early = cli_begin_design(&command, argc, argv, &a, &d, &file);
    if (early >= 0)
        return early;
    for (int i = 0; i < a.n_opts; i++)
        size_builtin |= a.opt[i].key == OPT_SIZE;
    if (!file && size_builtin) {
        /* the former default: Table 5's geometry sized from shares 5/9 : 4/9, no gauge */
        c = d.lms;
        aems_column_input_validation(&in);
    } else if (from_design(&d, file ? file : "built-in", &c, &in)) {
        return AEMS_EXIT_INPUT;
    }
    tuning = d.spring_tuning; /* <springs tuning="..."> (paper when built in) */
    for (int i = 0; i < a.n_opts; i++)
        if (apply_option(a.opt[i].key, a.opt[i].name, a.opt[i].value, &c, &in, &json, &tuning))
            return AEMS_EXIT_INPUT;

    aems_error err, verdict;
    static aems_crush_tuned tuned; /* large */
    double v_crush[2] = {c.v0_m_per_s, c.v0_m_per_s}; /* paper tuning: V0 for both regions */
    if (tuning == AEMS_TUNING_CRUSH) {
        if (cli_crush_tune(file ? file : "aems design", &d, &c, &in, &tuned) != 0)
            return AEMS_EXIT_INPUT;
        c = tuned.lms;
        in = tuned.columns;
        v_crush[0] = tuned.v_m_per_s[0];
        v_crush[1] = tuned.v_m_per_s[1];
    }
    aems_lms_tuning lt;
    static aems_column_result r; /* large; one per process */
    int rc = aems_pipeline_columns(&c, &in, &lt, &r, &verdict, &err);
    if (rc != AEMS_OK) {
        /* AEMS_EDESIGN: the design exists but cannot pass (a slender member beyond
         * 2π√(CE/Sy)): the verdict fails, exit 1 as in aems run; anything else (a section
         * that cannot carry its load, AEMS_EINVAL) is unusable input, exit 2 */
        if (file)
            locate_member(&d, file, &err);
        if (err.line > 0)
            aems_error_print(stderr, &err);
        else
            fprintf(stderr, "aems design: %s%s\n", rc == AEMS_EDESIGN ? "verdict FAIL: " : "",
                    err.message);
        return rc == AEMS_ENOMEM ? AEMS_EXIT_INTERNAL
               : rc == AEMS_EDESIGN ? AEMS_EXIT_VERDICT : AEMS_EXIT_INPUT;
    }

    static aems_crush_design_check crush; /* what the tubes deliver against the springs */
    if (aems_pipeline_crush_check(&d, &in, &r, &c, &lt, v_crush, &crush, &err) != AEMS_OK) {
        fprintf(stderr, "aems design: %s\n", err.message);
        return AEMS_EXIT_INPUT;
    }
    if (json) {
        cJSON *root = aems_column_to_json(&in, &r);
        if (root && (!cJSON_AddStringToObject(root, "tuning", tuning ? "crush" : "paper") ||
                     !cJSON_AddItemToObject(root, "crush", aems_crush_check_to_json(&crush)) ||
                     (tuning && !cJSON_AddItemToObject(root, "crush_tuning",
                                                       aems_crush_tuned_to_json(&tuned))))) {
            cJSON_Delete(root);
            root = NULL;
        }
        cJSON *lms = root ? cJSON_AddObjectToObject(root, "lms") : NULL;
        if (!lms || !cJSON_AddNumberToObject(lms, "v0_m_per_s", c.v0_m_per_s) ||
            !cJSON_AddNumberToObject(lms, "m1_kg", c.m1_kg) ||
            !cJSON_AddNumberToObject(lms, "rho", c.rho) ||
            !cJSON_AddNumberToObject(lms, "r", c.r) ||
            !cJSON_AddNumberToObject(lms, "gamma", c.gamma) ||
            !cJSON_AddNumberToObject(lms, "fp1_N", lt.spring[0].fp_N) ||
            !cJSON_AddNumberToObject(lms, "fp2_N", lt.spring[1].fp_N) ||
            !cJSON_AddNumberToObject(lms, "fp2_over_fp1", lt.fp2_over_fp1)) {
            cJSON_Delete(root);
            fprintf(stderr, "aems design: out of memory building the JSON\n");
            return AEMS_EXIT_INTERNAL;
        }
        if (cli_print_json(root)) {
            fprintf(stderr, "aems design: cannot write the JSON to stdout\n");
            return AEMS_EXIT_INTERNAL;
        }
    } else {
        printf("LMS case: V0 %g m/s, m1 %g kg, rho %g, r %g, gamma %g -> F̄p,1 %.3f kN, "
               "F̄p,2 %.3f kN (eqs. 5-10)\n",
               c.v0_m_per_s, c.m1_kg, c.rho, c.r, c.gamma, lt.spring[0].fp_N / 1e3,
               lt.spring[1].fp_N / 1e3);
        if (tuning)
            aems_crush_print_tuned(stdout, &tuned);
        if (aems_column_print_table(stdout, &in, &r) || aems_crush_print_table(stdout, &crush) ||
            fflush(stdout)) {
            fprintf(stderr, "aems design: cannot write the table to stdout\n");
            return AEMS_EXIT_INTERNAL;
        }
    }
    aems_error cv; /* <crush><verdict>: the crush check may count */
    int crush_fail = aems_pipeline_crush_verdict(&d, &crush, &cv) != AEMS_OK;
    if (verdict.code != AEMS_OK)
        fprintf(stderr, "aems design: verdict FAIL: %s\n", verdict.message);
    if (crush_fail)
        fprintf(stderr, "aems design: verdict FAIL: %s\n", cv.message);
    return verdict.code != AEMS_OK || crush_fail ? AEMS_EXIT_VERDICT : AEMS_EXIT_OK;
}
