/* aems — the whole pipeline of `aems run` (issue 4):
 *   design → sweep (when the design gives ranges; chooses r and γ, paper §3.1) → tune
 *   (eqs. 5–10) → simulate (LMS, eqs. 1–14) → column design (eqs. 16–23) → matching (eq. 24)
 *   → mesh → FE decks → report.
 * Each stage is a library call with plain structs; the pipeline only maps the design onto
 * each stage's input and keeps every result. A stage that is not in this build is recorded
 * as missing (and shown so in the report), never faked.
 *
 * Two steps, so that a run writes nothing until everything is computed:
 *   aems_pipeline_compute()  runs every stage in memory (no file is touched);
 *   aems_pipeline_write()    renders every output into a staging folder inside OUTDIR, then
 *                            renames each file into OUTDIR. A failed or killed run leaves
 *                            no half-written file under a final name and leaves the previous
 *                            run's files as they were until they are replaced whole. */
#ifndef AEMS_PIPELINE_H
#define AEMS_PIPELINE_H

#include <stddef.h>

#include "aems/column.h"
#include "aems/crush.h"
#include "aems/design.h"
#include "aems/error.h"
#include "aems/lms.h"
#include "aems/mesh.h"
#include "aems/sweep.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum aems_stage_id {
    AEMS_STAGE_SWEEP = 0,
    AEMS_STAGE_TUNE,
    AEMS_STAGE_SIMULATE,
    AEMS_STAGE_COLUMNS,
    AEMS_STAGE_MATCHING,
    AEMS_STAGE_MESH,
    AEMS_STAGE_DECKS,
    AEMS_STAGE_VERIFY,
    AEMS_STAGE_COUNT
} aems_stage_id;

typedef enum aems_stage_state {
    AEMS_STAGE_DONE = 0,     /* ran and produced its result */
    AEMS_STAGE_SKIPPED = 1,  /* not asked for (no sweep ranges, verify not requested) */
    AEMS_STAGE_MISSING = 2,  /* not part of this build yet (the note names the issue) */
    AEMS_STAGE_FAILED = 3,   /* ran and failed: the note holds the message */
    AEMS_STAGE_BLOCKED = 4   /* not run because a stage it needs did not run */
} aems_stage_state;

typedef struct aems_stage_status {
    int state;               /* aems_stage_state */
    char note[AEMS_ERROR_MSG_MAX];
} aems_stage_status;

/* "sweep", "tune", ... and "done", "skipped", "missing", "failed", "blocked". */
const char *aems_stage_name(int stage);
const char *aems_stage_state_name(int state);

/* One spring tuning of the design, for the side-by-side comparison of the paper and the crush
 * tuning (docs/crush-model.md): the same r, γ, V0, masses, Lc, p, q. */
typedef struct aems_tuning_side {
    int available;               /* 0: not computed (note says why) */
    char note[256];
    double fp_N[2], fs_N[2], s[2];
    size_t n_members;
    double t_m[AEMS_COLUMN_MAX_MEMBERS];     /* exact walls (given or sized) */
    double t_snapped_m[AEMS_COLUMN_MAX_MEMBERS];
    double fs_tubes_N[2];        /* Σ n Pm,dyn of the gauged walls */
    int crash_mode;              /* 1 CM1, 2 CM2 */
    double x1_max_m, peak_decel_g;
    int matching_pass;
    int iterations;              /* crush tuning: LMS rounds until the speeds settled */
} aems_tuning_side;

/* Everything one run computed. Initialise with aems_pipeline_result_init, free with
 * aems_pipeline_result_free. */
