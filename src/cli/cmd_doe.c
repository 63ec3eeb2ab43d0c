/* cmd_doe.c — `aems doe`: a design of experiments over the prospective domain, run as a
 * Slurm job array or on this machine (issue 15, docs/doe.md). Parses, calls src/doe/,
 * prints.
 *
 *   aems doe DESIGN.xml -o DIR      generate the study (points, decks, manifest, sbatch)
 *   aems doe run DIR [--jobs N]     run the tasks still to run, without Slurm
 *   aems doe task DIR ID            one point's task (what each Slurm array task runs)
 *   aems doe resubmit DIR           sbatch the failed or missing points again
 *   aems doe collect DIR            one table of every point, and doe_report.html */
#include <getopt.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "aems/doe.h"
#include "cli.h"

/* One option of a doe subcommand: getopt_long's entry and its help line. */
typedef struct doe_option {
    const char *name;
    int has_arg;
    int key;
    const char *arg;
    const char *help;
} doe_option;

enum { OPT_OUT = 'o', OPT_JOBS = 'j', OPT_HELP = 'h', OPT_CCX = 1000, OPT_THREADS, OPT_PAR,
       OPT_QUIET, OPT_DRY, OPT_ORAD };

static const doe_option gen_opts[] = {
    {"output", required_argument, OPT_OUT, "DIR", "study folder (created; required)"},
    {"max-parallel", required_argument, OPT_PAR, "M", "at most M tasks at once (%M of --array)"},
    {"quiet", no_argument, OPT_QUIET, NULL, "no progress lines"},
    {"help", no_argument, OPT_HELP, NULL, "this help"},
    {NULL, 0, 0, NULL, NULL}};
static const doe_option run_opts[] = {
    {"jobs", required_argument, OPT_JOBS, "N", "tasks at once (default 1)"},
    {"ccx", required_argument, OPT_CCX, "PATH", "CalculiX executable (default: ccx on PATH)"},
    {"openradioss", required_argument, OPT_ORAD, "DIR",
     "OpenRadioss install (else AEMS_OPENRADIOSS, else PATH)"},
    {"help", no_argument, OPT_HELP, NULL, "this help"},
    {NULL, 0, 0, NULL, NULL}};
static const doe_option task_opts[] = {
    {"threads", required_argument, OPT_THREADS, "N", "solver threads (--cpus-per-task)"},
    {"ccx", required_argument, OPT_CCX, "PATH", "CalculiX executable (default: ccx on PATH)"},
    {"openradioss", required_argument, OPT_ORAD, "DIR",
     "OpenRadioss install (else AEMS_OPENRADIOSS, else PATH)"},
    {"help", no_argument, OPT_HELP, NULL, "this help"},
    {NULL, 0, 0, NULL, NULL}};
static const doe_option resubmit_opts[] = {
    {"dry-run", no_argument, OPT_DRY, NULL, "print the sbatch command, do not run it"},
    {"help", no_argument, OPT_HELP, NULL, "this help"},
    {NULL, 0, 0, NULL, NULL}};
static const doe_option collect_opts[] = {
    {"help", no_argument, OPT_HELP, NULL, "this help"},
    {NULL, 0, 0, NULL, NULL}};

static const struct {
    const char *name, *synopsis, *what;
    const doe_option *opts;
} doe_commands[] = {
    {NULL, "aems doe DESIGN.xml -o DIR [OPTIONS]",
     "generate a study from the design file's <doe>: one folder per point (its design file\n"
     "and everything `aems run` writes), doe.csv, doe.json, submit.sbatch",
     gen_opts},
    {"run", "aems doe run DIR [OPTIONS]",
     "run the tasks of the points that have not ended ok, on this machine", run_opts},
    {"task", "aems doe task DIR ID [OPTIONS]",
     "run point ID's task and write its status.json (the body of each Slurm array task)",
     task_opts},
    {"resubmit", "aems doe resubmit DIR [OPTIONS]",
     "submit the failed or missing points again: sbatch --array=IDS DIR/submit.sbatch",
     resubmit_opts},
    {"collect", "aems doe collect DIR",
     "one table of every point (factors, LMS predictions, FE results, status): prints it and\n"
     "writes collect.csv, collect.json and doe_report.html", collect_opts},
};
#define N_DOE_COMMANDS (sizeof doe_commands / sizeof doe_commands[0])

