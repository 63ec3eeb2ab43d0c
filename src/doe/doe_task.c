/* doe_task.c — one point's solver task and its status file, the list of points still to
 * run, and running the tasks on this machine without Slurm (`aems doe run`). */
#include "aems/doe.h"
#include "aems/feresults.h"
#include "aems/verify.h"
#include "doe_internal.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

/* A Slurm environment variable as a number, or -1 outside Slurm. */
static long slurm_env(const char *name)
{
    const char *v = getenv(name);
    if (!v || !*v)
        return -1;
    char *end;
    long x = strtol(v, &end, 10);
    return *end ? -1 : x;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The status object every state shares: where and under which Slurm ids it ran. */
static cJSON *status_new(const char *state, const char *solver)
{
    cJSON *st = cJSON_CreateObject();
    cJSON_AddStringToObject(st, "state", state);
    cJSON_AddStringToObject(st, "solver", solver);
    char host[256] = "";
    gethostname(host, sizeof host - 1);
    cJSON_AddStringToObject(st, "host", host);
    cJSON_AddNumberToObject(st, "pid", (double)getpid());
    cJSON_AddNumberToObject(st, "slurm_job_id", (double)slurm_env("SLURM_JOB_ID"));
    cJSON_AddNumberToObject(st, "slurm_array_job_id", (double)slurm_env("SLURM_ARRAY_JOB_ID"));
    cJSON_AddNumberToObject(st, "slurm_array_task_id",
                            (double)slurm_env("SLURM_ARRAY_TASK_ID"));
    return st;
}

/* The point object of id in the manifest, or NULL. */
static const cJSON *manifest_point(const cJSON *manifest, long id)
{
    const cJSON *pt;
    cJSON_ArrayForEach(pt, cJSON_GetObjectItem(manifest, "points"))
        if ((long)doe_json_get(pt, "id") == id)
            return pt;
    return NULL;
}

/* CalculiX: `aems verify` on the point's decks; the FE mass and the worst stiffness
 * deviation go into the status. */
static int task_calculix(const char *pdir, const aems_doe_task_options *opt, cJSON *st,
                         char *reason, size_t rsize)
{
    aems_verify_options vo = {.ccx = opt ? opt->ccx : NULL, .tol = 0};
    aems_verify_report rep;
    memset(&rep, 0, sizeof rep);
    aems_error e;
    aems_error_clear(&e);
    int rc = aems_verify_dir(pdir, &vo, &rep, &e);
    if (rc != AEMS_OK) {
        snprintf(reason, rsize, "%s", e.message);
        return rc;
    }
    double kmax = 0;
    const char *why = "";
    for (size_t i = 0; i < rep.n_members; i++) {
        if (fabs(rep.members[i].k_dev) > kmax || !isfinite(rep.members[i].k_dev))
            kmax = fabs(rep.members[i].k_dev);
        if (!rep.members[i].pass && !why[0])
            why = rep.members[i].note;
    }
    cJSON *fe = cJSON_AddObjectToObject(st, "fe");
    cJSON_AddItemToObject(fe, "total_mass_kg", doe_json_number(rep.mass.total_fe_kg));
    cJSON_AddItemToObject(fe, "total_mass_design_kg", doe_json_number(rep.mass.total_design_kg));
    cJSON_AddItemToObject(fe, "mass_dev", doe_json_number(rep.mass.dev));
    cJSON_AddItemToObject(fe, "stiffness_dev_max", doe_json_number(kmax));
    cJSON_AddBoolToObject(fe, "pass", rep.pass != 0);
    if (!rep.pass)
        snprintf(reason, rsize, "CalculiX verification failed: %s",
                 why[0] ? why : rep.mass.note[0] ? rep.mass.note : "a check is out of tolerance");
    int pass = rep.pass;
    aems_verify_report_free(&rep);
    return pass ? AEMS_OK : AEMS_EDESIGN;
}

/* OpenRadioss: the Starter and Engine on the point's LS-DYNA deck (aems_openradioss_run,
 * the same run as `aems fe --run`), then the FE results read back against the LMS
 * (aems_fe_read_dir, fe.json in the point's folder); the regions' crush and energy go into
 * the status. */
static int task_openradioss(const char *pdir, const aems_doe_task_options *opt, cJSON *st,
                            char *reason, size_t rsize)
{
    aems_openradioss orad;
    aems_error e;
    aems_error_clear(&e);
    int rc = aems_openradioss_find(opt ? opt->openradioss : NULL, &orad, &e);
    if (rc == AEMS_OK)
        rc = aems_openradioss_run(&orad, pdir, opt && opt->threads > 0 ? opt->threads : 1,
                                  stderr, &e);
    static aems_fe_results fe;
    if (rc == AEMS_OK)
        rc = aems_fe_read_dir(pdir, &fe, &e);
    if (rc == AEMS_OK)
        rc = aems_fe_write(&fe, &e);
    if (rc != AEMS_OK) {
        snprintf(reason, rsize, "%s", e.message);
        return rc;
    }
    cJSON *o = cJSON_AddObjectToObject(st, "fe");
    cJSON_AddBoolToObject(o, "completed", fe.listing.completed != 0);
    for (int j = 0; j < 2; j++) {
        char key[48];
        snprintf(key, sizeof key, "crush_max_region%d_m", j + 1);
        cJSON_AddItemToObject(o, key, doe_json_number(fe.region[j].crush_max_m_fe));
        snprintf(key, sizeof key, "energy_region%d_J", j + 1);
        cJSON_AddItemToObject(o, key, doe_json_number(fe.region[j].energy_J_fe));
    }
    cJSON_AddItemToObject(o, "energy_share_region2", doe_json_number(fe.energy_share2_fe));
    cJSON_AddStringToObject(o, "crash_mode", fe.crash_mode_fe);
    int completed = fe.listing.completed;
    aems_fe_results_free(&fe);
    if (!completed) {
        snprintf(reason, rsize, "OpenRadioss did not complete (see the point's listings)");
        return AEMS_ESOLVER;
    }
    return AEMS_OK;
}

int aems_doe_task(const char *dir, long id, const aems_doe_task_options *opt, aems_error *err)
{
    char path[4200], pdir[4200], spath[4300];
    snprintf(path, sizeof path, "%s/%s", dir, DOE_MANIFEST);
    cJSON *manifest = doe_read_json(path, err);
    if (!manifest)
        return err ? err->code : AEMS_EIO;
    const cJSON *pt = manifest_point(manifest, id);
    const char *state = pt ? cJSON_GetStringValue(cJSON_GetObjectItem(pt, "state")) : NULL;
    if (!pt || !state) {
        cJSON_Delete(manifest);
        return aems_error_set(err, AEMS_ENOTFOUND, "%s: error: no point %ld in the study",
                              path, id);
    }
    const char *solver = cJSON_GetStringValue(
        cJSON_GetObjectItem(cJSON_GetObjectItem(manifest, "study"), "solver"));
    solver = solver ? solver : "none";
    snprintf(pdir, sizeof pdir, "%s/%s", dir,
             cJSON_GetStringValue(cJSON_GetObjectItem(pt, "folder")));
    snprintf(spath, sizeof spath, "%s/%s", pdir, DOE_STATUS);
    if (!strcmp(state, "invalid")) {
        cJSON_Delete(manifest);
        return aems_error_set(err, AEMS_EDESIGN, "point %ld is invalid (no task): see %s", id,
                              spath);
    }
    /* "running" first: a task killed from outside stays "running", so it is rerun. */
    cJSON *st = status_new("running", solver);
    int rc = doe_write_json(spath, st, err);
    cJSON_Delete(st);
    if (rc != AEMS_OK) {
        cJSON_Delete(manifest);
        return rc;
    }
    double t0 = now_s();
    char reason[AEMS_ERROR_MSG_MAX] = "";
    st = status_new("ok", solver);
    if (!strcmp(solver, "calculix")) {
        rc = task_calculix(pdir, opt, st, reason, sizeof reason);
    } else if (!strcmp(solver, "openradioss")) {
        rc = task_openradioss(pdir, opt, st, reason, sizeof reason);
    }
    cJSON_AddNumberToObject(st, "wall_s", now_s() - t0);
    if (rc != AEMS_OK) {
        cJSON_ReplaceItemInObject(st, "state", cJSON_CreateString("failed"));
        cJSON_AddStringToObject(st, "reason", reason);
    }
    int wrc = doe_write_json(spath, st, err);
    cJSON_Delete(st);
    cJSON_Delete(manifest);
    if (wrc != AEMS_OK)
        return wrc;
    if (rc != AEMS_OK)
        return aems_error_set(err, rc, "point %ld failed: %s", id, reason);
    return AEMS_OK;
}

int aems_doe_pending(const char *dir, long **ids, size_t *n, aems_error *err)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", dir, DOE_MANIFEST);
    *ids = NULL;
    *n = 0;
    cJSON *manifest = doe_read_json(path, err);
    if (!manifest)
        return err ? err->code : AEMS_EIO;
    const cJSON *points = cJSON_GetObjectItem(manifest, "points");
    long *out = malloc(((size_t)cJSON_GetArraySize(points) + 1) * sizeof *out);
    if (!out) {
        cJSON_Delete(manifest);
        return aems_error_set(err, AEMS_ENOMEM, "out of memory");
    }
    const cJSON *pt;
    cJSON_ArrayForEach(pt, points) {
        const char *state = cJSON_GetStringValue(cJSON_GetObjectItem(pt, "state"));
        if (state && !strcmp(state, "invalid"))
            continue;
        char spath[4300];
        snprintf(spath, sizeof spath, "%s/%s/%s", dir,
                 cJSON_GetStringValue(cJSON_GetObjectItem(pt, "folder")), DOE_STATUS);
        aems_error e;
        cJSON *st = doe_read_json(spath, &e);
        const char *s = st ? cJSON_GetStringValue(cJSON_GetObjectItem(st, "state")) : NULL;
        if (!s || strcmp(s, "ok"))
            out[(*n)++] = (long)doe_json_get(pt, "id");
        cJSON_Delete(st);
    }
    cJSON_Delete(manifest);
    *ids = out;
    return AEMS_OK;
}

