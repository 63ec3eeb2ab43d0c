/* doe_generate.c — a study folder from a plan: each point's design file (the study's design
 * with the factor values written in, the <doe> removed), everything `aems run` writes for
 * it (aems_pipeline_compute and aems_pipeline_write), the manifest doe.json / doe.csv with
 * the LMS predictions, and the Slurm job array submit.sbatch (docs/doe.md). */
#include "aems/design.h"
#include "aems/doe.h"
#include "aems/io.h"
#include "aems/pipeline.h"
#include "doe_internal.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <dirent.h>
#include <string.h>
#include <sys/stat.h>

#include <libxml/parser.h>
#include <libxml/tree.h>

/* The shortest %g text of v that reads back as v. */
static void format_exact(double v, char *buf, size_t size)
{
    for (int prec = 6; prec <= 17; prec++) {
        snprintf(buf, size, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            return;
    }
}

/* The child element name of n, created (appended) when missing. */
static xmlNodePtr ensure_child(xmlNodePtr n, const char *name)
{
    xmlNodePtr c = doe_child(n, name);
    return c ? c : xmlNewChild(n, NULL, (const xmlChar *)name, NULL);
}

/* Replace an element's text by v, with unit="..." when the quantity has one. */
static void set_value(xmlNodePtr n, double v, const char *unit)
{
    char text[40];
    format_exact(v, text, sizeof text);
    xmlNodeSetContent(n, (const xmlChar *)text);
    if (unit && unit[0])
        xmlSetProp(n, (const xmlChar *)"unit", (const xmlChar *)unit);
}

/* The <member name="NAME"> of <columns>, or NULL. */
static xmlNodePtr find_member(xmlNodePtr columns, const char *name)
{
    for (xmlNodePtr c = columns ? columns->children : NULL; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE || xmlStrcmp(c->name, (const xmlChar *)"member"))
            continue;
        xmlChar *nm = xmlGetProp(c, (const xmlChar *)"name");
        int hit = nm && !strcmp((const char *)nm, name);
        xmlFree(nm);
        if (hit)
            return c;
    }
    return NULL;
}

/* Write one factor's value into the point's document. A thickness scale multiplies the
 * number in each <t> and keeps its unit. */
static int apply_factor(xmlNodePtr root, const aems_doe_factor *f, double v, aems_error *err)
{
    xmlNodePtr columns = doe_child(root, "columns");
    switch (f->quantity) {
    case AEMS_DOE_THICKNESS: {
        xmlNodePtr m = find_member(columns, f->member);
        if (!m)
            return aems_error_set(err, AEMS_EINVAL, "no <member name=\"%s\">", f->member);
        set_value(ensure_child(m, "t"), v, f->unit);
        return AEMS_OK;
    }
    case AEMS_DOE_THICKNESS_SCALE:
        for (xmlNodePtr c = columns ? columns->children : NULL; c; c = c->next) {
            if (c->type != XML_ELEMENT_NODE || xmlStrcmp(c->name, (const xmlChar *)"member"))
                continue;
            xmlNodePtr t = doe_child(c, "t");
            xmlChar *text = t ? xmlNodeGetContent(t) : NULL;
            double t0 = text ? strtod((const char *)text, NULL) : 0;
            xmlFree(text);
            if (!(t0 > 0))
                return aems_error_set(err, AEMS_EINVAL, "a <member> without <t>");
            xmlChar *unit = xmlGetProp(t, (const xmlChar *)"unit");
            set_value(t, t0 * v, (const char *)unit);
            xmlFree(unit);
        }
        return AEMS_OK;
    default: break;
    }
    /* the one-number quantities: <parent><child> (in the factor's unit when it has one) */
    static const struct {
        int quantity;
        const char *parent, *child;
        int unit;
    } at[] = {
        {AEMS_DOE_R, "energy", "r", 0}, {AEMS_DOE_GAMMA, "energy", "gamma", 0},
        {AEMS_DOE_V0, "vehicle", "v0", 1}, {AEMS_DOE_RHO, "vehicle", "rho", 0},
        {AEMS_DOE_ELEMENT_SIZE, "export", "element-size", 1},
    };
    for (size_t k = 0; k < sizeof at / sizeof at[0]; k++)
        if ((int)f->quantity == at[k].quantity) {
            set_value(ensure_child(ensure_child(root, at[k].parent), at[k].child), v,
                      at[k].unit ? f->unit : NULL);
            return AEMS_OK;
        }
    return aems_error_set(err, AEMS_EINVAL, "unknown DOE quantity %d", f->quantity);
}

