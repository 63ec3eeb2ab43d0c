/* pipeline_fe_study.c — the member crush decks and the mesh study of a computed design
 * (issue 16 items 4 and 5; include/aems/fe_study.h, docs/fe-study.md). Both reuse the
 * pipeline's own mesher (aems_pipeline_mesh) and deck writer (aems_export_lsdyna through
 * aems_pipeline_decks): a member deck is the full deck's writer on a one-tube layout. */
#include "aems/fe_study.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include <cjson/cJSON.h>

#include "aems/io.h"
#include "aems/layout.h"
#include "aems/pipeline.h"

#include "json_util.h"

/* mkdir that accepts an existing folder. */
static int make_dir(const char *path, aems_error *err)
{
    struct stat st;
    if (mkdir(path, 0777) == 0 || (errno == EEXIST && stat(path, &st) == 0 && S_ISDIR(st.st_mode)))
        return AEMS_OK;
    return aems_error_set(err, AEMS_EIO, "%s: cannot create the folder: %s", path,
                          errno == EEXIST ? "a file is in the way" : strerror(errno));
}

/* The crush check's entry of member `name`, or NULL. */
static const aems_crush_member_check *crush_member(const aems_crush_design_check *c,
                                                   const char *name)
{
    for (size_t i = 0; i < c->n_members; i++)
        if (!strcmp(c->members[i].name, name))
            return &c->members[i];
    return NULL;
}

/* The FE input of member i's crush test (docs/fe-study.md "Member crush decks"): the tube
 * alone as a region-1 member between two rigid bodies of the full deck's writer: the
 * "engine" rigid body is the front plate (its front ring), at the full deck's gap from the
 * wall; the "body" rigid body is the rigid mass behind it (its rear ring). Both move at the
 * region's closing speed V towards the fixed rigid wall, which stops the plate: the tube is
 * crushed between the wall-held front end and the mass. The mass is the share of its
 * region's mass the member carries: region 2 (foremost) m1 + m2, the whole car, region 1
 * the body m1, times Pm,dyn / Σ n Pm,dyn of the region (1/n for equal members). The plate
 * weighs one element row of the tube (light: the wall sees the tube's force, not a plate's
 * impact). t_end = (gap + stroke) / V with the crush model's usable stroke (else 0.7 l). */
static int member_input(const aems_pipeline_result *r, size_t i, double h_m, aems_fe_input *in,
                        aems_member_deck *md, aems_error *err)
{
    const aems_fe_input *full = &r->fe_in;
    const aems_fe_member *mem = &full->member[i];
    const aems_crush_member_check *cm = crush_member(&r->crush, mem->name);
    if (!cm)
        return aems_error_set(err, AEMS_EINVAL, "member %s: not in the crush check", mem->name);
    const aems_crush_region_check *rg = &r->crush.region[mem->region - 1];
    double v = rg->closing_speed_m_per_s;
    if (!(v > 0) || !(rg->sum_pm_dynamic_N > 0))
        return aems_error_set(err, AEMS_EINVAL, "member %s: region %d has no closing speed "
                              "(%g m/s) or no Σ n Pm,dyn", mem->name, mem->region, v);
    memset(md, 0, sizeof *md);
    snprintf(md->name, sizeof md->name, "%s", mem->name);
    snprintf(md->folder, sizeof md->folder, "members/%s", mem->name);
    md->region = mem->region;
    md->count = cm->count;
    md->closing_speed_m_per_s = v;
    md->region_mass_kg = mem->region == 2 ? full->m1_kg + full->m2_kg : full->m1_kg;
    md->mass_share = cm->crush.pm_dynamic_N / rg->sum_pm_dynamic_N;
    md->mass_kg = md->region_mass_kg * md->mass_share;
    md->element_size_m = h_m;
    md->fold_half_wavelength_m = cm->crush.fold_half_wavelength_m;
    md->pcr_N = cm->pcr_N;
    md->pm_dynamic_N = cm->crush.pm_dynamic_N;
    md->fs_region_N = rg->fs_N;
    md->fs_share_N = rg->fs_N * md->mass_share;
    md->stroke_m = cm->crush.usable_stroke_m > 0 ? fmin(cm->crush.usable_stroke_m, mem->l_m)
                                                 : 0.7 * mem->l_m;
    md->t_end_s = (full->gap_m + md->stroke_m) / v;

    *in = *full;
    snprintf(in->title, sizeof in->title, "member crush test: %.40s at %.4g m/s", mem->name, v);
    in->n_members = 1;
    in->member[0] = *mem;
    in->member[0].region = 1;
    in->member[0].count = 1;
    in->element_size_m = h_m;
    in->v0_m_per_s = v;
    in->t_end_s = md->t_end_s;
    double rows = ceil(mem->l_m / h_m);
    double area = 2 * mem->t_m * (mem->b_m + mem->h_m) - 4 * mem->t_m * mem->t_m;
    md->plate_kg = full->material.density_kg_m3 * area * mem->l_m / (rows > 0 ? rows : 1);
    in->m2_kg = md->plate_kg;
    /* the body's lumped mass is m1 minus the tube's shells (the full deck's mass balance) */
    in->m1_kg = md->mass_kg;
    return AEMS_OK;
}

