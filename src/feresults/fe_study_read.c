/* fe_study_read.c — `aems fe OUT` on the folders of `aems fe --members OUT` and `aems fe
 * --mesh-study OUT` (issue 16 items 4 and 5; include/aems/fe_study.h, docs/fe-study.md):
 * the manifests, each folder's solver results through aems_fe_read_dir, the member table
 * (first peak against P̄cr, mean against Pm,dyn and F̄s,j) and the mesh-study table (region
 * mean forces and energy split per size, the size from which they change by < 5 %). */
#include "aems/fe_study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "aems/feresults.h"
#include "aems/io.h"
#include "fe_results_internal.h"

#include "json_util.h"

/* A manifest DIR/NAME parsed; NULL with ENOTFOUND when absent, EPARSE when not JSON of the
 * format `format`. */
static cJSON *read_manifest(const char *dir, const char *name, const char *format,
                            aems_error *err)
{
    char path[1100];
    if (fe_join(path, sizeof path, dir, name) || !fe_is_file(path)) {
        aems_error_set(err, AEMS_ENOTFOUND, "%s: no %s", dir, name);
        return NULL;
    }
    size_t len;
    char *text = fe_read_text(path, &len, err);
    if (!text)
        return NULL;
    cJSON *root = cJSON_ParseWithLength(text, len);
    free(text);
    const cJSON *f = cJSON_GetObjectItemCaseSensitive(root, "format");
    if (!root || !cJSON_IsString(f) || strcmp(f->valuestring, format)) {
        cJSON_Delete(root);
        aems_error_set(err, AEMS_EPARSE, "%s: error: not an aems manifest (\"format\": \"%s\")",
                       path, format);
        return NULL;
    }
    return root;
}

static double num(const cJSON *o, const char *k)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static void text(const cJSON *o, const char *k, char *dst, size_t size)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, k);
    snprintf(dst, size, "%s", cJSON_IsString(v) ? v->valuestring : "");
}

/* A manifest folder: relative, no "..", no leading '/'. */
static int safe_folder(const char *f)
{
    return f[0] && f[0] != '/' && !strstr(f, "..");
}

void aems_member_crush_force(const double *crush_m, const double *force_N, size_t n,
                             double peak_window_m, double *peak_N, double *crush_at_peak_m,
                             double *mean_N, double *crush_max_m)
{
    double peak = NAN, at = NAN, work = 0.0, dmax = 0.0;
    for (size_t j = 0; j < n; j++) {
        if (crush_m[j] < peak_window_m && (!isfinite(peak) || force_N[j] > peak))
            peak = force_N[j], at = crush_m[j];
        if (j > 0 && crush_m[j] > crush_m[j - 1]) /* loading steps only (trapezoids) */
            work += 0.5 * (force_N[j] + force_N[j - 1]) * (crush_m[j] - crush_m[j - 1]);
        if (crush_m[j] > dmax)
            dmax = crush_m[j];
    }
    *peak_N = peak;
    *crush_at_peak_m = at;
    *mean_N = dmax > 0 ? work / dmax : NAN;
    *crush_max_m = dmax;
}

/* One member folder's results (aems_fe_read_dir: its own fe.json etc. are written too). */
static int member_results(const char *dir, aems_member_crush_fe *m, aems_error *err)
{
    char sub[1100];
    if (fe_join(sub, sizeof sub, dir, m->deck.folder))
        return aems_error_set(err, AEMS_EINVAL, "%s: path too long", dir);
    aems_fe_results *r = malloc(sizeof *r);
    if (!r)
        return aems_error_set(err, AEMS_ENOMEM, "out of memory");
    aems_error e;
    int rc = aems_fe_read_dir(sub, r, &e);
    if (rc == AEMS_ENOTFOUND) {
        free(r);
        return AEMS_OK; /* not run yet */
    }
    if (rc != AEMS_OK) {
        free(r);
        *err = e;
        return rc;
    }
    m->has_results = 1;
    snprintf(m->solver, sizeof m->solver, "%s", r->solver_name);
    aems_member_crush_force(r->fe.crush1, r->fe.wall_force, r->fe.n,
                            2.0 * m->deck.fold_half_wavelength_m, &m->peak_N,
                            &m->crush_at_peak_m, &m->mean_N, &m->crush_max_m);
    for (size_t k = 0; k < r->n_members; k++)
        if (r->member[k].part_id == 1) /* the tube: the deck's only shell part */
            m->section_mean_N = r->member[k].section_force_mean_N_fe;
    m->peak_over_pcr = m->peak_N / m->deck.pcr_N;
    m->mean_over_pm = m->mean_N / m->deck.pm_dynamic_N;
    m->mean_over_fs_share = m->mean_N / m->deck.fs_share_N;
    rc = aems_fe_write(r, err);
    aems_fe_results_free(r);
    free(r);
    return rc;
}

