/* aems — reports of the crush stage: the "crush" JSON object of `aems design --json` (and
 * design.json) and the readable member/region table, so that the CLI and the pipeline print
 * the same thing. Keys and units: docs/crush-model.md. */
#ifndef AEMS_CRUSH_REPORT_H
#define AEMS_CRUSH_REPORT_H

#include <stdio.h>

#include "aems/crush.h"

#ifdef __cplusplus
extern "C" {
#endif

struct cJSON;

/* {"tolerance", "members"[] (name, region, count, t_m, then the member's crush result as
 * aems_crush_result_add_json writes it, then pcr_N, pcr_over_pm, bending{}), "regions"[] (region,
 * closing_speed_m_per_s, fp_N, fs_N, sum_pcr_N, sum_pm_static_N, sum_pm_dynamic_N,
 * fs_deviation, implied_s, lc_m, usable_stroke_m, e_J, e_tubes_J, force_ok, stroke_ok),
 * "warnings"[]}. NULL if out of memory. */
struct cJSON *aems_crush_check_to_json(const aems_crush_design_check *c);

/* The one serialiser of a crush result (issue 11 item 4): adds to o the keys mode,
 * mode_forced, c_m, c_over_t, extrapolated, flow_stress_Pa, m0_N, pm_static_N, pm_dynamic_N,
 * pm_symmetric_N, pm_mixed_N, pm_extensional_N, closing_speed_m_per_s, strain_rate_per_s,
 * rate_factor, fold_half_wavelength_m, effective_crush_ratio, fold_stroke_m, usable_stroke_m
 * and folds (the last two null when has_length is 0: no member length was given). Used by
 * `aems crush --json` and by each member of aems_crush_check_to_json. 0, or -1 when out of
 * memory. */
int aems_crush_result_add_json(struct cJSON *o, const aems_crush_result *r, int has_length);

/* The crush tuning's extra facts: {"iterations", "converged", "closing_speeds_m_per_s"[2],
 * "s"[2], "energy_residual_rel"[2], "t_m"{name: t}}. */
struct cJSON *aems_crush_tuned_to_json(const aems_crush_tuned *t);

/* One line: iterations, settled or not, closing speeds, s1, s2. 0 or −1. */
int aems_crush_print_tuned(FILE *out, const aems_crush_tuned *t);

/* Member table (mm, kN) and region lines (kN, mm, kJ), then the warnings. 0 or −1. */
int aems_crush_print_table(FILE *out, const aems_crush_design_check *c);

#ifdef __cplusplus
}
#endif
#endif