void aems_doe_array_spec(const long *ids, size_t n, char *buf, size_t size)
{
    size_t len = 0;
    buf[0] = 0;
    for (size_t i = 0; i < n && len < size;) {
        size_t j = i;
        while (j + 1 < n && ids[j + 1] == ids[j] + 1)
            j++;
        int k = j == i ? snprintf(buf + len, size - len, "%s%ld", len ? "," : "", ids[i])
                       : snprintf(buf + len, size - len, "%s%ld-%ld", len ? "," : "", ids[i],
                                  ids[j]);
        if (k < 0 || (size_t)k >= size - len) {
            buf[len] = 0;
            return;
        }
        len += (size_t)k;
        i = j + 1;
    }
}

int aems_doe_run_local(const char *dir, const long *ids_in, size_t n, int jobs,
                       const aems_doe_task_options *opt, aems_error *err)
{
    long *all = NULL;
    const long *ids = ids_in;
    if (!ids) {
        int rc = aems_doe_pending(dir, &all, &n, err);
        if (rc != AEMS_OK)
            return rc;
        ids = all;
    }
    if (jobs < 1)
        jobs = 1;
    size_t next = 0, done = 0, failed = 0;
    int running = 0;
    pid_t *pids = calloc((size_t)jobs, sizeof *pids);
    long *which = calloc((size_t)jobs, sizeof *which);
    if (!pids || !which) {
        free(pids);
        free(which);
        free(all);
        return aems_error_set(err, AEMS_ENOMEM, "out of memory");
    }
    fflush(NULL);
    while (done < n) {
        while (running < jobs && next < n) {
            int slot = 0;
            while (pids[slot])
                slot++;
            pid_t pid = fork();
            if (pid < 0) {
                failed += n - next;
                done += n - next;
                next = n;
                break;
            }
            if (pid == 0) {
                aems_error e;
                aems_error_clear(&e);
                int rc = aems_doe_task(dir, ids[next], opt, &e);
                if (rc != AEMS_OK)
                    fprintf(stderr, "aems doe: %s\n", e.message);
                fflush(NULL);
                _exit(rc == AEMS_OK ? 0 : 1);
            }
            pids[slot] = pid;
            which[slot] = ids[next++];
            running++;
        }
        if (running == 0)
            break;
        int status;
        pid_t pid = wait(&status);
        if (pid < 0 && errno == EINTR)
            continue;
        if (pid < 0)
            break;
        for (int s = 0; s < jobs; s++) {
            if (pids[s] != pid)
                continue;
            int ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
            done++;
            failed += !ok;
            fprintf(stderr, "aems doe: point %ld %s (%zu/%zu done, %zu failed)\n", which[s],
                    ok ? "ok" : "failed", done, n, failed);
            pids[s] = 0;
            running--;
        }
    }
    free(pids);
    free(which);
    free(all);
    if (failed)
        return aems_error_set(err, AEMS_EDESIGN, "%zu of %zu task(s) failed (see their "
                              "points/NNNN/status.json)", failed, n);
    return AEMS_OK;
}
