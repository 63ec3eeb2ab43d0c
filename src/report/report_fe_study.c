/* report_fe_study.c — fe_report.html of `aems fe OUT` on a member-crush or mesh-study folder
 * (issue 16 items 4 and 5, docs/fe-study.md): the member crush table (first force peak
 * against P̄cr, eq. 17; mean crushing force against Pm,dyn and the member's share of F̄s,j)
 * and the mesh-study table (region mean forces and energy split per element size). */
#include "aems/fe_study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_internal.h"

static void member_table(const aems_member_crush_set *mc, rpt_table *t)
{
    snprintf(t->id, sizeof t->id, "table-member-crush");
    snprintf(t->title, sizeof t->title, "Member crush tests (FE against the crush model)");
    static const char *const h[] = {"member", "region", "V (m/s)", "mass (kg)",
                                    "first peak FE (kN)", "P̄cr eq. 17 (kN)", "peak / P̄cr",
                                    "mean FE (kN)", "Pm,dyn (kN)", "mean / Pm,dyn",
                                    "F̄s,j share (kN)", "mean / F̄s,j share",
                                    "mean section force (kN, secforc)", "results"};
    t->n_cols = sizeof h / sizeof h[0];
    for (size_t k = 0; k < t->n_cols; k++)
        snprintf(t->head[k], RPT_CELL, "%s", h[k]);
    for (size_t i = 0; i < mc->n && t->n_rows < RPT_MAX_ROWS; i++) {
        const aems_member_crush_fe *m = &mc->m[i];
        char (*c)[RPT_CELL] = t->cell[t->n_rows];
        t->row_class[t->n_rows++] = m->has_results ? 0 : 2;
        snprintf(c[0], RPT_CELL, "%s", m->deck.name);
        snprintf(c[1], RPT_CELL, "%d", m->deck.region);
        rpt_num_cell(c[2], m->deck.closing_speed_m_per_s, "%.3f");
        rpt_num_cell(c[3], m->deck.mass_kg, "%.1f");
        rpt_num_cell(c[4], m->peak_N * 1e-3, "%.2f");
        rpt_num_cell(c[5], m->deck.pcr_N * 1e-3, "%.2f");
        rpt_num_cell(c[6], m->peak_over_pcr, "%.3f");
        rpt_num_cell(c[7], m->mean_N * 1e-3, "%.2f");
        rpt_num_cell(c[8], m->deck.pm_dynamic_N * 1e-3, "%.2f");
        rpt_num_cell(c[9], m->mean_over_pm, "%.3f");
        rpt_num_cell(c[10], m->deck.fs_share_N * 1e-3, "%.2f");
        rpt_num_cell(c[11], m->mean_over_fs_share, "%.3f");
        rpt_num_cell(c[12], m->section_mean_N * 1e-3, "%.2f");
        snprintf(c[13], RPT_CELL, "%s", m->has_results ? m->solver : "not run");
    }
}

static void study_table(const aems_mesh_study_set *ms, rpt_table *t)
{
    snprintf(t->id, sizeof t->id, "table-mesh-study");
    snprintf(t->title, sizeof t->title, "Mesh study (change to the next finer size; %.0f %% "
             "wanted)", 100 * AEMS_MESH_STUDY_TOL);
    static const char *const h[] = {"folder", "element size (mm)", "shells",
                                    "region 1 mean force (kN)", "region 2 mean force (kN)",
                                    "energy share region 2 (%)", "change to finer (%)",
                                    "wall time per ms (s)"};
    t->n_cols = sizeof h / sizeof h[0];
    for (size_t k = 0; k < t->n_cols; k++)
        snprintf(t->head[k], RPT_CELL, "%s", h[k]);
    for (size_t i = 0; i < ms->n && t->n_rows < RPT_MAX_ROWS; i++) {
        const aems_mesh_study_fe *z = &ms->s[i];
        char (*c)[RPT_CELL] = t->cell[t->n_rows];
        t->row_class[t->n_rows++] = !z->has_results ? 2
                                    : z->change_to_finer < AEMS_MESH_STUDY_TOL ? 1 : 0;
        snprintf(c[0], RPT_CELL, "%s", z->size.folder);
        rpt_num_cell(c[1], z->size.element_size_m * 1e3, "%.3f");
        snprintf(c[2], RPT_CELL, "%ld", z->size.elements);
        rpt_num_cell(c[3], z->mean_force_N[0] * 1e-3, "%.2f");
        rpt_num_cell(c[4], z->mean_force_N[1] * 1e-3, "%.2f");
        rpt_num_cell(c[5], z->energy_share2 * 100, "%.2f");
        rpt_num_cell(c[6], z->change_to_finer * 100, "%.2f");
        rpt_num_cell(c[7], z->wall_s_per_ms, "%.3g");
    }
}

int aems_report_fe_study_html(const char *dir, const aems_member_crush_set *mc,
                              const aems_mesh_study_set *ms, char **out, size_t *len,
                              aems_error *err)
{
    rpt_table *t = calloc(2, sizeof *t);
    if (!t)
        return aems_error_set(err, AEMS_ENOMEM, "fe_report.html: out of memory");
    member_table(mc, &t[0]);
    if (ms->present)
        study_table(ms, &t[1]);
    char intro[400];
    if (ms->present && isfinite(ms->converged_size_m))
        snprintf(intro, sizeof intro, "Mesh study: from %.3f mm on, a refinement changes the "
                 "region mean forces and the energy split by less than %.0f %%.",
                 ms->converged_size_m * 1e3, 100 * AEMS_MESH_STUDY_TOL);
    else if (ms->present)
        snprintf(intro, sizeof intro, "Mesh study: no size whose refinement changes the region "
                 "mean forces and the energy split by less than %.0f %% (or sizes not run).",
                 100 * AEMS_MESH_STUDY_TOL);
    else
        snprintf(intro, sizeof intro, "Member crush tests: %zu of %zu decks have results.",
                 mc->n_results, mc->n);
    int rc = rpt_tables_page("aems fe: member crush tests and mesh study", intro, dir, t,
                             ms->present ? 2 : 1, out, len, err);
    free(t);
    return rc;
}
