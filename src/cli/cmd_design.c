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

static void usage(FILE *out)
{
    fprintf(out,
            "usage: aems design [DESIGN] [OPTIONS]\n"
            "Size the energy-absorbing columns from the LMS peak forces (eqs. 16-23) and\n"
            "check the critical-load matching (eq. 24). DESIGN: an XML design file (the options\n"
            "below override it); without it the built-in validation case of `aems run`\n"
            "(examples/paper-validation.xml: Table 5's walls, 0.05 mm gauge). SI units (m, N).\n\n"
            "LMS case:   --r R  --gamma G  --v0 M_PER_S  --m1 KG  --rho RHO\n"
            "columns:    --section thin|exact      section model (built-in case: thin)\n"
            "            --axis weak|strong        bending axis of every member (built-in: strong)\n"
            "            --thickness k1p=1.5e-3,k1ppp=1.2e-3,...  evaluate these walls (m)\n"
            "            --size                    size every member from its share of F̄p\n"
            "                                      (without DESIGN: Table 5's geometry, shares\n"
            "                                      5/9, 4/9 and 1/2, 1/2, no gauge)\n"
            "            --shares k1p=0.6,k1ppp=0.4,...|equal     share of the region's F̄p\n"
            "            --count k1p=2,...         identical members per entry\n"
            "            --width|--height|--length k2p=0.1,...   outer b, h and length l (m)\n"
            "gauges:     --gauge-step M  |  --gauge-list M,M,...  [--gauge-round nearest|up]\n"
            "matching:   --tolerance REL           eq. 24 tolerance (default 0.01 = 1 %%)\n"
            "springs:    --tuning paper|crush      paper: F̄s = F̄p/s, s from the case (default);\n"
            "                                      crush: each spring is its tubes' envelope\n"
            "                                      (docs/crush-model.md)\n"
            "output:     --json                    one JSON object instead of the table\n"
            "exit: 0 pass, 1 verdict failed (slender member, matching outside tolerance),\n"
            "      2 unusable input (bad option, a member that cannot carry its load), 3 internal\n"
            "      (the same codes as aems run)\n");
}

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

static int set_thickness(const char *opt, const char *name, const char *val, void *ctx)
{
    aems_member_input *m = member_named(ctx, opt, name);
    double t;
    if (!m || cli_parse_double(opt, val, &t))
        return -1;
    if (!(t > 0.0)) {
        fprintf(stderr, "aems design: %s: member %s: t = %g m must be > 0\n", opt, name, t);
        return -1;
    }
    m->t_given_m = t;
    return 0;
}

static int set_share(const char *opt, const char *name, const char *val, void *ctx)
{
    aems_member_input *m = member_named(ctx, opt, name);
    double s;
    if (!m || cli_parse_double(opt, val, &s))
        return -1;
    if (!(s > 0.0)) {
        fprintf(stderr, "aems design: %s: member %s: share %g must be > 0\n", opt, name, s);
        return -1;
    }
    m->share = s;
    return 0;
}

/* --width/--height/--length NAME=M: which field of the member the value goes to. */
typedef struct dim_ctx {
    aems_column_input *in;
    int field; /* 0 b, 1 h, 2 l */
} dim_ctx;

