/* cmd_doe.c — `aems doe`: a design of experiments over the prospective domain, run as a
 * Slurm job array or on this machine (issue 15, docs/doe.md). Parses, calls src/doe/,
 * prints.
 *
 *   aems doe DESIGN.xml -o DIR      generate the study (points, decks, manifest, sbatch)
 *   aems doe run DIR [--jobs N]     run the tasks still to run, without Slurm
 *   aems doe task DIR ID            one point's task (what each Slurm array task runs)
 *   aems doe resubmit DIR           sbatch the failed or missing points again
 *   aems doe collect DIR            one table of every point, and doe_report.html
 *
 * Each subcommand has one static cli_option table (cli_parse reads argv from it, cli_usage
 * prints --help from it). */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "aems/doe.h"
#include "cli.h"

enum { OPT_OUT = 'o', OPT_JOBS = 'j', OPT_CCX = 1000, OPT_THREADS, OPT_PAR, OPT_QUIET,
       OPT_DRY, OPT_ORAD };

/* The option table of each subcommand: cli_parse reads argv from it and cli_usage prints
 * --help from it. */
static const cli_option gen_opts[] = {
    {"output", OPT_OUT, 'o', "DIR", "study folder (created; required)"},
    {"max-parallel", OPT_PAR, 0, "M", "at most M tasks at once (%M of --array)"},
    {"quiet", OPT_QUIET, 0, NULL, "no progress lines"},
    {0}};
static const cli_option run_opts[] = {
    {"jobs", OPT_JOBS, 'j', "N", "tasks at once (default 1)"},
    {"ccx", OPT_CCX, 0, "PATH", "CalculiX executable (default: ccx on PATH)"},
    {"openradioss", OPT_ORAD, 0, "DIR", "OpenRadioss install (else AEMS_OPENRADIOSS, else PATH)"},
    {0}};
static const cli_option task_opts[] = {
    {"threads", OPT_THREADS, 0, "N", "solver threads (--cpus-per-task)"},
    {"ccx", OPT_CCX, 0, "PATH", "CalculiX executable (default: ccx on PATH)"},
    {"openradioss", OPT_ORAD, 0, "DIR", "OpenRadioss install (else AEMS_OPENRADIOSS, else PATH)"},
    {0}};
static const cli_option resubmit_opts[] = {
    {"dry-run", OPT_DRY, 0, NULL, "print the sbatch command, do not run it"},
    {0}};
static const cli_option collect_opts[] = {{0}};

enum { DOE_GENERATE, DOE_RUN, DOE_TASK, DOE_RESUBMIT, DOE_COLLECT, N_DOE_COMMANDS };

static const cli_command doe_commands[N_DOE_COMMANDS] = {
    {"doe", "DESIGN.xml -o DIR [OPTIONS]",
     "generate a study from the design file's <doe>: one folder per point (its design file\n"
     "and everything `aems run` writes), doe.csv, doe.json, submit.sbatch\n",
     gen_opts, NULL},
    {"doe run", "DIR [OPTIONS]",
     "run the tasks of the points that have not ended ok, on this machine\n", run_opts, NULL},
    {"doe task", "DIR ID [OPTIONS]",
     "run point ID's task and write its status.json (the body of each Slurm array task)\n",
     task_opts, NULL},
    {"doe resubmit", "DIR [OPTIONS]",
     "submit the failed or missing points again: sbatch --array=IDS DIR/submit.sbatch\n",
     resubmit_opts, NULL},
    {"doe collect", "DIR",
     "one table of every point (factors, LMS predictions, FE results, status): prints it and\n"
     "writes collect.csv, collect.json and doe_report.html\n", collect_opts, NULL},
};

/* The help of `aems doe`: every subcommand's, each made from its option table. */
static void usage(FILE *out)
{
    for (size_t c = 0; c < N_DOE_COMMANDS; c++) {
        cli_usage(&doe_commands[c], out);
        fputc('\n', out);
    }
    fprintf(out, "exit status: 0 ok, 1 a task or point failed, 2 unusable input, "
                 "3 internal error or no solver\n");
}

/* Parse a subcommand's argv (argv[0] the subcommand) against its table and check that it has
 * n_pos positional arguments. Returns -1 to go on, or the exit status to return: 0 after
 * --help (the whole `aems doe` help for the generator), 2 after a message and the usage. */
static int doe_begin(size_t c, int argc, char **argv, int n_pos, cli_args *a)
{
    const cli_command *cmd = &doe_commands[c];
    if (cli_parse(cmd, argc, argv, a) != 0)
        return AEMS_EXIT_INPUT;
    if (a->help) {
        if (c == DOE_GENERATE)
            usage(stdout);
        else
            cli_usage(cmd, stdout);
        return AEMS_EXIT_OK;
    }
    if (a->n_pos != n_pos) {
        if (c == DOE_GENERATE)
            fprintf(stderr, "aems doe: give one design file and -o DIR\n");
        cli_usage(cmd, stderr);
        return AEMS_EXIT_INPUT;
    }
    return -1;
}

/* The options that `aems doe run` and `aems doe task` share (the solvers); 1 when key was
 * one of them. */
static int task_option(int key, const char *val, aems_doe_task_options *to)
{
    if (key == OPT_CCX)
        to->ccx = val;
    else if (key == OPT_ORAD)
        to->openradioss = val;
    else
        return 0;
    return 1;
}