/* The point's design file text: the study's document with the values of row k. */
static int point_document(xmlDocPtr study, const aems_doe_plan *p, size_t k, xmlChar **text,
                          int *len, aems_error *err)
{
    xmlDocPtr doc = xmlCopyDoc(study, 1);
    if (!doc)
        return aems_error_set(err, AEMS_ENOMEM, "out of memory copying the design");
    xmlNodePtr root = xmlDocGetRootElement(doc);
    xmlNodePtr doe = doe_child(root, "doe");
    if (doe) {
        xmlUnlinkNode(doe);
        xmlFreeNode(doe);
    }
    int rc = AEMS_OK;
    for (size_t f = 0; f < p->n_factors && rc == AEMS_OK; f++)
        rc = apply_factor(root, &p->factor[f], p->values[k * p->n_factors + f], err);
    if (rc == AEMS_OK) {
        xmlDocDumpFormatMemoryEnc(doc, text, len, "UTF-8", 0);
        if (!*text)
            rc = aems_error_set(err, AEMS_ENOMEM, "out of memory writing a point's design");
    }
    xmlFreeDoc(doc);
    return rc;
}

/* mkdir that accepts an existing folder. */
static int make_dir(const char *path, aems_error *err)
{
    if (mkdir(path, 0777) == 0 || errno == EEXIST)
        return AEMS_OK;
    return aems_error_set(err, AEMS_EIO, "%s: error: cannot create the folder: %s", path,
                          strerror(errno));
}

/* 1 when folder `path` exists and holds anything (an earlier study, other files). */
static int folder_in_use(const char *path)
{
    DIR *d = opendir(path);
    if (!d)
        return 0;
    struct dirent *e;
    int used = 0;
    while (!used && (e = readdir(d)))
        used = strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
    closedir(d);
    return used;
}

/* The LMS and column predictions of one computed point, for the manifest. */
static void add_predictions(cJSON *pt, const aems_pipeline_result *r)
{
    const aems_lms_metrics *m = &r->lms.metrics;
    aems_doe_row row = {.x1_max_m = m->x1_max_m,
                        .crush_m = {m->d_max_m[0], m->d_max_m[1]},
                        .peak_decel_g = m->peak_decel_g,
                        .cfc60_peak_g = r->decel_cfc_peak_g,
                        .absorbed_J = {m->absorbed_J[0], m->absorbed_J[1]},
                        .crash_mode = m->crash_mode};
    cJSON_AddItemToObject(pt, "lms", doe_lms_json(&row));
    cJSON_AddBoolToObject(pt, "verdict_pass", r->verdict_pass != 0);
    cJSON_AddItemToObject(pt, "fe_total_mass_kg", doe_json_number(r->mass.total_kg));
}

/* Compute and write one point into dir/points/NNNN; a point that cannot be realised (or
 * whose design the loader refuses) is recorded "invalid" with the reason, not an error. */