int aems_member_crush_read(const char *dir, aems_member_crush_set *s, aems_error *err)
{
    memset(s, 0, sizeof *s);
    cJSON *root = read_manifest(dir, AEMS_MEMBERS_MANIFEST, "aems-member-decks 1", err);
    if (!root)
        return err ? err->code : AEMS_EPARSE;
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(root, "members"), *e;
    int rc = AEMS_OK;
    cJSON_ArrayForEach(e, a)
    {
        if (s->n >= AEMS_FE_MAX_MEMBERS)
            break;
        aems_member_crush_fe *m = &s->m[s->n];
        memset(m, 0, sizeof *m);
        aems_member_deck *d = &m->deck;
        text(e, "name", d->name, sizeof d->name);
        text(e, "folder", d->folder, sizeof d->folder);
        if (!d->name[0] || !safe_folder(d->folder)) {
            rc = aems_error_set(err, AEMS_EPARSE, "%s/%s: error: member %zu: no name or a "
                                "folder outside %s", dir, AEMS_MEMBERS_MANIFEST, s->n + 1, dir);
            break;
        }
        d->region = (int)num(e, "region");
        d->count = (long)num(e, "count");
        d->closing_speed_m_per_s = num(e, "closing_speed_m_per_s");
        d->region_mass_kg = num(e, "region_mass_kg");
        d->mass_share = num(e, "mass_share");
        d->mass_kg = num(e, "mass_kg");
        d->plate_kg = num(e, "plate_kg");
        d->stroke_m = num(e, "stroke_m");
        d->t_end_s = num(e, "t_end_s");
        d->element_size_m = num(e, "element_size_m");
        d->fold_half_wavelength_m = num(e, "fold_half_wavelength_m");
        d->pcr_N = num(e, "pcr_N");
        d->pm_dynamic_N = num(e, "pm_dynamic_N");
        d->fs_region_N = num(e, "fs_region_N");
        d->fs_share_N = num(e, "fs_share_N");
        d->nodes = (long)num(e, "nodes");
        d->elements = (long)num(e, "elements");
        m->peak_N = m->mean_N = m->crush_max_m = m->crush_at_peak_m = NAN;
        m->section_mean_N = NAN;
        m->peak_over_pcr = m->mean_over_pm = m->mean_over_fs_share = NAN;
        s->n++;
        if ((rc = member_results(dir, m, err)) != AEMS_OK)
            break;
        s->n_results += (size_t)m->has_results;
    }
    cJSON_Delete(root);
    return rc;
}

/* The largest relative change of a size's three quantities to those of the next finer. */
static double change(const aems_mesh_study_fe *c, const aems_mesh_study_fe *f)
{
    const double a[3] = {c->mean_force_N[0], c->mean_force_N[1], c->energy_share2};
    const double b[3] = {f->mean_force_N[0], f->mean_force_N[1], f->energy_share2};
    double worst = 0.0;
    for (int k = 0; k < 3; k++) {
        double d = fabs(a[k] - b[k]) / fabs(b[k]);
        if (!isfinite(d))
            return NAN;
        worst = fmax(worst, d);
    }
    return worst;
}

int aems_mesh_study_read(const char *dir, aems_mesh_study_set *s, aems_error *err)
{
    memset(s, 0, sizeof *s);
    s->converged_size_m = NAN;
    cJSON *root = read_manifest(dir, AEMS_MESH_STUDY_MANIFEST, "aems-mesh-study 1", err);
    if (!root)
        return err ? err->code : AEMS_EPARSE;
    s->present = 1;
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(root, "sizes"), *e;
    int rc = AEMS_OK;
    aems_fe_results *r = malloc(sizeof *r);
    if (!r)
        rc = aems_error_set(err, AEMS_ENOMEM, "out of memory");
    cJSON_ArrayForEach(e, a)
    {
        if (rc || s->n >= AEMS_MESH_STUDY_SIZES)
            break;
        aems_mesh_study_fe *z = &s->s[s->n++];
        memset(z, 0, sizeof *z);
        text(e, "folder", z->size.folder, sizeof z->size.folder);
        z->size.element_size_m = num(e, "element_size_m");
        z->size.nodes = (long)num(e, "nodes");
        z->size.elements = (long)num(e, "elements");
        z->mean_force_N[0] = z->mean_force_N[1] = z->energy_share2 = NAN;
        z->change_to_finer = z->wall_s_per_ms = NAN;
        char sub[1100];
        if (!safe_folder(z->size.folder) || fe_join(sub, sizeof sub, dir, z->size.folder)) {
            rc = aems_error_set(err, AEMS_EPARSE, "%s/%s: error: size %zu: a folder outside %s",
                                dir, AEMS_MESH_STUDY_MANIFEST, s->n, dir);
            break;
        }
        aems_error fe;
        int k = aems_fe_read_dir(sub, r, &fe);
        if (k == AEMS_ENOTFOUND)
            continue; /* not run yet */
        if (k != AEMS_OK) {
            *err = fe;
            rc = k;
            break;
        }
        z->has_results = 1;
        z->mean_force_N[0] = r->region[0].mean_force_N_fe;
        z->mean_force_N[1] = r->region[1].mean_force_N_fe;
        z->energy_share2 = r->energy_share2_fe;
        z->wall_s_per_ms = r->wall_s_per_ms;
        rc = aems_fe_write(r, err);
        aems_fe_results_free(r);
    }
    free(r);
    cJSON_Delete(root);
    if (rc)
        return rc;
    /* sizes fine to coarse: a size's change is to the next finer one with results */
    for (size_t k = 1; k < s->n; k++)
        if (s->s[k].has_results && s->s[k - 1].has_results)
            s->s[k].change_to_finer = change(&s->s[k], &s->s[k - 1]);
    /* the coarsest size from which every refinement changes them by < the tolerance */
    for (size_t k = s->n; k-- > 1;) {
        int ok = 1;
        for (size_t j = 1; j <= k; j++)
            ok &= s->s[j].change_to_finer < AEMS_MESH_STUDY_TOL;
        if (ok) {
            s->converged_size_m = s->s[k].size.element_size_m;
            break;
        }
    }
    return AEMS_OK;
}