/* The one-tube layout of a member deck: no bumper, default CG positions. */
static void member_layout(const char *name, aems_layout *l)
{
    memset(l, 0, sizeof *l);
    snprintf(l->name, sizeof l->name, "member-crush");
    l->n_tubes = 1;
    snprintf(l->tube[0].name, sizeof l->tube[0].name, "tube");
    l->tube[0].z_m = 0.0;
    l->tube[0].n_segments = 1;
    snprintf(l->tube[0].segment[0].member, sizeof l->tube[0].segment[0].member, "%s", name);
    l->tube[0].segment[0].region = 1;
    for (int k = 0; k < 3; k++)
        l->engine_cg_m[k] = l->body_cg_m[k] = NAN;
}

static cJSON *deck_json(const aems_member_deck *d)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "name", d->name);
    cJSON_AddStringToObject(o, "folder", d->folder);
    cJSON_AddNumberToObject(o, "region", d->region);
    cJSON_AddNumberToObject(o, "count", (double)d->count);
    json_add_num(o, "closing_speed_m_per_s", d->closing_speed_m_per_s);
    json_add_num(o, "region_mass_kg", d->region_mass_kg);
    json_add_num(o, "mass_share", d->mass_share);
    json_add_num(o, "mass_kg", d->mass_kg);
    json_add_num(o, "plate_kg", d->plate_kg);
    json_add_num(o, "stroke_m", d->stroke_m);
    json_add_num(o, "t_end_s", d->t_end_s);
    json_add_num(o, "element_size_m", d->element_size_m);
    json_add_num(o, "fold_half_wavelength_m", d->fold_half_wavelength_m);
    json_add_num(o, "pcr_N", d->pcr_N);
    json_add_num(o, "pm_dynamic_N", d->pm_dynamic_N);
    json_add_num(o, "fs_region_N", d->fs_region_N);
    json_add_num(o, "fs_share_N", d->fs_share_N);
    cJSON_AddNumberToObject(o, "nodes", (double)d->nodes);
    cJSON_AddNumberToObject(o, "elements", (double)d->elements);
    return o;
}

/* A cJSON tree written atomically to DIR/NAME, the tree deleted. */
static int write_json(const char *dir, const char *name, cJSON *root, aems_error *err)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    char *text = root ? cJSON_Print(root) : NULL;
    cJSON_Delete(root);
    if (!text)
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
    int rc = aems_atomic_write(path, text, strlen(text), err);
    cJSON_free(text);
    return rc;
}

static int check_result(const aems_pipeline_result *r, const char *out_dir, aems_error *err)
{
    if (!r->crush_checked)
        return aems_error_set(err, AEMS_EINVAL, "no crush check of the design (its closing "
                              "speeds and Pm,dyn): the member crush decks need it");
    if (strlen(out_dir) > 3000)
        return aems_error_set(err, AEMS_EINVAL, "%s: folder name too long", out_dir);
    return make_dir(out_dir, err);
}

/* Mesh one study model and write its LS-DYNA deck into OUT/FOLDER (made here): the one step
 * that the member decks and every mesh-study size share. Counts the mesh into *nodes and
 * *elements. */
static int write_study_deck(const aems_fe_input *in, const aems_layout *l, const char *out_dir,
                            const char *folder, const aems_export_options *o, long *nodes,
                            long *elements, aems_error *err)
{
    aems_mesh *m = NULL;
    aems_fe_mass_balance mb;
    int rc = aems_pipeline_mesh(in, l, &m, &mb, err);
    if (rc)
        return rc;
    *nodes = aems_mesh_node_count(m);
    *elements = aems_mesh_element_count(m);
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", out_dir, folder);
    rc = make_dir(path, err);
    if (!rc)
        rc = aems_pipeline_decks(m, path, AEMS_FORMAT_LSDYNA, o, err);
    aems_mesh_free(m);
    return rc;
}