static int generate_point(const aems_doe_plan *p, xmlDocPtr study, const char *dir, size_t k,
                          cJSON *points, aems_error *err)
{
    char folder[32], pdir[4200], pfile[4300];
    doe_point_folder((long)k, folder, sizeof folder);
    snprintf(pdir, sizeof pdir, "%s/%s", dir, folder);
    snprintf(pfile, sizeof pfile, "%s/%s", pdir, DOE_POINT_DESIGN);
    cJSON *pt = cJSON_CreateObject();
    cJSON_AddItemToArray(points, pt);
    cJSON_AddNumberToObject(pt, "id", (double)k);
    cJSON_AddStringToObject(pt, "folder", folder);
    cJSON *fv = cJSON_AddObjectToObject(pt, "factors");
    for (size_t f = 0; f < p->n_factors; f++)
        cJSON_AddNumberToObject(fv, p->factor[f].label, p->values[k * p->n_factors + f]);

    xmlChar *text = NULL;
    int len = 0;
    int rc = point_document(study, p, k, &text, &len, err);
    if (rc != AEMS_OK)
        return rc;
    static aems_design d;
    static aems_pipeline_result res;
    aems_design_init(&d);
    aems_error perr;
    aems_error_clear(&perr);
    /* The loader names the point's file in its messages: the file is written below. */
    int lrc = aems_design_load_memory(pfile, (const char *)text, (size_t)len, &d, NULL, &perr);
    aems_pipeline_result_init(&res);
    int crc = lrc == AEMS_OK ? aems_pipeline_compute(&d, &res, &perr) : lrc;
    if ((rc = make_dir(pdir, err)) == AEMS_OK)
        rc = aems_atomic_write_owned(pfile, text, (size_t)len, err);
    xmlFree(text);
    if (rc == AEMS_OK && crc == AEMS_OK)
        rc = aems_pipeline_write(&res, pdir, NULL, err);
    if (rc == AEMS_OK && crc == AEMS_OK) {
        cJSON_AddStringToObject(pt, "state", "generated");
        add_predictions(pt, &res);
    } else if (rc == AEMS_OK) {
        /* the design of this point is not realisable: keep it, with why, and no task */
        char reason[AEMS_ERROR_FILE_MAX + AEMS_ERROR_MSG_MAX];
        aems_error_format(&perr, reason, sizeof reason); /* FILE:LINE: error: MESSAGE */
        cJSON_AddStringToObject(pt, "state", "invalid");
        cJSON_AddStringToObject(pt, "reason", reason);
        cJSON *st = cJSON_CreateObject();
        cJSON_AddStringToObject(st, "state", "invalid");
        cJSON_AddStringToObject(st, "reason", reason);
        char sfile[4300];
        snprintf(sfile, sizeof sfile, "%s/%s", pdir, DOE_STATUS);
        rc = doe_write_json(sfile, st, err);
        cJSON_Delete(st);
    }
    aems_pipeline_result_free(&res);
    return rc;
}

/* submit.sbatch: the job array over the valid points, each task running `aems doe task`. */
static int write_sbatch(const aems_doe_plan *p, const char *dir, const char *aems,
                        const long *ids, size_t n, int max_parallel, aems_error *err)
{
    char spec[8192];
    aems_doe_array_spec(ids, n, spec, sizeof spec);
    size_t cap = 16384 + 3 * strlen(dir) + strlen(aems) + strlen(spec);
    char *s = malloc(cap);
    if (!s)
        return aems_error_set(err, AEMS_ENOMEM, "out of memory writing submit.sbatch");
    char limit[32] = "";
    if (max_parallel > 0)
        snprintf(limit, sizeof limit, "%%%d", max_parallel);
    int len = snprintf(
        s, cap,
        "#!/bin/sh\n"
        "# aems doe: %zu point(s) of %s (docs/doe.md).\n"
        "# Submit: sbatch %s/submit.sbatch   (resubmit failed or missing points:\n"
        "#         %s doe resubmit %s)\n"
        "# Add the site's options at submit time: sbatch --partition=P --account=A\n"
        "# --time=HH:MM:SS submit.sbatch. Each task picks its point from\n"
        "# SLURM_ARRAY_TASK_ID and writes points/NNNN/status.json.\n"
        "#SBATCH --job-name=aems-doe\n"
        "#SBATCH --array=%s%s\n"
        "#SBATCH --output=%s/logs/%%A_%%a.out\n"
        "#SBATCH --chdir=%s\n"
        "#SBATCH --cpus-per-task=1\n"
        "#SBATCH --ntasks=1\n"
        "exec \"%s\" doe task \"%s\" \"$SLURM_ARRAY_TASK_ID\" --threads "
        "\"${SLURM_CPUS_PER_TASK:-1}\"\n",
        n, p->design_path, dir, aems, dir, spec, limit, dir, dir, aems, dir);
    char path[4200];
    snprintf(path, sizeof path, "%s/submit.sbatch", dir);
    int rc = aems_atomic_write_owned(path, s, (size_t)len, err);
    free(s);
    if (rc == AEMS_OK && chmod(path, 0755) != 0)
        rc = aems_error_set(err, AEMS_EIO, "%s: error: chmod: %s", path, strerror(errno));
    return rc;
}

