/* verify_json.c — the JSON of a verification report (`aems verify --json`), the one
 * serialiser of aems_verify_report (include/aems/verify.h; keys in
 * docs/calculix-verification.md). A value that could not be measured is null. */
#include "aems/verify.h"

#include <cjson/cJSON.h>

#include "json_util.h"

/* {"dir", "tolerance", "members"[] (name, count, k_fe_N_per_m, k_design_N_per_m, k_dev,
 * m_fe_kg, m_design_kg, m_dev, v_fe_m3, pass, note?), "mass"{} when present, "pass"}. */
cJSON *aems_verify_report_json(const char *dir, const aems_verify_report *r)
{
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "dir", dir);
    cJSON_AddNumberToObject(root, "tolerance", r->tol);
    cJSON *arr = cJSON_AddArrayToObject(root, "members");
    for (size_t i = 0; i < r->n_members; i++) {
        const aems_verify_member *m = &r->members[i];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "name", m->name);
        cJSON_AddNumberToObject(o, "count", m->count);
        json_add_num(o, "k_fe_N_per_m", m->k_fe_N_per_m);
        json_add_num(o, "k_design_N_per_m", m->k_design_N_per_m);
        json_add_num(o, "k_dev", m->k_dev);
        json_add_num(o, "m_fe_kg", m->m_fe_kg);
        json_add_num(o, "m_design_kg", m->m_design_kg);
        json_add_num(o, "m_dev", m->m_dev);
        json_add_num(o, "v_fe_m3", m->v_fe_m3);
        cJSON_AddBoolToObject(o, "pass", m->pass);
        if (m->note[0])
            cJSON_AddStringToObject(o, "note", m->note);
        cJSON_AddItemToArray(arr, o);
    }
    if (r->mass.present) {
        const aems_verify_mass *b = &r->mass;
        cJSON *o = cJSON_AddObjectToObject(root, "mass");
        json_add_num(o, "shells_fe_kg", b->shells_fe_kg);
        json_add_num(o, "shells_design_kg", b->shells_design_kg);
        json_add_num(o, "lumped_fe_kg", b->lumped_fe_kg);
        json_add_num(o, "lumped_design_kg", b->lumped_design_kg);
        json_add_num(o, "total_fe_kg", b->total_fe_kg);
        json_add_num(o, "total_design_kg", b->total_design_kg);
        json_add_num(o, "dev", b->dev);
        cJSON_AddBoolToObject(o, "pass", b->pass);
        if (b->note[0])
            cJSON_AddStringToObject(o, "note", b->note);
    }
    cJSON_AddBoolToObject(root, "pass", r->pass);
    return root;
}

