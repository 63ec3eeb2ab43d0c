/* column_report.c — the column design as JSON (cJSON) and as a table a crash engineer reads
 * at a glance: thicknesses, slenderness verdict (eq. 23), critical loads (eq. 17) and the
 * critical-load matching of eq. 24. */
#include "aems/column_report.h"

#include <cjson/cJSON.h>
#include <math.h>

/* A number, or null when it is not finite. */
static int add_num(cJSON *o, const char *key, double v)
{
    cJSON *n = isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
    return n && cJSON_AddItemToObject(o, key, n);
}

static int add_pair(cJSON *o, const char *key, const double v[2])
{
    cJSON *a = cJSON_CreateArray();
    if (!a || !cJSON_AddItemToObject(o, key, a))
        return (cJSON_Delete(a), 0);
    for (int j = 0; j < 2; j++) {
        cJSON *n = isfinite(v[j]) ? cJSON_CreateNumber(v[j]) : cJSON_CreateNull();
        if (!n || !cJSON_AddItemToArray(a, n))
            return (cJSON_Delete(n), 0);
    }
    return 1;
}

static const char *gauge_kind_name(int k)
{
    return k == AEMS_GAUGE_STEP ? "step" : k == AEMS_GAUGE_LIST ? "list" : "none";
}

static cJSON *member_json(const aems_member_result *m)
{
    cJSON *o = cJSON_CreateObject();
    if (!o)
        return NULL;
    int ok = cJSON_AddStringToObject(o, "name", m->name) &&
             cJSON_AddNumberToObject(o, "region", m->region) &&
             add_num(o, "b_m", m->b_m) && add_num(o, "h_m", m->h_m) && add_num(o, "l_m", m->l_m) &&
             cJSON_AddStringToObject(o, "axis", aems_axis_name(m->axis)) &&
             cJSON_AddNumberToObject(o, "count", (double)m->count) &&
             cJSON_AddBoolToObject(o, "sized", m->sized) &&
             add_num(o, "share", m->share) && add_num(o, "target_pcr_N", m->target_pcr_N) &&
             add_num(o, "t_m", m->t_m) && add_num(o, "t_snapped_m", m->t_snapped_m) &&
             add_num(o, "area_m2", m->area_m2) && add_num(o, "radius_m", m->radius_m) &&
             add_num(o, "slenderness", m->slenderness) &&
             add_num(o, "slenderness_limit", m->slenderness_limit) &&
             cJSON_AddBoolToObject(o, "intermediate", m->intermediate) &&
             add_num(o, "pcr_N", m->pcr_N) && add_num(o, "pcr_snapped_N", m->pcr_snapped_N) &&
             add_num(o, "area_snapped_m2", m->area_snapped_m2) &&
             add_num(o, "radius_snapped_m", m->radius_snapped_m) &&
             add_num(o, "slenderness_snapped", m->slenderness_snapped) &&
             add_num(o, "fp_share", m->fp_share) &&
             add_num(o, "fp_share_snapped", m->fp_share_snapped) &&
             add_num(o, "mass_kg", m->mass_kg) &&
             cJSON_AddNumberToObject(o, "iterations", m->iterations);
    cJSON *w = ok ? cJSON_AddArrayToObject(o, "warnings") : NULL;
    ok = ok && w;
    for (unsigned f = 1; ok && f <= AEMS_WARN_GAUGE_CLAMPED; f <<= 1)
        if (m->warnings & f) {
            cJSON *s = cJSON_CreateString(aems_column_warning_text(f));
            ok = s && cJSON_AddItemToArray(w, s);
        }
    if (!ok)
        return (cJSON_Delete(o), NULL);
    return o;
}

/* The eq. 24 values of one set of walls, into object o. */
static int matching_values_json(cJSON *o, const aems_matching_values *v)
{
    return add_num(o, "pcr2_over_pcr1", v->pcr2_over_pcr1) &&
           add_num(o, "deviation", v->deviation) && cJSON_AddBoolToObject(o, "pass", v->pass) &&
           add_num(o, "a2_over_a1", v->a2_over_a1) && add_num(o, "t2_over_t1", v->t2_over_t1) &&
           add_pair(o, "pcr_mean_N", v->pcr_mean_N) && add_pair(o, "pcr_total_N", v->pcr_total_N) &&
           add_pair(o, "a_mean_m2", v->a_mean_m2) && add_pair(o, "t_mean_m", v->t_mean_m);
}