int aems_pipeline_member_decks(const aems_pipeline_result *r, const char *out_dir,
                               double element_size_m, const aems_export_options *o,
                               aems_member_decks *decks, aems_error *err)
{
    memset(decks, 0, sizeof *decks);
    int rc = check_result(r, out_dir, err);
    if (rc)
        return rc;
    double h = element_size_m > 0 ? element_size_m : r->fe_in.element_size_m;
    char path[4200];
    snprintf(path, sizeof path, "%s/members", out_dir);
    if ((rc = make_dir(path, err)))
        return rc;
    for (size_t i = 0; i < r->fe_in.n_members && i < AEMS_FE_MAX_MEMBERS; i++) {
        aems_fe_input in;
        aems_member_deck *md = &decks->deck[decks->n];
        if ((rc = member_input(r, i, h, &in, md, err)))
            return rc;
        aems_layout l;
        member_layout(md->name, &l);
        /* the provenance line says what the deck is: the design, the member, mass and V */
        aems_export_options mo = o ? *o : (aems_export_options){0};
        char src[400];
        const char *ds = mo.design_source ? mo.design_source : "built-in";
        size_t dl = strlen(ds);
        snprintf(src, sizeof src, "%s; crush test %.16s %.6g kg %.5g m/s",
                 dl > 30 ? ds + dl - 30 : ds, md->name, md->mass_kg, md->closing_speed_m_per_s);
        mo.design_source = src;
        mo.has_verdict = 0;
        if ((rc = write_study_deck(&in, &l, out_dir, md->folder, &mo, &md->nodes, &md->elements,
                                   err)))
            return rc;
        decks->n++;
    }
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "format", "aems-member-decks 1");
    cJSON_AddStringToObject(root, "note", "not run in a solver by aems: run OpenRadioss or "
                            "LS-DYNA on each folder's aems_crash.k, then aems fe OUT");
    cJSON *a = cJSON_AddArrayToObject(root, "members");
    for (size_t i = 0; i < decks->n; i++)
        cJSON_AddItemToArray(a, deck_json(&decks->deck[i]));
    return write_json(out_dir, AEMS_MEMBERS_MANIFEST, root, err);
}

/* The shortest fold half-wavelength H of the members (the crush check's, W&A 1983) and its
 * member: the mesh study's finest size is H/5 (issue 16: at least 5 elements per H). */
static double shortest_h(const aems_pipeline_result *r, char *who, size_t size)
{
    double h = INFINITY;
    for (size_t i = 0; i < r->crush.n_members; i++)
        if (r->crush.members[i].crush.fold_half_wavelength_m < h) {
            h = r->crush.members[i].crush.fold_half_wavelength_m;
            snprintf(who, size, "%s", r->crush.members[i].name);
        }
    return h;
}

int aems_pipeline_mesh_study(const aems_pipeline_result *r, const char *out_dir,
                             const aems_export_options *o, aems_mesh_study *study,
                             aems_error *err)
{
    memset(study, 0, sizeof *study);
    int rc = check_result(r, out_dir, err);
    if (rc)
        return rc;
    study->h_min_m = shortest_h(r, study->h_member, sizeof study->h_member);
    if (!isfinite(study->h_min_m) || !(study->h_min_m > 0))
        return aems_error_set(err, AEMS_EINVAL, "no fold half-wavelength in the crush check");
    aems_layout l;
    if ((rc = aems_layout_load(r->design.export_.layout, &l, err)))
        return rc;
    for (int k = 0; k < AEMS_MESH_STUDY_SIZES; k++) {
        aems_mesh_study_size *s = &study->size[k];
        snprintf(s->folder, sizeof s->folder, "size-%d", k + 1);
        s->element_size_m = study->h_min_m / 5 * (double)(1 << k);
        aems_fe_input in = r->fe_in;
        in.element_size_m = s->element_size_m;
        if ((rc = write_study_deck(&in, &l, out_dir, s->folder, o, &s->nodes, &s->elements, err)))
            return rc;
    }
    if ((rc = aems_pipeline_member_decks(r, out_dir, study->size[0].element_size_m, o,
                                         &study->members, err)))
        return rc;
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "format", "aems-mesh-study 1");
    cJSON_AddStringToObject(root, "note", "not run in a solver by aems: run each size-K/"
                            "aems_crash.k and the member decks, then aems fe OUT");
    json_add_num(root, "fold_half_wavelength_min_m", study->h_min_m);
    cJSON_AddStringToObject(root, "fold_half_wavelength_member", study->h_member);
    json_add_num(root, "tolerance", AEMS_MESH_STUDY_TOL);
    cJSON *a = cJSON_AddArrayToObject(root, "sizes");
    for (int k = 0; k < AEMS_MESH_STUDY_SIZES; k++) {
        cJSON *e = cJSON_CreateObject();
        cJSON_AddStringToObject(e, "folder", study->size[k].folder);
        json_add_num(e, "element_size_m", study->size[k].element_size_m);
        json_add_num(e, "elements_per_h", study->h_min_m / study->size[k].element_size_m);
        cJSON_AddNumberToObject(e, "nodes", (double)study->size[k].nodes);
        cJSON_AddNumberToObject(e, "elements", (double)study->size[k].elements);
        cJSON_AddItemToArray(a, e);
    }
    cJSON_AddStringToObject(root, "members_manifest", AEMS_MEMBERS_MANIFEST);
    return write_json(out_dir, AEMS_MESH_STUDY_MANIFEST, root, err);
}

int aems_pipeline_fe_study(const char *dir, aems_member_crush_set *mc, aems_mesh_study_set *ms,
                           aems_error *err)
{
    int rc = aems_mesh_study_read(dir, ms, err);
    if (rc == AEMS_ENOTFOUND) {
        memset(ms, 0, sizeof *ms);
        ms->converged_size_m = NAN;
        rc = AEMS_OK;
    }
    if (rc == AEMS_OK)
        rc = aems_member_crush_read(dir, mc, err);
    if (rc == AEMS_OK)
        rc = aems_fe_study_write(dir, mc, ms, err);
    return rc;
}