static int set_dimension(const char *opt, const char *name, const char *val, void *ctx)
{
    dim_ctx *d = ctx;
    aems_member_input *m = member_named(d->in, opt, name);
    double x;
    if (!m || cli_parse_double(opt, val, &x))
        return -1;
    *(d->field == 0 ? &m->b_m : d->field == 1 ? &m->h_m : &m->l_m) = x;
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
    g->kind = AEMS_COLUMN_GAUGE_LIST;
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

/* Options that take a value (the next argument), so that the DESIGN file can be found before
 * the options are applied to it. Keep in step with apply_option. */
static int takes_value(const char *a)
{
    static const char *const with_value[] = {
        "--r", "--gamma", "--v0", "--m1", "--rho", "--section", "--axis", "--thickness",
        "--shares", "--width", "--height", "--length", "--count", "--gauge-step",
        "--gauge-list", "--gauge-round", "--tolerance", "--tuning",
    };
    for (size_t k = 0; k < sizeof with_value / sizeof with_value[0]; k++)
        if (!strcmp(a, with_value[k]))
            return 1;
    return 0;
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
    if (d->swept)
        fprintf(stderr, "aems design: note: %s sweeps r/gamma; this command uses r = %g, "
                        "gamma = %g (give --r/--gamma, or let aems run choose)\n",
                file, c->r, c->gamma);
    return 0;
}

/* What the command line asks for, applied to the case (built in or from DESIGN). */
typedef struct opts {
    int json;
    int tuning; /* AEMS_TUNING_PAPER or AEMS_TUNING_CRUSH (cli.h) */
    const char *file;
} opts;

/* Apply one option (argv[*i], value in argv[*i + 1]); returns 0, or −1 after a message. */
static int apply_option(int argc, char **argv, int *i, aems_lms_case *c, aems_column_input *in,
                        opts *o)
{
    const char *a = argv[*i];
    const char *v = *i + 1 < argc ? argv[*i + 1] : NULL;
    struct { const char *name; double *dst; } lms_opts[] = {
        {"--r", &c->r}, {"--gamma", &c->gamma}, {"--v0", &c->v0_m_per_s},
        {"--m1", &c->m1_kg}, {"--rho", &c->rho},
    };
    if (!strcmp(a, "--json")) {
        o->json = 1;
        return 0;
    }
    if (!strcmp(a, "--size")) {
        for (size_t k = 0; k < in->n_members; k++)
            in->members[k].t_given_m = 0.0;
        return 0;
    }
    for (size_t k = 0; k < sizeof lms_opts / sizeof lms_opts[0]; k++)
        if (!strcmp(a, lms_opts[k].name)) {
            (*i)++;
            return cli_parse_double(a, v, lms_opts[k].dst);
        }
    if (!strcmp(a, "--section") || !strcmp(a, "--axis")) {
        (*i)++;
        aems_axis axis;
        if (!strcmp(a, "--section") ? aems_section_model_parse(v, &in->section) == AEMS_OK
                                    : aems_axis_parse(v, &axis) == AEMS_OK) {
            if (!strcmp(a, "--axis"))
                for (size_t k = 0; k < in->n_members; k++)
                    in->members[k].axis = axis;
            return 0;
        }
        fprintf(stderr, "aems design: %s: '%s' is not %s\n", a, v ? v : "",
                !strcmp(a, "--section") ? "thin|exact" : "weak|strong");
        return -1;
    }
    if (!strcmp(a, "--thickness")) {
        (*i)++;
        return for_each_pair(a, v, set_thickness, in);
    }
    if (!strcmp(a, "--shares")) {
        (*i)++;
        if (v && !strcmp(v, "equal")) {
            for (size_t k = 0; k < in->n_members; k++)
                in->members[k].share = 0.0;
            return 0;
        }
        return for_each_pair(a, v, set_share, in);
    }
    if (!strcmp(a, "--width") || !strcmp(a, "--height") || !strcmp(a, "--length")) {
        (*i)++;
        dim_ctx d = {in, a[2] == 'w' ? 0 : a[2] == 'h' ? 1 : 2};
        return for_each_pair(a, v, set_dimension, &d);
    }
    if (!strcmp(a, "--count")) {
        (*i)++;
        return for_each_pair(a, v, set_count, in);
    }
    if (!strcmp(a, "--gauge-step")) {
        (*i)++;
        in->gauge.kind = AEMS_COLUMN_GAUGE_STEP;
        return cli_parse_double(a, v, &in->gauge.step_m);
    }
    if (!strcmp(a, "--gauge-list")) {
        (*i)++;
        return parse_gauge_list(a, v, &in->gauge);
    }
    if (!strcmp(a, "--gauge-round")) {
        (*i)++;
        if (v && !strcmp(v, "nearest"))
            in->gauge.round = AEMS_COLUMN_GAUGE_NEAREST;
        else if (v && !strcmp(v, "up"))
            in->gauge.round = AEMS_COLUMN_GAUGE_UP;
        else {
            fprintf(stderr, "aems design: %s: '%s' is not nearest|up\n", a, v ? v : "");
            return -1;
        }
        return 0;
    }
    if (!strcmp(a, "--tolerance")) {
        (*i)++;
        return cli_parse_double(a, v, &in->tolerance);
    }
    if (!strcmp(a, "--tuning")) {
        (*i)++;
        return cli_parse_tuning(a, v, &o->tuning);
    }
    if (a[0] == '-' && a[1]) {
        fprintf(stderr, "aems design: unknown option '%s' (aems design --help)\n", a);
        return -1;
    }
    if (o->file) {
        fprintf(stderr, "aems design: more than one DESIGN file ('%s', '%s')\n", o->file, a);
        return -1;
    }
    o->file = a;
    return 0;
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
    opts o = {0, AEMS_TUNING_PAPER, NULL};
    const char *file = NULL;
    int size_builtin = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            usage(stdout);
            return AEMS_EXIT_OK;
        }
        if (takes_value(argv[i]))
            i++;
        else if (!strcmp(argv[i], "--size"))
            size_builtin = 1;
        else if (argv[i][0] != '-' && !file)
            file = argv[i];
    }
    static aems_design d; /* large; one per process */
    if (file) {
        static aems_design_diags diags;
        aems_error err;
        int rc = aems_design_load_file(file, &d, &diags, &err);
        if (rc != AEMS_OK) {
            if (diags.n)
                aems_design_diags_print(&diags, file, stderr);
            else
                aems_error_print(stderr, &err);
            return rc == AEMS_ENOMEM ? AEMS_EXIT_INTERNAL : AEMS_EXIT_INPUT;
        }
        if (from_design(&d, file, &c, &in))
            return AEMS_EXIT_INPUT;
    } else if (size_builtin) {
        /* the former default: Table 5's geometry sized from shares 5/9 : 4/9, no gauge */
        aems_design_default(&d);
        aems_lms_case_validation(&c);
        aems_column_input_validation(&in);
    } else {
        /* the built-in case of aems run, identical to examples/paper-validation.xml */
        aems_design_default(&d);
        if (from_design(&d, "built-in", &c, &in))
            return AEMS_EXIT_INPUT;
    }
    o.tuning = d.spring_tuning; /* <springs tuning="..."> (paper when built in) */
    for (int i = 1; i < argc; i++)
        if (apply_option(argc, argv, &i, &c, &in, &o))
            return AEMS_EXIT_INPUT;

    aems_error err;
    static aems_crush_tuned tuned; /* large */
    double v_crush[2] = {c.v0_m_per_s, c.v0_m_per_s}; /* paper tuning: V0 for both regions */
    if (o.tuning == AEMS_TUNING_CRUSH) {
        if (cli_crush_tune(file ? file : "aems design", &d, &c, &in, &tuned) != 0)
            return AEMS_EXIT_INPUT;
        c = tuned.lms;
        in = tuned.columns;
        v_crush[0] = tuned.v_m_per_s[0];
        v_crush[1] = tuned.v_m_per_s[1];
    }
    aems_lms_tuning tuning;
    if (aems_lms_tune(&c, &tuning, &err) != AEMS_OK) {
        fprintf(stderr, "aems design: LMS case: %s\n", err.message);
        return AEMS_EXIT_INPUT;
    }
    in.fp_N[0] = tuning.spring[0].fp_N; /* F̄p,1: the total critical load of region 1 */
    in.fp_N[1] = tuning.spring[1].fp_N; /* F̄p,2 */

    static aems_column_result r; /* large; one per process */
    int rc = aems_column_design(&in, &r, &err);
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
    aems_crush_design_options copt;
    aems_crush_design_options_default(&copt);
    if (aems_crush_check_design(&in, &r, &c, &tuning, v_crush, &copt, &crush, &err) != AEMS_OK) {
        fprintf(stderr, "aems design: %s\n", err.message);
        return AEMS_EXIT_INPUT;
    }
    if (o.json) {
        cJSON *root = aems_column_to_json(&in, &r);
        if (root && (!cJSON_AddStringToObject(root, "tuning", o.tuning ? "crush" : "paper") ||
                     !cJSON_AddItemToObject(root, "crush", aems_crush_check_to_json(&crush)) ||
                     (o.tuning && !cJSON_AddItemToObject(root, "crush_tuning",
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
            !cJSON_AddNumberToObject(lms, "fp1_N", tuning.spring[0].fp_N) ||
            !cJSON_AddNumberToObject(lms, "fp2_N", tuning.spring[1].fp_N) ||
            !cJSON_AddNumberToObject(lms, "fp2_over_fp1", tuning.fp2_over_fp1)) {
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
               c.v0_m_per_s, c.m1_kg, c.rho, c.r, c.gamma, tuning.spring[0].fp_N / 1e3,
               tuning.spring[1].fp_N / 1e3);
        if (o.tuning)
            aems_crush_print_tuned(stdout, &tuned);
        if (aems_column_print_table(stdout, &in, &r) || aems_crush_print_table(stdout, &crush) ||
            fflush(stdout)) {
            fprintf(stderr, "aems design: cannot write the table to stdout\n");
            return AEMS_EXIT_INTERNAL;
        }
    }
    if (aems_column_verdict(&r, &err) != AEMS_OK) {
        fprintf(stderr, "aems design: verdict FAIL: %s\n", err.message);
        return AEMS_EXIT_VERDICT;
    }
    return AEMS_EXIT_OK;
}
