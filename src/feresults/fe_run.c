/* fe_run.c — finding and running OpenRadioss on the deck aems wrote (`aems fe DIR --run`).
 *
 * The solver is found, in this order, from `--openradioss DIR` (an install: DIR/exec/ holds
 * starter_linux64_gf and engine_linux64_gf, DIR/hm_cfg_files/ the LS-DYNA reader's
 * configuration), the environment variable AEMS_OPENRADIOSS (the same), or the two
 * executables on PATH. For an install the run gets RAD_CFG_PATH, RAD_H3D_PATH and
 * LD_LIBRARY_PATH (extlib/hm_reader/linux64, extlib/h3d/lib/linux64) as OpenRadioss' own
 * scripts set them. The Starter reads aems_crash.k and writes the Engine input
 * aems_crash_0001.rad; the Engine writes aems_crashT01 and the listings. */
#include "aems/feresults.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "fe_results_internal.h"

#define STARTER "starter_linux64_gf"
#define ENGINE "engine_linux64_gf"

static int is_exec(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode) && access(path, X_OK) == 0;
}

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* An install root: exec/STARTER, exec/ENGINE and hm_cfg_files/. */
static int from_install(const char *root, aems_openradioss *o, char *why, size_t whysize)
{
    char cfg[1100];
    snprintf(o->starter, sizeof o->starter, "%s/exec/%s", root, STARTER);
    snprintf(o->engine, sizeof o->engine, "%s/exec/%s", root, ENGINE);
    snprintf(cfg, sizeof cfg, "%s/hm_cfg_files", root);
    if (!is_exec(o->starter) || !is_exec(o->engine) || !is_dir(cfg)) {
        snprintf(why, whysize, "%s is not an OpenRadioss install (no executable exec/%s, "
                 "exec/%s or no hm_cfg_files/)", root, STARTER, ENGINE);
        return -1;
    }
    snprintf(o->root, sizeof o->root, "%s", root);
    return 0;
}

static int on_path(const char *name, char *out, size_t size)
{
    const char *env = getenv("PATH");
    if (!env || !*env)
        return -1;
    const char *p = env;
    while (*p) {
        const char *colon = strchr(p, ':');
        size_t n = colon ? (size_t)(colon - p) : strlen(p);
        int k = snprintf(out, size, "%.*s/%s", (int)n, n ? p : ".", name);
        if (k > 0 && (size_t)k < size && is_exec(out))
            return 0;
        if (!colon)
            break;
        p = colon + 1;
    }
    return -1;
}

int aems_openradioss_find(const char *install, aems_openradioss *o, aems_error *err)
{
    memset(o, 0, sizeof o[0]);
    char why[1200];
    if (install && *install) {
        if (from_install(install, o, why, sizeof why))
            return aems_error_set(err, AEMS_ENOTFOUND, "--openradioss: %s", why);
        snprintf(o->how, sizeof o->how, "--openradioss");
        return AEMS_OK;
    }
    const char *env = getenv("AEMS_OPENRADIOSS");
    if (env && *env) {
        if (from_install(env, o, why, sizeof why))
            return aems_error_set(err, AEMS_ENOTFOUND, "AEMS_OPENRADIOSS: %s", why);
        snprintf(o->how, sizeof o->how, "AEMS_OPENRADIOSS");
        return AEMS_OK;
    }
    if (!on_path(STARTER, o->starter, sizeof o->starter) &&
        !on_path(ENGINE, o->engine, sizeof o->engine)) {
        snprintf(o->how, sizeof o->how, "PATH");
        return AEMS_OK;
    }
    return aems_error_set(err, AEMS_ENOTFOUND,
                          "OpenRadioss not found: give --openradioss DIR (an install with "
                          "exec/ and hm_cfg_files/), or set AEMS_OPENRADIOSS to it, or put "
                          "%s and %s on PATH (OpenRadioss is not a Debian package; aems "
                          "never installs it)", STARTER, ENGINE);
}

/* Run exe with args in dir, stdout+stderr to dir/log; report its progress (the listing's
 * last lines are the solver's own) every few seconds. */