cJSON *aems_column_to_json(const aems_column_input *in, const aems_column_result *r)
{
    cJSON *root = cJSON_CreateObject();
    if (!root)
        return NULL;
    const aems_material *mat = &in->material;
    int ok = cJSON_AddStringToObject(root, "section", aems_section_model_name(r->section)) != NULL;
    cJSON *t = ok ? cJSON_AddObjectToObject(root, "targets") : NULL;
    cJSON *m = t ? cJSON_AddObjectToObject(root, "material") : NULL;
    cJSON *g = m ? cJSON_AddObjectToObject(root, "gauge") : NULL;
    ok = ok && t && add_num(t, "fp1_N", r->fp_N[0]) && add_num(t, "fp2_N", r->fp_N[1]) &&
             m && add_num(m, "sy_Pa", mat->sy_Pa) && add_num(m, "su_Pa", mat->su_Pa) &&
             add_num(m, "e_Pa", mat->e_Pa) && add_num(m, "nu", mat->nu) &&
             add_num(m, "density_kg_per_m3", mat->density_kg_per_m3) && g &&
             cJSON_AddStringToObject(g, "kind", gauge_kind_name(in->gauge.kind)) &&
             cJSON_AddStringToObject(g, "round", in->gauge.round == AEMS_ROUND_UP
                                                     ? "up" : "nearest");
    if (ok && in->gauge.kind == AEMS_GAUGE_STEP)
        ok = add_num(g, "step_m", in->gauge.step_m);
    if (ok && in->gauge.kind == AEMS_GAUGE_LIST) {
        cJSON *l = cJSON_AddArrayToObject(g, "list_m");
        ok = l != NULL;
        for (size_t i = 0; ok && i < in->gauge.n_list && i < AEMS_GAUGE_LIST_MAX; i++) {
            cJSON *n = cJSON_CreateNumber(in->gauge.list_m[i]);
            ok = n && cJSON_AddItemToArray(l, n);
        }
    }
    cJSON *arr = ok ? cJSON_AddArrayToObject(root, "members") : NULL;
    ok = ok && arr;
    for (size_t i = 0; ok && i < r->n_members; i++) {
        cJSON *o = member_json(&r->members[i]);
        ok = o && cJSON_AddItemToArray(arr, o);
    }
    const aems_matching_result *mt = &r->matching;
    cJSON *mj = ok ? cJSON_AddObjectToObject(root, "matching") : NULL;
    cJSON *ex = mj ? cJSON_CreateObject() : NULL;
    ok = ok && mj && ex && matching_values_json(mj, &mt->snapped) &&
         add_num(mj, "fp2_over_fp1", mt->fp2_over_fp1) && add_num(mj, "tolerance", mt->tolerance) &&
         cJSON_AddBoolToObject(mj, "equal_counts", mt->equal_counts) &&
         matching_values_json(ex, &mt->exact) && add_num(ex, "fp2_over_fp1", mt->fp2_over_fp1);
    if (ex && !(ok && cJSON_AddItemToObject(mj, "exact", ex))) {
        cJSON_Delete(ex);
        ok = 0;
    }
    ok = ok && cJSON_AddBoolToObject(root, "all_intermediate", r->all_intermediate) &&
         cJSON_AddBoolToObject(root, "pass", r->pass);
    if (!ok)
        return (cJSON_Delete(root), NULL);
    return root;
}

static void matching_line(FILE *out, const char *label, const aems_matching_values *v,
                          const aems_matching_result *mt)
{
    fprintf(out,
            "%s P̄cr2/P̄cr1 = %.5f vs F̄p2/F̄p1 = %.5f: deviation %+.2f %% (tolerance %.2f %%) "
            "%s\n",
            label, v->pcr2_over_pcr1, mt->fp2_over_fp1, 100.0 * v->deviation,
            100.0 * mt->tolerance, v->pass ? "PASS" : "FAIL");
    fprintf(out, "    approximations: Ā*2/Ā*1 = %.5f, t̄2/t̄1 = %.5f; region totals Σ n P̄cr = "
                 "%.3f / %.3f kN\n",
            v->a2_over_a1, v->t2_over_t1, v->pcr_total_N[0] / 1e3, v->pcr_total_N[1] / 1e3);
}

