/* pipeline_write.c — write a computed run into OUTDIR without ever exposing a partial file:
 * everything is rendered in memory first, then written (through aems/io.h) into a staging
 * folder OUTDIR/.aems-staging-PID, and only then each file is renamed over its final name.
 * A run that fails or is killed before the renames leaves OUTDIR's files untouched; one
 * killed during the renames leaves every file whole (old or new). summary.json is renamed
 * last: its presence with this run's content marks a complete run. */
#include "aems/export.h"
#include "aems/io.h"
#include "aems/report.h"
#include "pipeline_internal.h"

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

typedef struct out_file {
    const char *name;
    char *data;
    size_t len;
} out_file;

/* mkdir -p */
static int make_dirs(const char *path, aems_error *err)
{
    char buf[4096];
    if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
        return aems_error_set(err, AEMS_EINVAL, "%s: output path too long", path);
    for (char *p = buf + 1;; p++) {
        if (*p == '/' || *p == '\0') {
            char c = *p;
            *p = '\0';
            if (mkdir(buf, 0777) != 0 && errno != EEXIST)
                return aems_error_set(err, AEMS_EIO, "%s: cannot create folder: %s", buf,
                                      strerror(errno));
            *p = c;
            if (!c)
                break;
        }
    }
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode))
        return aems_error_set(err, AEMS_EIO, "%s: not a folder", path);
    return AEMS_OK;
}

/* Remove a staging folder and the files in it (only regular files: it holds nothing else). */
static void remove_staging(const char *dir)
{
    DIR *d = opendir(dir);
    if (d) {
        struct dirent *e;
        while ((e = readdir(d))) {
            if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
                continue;
            char p[4096];
            if (snprintf(p, sizeof p, "%s/%s", dir, e->d_name) < (int)sizeof p)
                unlink(p);
        }
        closedir(d);
    }
    rmdir(dir);
}

/* Whether the staging folder NAME (.aems-staging-PID) belongs to a run still alive: another
 * process with that PID exists (kill with signal 0 succeeds, or is refused: EPERM). A name
 * that is not of that form counts as stale. */
static int staging_owner_alive(const char *name)
{
    char *end;
    errno = 0;
    long pid = strtol(name + 14, &end, 10);
    if (errno || end == name + 14 || *end != '\0' || pid <= 0 || (pid_t)pid != pid ||
        (pid_t)pid == getpid())
        return 0;
    return kill((pid_t)pid, 0) == 0 || errno == EPERM;
}

/* Staging folders left by killed runs (.aems-staging-PID whose process is gone) are
 * removed; one of a run that is still writing into the same folder is left alone. */
static void remove_stale_staging(const char *outdir)
{
    DIR *d = opendir(outdir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (strncmp(e->d_name, ".aems-staging-", 14) != 0 || staging_owner_alive(e->d_name))
            continue;
        char p[4096];
        if (snprintf(p, sizeof p, "%s/%s", outdir, e->d_name) < (int)sizeof p)
            remove_staging(p);
    }
    closedir(d);
}

static char *json_text(cJSON *o)
{
    if (!o)
        return NULL;
    char *t = cJSON_Print(o);
    cJSON_Delete(o);
    if (!t)
        return NULL;
    size_t n = strlen(t);
    char *s = malloc(n + 2);
    if (s) {
        memcpy(s, t, n);
        s[n] = '\n';
        s[n + 1] = '\0';
    }
    cJSON_free(t);
    return s;
}

static void add_name(aems_pipeline_files *f, const char *name)
{
    if (f->n < AEMS_PIPELINE_MAX_FILES)
        snprintf(f->name[f->n++], sizeof f->name[0], "%s", name);
}

static int cmp_name(const void *a, const void *b)
{
    return strcmp((const char *)a, (const char *)b);
}

/* The decks of every requested format, streamed from the mesh into the staging folder. */
static int write_decks(const aems_pipeline_result *r, const char *staging, aems_error *err)
{
    if (r->stage[AEMS_STAGE_DECKS].state != AEMS_STAGE_DONE || !r->mesh)
        return AEMS_OK;
    unsigned f = r->design.export_.formats;
    aems_export_options opt = {0};
    char p[4200];
    int rc = AEMS_OK;
    if (!rc && (f & AEMS_FORMAT_LSDYNA)) {
        snprintf(p, sizeof p, "%s/%s", staging, AEMS_EXPORT_LSDYNA);
        rc = aems_export_lsdyna(r->mesh, p, &opt, err);
    }
    if (!rc && (f & AEMS_FORMAT_ABAQUS)) {
        snprintf(p, sizeof p, "%s/%s", staging, AEMS_EXPORT_ABAQUS);
        rc = aems_export_abaqus(r->mesh, p, AEMS_EXPORT_ABAQUS_MESH, &opt, err);
    }
    if (!rc && (f & AEMS_FORMAT_VTU)) {
        snprintf(p, sizeof p, "%s/%s", staging, AEMS_EXPORT_VTU);
        rc = aems_export_vtu(r->mesh, p, &opt, err);
    }
    if (!rc && (f & AEMS_FORMAT_CALCULIX))
        rc = aems_export_calculix(r->mesh, staging, &opt, err);
    return rc;
}

