/* cli_util.c — the option tables (getopt_long and --help from one table), number parsing and
 * JSON printing shared by the subcommands. */
#define _XOPEN_SOURCE 700 /* realpath */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "aems/design.h"
#include "aems/pipeline.h"
#include "cli.h"
#include "number.h"

enum { KEY_HELP = 999, KEY_LONG0 = 1000 };

/* "--name" or "-o" of table entry k, for messages. */
static const char *option_text(const cli_option *o, char *buf, size_t n)
{
    if (o->name)
        snprintf(buf, n, "--%s", o->name);
    else
        snprintf(buf, n, "-%c", o->short_name);
    return buf;
}

static const cli_option *by_short(const cli_option *t, int c)
{
    for (; t->name || t->help; t++)
        if (t->name && t->short_name == c)
            return t;
    return NULL;
}

/* "aems NAME" of the command being parsed (set by cli_parse), for the value parsers'
 * messages: one prefix style, "aems lms: --r: 'x' is not a finite number". */
static char who_buf[48] = "aems";

static const char *who(void)
{
    return who_buf;
}

int cli_parse(const cli_command *cmd, int argc, char **argv, cli_args *out)
{
    snprintf(who_buf, sizeof who_buf, "aems %s", cmd->name);
    struct option lo[CLI_MAX_ARGS + 2];
    char so[2 * CLI_MAX_ARGS + 4] = ":h";
    size_t n = 0, ns = 2;
    const cli_option *t = cmd->options;
    for (size_t k = 0; t[k].name || t[k].help; k++) {
        if (!t[k].name)
            continue;
        lo[n++] = (struct option){t[k].name, t[k].arg ? required_argument : no_argument, NULL,
                                  KEY_LONG0 + (int)k};
        if (t[k].short_name) {
            so[ns++] = (char)t[k].short_name;
            if (t[k].arg)
                so[ns++] = ':';
        }
    }
    so[ns] = '\0';
    lo[n++] = (struct option){"help", no_argument, NULL, KEY_HELP};
    lo[n] = (struct option){NULL, 0, NULL, 0};
    memset(out, 0, sizeof *out);
    optind = 0; /* glibc: a full re-initialisation */
    opterr = 0;
    char name[80];
    for (;;) {
        int c = getopt_long(argc, argv, so, lo, NULL);
        if (c == -1)
            break;
        const cli_option *o = NULL;
        if (c == 'h' || c == KEY_HELP) {
            out->help = 1;
            continue;
        } else if (c == '?') {
            if (optopt && optopt < KEY_LONG0)
                fprintf(stderr, "aems %s: unknown option '-%c' (aems %s --help)\n", cmd->name,
                        optopt, cmd->name);
            else
                fprintf(stderr, "aems %s: unknown option '%s' (aems %s --help)\n", cmd->name,
                        argv[optind - 1], cmd->name);
            return -1;
        } else if (c == ':') {
            o = optopt >= KEY_LONG0 ? &t[optopt - KEY_LONG0] : by_short(t, optopt);
            fprintf(stderr, "aems %s: %s: missing value (aems %s --help)\n", cmd->name,
                    o ? option_text(o, name, sizeof name) : "option", cmd->name);
            return -1;
        }
        o = c >= KEY_LONG0 ? &t[c - KEY_LONG0] : by_short(t, c);
        if (!o)
            continue;
        if (o->arg && !optarg[0]) {
            fprintf(stderr, "aems %s: %s: missing value\n", cmd->name,
                    option_text(o, name, sizeof name));
            return -1;
        }
        if (out->n_opts >= CLI_MAX_ARGS) {
            fprintf(stderr, "aems %s: more than %d options\n", cmd->name, CLI_MAX_ARGS);
            return -1;
        }
        out->opt[out->n_opts].key = o->key;
        option_text(o, out->opt[out->n_opts].name, sizeof out->opt[out->n_opts].name);
        out->opt[out->n_opts].value = o->arg ? optarg : NULL;
        out->n_opts++;
    }
    for (int i = optind; i < argc; i++) {
        if (out->n_pos >= CLI_MAX_ARGS) {
            fprintf(stderr, "aems %s: more than %d arguments\n", cmd->name, CLI_MAX_ARGS);
            return -1;
        }
        out->pos[out->n_pos++] = argv[i];
    }
    return 0;
}