/* The help of one subcommand, made from its option table. */
static void usage_one(FILE *out, size_t c)
{
    fprintf(out, "usage: %s\n%s\n", doe_commands[c].synopsis, doe_commands[c].what);
    for (const doe_option *o = doe_commands[c].opts; o->name; o++) {
        char left[48];
        snprintf(left, sizeof left, "--%s%s%s", o->name, o->arg ? " " : "", o->arg ? o->arg : "");
        fprintf(out, "  %-22s %s\n", left, o->help);
    }
}

static void usage(FILE *out)
{
    for (size_t c = 0; c < N_DOE_COMMANDS; c++) {
        usage_one(out, c);
        fputc('\n', out);
    }
    fprintf(out, "exit status: 0 ok, 1 a task or point failed, 2 unusable input, "
                 "3 internal error or no solver\n");
}

/* getopt_long over a table; returns the option key, -1 at the end, '?' on an error. */
static int next_option(int argc, char **argv, const doe_option *table)
{
    struct option lo[16];
    char shortopts[40] = "";
    size_t n = 0, s = 0;
    for (const doe_option *o = table; o->name && n < 15; o++, n++) {
        lo[n] = (struct option){o->name, o->has_arg, NULL, o->key};
        if (o->key < 256 && s + 3 < sizeof shortopts) {
            shortopts[s++] = (char)o->key;
            if (o->has_arg == required_argument)
                shortopts[s++] = ':';
        }
    }
    shortopts[s] = 0;
    lo[n] = (struct option){NULL, 0, NULL, 0};
    return getopt_long(argc, argv, shortopts, lo, NULL);
}

/* An absolute form of path (the job array runs from elsewhere). */
static int absolute(const char *path, char *out, size_t size)
{
    if (path[0] == '/')
        return snprintf(out, size, "%s", path) < (int)size ? 0 : -1;
    char cwd[PATH_MAX];
    if (!getcwd(cwd, sizeof cwd))
        return -1;
    return snprintf(out, size, "%s/%s", cwd, path) < (int)size ? 0 : -1;
}

static int exit_for(int rc)
{
    switch (rc) {
    case AEMS_OK: return AEMS_EXIT_OK;
    case AEMS_EDESIGN: return AEMS_EXIT_VERDICT;
    case AEMS_EINVAL: case AEMS_EPARSE: case AEMS_ENOTFOUND: return AEMS_EXIT_INPUT;
    default: return AEMS_EXIT_INTERNAL;
    }
}

static int cmd_generate(int argc, char **argv)
{
    const char *outdir = NULL;
    aems_doe_generate_options go = {0};
    long par = 0;
    int key;
    optind = 1;
    while ((key = next_option(argc, argv, gen_opts)) != -1) {
        if (key == OPT_HELP) {
            usage(stdout);
            return AEMS_EXIT_OK;
        } else if (key == OPT_OUT) {
            outdir = optarg;
        } else if (key == OPT_PAR) {
            if (cli_parse_long("aems doe: --max-parallel", optarg, 1, 100000, &par) != 0)
                return AEMS_EXIT_INPUT;
        } else if (key == OPT_QUIET) {
            go.quiet = 1;
        } else {
            usage_one(stderr, 0);
            return AEMS_EXIT_INPUT;
        }
    }
    if (optind != argc - 1 || !outdir || !outdir[0]) {
        fprintf(stderr, "aems doe: give one design file and -o DIR\n");
        usage_one(stderr, 0);
        return AEMS_EXIT_INPUT;
    }
    char dir[PATH_MAX], exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0 || absolute(outdir, dir, sizeof dir) != 0) {
        fprintf(stderr, "aems doe: %s: cannot make an absolute path\n", outdir);
        return AEMS_EXIT_INPUT;
    }
    exe[n] = 0;
    go.aems_exe = exe;
    go.max_parallel = (int)par;
    static aems_doe_plan plan;
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_doe_plan_load(argv[optind], &plan, &err);
    if (rc == AEMS_OK)
        rc = aems_doe_generate(&plan, dir, &go, &err);
    if (rc != AEMS_OK) {
        fprintf(stderr, "%s\n", cli_error_text(&err));
        aems_doe_plan_free(&plan);
        return exit_for(rc) == AEMS_EXIT_VERDICT ? AEMS_EXIT_INPUT : exit_for(rc);
    }
    printf("aems doe: %zu points (%s, %zu factor%s) in %s\n", plan.n_points,
           plan.method == AEMS_DOE_LATIN_HYPERCUBE ? "Latin hypercube" : "full factorial",
           plan.n_factors, plan.n_factors == 1 ? "" : "s", dir);
    printf("  on Slurm:     sbatch %s/submit.sbatch\n", dir);
    printf("  without it:   %s doe run %s --jobs 2\n", exe, dir);
    printf("  then:         %s doe collect %s\n", exe, dir);
    aems_doe_plan_free(&plan);
    return AEMS_EXIT_OK;
}