/* doe.csv: one row a point, the factors and the LMS predictions (the manifest's table). */
static int write_table(const aems_doe_plan *p, const char *dir, const cJSON *points,
                       aems_error *err)
{
    size_t cap = 4096 + (size_t)cJSON_GetArraySize(points) * (256 + 32 * p->n_factors);
    char *s = malloc(cap);
    if (!s)
        return aems_error_set(err, AEMS_ENOMEM, "out of memory writing doe.csv");
    size_t len = (size_t)snprintf(s, cap, "id,folder,state");
    for (size_t f = 0; f < p->n_factors; f++)
        len += (size_t)snprintf(s + len, cap - len, ",%s", p->factor[f].label);
    len += (size_t)snprintf(s + len, cap - len,
                            ",x1_max_m,crush_k1_max_m,crush_k2_max_m,peak_decel_g,"
                            "cfc60_peak_g,crash_mode,verdict_pass\n");
    const cJSON *pt;
    cJSON_ArrayForEach(pt, points) {
        const cJSON *fv = cJSON_GetObjectItem(pt, "factors");
        const cJSON *lms = cJSON_GetObjectItem(pt, "lms");
        len += (size_t)snprintf(s + len, cap - len, "%d,%s,%s",
                                cJSON_GetObjectItem(pt, "id")->valueint,
                                cJSON_GetStringValue(cJSON_GetObjectItem(pt, "folder")),
                                cJSON_GetStringValue(cJSON_GetObjectItem(pt, "state")));
        for (size_t f = 0; f < p->n_factors; f++)
            len += (size_t)snprintf(s + len, cap - len, ",%.10g",
                                    doe_json_get(fv, p->factor[f].label));
        if (lms)
            len += (size_t)snprintf(s + len, cap - len, ",%.10g,%.10g,%.10g,%.10g,%.10g,%d,%d\n",
                                    doe_json_get(lms, "x1_max_m"),
                                    doe_json_get(lms, "crush_k1_max_m"),
                                    doe_json_get(lms, "crush_k2_max_m"),
                                    doe_json_get(lms, "peak_decel_g"),
                                    doe_json_get(lms, "cfc60_peak_g"),
                                    (int)doe_json_get(lms, "crash_mode"),
                                    cJSON_IsTrue(cJSON_GetObjectItem(pt, "verdict_pass")));
        else
            len += (size_t)snprintf(s + len, cap - len, ",,,,,,,\n");
    }
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", dir, DOE_TABLE);
    int rc = aems_atomic_write_owned(path, s, len, err);
    free(s);
    return rc;
}