static int run_one(const aems_openradioss *o, const char *dir, const char *exe,
                   const char *const argv[], const char *log, int threads, FILE *progress,
                   const char *what, aems_error *err)
{
    char logpath[1100];
    if (fe_join(logpath, sizeof logpath, dir, log))
        return aems_error_set(err, AEMS_EINVAL, "%s: path too long", dir);
    time_t t0 = time(NULL);
    pid_t pid = fork();
    if (pid < 0)
        return aems_error_set(err, AEMS_EIO, "%s: fork: %s", what, strerror(errno));
    if (pid == 0) {
        if (chdir(dir) != 0)
            _exit(126);
        int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
            close(fd);
        }
        char nt[16];
        snprintf(nt, sizeof nt, "%d", threads);
        setenv("OMP_NUM_THREADS", nt, 1);
        setenv("OMP_STACKSIZE", "400m", 0);
        setenv("KMP_STACKSIZE", "400m", 0);
        if (o->root[0]) {
            char v[4096];
            snprintf(v, sizeof v, "%s/hm_cfg_files", o->root);
            setenv("RAD_CFG_PATH", v, 1);
            snprintf(v, sizeof v, "%s/extlib/h3d/lib/linux64", o->root);
            setenv("RAD_H3D_PATH", v, 1);
            const char *old = getenv("LD_LIBRARY_PATH");
            snprintf(v, sizeof v, "%s/extlib/hm_reader/linux64:%s/extlib/h3d/lib/linux64%s%s",
                     o->root, o->root, old && *old ? ":" : "", old ? old : "");
            setenv("LD_LIBRARY_PATH", v, 1);
        }
        execv(exe, (char *const *)argv);
        _exit(127);
    }
    int status = 0;
    for (;;) {
        pid_t w = waitpid(pid, &status, WNOHANG);
        if (w == pid)
            break;
        if (w < 0 && errno != EINTR)
            return aems_error_set(err, AEMS_EIO, "%s: waitpid: %s", what, strerror(errno));
        if (progress) {
            fprintf(progress, "\raems fe: %s running, %ld s ", what, (long)(time(NULL) - t0));
            fflush(progress);
        }
        struct timespec ts = {1, 0};
        nanosleep(&ts, NULL);
    }
    if (progress)
        fprintf(progress, "\raems fe: %s finished in %ld s\n", what, (long)(time(NULL) - t0));
    if (WIFSIGNALED(status))
        return aems_error_set(err, AEMS_ESOLVER, "%s killed by signal %d (log %s)", what,
                              WTERMSIG(status), logpath);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return aems_error_set(err, AEMS_ESOLVER, "%s exited with status %d (log %s)", what,
                              WIFEXITED(status) ? WEXITSTATUS(status) : -1, logpath);
    return AEMS_OK;
}

int aems_openradioss_run(const aems_openradioss *o, const char *dir, int threads,
                         void *progress_fp, aems_error *err)
{
    FILE *progress = progress_fp;
    char deck[1100];
    if (fe_join(deck, sizeof deck, dir, "aems_crash.k") || !fe_is_file(deck))
        return aems_error_set(err, AEMS_ENOTFOUND, "%s: no aems_crash.k to run (aems export "
                              "--format lsdyna -o %s)", dir, dir);
    if (threads < 1)
        threads = 1;
    const char *sargv[] = {o->starter, "-i", "aems_crash.k", "-np", "1", NULL};
    int rc = run_one(o, dir, o->starter, sargv, "starter.log", threads, progress,
                     "OpenRadioss Starter", err);
    if (rc != AEMS_OK)
        return rc;
    char path[1100];
    size_t len;
    char *text;
    aems_fe_listing l;
    aems_fe_listing_init(&l);
    if (!fe_join(path, sizeof path, dir, "aems_crash_0000.out") &&
        (text = fe_read_text(path, &len, NULL)) != NULL) {
        aems_fe_listing_parse_starter(text, len, &l);
        free(text);
    }
    if (l.starter_errors != 0)
        return aems_error_set(err, AEMS_ESOLVER, "OpenRadioss Starter: %d error(s) in %s/"
                              "aems_crash_0000.out", l.starter_errors, dir);
    if (fe_join(path, sizeof path, dir, "aems_crash_0001.rad") || !fe_is_file(path))
        return aems_error_set(err, AEMS_ESOLVER, "OpenRadioss Starter wrote no "
                              "aems_crash_0001.rad (Engine input) in %s", dir);
    const char *eargv[] = {o->engine, "-i", "aems_crash_0001.rad", "-nt", NULL, NULL};
    char nt[16];
    snprintf(nt, sizeof nt, "%d", threads);
    eargv[4] = nt;
    return run_one(o, dir, o->engine, eargv, "engine.log", threads, progress,
                   "OpenRadioss Engine", err);
}