/* One --help line: "  -o, --output DIR   help", continuation lines indented alike. */
static void usage_line(const cli_option *o, int width, FILE *out)
{
    char left[96];
    int n = snprintf(left, sizeof left, "  %s%s%s--%s%s%s", o->short_name ? "-" : "",
                     o->short_name ? (char[2]){(char)o->short_name, 0} : "",
                     o->short_name ? ", " : "", o->name, o->arg ? " " : "",
                     o->arg ? o->arg : "");
    const char *h = o->help ? o->help : "";
    if (n > width) {
        fprintf(out, "%s\n%*s", left, width + 2, "");
    } else {
        fprintf(out, "%-*s  ", width, left);
    }
    for (; *h; h++) {
        fputc(*h, out);
        if (*h == '\n' && h[1])
            fprintf(out, "%*s", width + 2, "");
    }
    fputc('\n', out);
}

void cli_usage(const cli_command *cmd, FILE *out)
{
    fprintf(out, "usage: aems %s %s\n", cmd->name, cmd->synopsis);
    if (cmd->intro)
        fputs(cmd->intro, out);
    int width = 12; /* "  -h, --help" */
    for (const cli_option *o = cmd->options; o->name || o->help; o++) {
        if (!o->name)
            continue;
        int w = 4 + (o->short_name ? 4 : 0) + (int)strlen(o->name) +
                (o->arg ? 1 + (int)strlen(o->arg) : 0);
        if (w > width && w <= 26)
            width = w;
    }
    for (const cli_option *o = cmd->options; o->name || o->help; o++) {
        if (o->name)
            usage_line(o, width, out);
        else
            fprintf(out, "%s\n", o->help);
    }
    fprintf(out, "  -h, --help%*s  this text\n", width > 12 ? width - 12 : 0, "");
    if (cmd->outro)
        fputs(cmd->outro, out);
}

int cli_begin(const cli_command *cmd, int argc, char **argv, cli_args *a)
{
    if (cli_parse(cmd, argc, argv, a) != 0)
        return AEMS_EXIT_INPUT; /* the message names the option (and `aems NAME --help`) */
    if (a->help) {
        cli_usage(cmd, stdout);
        return AEMS_EXIT_OK;
    }
    return -1;
}

int cli_begin_design(const cli_command *cmd, int argc, char **argv, cli_args *a,
                     aems_design *d, const char **file)
{
    int early = cli_begin(cmd, argc, argv, a);
    if (early >= 0)
        return early;
    if (cli_one_positional(cmd, a, "design file", file) != 0)
        return AEMS_EXIT_INPUT;
    int rc = cli_load_design(*file, d);
    return rc == 0 ? -1 : rc == -2 ? AEMS_EXIT_INTERNAL : AEMS_EXIT_INPUT;
}

int cli_one_positional(const cli_command *cmd, const cli_args *a, const char *what,
                       const char **out)
{
    *out = a->n_pos ? a->pos[0] : NULL;
    if (a->n_pos > 1) {
        fprintf(stderr, "aems %s: one %s only ('%s' and '%s')\n", cmd->name, what, a->pos[0],
                a->pos[1]);
        return -1;
    }
    return 0;
}

int cli_required_positional(const cli_command *cmd, const cli_args *a, const char *what,
                            const char **out)
{
    if (cli_one_positional(cmd, a, what, out) != 0)
        return -1;
    if (*out)
        return 0;
    fprintf(stderr, "aems %s: missing %s\n", cmd->name, what);
    cli_usage(cmd, stderr);
    return -1;
}

int cli_parse_double(const char *opt, const char *val, double *out)
{
    if (!val) {
        fprintf(stderr, "%s: %s: missing value\n", who(), opt);
        return -1;
    }
    const char *stop;
    double v;
    if (aems_decimal_parse(val, &v, &stop) != 0 || *stop != '\0') {
        fprintf(stderr, "%s: %s: '%s' is not a finite number\n", who(), opt, val);
        return -1;
    }
    *out = v;
    return 0;
}

int cli_parse_long(const char *opt, const char *val, long lo, long hi, long *out)
{
    char *end;
    if (!val) {
        fprintf(stderr, "%s: %s: missing value\n", who(), opt);
        return -1;
    }
    errno = 0;
    long v = strtol(val, &end, 10);
    if (end == val || *end != '\0' || errno == ERANGE || v < lo || v > hi) {
        fprintf(stderr, "%s: %s: '%s' is not a whole number in [%ld, %ld]\n", who(), opt, val, lo, hi);
        return -1;
    }
    *out = v;
    return 0;
}

const char *cli_error_text(const aems_error *err)
{
    static char text[AEMS_ERROR_FILE_MAX + 2 * AEMS_ERROR_MSG_MAX];
    aems_error_format(err, text, sizeof text);
    return text;
}