/* doe_begin for `aems doe run` and `aems doe task`: then the solver options (task_option)
 * and their one count option `key` (run's --jobs, task's --threads, named `what` in a
 * message) in [1, hi] into *count. Returns -1 to go on, or doe_begin's exit status. */
static int task_begin(size_t c, int argc, char **argv, int n_pos, cli_args *a,
                      aems_doe_task_options *to, int key, const char *what, long hi, long *count)
{
    int early = doe_begin(c, argc, argv, n_pos, a);
    if (early >= 0)
        return early;
    for (int i = 0; i < a->n_opts; i++) {
        if (task_option(a->opt[i].key, a->opt[i].value, to))
            continue;
        if (a->opt[i].key == key && cli_parse_long(what, a->opt[i].value, 1, hi, count) != 0)
            return AEMS_EXIT_INPUT;
    }
    return -1;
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

/* The exit status of a doe library status. */
static int exit_for(int rc)
{
    switch (rc) {
    case AEMS_OK: return AEMS_EXIT_OK;
    case AEMS_EDESIGN: return AEMS_EXIT_VERDICT;
    case AEMS_EINVAL: case AEMS_EPARSE: case AEMS_ENOTFOUND: return AEMS_EXIT_INPUT;
    default: return AEMS_EXIT_INTERNAL;
    }
}

/* `aems doe DESIGN.xml -o DIR`: load the plan and write the study (points, manifest, sbatch). */
static int cmd_generate(int argc, char **argv)
{
    const char *outdir = NULL;
    aems_doe_generate_options go = {0};
    long par = 0;
    cli_args a;
    int early = doe_begin(DOE_GENERATE, argc, argv, 1, &a);
    if (early >= 0)
        return early;
    for (int i = 0; i < a.n_opts; i++) {
        if (a.opt[i].key == OPT_OUT) {
            outdir = a.opt[i].value;
        } else if (a.opt[i].key == OPT_PAR) {
            if (cli_parse_long("--max-parallel", a.opt[i].value, 1, 100000, &par) != 0)
                return AEMS_EXIT_INPUT;
        } else if (a.opt[i].key == OPT_QUIET) {
            go.quiet = 1;
        }
    }
    if (!outdir) {
        fprintf(stderr, "aems doe: give one design file and -o DIR\n");
        cli_usage(&doe_commands[DOE_GENERATE], stderr);
        return AEMS_EXIT_INPUT;
    }
    const char *design = a.pos[0];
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
    int rc = aems_doe_plan_load(design, &plan, &err);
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

/* `aems doe run DIR`: run the points' tasks that have not ended ok, on this machine. */
static int cmd_run(int argc, char **argv)
{
    aems_doe_task_options to = {0};
    long jobs = 1;
    cli_args a;
    int early = task_begin(DOE_RUN, argc, argv, 1, &a, &to, OPT_JOBS, "--jobs", 256, &jobs);
    if (early >= 0)
        return early;
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_doe_run_local(a.pos[0], NULL, 0, (int)jobs, &to, &err);
    if (rc != AEMS_OK)
        fprintf(stderr, "aems doe run: %s\n", cli_error_text(&err));
    return exit_for(rc);
}

/* `aems doe task DIR ID`: one point's task (what each Slurm array task runs). */
static int cmd_task(int argc, char **argv)
{
    aems_doe_task_options to = {0};
    long threads = 1, id;
    cli_args a;
    int early = task_begin(DOE_TASK, argc, argv, 2, &a, &to, OPT_THREADS, "--threads", 1024,
                           &threads);
    if (early >= 0)
        return early;
    if (cli_parse_long("ID", a.pos[1], 0, AEMS_DOE_MAX_POINTS, &id) != 0) {
        cli_usage(&doe_commands[DOE_TASK], stderr);
        return AEMS_EXIT_INPUT;
    }
    to.threads = (int)threads;
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_doe_task(a.pos[0], id, &to, &err);
    if (rc != AEMS_OK)
        fprintf(stderr, "aems doe task: %s\n", cli_error_text(&err));
    else
        printf("aems doe task: point %ld ok\n", id);
    return exit_for(rc);
}

/* `aems doe resubmit DIR`: sbatch the failed or missing points again (or print the command). */
static int cmd_resubmit(int argc, char **argv)
{
    int dry = 0;
    cli_args a;
    int early = doe_begin(DOE_RESUBMIT, argc, argv, 1, &a);
    if (early >= 0)
        return early;
    for (int i = 0; i < a.n_opts; i++)
        if (a.opt[i].key == OPT_DRY)
            dry = 1;
    const char *dir = a.pos[0];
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

/* `aems doe collect DIR`: one table of every point, printed, and collect.csv/.json and the
 * report written. */
static int cmd_collect(int argc, char **argv)
{
    cli_args a;
    int early = doe_begin(DOE_COLLECT, argc, argv, 1, &a);
    if (early >= 0)
        return early;
    const char *dir = a.pos[0];
    static aems_doe_table t;
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_doe_collect(dir, &t, &err);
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
           dir);
    int all_ok = t.n_ok + t.n_invalid == t.n_rows;
    aems_doe_table_free(&t);
    return all_ok ? AEMS_EXIT_OK : AEMS_EXIT_VERDICT;
}

/* `aems doe [SUBCOMMAND]`: the generator, or the subcommand argv[1] names. */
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
