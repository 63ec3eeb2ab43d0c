/* crush_report.c — the crush check of a design as JSON (cJSON) and as a table
 * (aems/crush_report.h). */
#include <math.h>
#include <stdio.h>

#include <cjson/cJSON.h>

#include "aems/crush_report.h"
#include "json_util.h"

int aems_crush_result_add_json(cJSON *o, const aems_crush_result *r, int has_length)
{
    if (!o || !r)
        return -1;
    cJSON_AddStringToObject(o, "mode", aems_crush_mode_name(r->mode));
    cJSON_AddBoolToObject(o, "mode_forced", r->mode_forced);
    json_add_num(o, "c_m", r->c_m);
    json_add_num(o, "c_over_t", r->c_over_t);
    cJSON_AddBoolToObject(o, "extrapolated", r->extrapolated);
    json_add_num(o, "flow_stress_Pa", r->flow_stress_Pa);
    json_add_num(o, "m0_N", r->m0_N);
    json_add_num(o, "pm_static_N", r->pm_static_N);
    json_add_num(o, "pm_dynamic_N", r->pm_dynamic_N);
    json_add_num(o, "pm_symmetric_N", r->pm_symmetric_N);
    json_add_num(o, "pm_mixed_N", r->pm_mixed_N);
    json_add_num(o, "pm_extensional_N", r->pm_extensional_N);
    json_add_num(o, "closing_speed_m_per_s", r->closing_speed_m_per_s);
    json_add_num(o, "strain_rate_per_s", r->strain_rate_per_s);
    json_add_num(o, "rate_factor", r->rate_factor);
    json_add_num(o, "fold_half_wavelength_m", r->fold_half_wavelength_m);
    json_add_num(o, "effective_crush_ratio", r->effective_crush_ratio);
    json_add_num(o, "fold_stroke_m", r->fold_stroke_m);
    json_add_num(o, "usable_stroke_m", has_length ? r->usable_stroke_m : NAN);
    json_add_num(o, "folds", has_length ? r->folds : NAN);
    return cJSON_GetObjectItemCaseSensitive(o, "folds") ? 0 : -1;
}

cJSON *aems_crush_check_to_json(const aems_crush_design_check *c)
{
    cJSON *root = cJSON_CreateObject();
    if (!root)
        return NULL;
    json_add_num(root, "tolerance", c->tolerance);
    cJSON *ms = cJSON_AddArrayToObject(root, "members");
    for (size_t i = 0; ms && i < c->n_members; i++) {
        const aems_crush_member_check *m = &c->members[i];
        cJSON *o = cJSON_CreateObject();
        if (!o || !cJSON_AddItemToArray(ms, o))
            break;
        cJSON_AddStringToObject(o, "name", m->name);
        cJSON_AddNumberToObject(o, "region", m->region);
        cJSON_AddNumberToObject(o, "count", (double)m->count);
        json_add_num(o, "t_m", m->t_m);
        aems_crush_result_add_json(o, &m->crush, 1);
        json_add_num(o, "pcr_N", m->pcr_N);
        json_add_num(o, "pcr_over_pm", m->pcr_over_pm);
        cJSON *b = cJSON_AddObjectToObject(o, "bending");
        if (b) {
            json_add_num(b, "plate_buckling_Pa", m->bending.plate_buckling_Pa);
            json_add_num(b, "fold_stress_Pa", m->bending.fold_stress_Pa);
            json_add_num(b, "p_fold_N", m->bending.p_fold_N);
            json_add_num(b, "slenderness", m->bending.slenderness);
            json_add_num(b, "p_global_N", m->bending.p_global_N);
            json_add_num(b, "ratio", m->bending.ratio);
            json_add_num(b, "critical_length_m", m->bending.critical_length_m);
            cJSON_AddBoolToObject(b, "bending_likely", m->bending.bending_likely);
        }
    }
    cJSON *rs = cJSON_AddArrayToObject(root, "regions");
    for (int j = 0; rs && j < 2; j++) {
        const aems_crush_region_check *g = &c->region[j];
        cJSON *o = cJSON_CreateObject();
        if (!o || !cJSON_AddItemToArray(rs, o))
            break;
        cJSON_AddNumberToObject(o, "region", j + 1);
        json_add_num(o, "closing_speed_m_per_s", g->closing_speed_m_per_s);
        json_add_num(o, "fp_N", g->fp_N);
        json_add_num(o, "fs_N", g->fs_N);
        json_add_num(o, "sum_pcr_N", g->sum_pcr_N);
        json_add_num(o, "sum_pm_static_N", g->sum_pm_static_N);
        json_add_num(o, "sum_pm_dynamic_N", g->sum_pm_dynamic_N);
        json_add_num(o, "fs_deviation", g->fs_deviation);
        json_add_num(o, "implied_s", g->implied_s);
        json_add_num(o, "lc_m", g->lc_m);
        json_add_num(o, "usable_stroke_m", g->usable_stroke_m);
        json_add_num(o, "e_J", g->e_J);
        json_add_num(o, "e_tubes_J", g->e_tubes_J);
        cJSON_AddBoolToObject(o, "force_ok", g->force_ok);
        cJSON_AddBoolToObject(o, "stroke_ok", g->stroke_ok);
    }
    cJSON *ws = cJSON_AddArrayToObject(root, "warnings");
    for (int k = 0; ws && k < c->n_warnings; k++)
        cJSON_AddItemToArray(ws, cJSON_CreateString(c->warnings[k]));
    if (!ms || !rs || !ws) {
        cJSON_Delete(root);
        return NULL;
    }
    return root;
}

