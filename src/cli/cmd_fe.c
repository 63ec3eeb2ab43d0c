/* cmd_fe.c — `aems fe DIR [--run]`: read what OpenRadioss wrote for the decks in DIR and
 * lay it over the LMS of `aems run -o DIR` (include/aems/feresults.h, docs/fe-results.md):
 * DIR/fe.json, DIR/fe_history.csv, DIR/fe_report.html. With --run, OpenRadioss is run on
 * DIR/aems_crash.k first. Options come from one static cli_option table (cli_parse reads
 * argv from it, cli_usage prints --help from it). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aems/feresults.h"
#include "aems/pipeline.h"
#include "cli.h"

/* Exit status when --run finds no solver (documented in --help and docs/fe-results.md). */
#define FE_EXIT_NO_SOLVER AEMS_EXIT_INTERNAL

enum { OPT_RUN = 1, OPT_OPENRADIOSS, OPT_THREADS, OPT_JSON };

/* The option table: cli_parse reads argv from it and cli_usage prints --help from it. */
static const cli_option options[] = {
    {"run", OPT_RUN, 0, NULL, "run OpenRadioss (Starter, then Engine) on DIR/aems_crash.k first"},
    {"openradioss", OPT_OPENRADIOSS, 0, "DIR",
     "OpenRadioss install (exec/ and hm_cfg_files/); else $AEMS_OPENRADIOSS, else PATH"},
    {"threads", OPT_THREADS, 0, "N", "OpenMP threads of the run (default 2)"},
    {"json", OPT_JSON, 0, NULL, "print fe.json to stdout as well"},
    {0},
};

static const cli_command command = {
    "fe", "DIR [OPTIONS]",
    "  Reads OpenRadioss' time history (aems_crashT01 + _TITLES, or\n"
    "  aems_crashT01.csv), its listings (aems_crash_0000.out, _0001.out), the deck\n"
    "  aems_crash.k and the LMS results (summary.json, lms_history.csv) in DIR and\n"
    "  writes DIR/fe.json, DIR/fe_history.csv and DIR/fe_report.html.\n",
    options,
    "exit status: 0 ok, 2 unusable input (no deck or time history), 3 no\n"
    "             OpenRadioss found for --run, a failed run or an internal error\n",
};

/* The FE-against-LMS table of `aems fe` (what fe.json holds, for a reader). */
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
    if (isfinite(r->wall_s_per_ms))
        printf("  Engine wall time: %.3g s per simulated ms (%.2f s for %.4g ms)\n",
               r->wall_s_per_ms, l->engine_wall_s,
               l->engine_wall_s / r->wall_s_per_ms);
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

/* `aems fe DIR`: parse, optionally run OpenRadioss, read its results against the LMS run
 * through the pipeline's steps, write fe.json/fe_history.csv/fe_report.html and print. */
int aems_cli_fe(int argc, char **argv)
{
    int run = 0, json = 0;
    long threads = 2;
    const char *install = NULL, *dir = NULL;
    cli_args a;
    int early = cli_begin(&command, argc, argv, &a);
    if (early >= 0)
        return early;
    for (int i = 0; i < a.n_opts; i++) {
        switch (a.opt[i].key) {
        case OPT_RUN: run = 1; break;
        case OPT_JSON: json = 1; break;
        case OPT_OPENRADIOSS: install = a.opt[i].value; break;
        case OPT_THREADS:
            if (cli_parse_long("--threads", a.opt[i].value, 1, 256, &threads))
                return AEMS_EXIT_INPUT;
            break;
        default: break;
        }
    }
    if (cli_required_positional(&command, &a, "DIR", &dir) != 0)
        return AEMS_EXIT_INPUT;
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
        /* a file of DIR that cannot be written (a folder in the way, a full disk) is the
         * user's to fix */
        code = err.code == AEMS_ENOMEM ? AEMS_EXIT_INTERNAL : AEMS_EXIT_INPUT;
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
