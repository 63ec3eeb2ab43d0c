/* export_calculix.c — the CalculiX (ccx 2.20) verification decks of the FE model: one linear
 * *STATIC axial-stiffness deck per member part, one mass deck of the whole model, and the
 * manifest ccx_verify.json that `aems verify` reads (include/aems/verify.h,
 * docs/calculix-verification.md). They prove that the mesh, sections, materials and lumped
 * masses of the crash decks are what the column design and the LMS case say (paper §2.4,
 * Tables 3 and 5). Cards live in templates/calculix/{axial,mass}.inp; this file fills in the
 * mesh and the numbers. SI units in every deck. */
#include "aems/export.h"
#include "aems/io.h"
#include "aems/template.h"
#include "aems/verify.h"
#include "export_common.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Gravity used by the mass deck (the LMS stage's g). */
#define CCX_G_M_PER_S2 9.81
/* Axial strain imposed by the stiffness decks (linear: any small value gives the same k). */
#define CCX_AXIAL_STRAIN 1e-4

/* The mesh block of a deck: Abaqus syntax, S4 shells, SI lengths. */
typedef struct mesh_block {
    const aems_mesh *m;
    aems_inp_mesh_options o;
} mesh_block;

static int write_mesh_block(FILE *out, void *user, aems_error *err)
{
    const mesh_block *b = user;
    return aems_inp_write_mesh(out, b->m, &b->o, err);
}

/* One *SHELL SECTION per shell part (member instances and the bumper), each with its own
 * thickness: the mass deck then weighs exactly what the crash decks hold. */
typedef struct parts_block {
    const aems_mesh *m;
    const char *material;
} parts_block;

static int write_sections(FILE *out, void *user, aems_error *err)
{
    const parts_block *b = user;
    size_t n = aems_mesh_part_count(b->m);
    for (size_t i = 0; i < n; i++) {
        const aems_mesh_part *p = aems_mesh_part_get(b->m, i);
        if (fprintf(out, "*SHELL SECTION, ELSET=%s, MATERIAL=%s, OFFSET=0\n%.12g\n", p->label,
                    b->material, p->thickness_m) < 0)
            return aems_error_set(err, AEMS_EIO, "CalculiX mass deck: write error");
    }
    return AEMS_OK;
}

static int write_part_prints(FILE *out, void *user, aems_error *err)
{
    const parts_block *b = user;
    size_t n = aems_mesh_part_count(b->m);
    for (size_t i = 0; i < n; i++) {
        const aems_mesh_part *p = aems_mesh_part_get(b->m, i);
        if (fprintf(out, "*EL PRINT, ELSET=%s, TOTALS=ONLY\nEVOL, EMAS\n", p->label) < 0)
            return aems_error_set(err, AEMS_EIO, "CalculiX mass deck: write error");
    }
    return AEMS_OK;
}

/* A material name ccx takes: letters, digits and '_' (others become '_'), "STEEL" if empty. */
static void ccx_name(const char *in, char *out, size_t size)
{
    size_t k = 0;
    for (const char *c = in; *c && k + 1 < size; c++) {
        int ok = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9');
        out[k++] = ok ? *c : '_';
    }
    out[k] = '\0';
    if (k == 0)
        snprintf(out, size, "STEEL");
}

/* Set the placeholders every CalculiX template shares. */
static int set_common(aems_template_vars *v, const aems_fe_input *in, const char *material)
{
    char title[FE_SAFE_TEXT_MAX + 1];
    fe_safe_text(title, sizeof title, in->title);
    int rc = aems_template_set(v, "title", title);
    if (rc == AEMS_OK)
        rc = aems_template_set(v, "material", material);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "e_Pa", "%.12g", in->material.e_Pa);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "nu", "%.12g", in->material.nu);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "density_kg_m3", "%.12g", in->material.density_kg_m3);
    return rc;
}

/* Render template `rel` with `v` into dir/job.inp atomically (checked before opening). */
static int render_deck(const char *dir, const char *job, const aems_export_options *o,
                       const char *rel, const aems_template_vars *v, aems_error *err)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.inp", dir, job);
    return fe_render_template(o ? o->templates_dir : NULL, rel, v, path, NULL, NULL, err);
}

/* The axial deck of one member part: its shells only, ends held axially (see the template),
 * u = CCX_AXIAL_STRAIN * l. Adds its run to `runs` of the manifest. */
