/* cli_util.c — option parsing and JSON printing shared by the subcommands. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <string.h>

#include "aems/design.h"
#include "aems/pipeline.h"
#include "aems/crush.h"
#include "cli.h"

int cli_parse_double(const char *opt, const char *val, double *out)
{
    char *end;
    if (!val) {
        fprintf(stderr, "aems: %s: missing value\n", opt);
        return -1;
    }
    errno = 0;
    double v = strtod(val, &end);
    if (end == val || *end != '\0' || errno == ERANGE || !isfinite(v)) {
        fprintf(stderr, "aems: %s: '%s' is not a finite number\n", opt, val);
        return -1;
    }
    *out = v;
    return 0;
}

int cli_parse_long(const char *opt, const char *val, long lo, long hi, long *out)
{
    char *end;
    if (!val) {
        fprintf(stderr, "aems: %s: missing value\n", opt);
        return -1;
    }
    errno = 0;
    long v = strtol(val, &end, 10);
    if (end == val || *end != '\0' || errno == ERANGE || v < lo || v > hi) {
        fprintf(stderr, "aems: %s: '%s' is not a whole number in [%ld, %ld]\n", opt, val, lo, hi);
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

cJSON *cli_json_number(double v)
{
    return isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
}

int cli_load_design(const char *path, aems_design *design)
{
    if (!path) {
        aems_design_default(design);
        return 0;
    }
    static aems_design_diags diags;
    aems_error err;
    if (aems_design_load_file(path, design, &diags, &err) == AEMS_OK)
        return 0;
    if (diags.n)
        aems_design_diags_print(&diags, path, stderr);
    else
        aems_error_print(stderr, &err);
    return -1;
}

const char *cli_find_design_arg(int argc, char **argv, const char *const *flags)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (a[0] != '-' || !a[1])
            return a;
        int flag = 0;
        for (const char *const *f = flags; f && *f; f++)
            flag |= strcmp(a, *f) == 0;
        if (!flag && !strchr(a, '='))
            i++; /* its value */
    }
    return NULL;
}

int cli_design_fe_input(const aems_design *d, aems_fe_input *in)
{
    aems_error err;
    aems_lms_tuning t;
    static aems_column_input ci;
    static aems_column_result cr;
    if (d->swept)
        fprintf(stderr, "aems: note: %s sweeps r/gamma; this command uses r = %g, gamma = %g "
                "(`aems run` chooses them by the sweep)\n", d->source, d->lms.r, d->lms.gamma);
    if (aems_lms_tune(&d->lms, &t, &err) != AEMS_OK) {
        fprintf(stderr, "%s: error: %s\n", d->source, err.message);
        return -1;
    }
    aems_pipeline_column_input(d, &t, &ci);
    if (aems_column_design(&ci, &cr, &err) != AEMS_OK ||
        aems_pipeline_fe_input(d, &t, &cr, in, &err) != AEMS_OK) {
        fprintf(stderr, "%s: error: %s\n", d->source, err.message);
        return -1;
    }
    return 0;
}

/* "adams", "bdf" or "taylor" (aems_lms_method_name) for option `opt`. */
int cli_parse_method(const char *opt, const char *val, int *method)
{
    for (int k = 0; val && aems_lms_method_name(k); k++)
        if (!strcmp(val, aems_lms_method_name(k))) {
            *method = k;
            return 0;
        }
    fprintf(stderr, "aems: %s: '%s' is not a method: adams, bdf or taylor\n", opt,
            val ? val : "");
    return -1;
}

int cli_parse_tuning(const char *opt, const char *val, int *tuning)
{
    if (val && !strcmp(val, "paper"))
        *tuning = AEMS_TUNING_PAPER;
    else if (val && !strcmp(val, "crush"))
        *tuning = AEMS_TUNING_CRUSH;
    else {
        fprintf(stderr, "aems: %s: '%s' is not a tuning: paper or crush\n", opt, val ? val : "");
        return -1;
    }
    return 0;
}

int cli_crush_tune(const char *who, const aems_design *d, const aems_lms_case *c,
                   const aems_column_input *in, aems_crush_tuned *out)
{
    aems_error err;
    aems_crush_design_options o;
    aems_crush_design_options_default(&o);
    aems_lms_options lo;
    aems_lms_options_default(&lo);
    lo.rtol = d->lms_options.rtol > 0 ? d->lms_options.rtol : lo.rtol;
    lo.method = d->lms_options.method;
    if (aems_crush_tune(c, in, &o, &lo, out, &err) != AEMS_OK) {
        fprintf(stderr, "%s: error: %s\n", who, err.message);
        return -1;
    }
    return 0;
}