static int cmd_run(int argc, char **argv)
{
    aems_doe_task_options to = {0};
    long jobs = 1;
    int key;
    optind = 1;
    while ((key = next_option(argc, argv, run_opts)) != -1) {
        if (key == OPT_HELP) {
            usage_one(stdout, 1);
            return AEMS_EXIT_OK;
        } else if (key == OPT_JOBS) {
            if (cli_parse_long("aems doe run: --jobs", optarg, 1, 256, &jobs) != 0)
                return AEMS_EXIT_INPUT;
        } else if (key == OPT_CCX) {
            to.ccx = optarg;
        } else if (key == OPT_ORAD) {
            to.openradioss = optarg;
        } else {
            usage_one(stderr, 1);
            return AEMS_EXIT_INPUT;
        }
    }
    if (optind != argc - 1) {
        usage_one(stderr, 1);
        return AEMS_EXIT_INPUT;
    }
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_doe_run_local(argv[optind], NULL, 0, (int)jobs, &to, &err);
    if (rc != AEMS_OK)
        fprintf(stderr, "aems doe run: %s\n", cli_error_text(&err));
    return exit_for(rc);
}

static int cmd_task(int argc, char **argv)
{
    aems_doe_task_options to = {0};
    long threads = 1, id;
    int key;
    optind = 1;
    while ((key = next_option(argc, argv, task_opts)) != -1) {
        if (key == OPT_HELP) {
            usage_one(stdout, 2);
            return AEMS_EXIT_OK;
        } else if (key == OPT_THREADS) {
            if (cli_parse_long("aems doe task: --threads", optarg, 1, 1024, &threads) != 0)
                return AEMS_EXIT_INPUT;
        } else if (key == OPT_CCX) {
            to.ccx = optarg;
        } else if (key == OPT_ORAD) {
            to.openradioss = optarg;
        } else {
            usage_one(stderr, 2);
            return AEMS_EXIT_INPUT;
        }
    }
    if (optind != argc - 2 ||
        cli_parse_long("aems doe task: ID", argv[optind + 1], 0, AEMS_DOE_MAX_POINTS, &id) != 0) {
        usage_one(stderr, 2);
        return AEMS_EXIT_INPUT;
    }
    to.threads = (int)threads;
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_doe_task(argv[optind], id, &to, &err);
    if (rc != AEMS_OK)
        fprintf(stderr, "aems doe task: %s\n", cli_error_text(&err));
    else
        printf("aems doe task: point %ld ok\n", id);
    return exit_for(rc);
}