/* "adams", "bdf" or "taylor" (aems_lms_method_name) for option `opt`. */
int cli_parse_method(const char *opt, const char *val, int *method)
{
    for (int k = 0; val && aems_lms_method_name(k); k++)
        if (!strcmp(val, aems_lms_method_name(k))) {
            *method = k;
            return 0;
        }
    fprintf(stderr, "%s: %s: '%s' is not a method: adams, bdf or taylor\n", who(), opt,
            val ? val : "");
    return -1;
}

int cli_print_json(cJSON *root)
{
    if (!root)
        return -1;
    char *text = cJSON_Print(root);
    cJSON_Delete(root);
    if (!text)
        return -1;
    int ok = puts(text) >= 0;
    cJSON_free(text);
    return ok ? 0 : -1;
}

int cli_load_design(const char *path, aems_design *design)
{
    static aems_design_diags diags;
    aems_error err;
    int rc = aems_pipeline_load(path, design, &diags, &err);
    if (rc == AEMS_OK)
        return 0;
    if (diags.n)
        aems_design_diags_print(&diags, path, stderr);
    else
        aems_error_print(stderr, &err);
    return rc == AEMS_ENOMEM ? -2 : -1;
}

void cli_note_swept(const char *cmd, const aems_design *d)
{
    if (d->swept)
        fprintf(stderr, "aems %s: note: %s sweeps r/gamma; this command uses r = %g, "
                "gamma = %g (`aems run` chooses them by the sweep)\n", cmd, d->source,
                d->lms.r, d->lms.gamma);
}

/* The folder of path, resolved, with the last component appended ("./x" -> "/cwd/x");
 * NULL when the folder does not resolve. Free the result. */
static char *resolved_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    char *dir = slash ? strndup(path, (size_t)(slash - path) + (slash == path)) : strdup(".");
    char *real = dir ? realpath(dir, NULL) : NULL;
    free(dir);
    if (!real)
        return NULL;
    const char *base = slash ? slash + 1 : path;
    size_t n = strlen(real) + strlen(base) + 2;
    char *out = malloc(n);
    if (out)
        snprintf(out, n, "%s/%s", real, base);
    free(real);
    return out;
}

int cli_same_file(const char *a, const char *b)
{
    if (strcmp(a, b) == 0)
        return 1;
    if (strcmp(a, "-") == 0 || strcmp(b, "-") == 0)
        return 0;
    struct stat sa, sb;
    int ea = stat(a, &sa) == 0, eb = stat(b, &sb) == 0;
    if (ea && eb)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    if (ea != eb)
        return 0; /* one exists, the other not: two files */
    char *ra = resolved_name(a), *rb = resolved_name(b);
    int same = ra && rb && strcmp(ra, rb) == 0;
    free(ra);
    free(rb);
    return same;
}

int cli_parse_budget(const char *opt, const char *val, int is_time, aems_budget *b)
{
    int rc = is_time ? aems_budget_time_parse(val, &b->wall_s)
                     : aems_budget_memory_parse(val, &b->memory_bytes);
    if (rc != 0)
        fprintf(stderr, "%s: %s: '%s' is not a %s: %s\n", who(), opt, val ? val : "",
                is_time ? "duration" : "memory size",
                is_time ? "a number > 0 with s, min or h (90s, 30min, 1h), or none"
                        : "a number > 0 with K, M, G or T (512M, 2G), or none");
    return rc;
}

int cli_check_budget(const char *cmd, const char *what, const aems_budget_estimate *e,
                     const aems_budget *b)
{
    aems_error err;
    aems_error_clear(&err);
    if (aems_pipeline_budget_check(e, b, &err) == AEMS_OK)
        return 0;
    fprintf(stderr, "aems %s: %s: %s\n", cmd, what, err.message);
    return -1;
}

int cli_parse_tuning(const char *opt, const char *val, int *tuning)
{
    if (val && !strcmp(val, "paper"))
        *tuning = AEMS_TUNING_PAPER;
    else if (val && !strcmp(val, "crush"))
        *tuning = AEMS_TUNING_CRUSH;
    else {
        fprintf(stderr, "%s: %s: '%s' is not a tuning: paper or crush\n", who(), opt, val ? val : "");
        return -1;
    }
    return 0;
}

int cli_crush_tune(const char *who, const aems_design *d, const aems_lms_case *c,
                   const aems_column_input *in, aems_crush_tuned *out)
{
    aems_error err;
    if (aems_pipeline_crush_springs(d, c, in, out, &err) != AEMS_OK) {
        fprintf(stderr, "%s: error: %s\n", who, err.message);
        return -1;
    }
    return 0;
}

int cli_compute(const aems_design *d, aems_pipeline_result *res, aems_error *err)
{
    aems_pipeline_result_init(res);
    aems_error_clear(err);
    return aems_pipeline_compute(d, res, err);
}
