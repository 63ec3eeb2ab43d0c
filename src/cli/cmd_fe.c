/* cmd_fe.c — `aems fe DIR [--run]`: read what OpenRadioss wrote for the decks in DIR and
 * lay it over the LMS of `aems run -o DIR` (include/aems/feresults.h, docs/fe-results.md):
 * DIR/fe.json, DIR/fe_history.csv, DIR/fe_report.html. With --run, OpenRadioss is run on
 * DIR/aems_crash.k first. Options are parsed with getopt_long from one static table, which
 * also gives --help. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aems/feresults.h"
#include "aems/pipeline.h"
#include "cli.h"

/* Exit status when --run finds no solver (documented in --help and docs/fe-results.md). */
#define FE_EXIT_NO_SOLVER AEMS_EXIT_INTERNAL

static const struct fe_opt {
    struct option o;
    const char *arg, *help;
} fe_opts[] = {
    {{"run", no_argument, NULL, 'r'}, NULL,
     "run OpenRadioss (Starter, then Engine) on DIR/aems_crash.k first"},
    {{"openradioss", required_argument, NULL, 'O'}, "DIR",
     "OpenRadioss install (exec/ and hm_cfg_files/); else $AEMS_OPENRADIOSS, else PATH"},
    {{"threads", required_argument, NULL, 't'}, "N", "OpenMP threads of the run (default 2)"},
    {{"json", no_argument, NULL, 'j'}, NULL, "print fe.json to stdout as well"},
    {{"help", no_argument, NULL, 'h'}, NULL, "this text"},
};
#define N_FE_OPTS (sizeof fe_opts / sizeof fe_opts[0])

static void usage(FILE *out)
{
    fprintf(out, "usage: aems fe DIR [OPTIONS]\n"
                 "  Reads OpenRadioss' time history (aems_crashT01 + _TITLES, or\n"
                 "  aems_crashT01.csv), its listings (aems_crash_0000.out, _0001.out), the deck\n"
                 "  aems_crash.k and the LMS results (summary.json, lms_history.csv) in DIR and\n"
                 "  writes DIR/fe.json, DIR/fe_history.csv and DIR/fe_report.html.\n");
    for (size_t i = 0; i < N_FE_OPTS; i++) {
        char left[48];
        snprintf(left, sizeof left, "--%s%s%s", fe_opts[i].o.name, fe_opts[i].arg ? " " : "",
                 fe_opts[i].arg ? fe_opts[i].arg : "");
        fprintf(out, "  %-20s %s\n", left, fe_opts[i].help);
    }
    fprintf(out, "exit status: 0 ok, 2 unusable input (no deck or time history), 3 no\n"
                 "             OpenRadioss found for --run, a failed run or an internal error\n");
}

static void print_summary(const aems_fe_results *r)
{
    const aems_fe_listing *l = &r->listing;
    printf("aems fe: %s (%s)\n", r->solver_name, r->th_file);
    if (l->starter_found)
        printf("  Starter: %d error(s), %d warning(s), %.2f s\n", l->starter_errors,
               l->starter_warnings, l->starter_wall_s);
    else
        printf("  Starter: no listing aems_crash_0000.out\n");
    if (l->engine_found)
        printf("  Engine: %s, %ld cycles, %.2f s\n",
               l->completed ? "NORMAL TERMINATION" : "not completed", l->cycles, l->engine_wall_s);
    else
        printf("  Engine: no listing aems_crash_0001.out (completion unknown)\n");
    printf("%-40s %10s %10s %10s %10s\n", "quantity", "unit", "FE", "LMS", "FE - LMS");
    for (size_t i = 0; i < r->n_diffs; i++) {
        const aems_fe_diff *d = &r->diff[i];
        printf("%-40s %10s %10.4g %10.4g %10.4g\n", d->quantity, d->unit, d->fe * d->scale,
               d->lms * d->scale, (d->fe - d->lms) * d->scale);
    }
    printf("%-40s %10s %10s %10s\n", "crash mode", "", r->crash_mode_fe,
           r->crash_mode_lms[0] ? r->crash_mode_lms : "-");
    printf("%-40s %10s %10s %10s\n", "body reached the wall", "",
           r->body_reached_wall_fe ? "yes" : "no", "no");
    if (r->note[0])
        printf("note: %s\n", r->note);
    printf("wrote %s/fe.json, %s/fe_history.csv, %s/fe_report.html\n", r->dir, r->dir, r->dir);
}