static int cmd_resubmit(int argc, char **argv)
{
    int dry = 0, key;
    optind = 1;
    while ((key = next_option(argc, argv, resubmit_opts)) != -1) {
        if (key == OPT_HELP) {
            usage_one(stdout, 3);
            return AEMS_EXIT_OK;
        } else if (key == OPT_DRY) {
            dry = 1;
        } else {
            usage_one(stderr, 3);
            return AEMS_EXIT_INPUT;
        }
    }
    if (optind != argc - 1) {
        usage_one(stderr, 3);
        return AEMS_EXIT_INPUT;
    }
    const char *dir = argv[optind];
    long *ids = NULL;
    size_t n = 0;
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_doe_pending(dir, &ids, &n, &err);
    if (rc != AEMS_OK) {
        fprintf(stderr, "aems doe resubmit: %s\n", cli_error_text(&err));
        return exit_for(rc);
    }
    if (n == 0) {
        printf("aems doe resubmit: every point of %s ended ok; nothing to submit\n", dir);
        free(ids);
        return AEMS_EXIT_OK;
    }
    static char spec[65536], arg[65600], script[PATH_MAX];
    aems_doe_array_spec(ids, n, spec, sizeof spec);
    free(ids);
    snprintf(arg, sizeof arg, "--array=%s", spec);
    snprintf(script, sizeof script, "%s/submit.sbatch", dir);
    printf("sbatch %s %s\n", arg, script);
    fflush(stdout);
    if (dry)
        return AEMS_EXIT_OK;
    pid_t pid = fork();
    if (pid == 0) {
        execlp("sbatch", "sbatch", arg, script, (char *)NULL);
        fprintf(stderr, "aems doe resubmit: sbatch: not found (is Slurm's client installed? "
                        "Debian: apt-get install slurm-client)\n");
        _exit(127);
    }
    int status = 0;
    if (pid < 0 || waitpid(pid, &status, 0) < 0)
        return AEMS_EXIT_INTERNAL;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? AEMS_EXIT_OK : AEMS_EXIT_INTERNAL;
}

static int cmd_collect(int argc, char **argv)
{
    int key;
    optind = 1;
    while ((key = next_option(argc, argv, collect_opts)) != -1) {
        if (key == OPT_HELP) {
            usage_one(stdout, 4);
            return AEMS_EXIT_OK;
        }
        usage_one(stderr, 4);
        return AEMS_EXIT_INPUT;
    }
    if (optind != argc - 1) {
        usage_one(stderr, 4);
        return AEMS_EXIT_INPUT;
    }
    static aems_doe_table t;
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_doe_collect(argv[optind], &t, &err);
    if (rc != AEMS_OK) {
        fprintf(stderr, "aems doe collect: %s\n", cli_error_text(&err));
        aems_doe_table_free(&t);
        return exit_for(rc);
    }
    printf("%5s %-8s", "id", "state");
    for (size_t f = 0; f < t.plan.n_factors; f++)
        printf(" %14s", t.plan.factor[f].label);
    printf(" %10s %10s %4s %12s %14s\n", "x1_max_m", "cfc60_g", "mode", "fe_mass_kg",
           "slurm");
    for (size_t i = 0; i < t.n_rows; i++) {
        const aems_doe_row *r = &t.rows[i];
        printf("%5ld %-8s", r->id, r->state);
        for (size_t f = 0; f < t.plan.n_factors; f++)
            printf(" %14.6g", r->factor[f]);
        printf(" %10.4f %10.2f  CM%d %12.3f", r->x1_max_m, r->cfc60_peak_g, r->crash_mode,
               r->fe_mass_kg);
        if (r->slurm_array_job_id >= 0)
            printf(" %8ld_%ld", r->slurm_array_job_id, r->slurm_array_task_id);
        if (strcmp(r->state, "ok"))
            printf("  %s", r->reason);
        printf("\n");
    }
    printf("aems doe collect: %zu points: %zu ok, %zu failed, %zu not run, %zu invalid; "
           "%s/doe_report.html\n", t.n_rows, t.n_ok, t.n_failed, t.n_missing, t.n_invalid,
           argv[optind]);
    int all_ok = t.n_ok + t.n_invalid == t.n_rows;
    aems_doe_table_free(&t);
    return all_ok ? AEMS_EXIT_OK : AEMS_EXIT_VERDICT;
}

int aems_cli_doe(int argc, char **argv)
{
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        usage(stdout);
        return AEMS_EXIT_OK;
    }
    if (argc >= 2) {
        if (!strcmp(argv[1], "run"))
            return cmd_run(argc - 1, argv + 1);
        if (!strcmp(argv[1], "task"))
            return cmd_task(argc - 1, argv + 1);
        if (!strcmp(argv[1], "resubmit"))
            return cmd_resubmit(argc - 1, argv + 1);
        if (!strcmp(argv[1], "collect"))
            return cmd_collect(argc - 1, argv + 1);
    }
    return cmd_generate(argc, argv);
}