int aems_column_print_table(FILE *out, const aems_column_input *in, const aems_column_result *r)
{
    const aems_material *mat = &in->material;
    fprintf(out, "column design (eqs. 17-23), section %s; Sy %.6g MPa, E %.6g GPa; targets "
                 "F̄p,1 = %.3f kN (region 1), F̄p,2 = %.3f kN (region 2)\n",
            aems_section_model_name(r->section), mat->sy_Pa / 1e6, mat->e_Pa / 1e9,
            r->fp_N[0] / 1e3, r->fp_N[1] / 1e3);
    if (in->gauge.kind == AEMS_GAUGE_STEP)
        fprintf(out, "gauge: step %.4g mm, %s\n", in->gauge.step_m * 1e3,
                in->gauge.round == AEMS_ROUND_UP ? "rounded up" : "nearest");
    else if (in->gauge.kind == AEMS_GAUGE_LIST)
        fprintf(out, "gauge: list of %zu thicknesses, %s\n", in->gauge.n_list,
                in->gauge.round == AEMS_ROUND_UP ? "rounded up" : "nearest");
    else
        fprintf(out, "gauge: none (t gauge = t exact)\n");
    fprintf(out, "\n%-8s %3s %3s %6s %6s %6s %6s %6s %9s %9s %7s %6s %7s %-12s %8s %8s %6s\n",
            "member", "reg", "n", "axis", "b", "h", "l", "mode", "t exact", "t gauge", "A*", "l/eps",
            "l/eps1", "verdict", "Pcr", "Pcr gg", "Fp");
    fprintf(out, "%-8s %3s %3s %6s %6s %6s %6s %6s %9s %9s %7s %6s %7s %-12s %8s %8s %6s\n", "",
            "", "", "", "[mm]", "[mm]", "[m]", "", "[mm]", "[mm]", "[mm2]", "[-]", "[-]", "",
            "[kN]", "[kN]", "[%]");
    for (size_t i = 0; i < r->n_members; i++) {
        const aems_member_result *m = &r->members[i];
        fprintf(out,
                "%-8s %3d %3ld %6s %6.1f %6.1f %6.3f %6s %9.5f %9.5f %7.1f %6.3f %7.3f %-12s "
                "%8.3f %8.3f %6.1f\n",
                m->name, m->region, m->count, aems_axis_name(m->axis), m->b_m * 1e3,
                m->h_m * 1e3, m->l_m, m->sized ? "sized" : "given", m->t_m * 1e3,
                m->t_snapped_m * 1e3, m->area_m2 * 1e6, m->slenderness, m->slenderness_limit,
                m->intermediate ? "intermediate" : "SLENDER", m->pcr_N / 1e3,
                m->pcr_snapped_N / 1e3, 100.0 * m->fp_share_snapped);
    }
    fprintf(out, "(Pcr gg: P̄cr with the gauge; Fp: share of the region's F̄p carried by the "
                 "n members with the gauge)\n\n");
    const aems_matching_result *mt = &r->matching;
    if (in->gauge.kind == AEMS_GAUGE_NONE) {
        matching_line(out, "matching (eq. 24):", &mt->snapped, mt);
    } else {
        matching_line(out, "matching (eq. 24), gauged walls:", &mt->snapped, mt);
        matching_line(out, "                   exact walls: ", &mt->exact, mt);
    }
    if (!mt->equal_counts)
        fprintf(out, "    note: the regions hold different numbers of columns; eq. 24 "
                     "compares mean member loads and assumes equal counts\n");
    for (size_t i = 0; i < r->n_members; i++)
        for (unsigned f = 1; f <= AEMS_WARN_GAUGE_CLAMPED; f <<= 1)
            if (r->members[i].warnings & f)
                fprintf(out, "warning: member %s: %s\n", r->members[i].name,
                        aems_column_warning_text(f));
    fprintf(out, "verdict: %s (%s; matching %s)\n", r->pass ? "PASS" : "FAIL",
            r->all_intermediate ? "every member an intermediate column"
                                : "a member is slender: global buckling",
            mt->pass ? "within tolerance" : "outside tolerance");
    return ferror(out) ? -1 : 0;
}