static int write_axial(const aems_mesh *m, const aems_mesh_part *p, const char *dir,
                       const aems_export_options *o, const char *material, cJSON *runs,
                       aems_error *err)
{
    const aems_fe_input *in = aems_mesh_input(m);
    const aems_fe_member *mem = &in->member[p->member];
    char job[AEMS_VERIFY_NAME_MAX], held[AEMS_VERIFY_NAME_MAX], moved[AEMS_VERIFY_NAME_MAX];
    snprintf(job, sizeof job, "ccx_axial_%.40s", p->label);
    snprintf(held, sizeof held, "%.40s_FRONT", p->label);
    snprintf(moved, sizeof moved, "%.40s_REAR", p->label);
    double u_m = CCX_AXIAL_STRAIN * (p->x1_m - p->x0_m);
    /* Rigid-body motions left when both rings are held in x: y, z and the rotation about x.
     * Corner (y-, z-) of the front ring held in y and z, corner (y+, z-) held in z. */
    long node_a = aems_mesh_ring_node(m, p, 0, 0);
    long node_b = aems_mesh_ring_node(m, p, 0, p->nb);

    mesh_block mb = {.m = m,
                     .o = {.length_scale = 1.0, .element_type = "S4", .with_ref_nodes = 0,
                           .only_part = p->id}};
    aems_template_vars *v = aems_template_vars_new();
    if (!v)
        return aems_error_set(err, AEMS_ENOMEM, "CalculiX deck %s: out of memory", job);
    int rc = set_common(v, in, material);
    if (rc == AEMS_OK)
        rc = aems_template_set(v, "member", mem->name);
    if (rc == AEMS_OK)
        rc = aems_template_set(v, "label", p->label);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "part_id", "%d", p->id);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "region", "%d", p->region);
    if (rc == AEMS_OK)
        rc = aems_template_set(v, "held_nset", held);
    if (rc == AEMS_OK)
        rc = aems_template_set(v, "moved_nset", moved);
    if (rc == AEMS_OK)
        rc = aems_template_set(v, "elset", p->label);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "t_m", "%.12g", p->thickness_m);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "u_m", "%.12g", u_m);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "lat_node_a", "%ld", node_a);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "lat_node_b", "%ld", node_b);
    if (rc == AEMS_OK)
        rc = aems_template_set_block(v, "mesh", write_mesh_block, &mb);
    if (rc != AEMS_OK) {
        aems_template_vars_free(v);
        return rc == AEMS_ENOMEM ? aems_error_set(err, rc, "CalculiX deck %s: out of memory",
                                                  job)
                                 : aems_error_set(err, rc, "CalculiX deck %s: bad variable",
                                                  job);
    }
    rc = render_deck(dir, job, o, "calculix/axial.inp", v, err);
    aems_template_vars_free(v);
    if (rc != AEMS_OK)
        return rc;
    /* A front ring owned by the member in front (only two members of one region in a tube
     * share their interface ring; at the engine mount each has its own) lies on that
     * member's mid-surface: noted so that `aems verify` can explain a softer first row. */
    const aems_mesh_part *owner = NULL;
    for (size_t k = 0; k < aems_mesh_part_count(m); k++) {
        const aems_mesh_part *q = aems_mesh_part_get(m, k);
        if (q != p && node_a >= q->node_first && node_a < q->node_first + q->node_count)
            owner = q;
    }
    cJSON *r = cJSON_CreateObject();
    if (r && owner && (!cJSON_AddStringToObject(r, "front_ring_of", owner->label) ||
                       !cJSON_AddNumberToObject(r, "front_ring_t_m", owner->thickness_m))) {
        cJSON_Delete(r);
        r = NULL;
    }
    if (!r || !cJSON_AddItemToArray(runs, r) || !cJSON_AddStringToObject(r, "job", job) ||
        !cJSON_AddStringToObject(r, "part", p->label) ||
        !cJSON_AddStringToObject(r, "held_nset", held) ||
        !cJSON_AddStringToObject(r, "moved_nset", moved) ||
        !cJSON_AddStringToObject(r, "elset", p->label) ||
        !cJSON_AddNumberToObject(r, "u_m", u_m))
        return aems_error_set(err, AEMS_ENOMEM, "ccx_verify.json: out of memory");
    return AEMS_OK;
}

/* "x, y, z" of a ground node 0.1 m below `xyz`. */
static int set_ground(aems_template_vars *v, const char *name, const double xyz[3])
{
    return aems_template_setf(v, name, "%.12g, %.12g, %.12g", xyz[0], xyz[1], xyz[2] - 0.1);
}

