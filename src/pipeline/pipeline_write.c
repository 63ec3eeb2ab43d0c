/* pipeline_write.c — write a computed run into OUTDIR without ever exposing a partial file
 * or a mixed set: everything small is rendered in memory first, then every file is written
 * (through aems/io.h) into the staging folder of an aems_outset (OUTDIR/.aems-staging-PID,
 * or beside OUTDIR when it does not exist yet), and only then the set is committed: all the
 * new files or, on any failure, all the old ones (aems_outset_commit). summary.json is
 * renamed last: its presence with this run's content marks a complete run. */
#include "aems/export.h"
#include "aems/io.h"
#include "aems/report.h"
#include "pipeline_internal.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "file_read.h"

typedef struct out_file {
    const char *name;
    char *data;
    size_t len;
} out_file;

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
    aems_export_options o = {0};
    o.templates_dir = r->design.export_.templates_dir[0] ? r->design.export_.templates_dir : NULL;
    o.design_source = r->design.source; /* issue 16: the decks' provenance lines */
    o.has_verdict = 1, o.verdict_pass = r->verdict_pass, o.verdict = r->verdict;
    return aems_pipeline_decks(r->mesh, staging, r->design.export_.formats, &o, err);
}

/* The files the previous aems run into outdir wrote: the "files" list of its summary.json
 * (format aems-summary), plain names only (no '/', not starting with '.'). Empty when there
 * is no such manifest or it is not one aems wrote. */
static void previous_files(const char *outdir, aems_pipeline_files *prev)
{
    prev->n = 0;
    char p[4200], *text = NULL;
    size_t len;
    aems_read_info info;
    snprintf(p, sizeof p, "%s/summary.json", outdir);
    if (aems_file_read(p, 1u << 24, &text, &len, &info) != AEMS_READ_OK)
        return;
    cJSON *o = cJSON_ParseWithLength(text, len);
    free(text);
    const cJSON *fmt = cJSON_GetObjectItemCaseSensitive(o, "format");
    const cJSON *fl = cJSON_GetObjectItemCaseSensitive(o, "files"), *e;
    if (cJSON_IsString(fmt) && !strncmp(fmt->valuestring, "aems-summary", 12))
        cJSON_ArrayForEach(e, fl) {
            const char *s = cJSON_IsString(e) ? e->valuestring : "";
            if (*s && *s != '.' && !strchr(s, '/') && strlen(s) < sizeof prev->name[0])
                add_name(prev, s);
        }
    cJSON_Delete(o);
}

/* After a commit: remove each regular file the previous run listed and this one did not
 * write (e.g. a mirrored layout's *_left / *_right decks); nothing else is ever touched. */
static void remove_previous(const char *outdir, const aems_pipeline_files *prev,
                            const aems_pipeline_files *now)
{
    for (size_t i = 0; i < prev->n; i++) {
        size_t k = 0;
        while (k < now->n && strcmp(now->name[k], prev->name[i]))
            k++;
        char p[4200];
        struct stat st;
        snprintf(p, sizeof p, "%s/%s", outdir, prev->name[i]);
        if (k == now->n && lstat(p, &st) == 0 && S_ISREG(st.st_mode))
            (void)unlink(p);
    }
}

int aems_pipeline_write(const aems_pipeline_result *r, const char *outdir,
                        aems_pipeline_files *files, aems_error *err)
{
    aems_pipeline_files prev;
    aems_pipeline_files local;
    if (!files)
        files = &local;
    memset(files, 0, sizeof *files);
    out_file out[8];
    size_t n_out = 0;
    int rc = AEMS_OK;
    aems_outset *set = NULL;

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
    if (r->stage[AEMS_STAGE_SIMULATE].state == AEMS_STAGE_DONE && r->lms.n_a1 >= 2) {
        /* the sled pulse (docs/pulse.md): the same files as `aems pulse -o pulse.k --csv` */
        out[n_out].name = "pulse.k";
        out[n_out + 1].name = "pulse.csv";
        if ((rc = aems_pipeline_pulse_files(r, &out[n_out].data, &out[n_out].len,
                                            &out[n_out + 1].data, &out[n_out + 1].len, err)) !=
            AEMS_OK)
            goto fail;
        n_out += 2;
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
    if ((rc = aems_outset_begin(outdir, &set, err)) != AEMS_OK)
        goto fail;
    const char *staging = aems_outset_dir(set);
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

    /* 3. commit the set, summary.json last; then the previous run's files this one lacks */
    previous_files(outdir, &prev);
    rc = aems_outset_commit(set, "summary.json", err);
    set = NULL;
    if (rc == AEMS_OK)
        remove_previous(outdir, &prev, files);
fail:
    aems_outset_abort_named(set, err);
    for (size_t i = 0; i < n_out; i++)
        free(out[i].data);
    return rc;
}
