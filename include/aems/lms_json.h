/* aems — the JSON form of the LMS stage's structs (cJSON), one serializer per struct: the
 * same objects appear in `aems lms --json`, summary.json and the sweep JSON (issue 11).
 * Keys carry their units (docs/lms-model.md "JSON"); a time that never happens is null.
 * Each returns a new tree (the caller owns it: cJSON_Delete) or NULL when out of memory. */
#ifndef AEMS_LMS_JSON_H
#define AEMS_LMS_JSON_H

#include "aems/lms.h"

#ifdef __cplusplus
extern "C" {
#endif

struct cJSON;

/* The case: v0_m_per_s, m1_kg, rho, gamma, r, e, v_lock_m_per_s, t_end_s, k1/k2 {lc_m, p,
 * q, s}. */
struct cJSON *aems_lms_case_json(const aems_lms_case *c);

/* The tuning (eqs. 5–10): m1_kg, m2_kg, m_kg, ke0_J, e_total_J, per spring j e<j>_J,
 * fs<j>_N, fp<j>_N, k<j>_N_per_m, dp<j>_m, ds<j>_m, b<j>_N_per_m, and fp2_over_fp1. */
struct cJSON *aems_lms_tuning_json(const aems_lms_tuning *t);

/* The metrics: x1_max_m, d1/d2_max_m, peak_decel_g, t_peak_decel_s, t_yield1/2_s,
 * t_full1/2_s, t_v1_zero_s, ke_end_J, work1/2_J, stored1/2_J, absorbed1/2_J, impact_loss_J,
 * impact_dv1_m_per_s, n_impacts, energy_balance_rel, engine_rebound_m, olc_g (null when
 * not computed or not reached), crash_mode "CM1" or
 * "CM2". */
struct cJSON *aems_lms_metrics_json(const aems_lms_metrics *m);

/* The solver: steps, rhs_evals, root_evals, events, reinits, rtol and method ("Adams",
 * "BDF", "Taylor") of the options o the run used. */
struct cJSON *aems_lms_solver_json(const aems_lms_stats *s, const aems_lms_options *o);

/* The events: an array of {t_s, spring, from, to, impact_loss_J}. */
struct cJSON *aems_lms_events_json(const aems_lms_event *e, size_t n);

#ifdef __cplusplus
}
#endif
#endif