static cJSON *members_json(const aems_member_crush_set *mc)
{
    cJSON *a = cJSON_CreateArray();
    for (size_t i = 0; i < mc->n; i++) {
        const aems_member_crush_fe *m = &mc->m[i];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "name", m->deck.name);
        cJSON_AddStringToObject(o, "folder", m->deck.folder);
        cJSON_AddNumberToObject(o, "region", m->deck.region);
        cJSON_AddBoolToObject(o, "results", m->has_results);
        cJSON_AddStringToObject(o, "solver", m->solver);
        json_add_num(o, "closing_speed_m_per_s", m->deck.closing_speed_m_per_s);
        json_add_num(o, "mass_kg", m->deck.mass_kg);
        json_add_num(o, "first_peak_N_fe", m->peak_N);
        json_add_num(o, "crush_at_first_peak_m_fe", m->crush_at_peak_m);
        json_add_num(o, "pcr_N", m->deck.pcr_N);
        json_add_num(o, "first_peak_over_pcr", m->peak_over_pcr);
        json_add_num(o, "mean_force_N_fe", m->mean_N);
        json_add_num(o, "crush_max_m_fe", m->crush_max_m);
        json_add_num(o, "section_force_mean_N_fe", m->section_mean_N);
        json_add_num(o, "pm_dynamic_N", m->deck.pm_dynamic_N);
        json_add_num(o, "mean_over_pm_dynamic", m->mean_over_pm);
        json_add_num(o, "fs_region_N", m->deck.fs_region_N);
        json_add_num(o, "fs_share_N", m->deck.fs_share_N);
        json_add_num(o, "mean_over_fs_share", m->mean_over_fs_share);
        cJSON_AddItemToArray(a, o);
    }
    return a;
}

static cJSON *study_json(const aems_mesh_study_set *ms)
{
    cJSON *o = cJSON_CreateObject();
    json_add_num(o, "tolerance", AEMS_MESH_STUDY_TOL);
    json_add_num(o, "converged_element_size_m", ms->converged_size_m);
    cJSON *a = cJSON_AddArrayToObject(o, "sizes");
    for (size_t k = 0; k < ms->n; k++) {
        const aems_mesh_study_fe *z = &ms->s[k];
        cJSON *e = cJSON_CreateObject();
        cJSON_AddStringToObject(e, "folder", z->size.folder);
        json_add_num(e, "element_size_m", z->size.element_size_m);
        cJSON_AddNumberToObject(e, "elements", (double)z->size.elements);
        cJSON_AddBoolToObject(e, "results", z->has_results);
        json_add_num(e, "mean_force_N_region1", z->mean_force_N[0]);
        json_add_num(e, "mean_force_N_region2", z->mean_force_N[1]);
        json_add_num(e, "energy_share_region2", z->energy_share2);
        json_add_num(e, "change_to_finer", z->change_to_finer);
        json_add_num(e, "wall_s_per_ms", z->wall_s_per_ms);
        cJSON_AddItemToArray(a, e);
    }
    return o;
}

int aems_fe_study_write(const char *dir, const aems_member_crush_set *mc,
                        const aems_mesh_study_set *ms, aems_error *err)
{
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "format", "aems-fe-study 1");
    cJSON_AddStringToObject(root, "dir", dir);
    cJSON_AddItemToObject(root, "member_crush", members_json(mc));
    if (ms->present)
        cJSON_AddItemToObject(root, "mesh_study", study_json(ms));
    else
        cJSON_AddNullToObject(root, "mesh_study");
    char *json = cJSON_Print(root);
    cJSON_Delete(root);
    if (!json)
        return aems_error_set(err, AEMS_ENOMEM, "fe.json: out of memory");
    char path[1100];
    int rc = fe_join(path, sizeof path, dir, "fe.json")
                 ? aems_error_set(err, AEMS_EINVAL, "%s: path too long", dir)
                 : aems_atomic_write(path, json, strlen(json), err);
    cJSON_free(json);
    char *html = NULL;
    size_t len = 0;
    if (!rc)
        rc = aems_report_fe_study_html(dir, mc, ms, &html, &len, err);
    if (!rc)
        rc = fe_join(path, sizeof path, dir, "fe_report.html")
                 ? aems_error_set(err, AEMS_EINVAL, "%s: path too long", dir)
                 : aems_atomic_write(path, html, len, err);
    free(html);
    return rc;
}