/* The plan as the manifest's "study" object (read back by aems_doe_collect). */
static cJSON *plan_json(const aems_doe_plan *p, const char *aems)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "design", p->design_path);
    cJSON_AddStringToObject(o, "method", p->method == AEMS_DOE_LATIN_HYPERCUBE
                                             ? "latin-hypercube" : "full-factorial");
    cJSON_AddNumberToObject(o, "seed", (double)p->seed);
    cJSON_AddStringToObject(o, "solver", aems_doe_solver_name(p->solver));
    cJSON_AddStringToObject(o, "aems", aems);
    cJSON *fa = cJSON_AddArrayToObject(o, "factors");
    for (size_t f = 0; f < p->n_factors; f++) {
        cJSON *fo = cJSON_CreateObject();
        cJSON_AddStringToObject(fo, "label", p->factor[f].label);
        cJSON_AddStringToObject(fo, "quantity", aems_doe_quantity_name(p->factor[f].quantity));
        if (p->factor[f].member[0])
            cJSON_AddStringToObject(fo, "member", p->factor[f].member);
        if (p->factor[f].unit[0])
            cJSON_AddStringToObject(fo, "unit", p->factor[f].unit);
        cJSON_AddItemToArray(fa, fo);
    }
    return o;
}

int aems_doe_generate(const aems_doe_plan *p, const char *dir,
                      const aems_doe_generate_options *opt, aems_error *err)
{
    const char *aems = opt && opt->aems_exe ? opt->aems_exe : "aems";
    if (!doe_path_is_plain(dir) || !doe_path_is_plain(aems) || dir[0] != '/')
        return aems_error_set(err, AEMS_EINVAL, "%s: error: the study folder must be an "
                              "absolute path without quotes, $, `, \\, %% or control "
                              "characters (it is written into submit.sbatch)", dir);
    /* a study is generated into a new (or empty) folder only: regenerating over one that
     * ran replaced its point folders' files and left points of the old plan beside the new
     * manifest, its results lost */
    if (folder_in_use(dir))
        return aems_error_set(err, AEMS_EINVAL,
                              "%s: error: the folder exists and is not empty (a study there "
                              "would be overwritten and its results lost): give a new folder, "
                              "or remove this one first", dir);
    xmlDocPtr study = doe_read_doc(p->design_path, err);
    if (!study)
        return err ? err->code : AEMS_EPARSE;
    char sub[4200];
    int rc = make_dir(dir, err);
    snprintf(sub, sizeof sub, "%s/points", dir);
    if (rc == AEMS_OK)
        rc = make_dir(sub, err);
    snprintf(sub, sizeof sub, "%s/logs", dir);
    if (rc == AEMS_OK)
        rc = make_dir(sub, err);
    cJSON *manifest = cJSON_CreateObject();
    cJSON_AddItemToObject(manifest, "study", plan_json(p, aems));
    cJSON *points = cJSON_AddArrayToObject(manifest, "points");
    long *ids = malloc((p->n_points + 1) * sizeof *ids);
    size_t n_valid = 0;
    if (!ids && rc == AEMS_OK)
        rc = aems_error_set(err, AEMS_ENOMEM, "out of memory");
    for (size_t k = 0; rc == AEMS_OK && k < p->n_points; k++) {
        if (!(opt && opt->quiet))
            fprintf(stderr, "aems doe: point %zu/%zu\n", k + 1, p->n_points);
        rc = generate_point(p, study, dir, k, points, err);
        const cJSON *st = cJSON_GetObjectItem(cJSON_GetArrayItem(points, (int)k), "state");
        if (rc == AEMS_OK && st && !strcmp(st->valuestring, "generated"))
            ids[n_valid++] = (long)k;
    }
    xmlFreeDoc(study);
    int par = opt && opt->max_parallel > 0 ? opt->max_parallel : p->max_parallel;
    if (rc == AEMS_OK)
        rc = write_sbatch(p, dir, aems, ids, n_valid, par, err);
    if (rc == AEMS_OK)
        rc = write_table(p, dir, points, err);
    /* the manifest last: its presence marks a complete study folder */
    if (rc == AEMS_OK) {
        char path[4200];
        snprintf(path, sizeof path, "%s/%s", dir, DOE_MANIFEST);
        rc = doe_write_json(path, manifest, err);
    }
    free(ids);
    cJSON_Delete(manifest);
    return rc;
}