int aems_pipeline_write(const aems_pipeline_result *r, const char *outdir,
                        aems_pipeline_files *files, aems_error *err)
{
    aems_pipeline_files local;
    if (!files)
        files = &local;
    memset(files, 0, sizeof *files);
    out_file out[8];
    size_t n_out = 0;
    int rc = AEMS_OK;
    char staging[4096] = "";

    /* 1. render every small output in memory: nothing is written if any of it fails */
    if (r->stage[AEMS_STAGE_SIMULATE].state == AEMS_STAGE_DONE) {
        out[n_out].name = "lms_history.csv";
        if (aems_pipeline_history_csv(r, &out[n_out].data, &out[n_out].len) != 0) {
            rc = aems_error_set(err, AEMS_ENOMEM, "lms_history.csv: out of memory");
            goto fail;
        }
        n_out++;
    }
    if (r->stage[AEMS_STAGE_COLUMNS].state == AEMS_STAGE_DONE) {
        out[n_out].name = "design.json";
        out[n_out].data = json_text(aems_pipeline_design_json(r));
        if (!out[n_out].data) {
            rc = aems_error_set(err, AEMS_ENOMEM, "design.json: out of memory");
            goto fail;
        }
        out[n_out].len = strlen(out[n_out].data);
        n_out++;
    }
    out[n_out].name = "report.html";
    if ((rc = aems_report_html(r, &out[n_out].data, &out[n_out].len, err)) != AEMS_OK)
        goto fail;
    n_out++;
    out[n_out].name = "report.md";
    if ((rc = aems_report_markdown(r, &out[n_out].data, &out[n_out].len, err)) != AEMS_OK)
        goto fail;
    n_out++;

    /* 2. write into the staging folder: the decks (streamed), the sweep table, the rest */
    if ((rc = make_dirs(outdir, err)) != AEMS_OK)
        goto fail;
    remove_stale_staging(outdir);
    if (snprintf(staging, sizeof staging, "%s/.aems-staging-%ld", outdir, (long)getpid()) >=
        (int)sizeof staging) {
        staging[0] = '\0';
        rc = aems_error_set(err, AEMS_EINVAL, "%s: output path too long", outdir);
        goto fail;
    }
    if (mkdir(staging, 0777) != 0) {
        rc = aems_error_set(err, AEMS_EIO, "%s: cannot create folder: %s", staging,
                            strerror(errno));
        staging[0] = '\0';
        goto fail;
    }
    if ((rc = write_decks(r, staging, err)) != AEMS_OK)
        goto fail;
    if (r->stage[AEMS_STAGE_SWEEP].state == AEMS_STAGE_DONE) {
        char p[4200];
        snprintf(p, sizeof p, "%s/sweep.csv", staging);
        if ((rc = aems_sweep_write_csv(&r->sweep, p, err)) != AEMS_OK)
            goto fail;
    }
    for (size_t i = 0; i < n_out; i++) {
        char p[4200];
        snprintf(p, sizeof p, "%s/%s", staging, out[i].name);
        if ((rc = aems_atomic_write(p, out[i].data, out[i].len, err)) != AEMS_OK)
            goto fail;
    }
    /* every file now in staging, sorted, then summary.json (it lists them) */
    DIR *dir = opendir(staging);
    if (!dir) {
        rc = aems_error_set(err, AEMS_EIO, "%s: cannot list: %s", staging, strerror(errno));
        goto fail;
    }
    struct dirent *e;
    while ((e = readdir(dir))) {
        if (e->d_name[0] == '.')
            continue;
        if (files->n >= AEMS_PIPELINE_MAX_FILES || strlen(e->d_name) >= sizeof files->name[0]) {
            closedir(dir);
            rc = aems_error_set(err, AEMS_EIO, "%s: too many or too long file names", staging);
            goto fail;
        }
        add_name(files, e->d_name);
    }
    closedir(dir);
    qsort(files->name, files->n, sizeof files->name[0], cmp_name);
    char *summary = json_text(aems_pipeline_summary_json(r, files));
    if (!summary) {
        rc = aems_error_set(err, AEMS_ENOMEM, "summary.json: out of memory");
        goto fail;
    }
    char sp[4200];
    snprintf(sp, sizeof sp, "%s/summary.json", staging);
    rc = aems_atomic_write(sp, summary, strlen(summary), err);
    free(summary);
    if (rc != AEMS_OK)
        goto fail;
    add_name(files, "summary.json");

    /* 3. commit: rename each file over its final name, summary.json last */
    for (size_t i = 0; i < files->n; i++) {
        char from[4200], to[4200];
        snprintf(from, sizeof from, "%s/%s", staging, files->name[i]);
        snprintf(to, sizeof to, "%s/%s", outdir, files->name[i]);
        if (rename(from, to) != 0) {
            rc = aems_error_set(err, AEMS_EIO, "%s: cannot move into place: %s", to,
                                strerror(errno));
            goto fail;
        }
    }
    rmdir(staging);
    staging[0] = '\0';
fail:
    if (staging[0])
        remove_staging(staging);
    for (size_t i = 0; i < n_out; i++)
        free(out[i].data);
    return rc;
}