typedef struct aems_pipeline_result {
    aems_design design;          /* as run: r and γ (ρ, V0) replaced by the chosen point */
    aems_stage_status stage[AEMS_STAGE_COUNT];
    aems_sweep_result sweep;     /* when swept */
    aems_sweep_rules sweep_rules;
    aems_lms_tuning tuning;
    aems_lms_result lms;         /* history, events, metrics (when simulated) */
    double *decel_cfc_g;         /* payload deceleration, SAE J211 CFC (criteria class) */
    size_t n_decel_cfc;          /*   filtered, sampled at k * decel_dt_s (owned) */
    double decel_dt_s;
    double decel_cfc_peak_g;     /* its peak, and the 3 ms clip (FMVSS 208) */
    double decel_clip3ms_g;
    aems_column_input column_in;
    aems_column_result columns;
    aems_fe_input fe_in;         /* the FE model input (from the LMS case and the columns) */
    aems_mesh *mesh;             /* owned; NULL when the mesh stage did not run */
    aems_fe_mass_balance mass;   /* when the mesh exists (paper Table 3) */
    long mesh_nodes, mesh_elements;
    int verdict_pass;            /* columns all intermediate and matching within tolerance */
    int error_line;              /* design-file line of the element an AEMS_EDESIGN names */
    char verdict[AEMS_ERROR_MSG_MAX];
    /* --- additive fields (issue 13) --- */
    int crush_tuned;             /* 1: the springs are the tubes' envelopes (crush tuning) */
    aems_crush_tuned crush_tuning; /* when crush_tuned */
    int crush_checked;           /* 1 when `crush` holds the crush check of the columns */
    aems_crush_design_check crush; /* the tubes against the springs, at the LMS closing speeds */
    aems_tuning_side tunings[2]; /* [0] paper, [1] crush: side by side */
} aems_pipeline_result;

void aems_pipeline_result_init(aems_pipeline_result *r);
void aems_pipeline_result_free(aems_pipeline_result *r);

/* Run every stage of the design in memory. Returns AEMS_OK when the pipeline ran to the end
 * (stages may be missing or the matching verdict may fail: see r->stage, r->verdict_pass);
 * AEMS_EDESIGN when the design cannot be realised (a section that carries no thickness, a
 * slender member, structure heavier than its LMS mass: nothing should be written; the
 * message names the member and r->error_line its <member> line); another negative status
 * when the design is unusable or a stage failed (the message names stage and cause). */
int aems_pipeline_compute(const aems_design *d, aems_pipeline_result *r, aems_error *err);

/* ---- the design mapped onto each stage's input (also for `aems design/sweep/export
 * DESIGN`) ---- */

/* The column-design input (eqs. 16–24) of a design, with the targets F̄p,1 and F̄p,2 of the
 * tuning t (aems_lms_tune of the design's case); t may be NULL: the targets are left 0 for
 * the caller to fill. */
void aems_pipeline_column_input(const aems_design *d, const aems_lms_tuning *t,
                                aems_column_input *in);

/* The FE model input: LMS masses and V0, the members at their gauge thickness (c), the
 * design's material with the plastic curve Sy (0) → Su (0.2, 1.0), element size, gap,
 * t_end and deck units. AEMS_EINVAL for an unknown unit system. */
int aems_pipeline_fe_input(const aems_design *d, const aems_lms_tuning *t,
                           const aems_column_result *c, aems_fe_input *in, aems_error *err);

/* The sweep configuration of a design: the case as base, one grid per swept axis, the
 * criteria as rules, the integration options. The grids are allocated: release them with
 * aems_sweep_grid_free (r, gamma, rho, v0). */
int aems_pipeline_sweep_config(const aems_design *d, aems_sweep_config *cfg, aems_error *err);

/* The files a run writes, in the order they are committed. */
#define AEMS_PIPELINE_MAX_FILES 48
typedef struct aems_pipeline_files {
    size_t n;
    char name[AEMS_PIPELINE_MAX_FILES][64]; /* file names inside OUTDIR */
} aems_pipeline_files;

/* Write every output of a computed run into outdir (created if missing): summary.json,
 * design.json, lms_history.csv, sweep.csv (when swept), the decks, report.html, report.md.
 * Re-running the same design gives byte-identical files (no time stamps, fixed number
 * formats). files (nullable) receives the list. */
int aems_pipeline_write(const aems_pipeline_result *r, const char *outdir,
                        aems_pipeline_files *files, aems_error *err);

#ifdef __cplusplus
}
#endif
#endif