cJSON *aems_crush_tuned_to_json(const aems_crush_tuned *t)
{
    cJSON *o = cJSON_CreateObject();
    if (!o)
        return NULL;
    cJSON_AddNumberToObject(o, "iterations", t->iterations);
    cJSON_AddBoolToObject(o, "converged", t->converged);
    const double s[2] = {t->lms.spring[0].s, t->lms.spring[1].s};
    cJSON_AddItemToObject(o, "closing_speeds_m_per_s", cJSON_CreateDoubleArray(t->v_m_per_s, 2));
    cJSON_AddItemToObject(o, "s", cJSON_CreateDoubleArray(s, 2));
    cJSON_AddItemToObject(o, "energy_residual_rel",
                          cJSON_CreateDoubleArray(t->energy_residual_rel, 2));
    cJSON *tm = cJSON_AddObjectToObject(o, "t_m");
    for (size_t i = 0; tm && i < t->columns.n_members; i++)
        json_add_num(tm, t->columns.members[i].name, t->t_m[i]);
    return o;
}

int aems_crush_print_table(FILE *out, const aems_crush_design_check *c)
{
    int bad = 0;
    bad |= fprintf(out, "\ncrush model (Abramowicz & Jones mean crushing force, docs/crush-model.md):\n"
                        "%-8s %3s %5s %7s %-11s %7s %9s %9s %7s %8s %9s %8s %8s\n",
                   "member", "reg", "count", "t mm", "mode", "C/t", "Pm kN", "Pm,dyn kN",
                   "H mm", "rate 1/s", "stroke mm", "Pcr/Pm", "l_cr m") < 0;
    for (size_t i = 0; i < c->n_members; i++) {
        const aems_crush_member_check *m = &c->members[i];
        bad |= fprintf(out, "%-8s %3d %5ld %7.3f %-11s %7.1f%s %9.3f %9.3f %7.2f %8.2f %9.1f %8.3f %7.2f%s\n",
                       m->name, m->region, m->count, m->t_m * 1e3,
                       aems_crush_mode_name(m->crush.mode), m->crush.c_over_t,
                       m->crush.extrapolated ? "*" : " ", m->crush.pm_static_N / 1e3,
                       m->crush.pm_dynamic_N / 1e3, m->crush.fold_half_wavelength_m * 1e3,
                       m->crush.strain_rate_per_s, m->crush.usable_stroke_m * 1e3,
                       m->pcr_over_pm, m->bending.critical_length_m,
                       m->bending.bending_likely ? "!" : " ") < 0;
    }
    if (c->any_bending)
        bad |= fprintf(out, "  ! l > l_cr: the column buckles globally (eq. 21) before its first "
                            "fold forms\n") < 0;
    if (c->any_extrapolated)
        bad |= fprintf(out, "  * C/t outside the tested %g..%g: the laws are extrapolated\n",
                       AEMS_CRUSH_CT_TESTED_MIN, AEMS_CRUSH_CT_TESTED_MAX) < 0;
    for (int j = 0; j < 2; j++) {
        const aems_crush_region_check *g = &c->region[j];
        bad |= fprintf(out,
                       "region %d (V %.3f m/s): sum n Pm,dyn %.2f kN vs F̄s,%d %.2f kN (%+.1f %%, %s); "
                       "implied s %.3f; usable stroke %.1f mm vs Lc%d %.1f mm (%s); "
                       "tubes absorb %.2f kJ vs E%d %.2f kJ\n",
                       j + 1, g->closing_speed_m_per_s, g->sum_pm_dynamic_N / 1e3, j + 1,
                       g->fs_N / 1e3, 100.0 * g->fs_deviation, g->force_ok ? "ok" : "MISS",
                       g->implied_s, g->usable_stroke_m * 1e3, j + 1, g->lc_m * 1e3,
                       g->stroke_ok ? "ok" : "SHORT", g->e_tubes_J / 1e3, j + 1,
                       g->e_J / 1e3) < 0;
    }
    for (int k = 0; k < c->n_warnings; k++)
        bad |= fprintf(out, "warning: %s\n", c->warnings[k]) < 0;
    return bad ? -1 : 0;
}

int aems_crush_print_tuned(FILE *out, const aems_crush_tuned *t)
{
    return fprintf(out, "crush tuning: %d iteration(s)%s, closing speeds V1 %.4f m/s, V2 %.4f m/s, "
                        "s1 %.4f, s2 %.4f (springs = the tubes' envelopes)\n",
                   t->iterations, t->converged ? "" : " (NOT settled)", t->v_m_per_s[0],
                   t->v_m_per_s[1], t->lms.spring[0].s, t->lms.spring[1].s) < 0 ? -1 : 0;
}