int aems_cli_fe(int argc, char **argv)
{
    struct option longopts[N_FE_OPTS + 1];
    for (size_t i = 0; i < N_FE_OPTS; i++)
        longopts[i] = fe_opts[i].o;
    memset(&longopts[N_FE_OPTS], 0, sizeof longopts[0]);
    int run = 0, json = 0;
    long threads = 2;
    const char *install = NULL;
    optind = 1;
    opterr = 0;
    int c;
    while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
        switch (c) {
        case 'r': run = 1; break;
        case 'j': json = 1; break;
        case 'O': install = optarg; break;
        case 't':
            if (cli_parse_long("--threads", optarg, 1, 256, &threads))
                return AEMS_EXIT_INPUT;
            break;
        case 'h': usage(stdout); return AEMS_EXIT_OK;
        case ':':
            fprintf(stderr, "aems fe: %s: missing value\n", argv[optind - 1]);
            return AEMS_EXIT_INPUT;
        default:
            fprintf(stderr, "aems fe: unknown option '%s'\n", argv[optind - 1]);
            usage(stderr);
            return AEMS_EXIT_INPUT;
        }
    }
    if (optind >= argc) {
        fprintf(stderr, "aems fe: missing DIR\n");
        usage(stderr);
        return AEMS_EXIT_INPUT;
    }
    if (optind + 1 < argc) {
        fprintf(stderr, "aems fe: one DIR only ('%s' and '%s')\n", argv[optind], argv[optind + 1]);
        return AEMS_EXIT_INPUT;
    }
    const char *dir = argv[optind];
    aems_error err;
    aems_error_clear(&err);
    if (run) {
        aems_openradioss o;
        if (aems_openradioss_find(install, &o, &err) != AEMS_OK) {
            fprintf(stderr, "aems fe: %s\n", err.message);
            return FE_EXIT_NO_SOLVER;
        }
        fprintf(stderr, "aems fe: OpenRadioss from %s: %s, %s\n", o.how, o.starter, o.engine);
        if (aems_pipeline_openradioss(&o, dir, (int)threads, stderr, &err) != AEMS_OK) {
            fprintf(stderr, "aems fe: %s\n", err.message);
            return err.code == AEMS_ENOTFOUND ? AEMS_EXIT_INPUT : AEMS_EXIT_INTERNAL;
        }
    } else if (install) {
        fprintf(stderr, "aems fe: note: --openradioss is used with --run only\n");
    }
    aems_fe_results *r = malloc(sizeof *r);
    if (!r) {
        fprintf(stderr, "aems fe: out of memory\n");
        return AEMS_EXIT_INTERNAL;
    }
    int rc = aems_pipeline_fe_read(dir, r, &err);
    if (rc != AEMS_OK) {
        fprintf(stderr, "aems fe: %s\n", err.message);
        free(r);
        return rc == AEMS_ENOTFOUND || rc == AEMS_EPARSE || rc == AEMS_EINVAL ? AEMS_EXIT_INPUT
                                                                              : AEMS_EXIT_INTERNAL;
    }
    if (!r->has_lms)
        fprintf(stderr, "aems fe: note: no %s/summary.json: FE side only (aems run -o %s "
                "writes the LMS results)\n", dir, dir);
    int code = AEMS_EXIT_OK;
    if (aems_pipeline_fe_write(r, &err) != AEMS_OK) {
        fprintf(stderr, "aems fe: %s\n", err.message);
        code = AEMS_EXIT_INTERNAL;
    } else if (json) {
        char path[1100];
        snprintf(path, sizeof path, "%s/fe.json", dir);
        FILE *fp = fopen(path, "r");
        int ch;
        while (fp && (ch = fgetc(fp)) != EOF)
            putchar(ch);
        if (fp)
            fclose(fp);
    } else {
        print_summary(r);
    }
    aems_fe_results_free(r);
    free(r);
    return code;
}