/* The mass deck of the whole model and the manifest's "mass" object. */
static int write_mass(const aems_mesh *m, const char *dir, const aems_export_options *o,
                      const char *material, cJSON *root, aems_error *err)
{
    const aems_fe_input *in = aems_mesh_input(m);
    aems_fe_mass_balance bal;
    int rc = aems_fe_mass_balance_compute(m, &bal, err);
    if (rc != AEMS_OK)
        return rc;
    double eng_xyz[3], body_xyz[3];
    long eng = aems_mesh_ref_node(m, AEMS_REF_ENGINE, eng_xyz);
    long body = aems_mesh_ref_node(m, AEMS_REF_BODY, body_xyz);
    long n_nodes = aems_mesh_node_count(m);
    long n_shells = aems_mesh_element_count(m);

    mesh_block mb = {.m = m,
                     .o = {.length_scale = 1.0, .element_type = "S4", .with_ref_nodes = 1,
                           .only_part = 0}};
    parts_block pb = {.m = m, .material = material};
    aems_template_vars *v = aems_template_vars_new();
    if (!v)
        return aems_error_set(err, AEMS_ENOMEM, "CalculiX mass deck: out of memory");
    rc = set_common(v, in, material);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "lms_total_kg", "%.12g", in->m1_kg + in->m2_kg);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "n_shells", "%ld", n_shells);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "n_shell_nodes", "%ld", aems_mesh_shell_node_count(m));
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "engine_lumped_kg", "%.12g", bal.engine_lumped_kg);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "body_lumped_kg", "%.12g", bal.body_lumped_kg);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "engine_ref_node", "%ld", eng);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "body_ref_node", "%ld", body);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "engine_ground_node", "%ld", n_nodes + 1);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "body_ground_node", "%ld", n_nodes + 2);
    if (rc == AEMS_OK)
        rc = set_ground(v, "engine_ground_xyz", eng_xyz);
    if (rc == AEMS_OK)
        rc = set_ground(v, "body_ground_xyz", body_xyz);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "engine_mass_elem", "%ld", n_shells + 1);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "body_mass_elem", "%ld", n_shells + 2);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "engine_spring_elem", "%ld", n_shells + 3);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "body_spring_elem", "%ld", n_shells + 4);
    if (rc == AEMS_OK)
        rc = aems_template_setf(v, "g_m_per_s2", "%.12g", CCX_G_M_PER_S2);
    if (rc == AEMS_OK)
        rc = aems_template_set_block(v, "mesh", write_mesh_block, &mb);
    if (rc == AEMS_OK)
        rc = aems_template_set_block(v, "sections", write_sections, &pb);
    if (rc == AEMS_OK)
        rc = aems_template_set_block(v, "part_prints", write_part_prints, &pb);
    if (rc != AEMS_OK) {
        aems_template_vars_free(v);
        return aems_error_set(err, rc, "CalculiX mass deck: cannot set its variables");
    }
    rc = render_deck(dir, "ccx_mass", o, "calculix/mass.inp", v, err);
    aems_template_vars_free(v);
    if (rc != AEMS_OK)
        return rc;

    cJSON *jm = cJSON_AddObjectToObject(root, "mass");
    cJSON *lumped = jm ? cJSON_AddArrayToObject(jm, "lumped") : NULL;
    cJSON *le = cJSON_CreateObject(), *lb = cJSON_CreateObject();
    int ok = jm && lumped && le && lb && cJSON_AddStringToObject(jm, "job", "ccx_mass") &&
             cJSON_AddStringToObject(jm, "elset", "SHELLS") &&
             cJSON_AddNumberToObject(jm, "g_m_per_s2", CCX_G_M_PER_S2) &&
             cJSON_AddNumberToObject(jm, "lms_m1_kg", in->m1_kg) &&
             cJSON_AddNumberToObject(jm, "lms_m2_kg", in->m2_kg) &&
             cJSON_AddNumberToObject(jm, "total_design_kg", in->m1_kg + in->m2_kg) &&
             cJSON_AddNumberToObject(jm, "shells_design_kg", bal.structure_kg) &&
             cJSON_AddStringToObject(le, "name", "engine") &&
             cJSON_AddStringToObject(le, "ground_nset", "ENGINE_GROUND") &&
             cJSON_AddNumberToObject(le, "design_kg", bal.engine_lumped_kg) &&
             cJSON_AddStringToObject(lb, "name", "body") &&
             cJSON_AddStringToObject(lb, "ground_nset", "BODY_GROUND") &&
             cJSON_AddNumberToObject(lb, "design_kg", bal.body_lumped_kg);
    if (ok) {
        cJSON_AddItemToArray(lumped, le);
        cJSON_AddItemToArray(lumped, lb);
    } else {
        cJSON_Delete(le);
        cJSON_Delete(lb);
    }
    return ok ? AEMS_OK : aems_error_set(err, AEMS_ENOMEM, "ccx_verify.json: out of memory");
}

