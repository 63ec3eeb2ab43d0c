/* pipeline_internal.h — shared by the pipeline's writers (internal to aems). */
#ifndef AEMS_PIPELINE_INTERNAL_H
#define AEMS_PIPELINE_INTERNAL_H

#include <cjson/cJSON.h>

#include "aems/pipeline.h"

/* Every input of a design (SI, units in the key names). */
cJSON *aems_pipeline_inputs_json(const aems_design *d);

/* design.json: the column design input, members and matching (eqs. 16–24). */
cJSON *aems_pipeline_design_json(const aems_pipeline_result *r);

/* summary.json: stages, verdict, inputs, tuning, metrics, columns, mass balance, files. */
cJSON *aems_pipeline_summary_json(const aems_pipeline_result *r, const aems_pipeline_files *f);

/* The LMS time history as CSV text (header with units; fixed %.10g numbers). */
int aems_pipeline_history_csv(const aems_pipeline_result *r, char **out, size_t *len);

/* The crush tuning of the design as run (when it asks for it): springs s_j from the tubes,
 * members sized. Before the tune stage. */
int aems_pipeline_crush_tune(aems_pipeline_result *r, aems_error *err);

/* After the column stage: the crush check of the columns at the LMS closing speeds, and the
 * paper and crush tunings side by side (the other tuning computed here; its failure is a
 * note, never an error of the run). */
void aems_pipeline_crush_report(aems_pipeline_result *r);

/* The "crush" object of design.json (NULL when not checked). */
cJSON *aems_pipeline_crush_json(const aems_pipeline_result *r);

/* summary.json "spring_tunings": {"used": "paper"|"crush", "paper": {...}, "crush": {...}}. */
cJSON *aems_pipeline_tunings_json(const aems_pipeline_result *r);

/* The payload deceleration in g of a run's uniform a1 samples (lms->n_a1 of them,
 * non-finite samples as 0 g, as in the sweep), malloc'd; NULL when out of memory or empty. */
double *aems_pipeline_decel_g(const aems_lms_result *lms);

/* The sled pulse files of a run (docs/pulse.md): pulse.k, the LS-DYNA include of the raw
 * payload pulse at 0.1 ms in the LS-DYNA deck's units, and pulse.csv; both malloc'd. */
int aems_pipeline_pulse_files(const aems_pipeline_result *r, char **k, size_t *k_len,
                              char **csv, size_t *csv_len, aems_error *err);

/* The OLC (aems/pulse.h, CFC cfc_hz) of a run's uniform a1 samples starting at v0; out is
 * "not found" (olc_g NAN) when the run has fewer than 2 samples. Non-finite samples count
 * as 0 g, as in the sweep. AEMS_ENOMEM is the only error. */
int aems_pipeline_olc_of(const aems_lms_result *lms, double v0_m_per_s, double cfc_hz,
                         aems_olc_result *out, aems_error *err);

#endif