/* The design values of one member for the manifest: what `aems verify` compares with. */
static cJSON *member_json(const aems_fe_input *in, const aems_fe_member *mem)
{
    cJSON *o = cJSON_CreateObject();
    if (!o || !cJSON_AddStringToObject(o, "name", mem->name) ||
        !cJSON_AddNumberToObject(o, "region", mem->region) ||
        !cJSON_AddNumberToObject(o, "count", mem->count) ||
        !cJSON_AddNumberToObject(o, "E_Pa", in->material.e_Pa) ||
        !cJSON_AddNumberToObject(o, "nu", in->material.nu) ||
        !cJSON_AddNumberToObject(o, "density_kg_m3", in->material.density_kg_m3) ||
        !cJSON_AddNumberToObject(o, "b_m", mem->b_m) ||
        !cJSON_AddNumberToObject(o, "h_m", mem->h_m) ||
        !cJSON_AddNumberToObject(o, "t_m", mem->t_m) ||
        !cJSON_AddNumberToObject(o, "l_m", mem->l_m) || !cJSON_AddArrayToObject(o, "runs")) {
        cJSON_Delete(o);
        return NULL;
    }
    return o;
}

int aems_export_calculix(const aems_mesh *m, const char *dir, const aems_export_options *o,
                         aems_error *err)
{
    const aems_fe_input *in = aems_mesh_input(m);
    char material[AEMS_NAME_MAX];
    ccx_name(in->material.name, material, sizeof material);
    cJSON *root = cJSON_CreateObject();
    cJSON *members = root ? cJSON_CreateArray() : NULL;
    if (!root || !members || !cJSON_AddStringToObject(root, "format", "aems-calculix-verify") ||
        !cJSON_AddNumberToObject(root, "version", 1) ||
        !cJSON_AddStringToObject(root, "units", "SI: m, kg, s, N, Pa") ||
        !cJSON_AddStringToObject(root, "title", in->title) ||
        !cJSON_AddNumberToObject(root, "tolerance", AEMS_VERIFY_TOL_DEFAULT)) {
        cJSON_Delete(members);
        cJSON_Delete(root);
        return aems_error_set(err, AEMS_ENOMEM, "ccx_verify.json: out of memory");
    }
    cJSON_AddItemToObject(root, "members", members);
    int rc = AEMS_OK;
    for (size_t i = 0; i < in->n_members && rc == AEMS_OK; i++) {
        cJSON *jm = member_json(in, &in->member[i]);
        if (!jm) {
            rc = aems_error_set(err, AEMS_ENOMEM, "ccx_verify.json: out of memory");
            break;
        }
        cJSON_AddItemToArray(members, jm);
        cJSON *runs = cJSON_GetObjectItemCaseSensitive(jm, "runs");
        size_t np = aems_mesh_part_count(m);
        for (size_t k = 0; k < np && rc == AEMS_OK; k++) {
            const aems_mesh_part *p = aems_mesh_part_get(m, k);
            if (p->kind == AEMS_PART_MEMBER && p->member == (int)i)
                rc = write_axial(m, p, dir, o, material, runs, err);
        }
    }
    if (rc == AEMS_OK)
        rc = write_mass(m, dir, o, material, root, err);
    if (rc == AEMS_OK) {
        char *text = cJSON_Print(root);
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, AEMS_VERIFY_MANIFEST);
        if (!text) {
            rc = aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
        } else {
            size_t n = strlen(text);
            char *buf = malloc(n + 2);
            if (!buf) {
                rc = aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
            } else {
                memcpy(buf, text, n);
                buf[n] = '\n';
                rc = aems_atomic_write(path, buf, n + 1, err);
                free(buf);
            }
            cJSON_free(text);
        }
    }
    cJSON_Delete(root);
    return rc;
}
