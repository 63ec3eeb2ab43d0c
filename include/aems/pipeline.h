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

#include "aems/budget.h"
#include "aems/column.h"
#include "aems/crush.h"
#include "aems/design.h"
#include "aems/error.h"
#include "aems/fe_study.h"
#include "aems/export.h"
#include "aems/feresults.h"
#include "aems/layout.h"
#include "aems/lms.h"
#include "aems/mesh.h"
#include "aems/pulse.h"
#include "aems/sweep.h"
#include "aems/verify.h"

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
    /* --- additive fields (issue 14) --- */
    aems_olc_result olc;         /* the OLC of the payload pulse (CFC 180; lms.metrics.olc_g) */
} aems_pipeline_result;

void aems_pipeline_result_init(aems_pipeline_result *r);

/* Point a stage's error about a member or a design element (err's subject) at its line of
 * d's design file, so that it prints as FILE:LINE: error:. Returns the line, 0 when the
 * error has no subject, the design is built in, or the element is not in the file. */
int aems_pipeline_locate(const aems_design *d, aems_error *err);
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

/* What `aems run` of design d needs (aems/budget.h): the sweep when the design sweeps, then
 * the single run with its held history and 10 kHz record. Check it with aems_budget_check
 * before aems_pipeline_compute. AEMS_EINVAL when the sweep's grids cannot be built. */
int aems_pipeline_estimate(const aems_design *d, aems_budget_estimate *e, aems_error *err);

/* aems_budget_check of design d's estimate e, with the error put at the design element
 * that drives it (FILE:LINE: the <history-interval> when the held history dominates the
 * memory, else the <sweep> of a swept design, else <t-end>). */
int aems_pipeline_budget_check_design(const aems_design *d, const aems_budget_estimate *e,
                                      const aems_budget *b, aems_error *err);

/* The same for `aems lms` (one run of case c with options o; streamed: its history goes to
 * a file as it is made) and `aems sweep` (cfg), and the check of an estimate against a
 * budget (aems_budget_check) before the command runs. */
void aems_pipeline_estimate_lms(const aems_lms_case *c, const aems_lms_options *o, int crush,
                                int streamed, aems_budget_estimate *e);
void aems_pipeline_estimate_sweep(const aems_sweep_config *cfg, aems_budget_estimate *e);
int aems_pipeline_budget_check(const aems_budget_estimate *e, const aems_budget *b,
                               aems_error *err);

/* The sweep configuration of a design: the case as base, one grid per swept axis, the
 * criteria as rules, the integration options. The grids are allocated: release them with
 * aems_sweep_grid_free (r, gamma, rho, v0). */
int aems_pipeline_sweep_config(const aems_design *d, aems_sweep_config *cfg, aems_error *err);

/* ---- the built-in case (the paper's validation case, Tables 4 and 5) as each stage's
 * input. aems_design_default (src/design/design_default.c) is its only definition; these
 * derive from it through the same mappings as aems run (tests/test_pipeline.c checks that
 * examples/paper-validation.xml loads to the same design). ---- */

/* The LMS case of the built-in design (Table 4: V0 10, m1 820, rho 0.25, Lc 0.35/0.75,
 * p 0.01/0.02, q 0.015/0.025, s 3/3, gamma 1.2, r 1.6) with e = 0.5, v_lock 1e-5 and
 * t_end 0.2 s. */
void aems_lms_case_validation(aems_lms_case *c);

/* The column input of the built-in design (aems_pipeline_column_input: Table 5 geometry,
 * b 0.09 m, h 0.15 m, C 1, η 1, count 1, the paper steel, section `thin`, axis `strong`,
 * tolerance 1 %) to be sized: no thickness given, no gauge snapping, region 1 split 5/9 :
 * 4/9 (as Table 5's walls 1.5 : 1.2 mm are) and region 2 evenly. fp_N is NAN: the caller
 * sets it from aems_lms_tuning. */
void aems_column_input_validation(aems_column_input *in);

/* The built-in design's steel as the column stage's material (Sy 180 MPa and E 210 GPa of
 * Table 5; Su 300 MPa, ν 0.3, 7850 kg/m³ of a mild deep-drawing steel). */
void aems_material_paper_steel(aems_material *m);

/* As aems_column_input_validation, with the built-in design's walls given (Table 5: 1.5,
 * 1.2, 1.0, 1.0 mm): the forward check of the paper's FE design. */
void aems_column_input_table5(aems_column_input *in);

/* The FE model input of the built-in design (aems_pipeline_fe_model: its walls as given,
 * Table 5's 1.5/1.2/1.0/1.0 mm, on its 0.05 mm gauge): m1 820 kg, m2 = 0.25 m1, V0 10 m/s, the design's steel (plastic curve
 * 0 -> 180 MPa, 0.2 -> 300 MPa, 1.0 -> 300 MPa), element size 0.01 m, gap 1 mm,
 * t_end 0.2 s, title "Paper validation case (Tables 4 and 5)". */
void aems_fe_input_default(aems_fe_input *in);

/* The element size of a design that gives none (issue 16): 5 elements per fold
 * half-wavelength H of the member with the shortest H, floored to 0.1 mm; name (nullable)
 * receives that member. */
double aems_pipeline_fold_element_size(const aems_fe_input *in, const char **name);

/* ---- the steps: aems_pipeline_compute runs them in order, and every command of the CLI
 * (src/cli/) runs the ones it needs (docs/architecture.md) ---- */

/* 1. The design: the file at path (diags, nullable, receives every problem with its line),
 * or the built-in paper validation case (aems_design_default) when path is NULL. */
int aems_pipeline_load(const char *path, aems_design *d, aems_design_diags *diags,
                       aems_error *err);

/* 2. The LMS stage of one case: tune (eqs. 5–10) and simulate (eqs. 1–14). AEMS_EINVAL for
 * a case or options it cannot run (the message names the field). */
int aems_pipeline_lms(const aems_lms_case *c, const aems_lms_options *o, aems_lms_result *r,
                      aems_error *err);

/* 2b. The same with the history as CSV on csv (`aems lms --csv`): the rows of
 * aems_lms_history_write_csv, streamed through a spool file while the run goes (o's history
 * options are replaced: history on, the 10 kHz a1 record for the CFC 60 column) and written
 * after it, so the history is never held (r->n_history stays 0). AEMS_EIO when the spool or
 * csv cannot be written. */
int aems_pipeline_lms_csv(const aems_lms_case *c, const aems_lms_options *o,
                          aems_lms_result *r, FILE *csv, aems_error *err);

/* 3. The sweep of r and γ (ρ, V0) and the choice of r and γ (paper §3.1). Its configuration
 * comes from a design (aems_pipeline_sweep_config) or is the paper's Table 2 study
 * (aems_sweep_config_preliminary). */
int aems_pipeline_sweep(const aems_sweep_config *cfg, aems_sweep_result *res, aems_error *err);

/* 4. The columns: tune the case c (t, nullable, receives the tuning), set in->fp_N to its
 * F̄p,1 and F̄p,2, size or evaluate the members (eqs. 16–23) and check the matching
 * (eq. 24). Returns the column design's status (AEMS_EDESIGN: a slender member; AEMS_EINVAL:
 * a member that cannot carry its load); verdict (nullable) receives the verdict, code
 * AEMS_OK when the design passes. */
int aems_pipeline_columns(const aems_lms_case *c, aems_column_input *in, aems_lms_tuning *t,
                          aems_column_result *out, aems_error *verdict, aems_error *err);

/* 5. The FE model input of a design as `aems run` builds it: tune, columns (the design's
 * r and γ, not swept), aems_pipeline_fe_input. */
int aems_pipeline_fe_model(const aems_design *d, aems_fe_input *in, aems_error *err);

/* A layout by built-in name, or an XML file (a name ending in .xml or holding a '/'). */
int aems_pipeline_layout(const char *name_or_file, aems_layout *l, aems_error *err);

/* The members of in fitted to a layout: each member's count is the number of its instances
 * in the layout (a mirrored tube counts 2), members the layout does not place are dropped. */
void aems_pipeline_fit_layout(aems_fe_input *in, const aems_layout *l);

/* 6. The shell mesh of in on a layout and its mass balance (paper Table 3); *mesh is the
 * caller's (aems_mesh_free). */
int aems_pipeline_mesh(const aems_fe_input *in, const aems_layout *l, aems_mesh **mesh,
                       aems_fe_mass_balance *mass, aems_error *err);

/* 7. The decks of the formats (AEMS_FORMAT_* bits) streamed from the mesh into dir (which
 * exists); o may be NULL (the embedded templates). */
int aems_pipeline_decks(const aems_mesh *m, const char *dir, unsigned formats,
                        const aems_export_options *o, aems_error *err);

/* 8. CalculiX on the verification decks in dir (include/aems/verify.h). */
int aems_pipeline_verify(const char *dir, const aems_verify_options *o, aems_verify_report *r,
                         aems_error *err);

/* 9. The crush model (include/aems/crush.h, docs/crush-model.md): one tube at closing speed
 * v (`aems crush`). */
int aems_pipeline_crush(const aems_crush_member *m, const aems_crush_options *o, double v,
                        aems_crush_result *r, aems_error *err);

/* The crush model's settings of design d (<crush>: tolerance, rate constants D and q; auto
 * mode, flow ultimate). */
void aems_pipeline_crush_options(const aems_design *d, aems_crush_design_options *o);

/* The crush model of a sized column design against the LMS springs, with the settings of
 * design d (aems_pipeline_crush_options); v: each region's closing speed. */
int aems_pipeline_crush_check(const aems_design *d, const aems_column_input *in,
                              const aems_column_result *cr, const aems_lms_case *c,
                              const aems_lms_tuning *t, const double v_m_per_s[2],
                              aems_crush_design_check *out, aems_error *err);

/* The crush check as part of design d's verdict (<crush><verdict>): AEMS_OK, or
 * AEMS_EDESIGN with the reason in verdict (nullable). */
int aems_pipeline_crush_verdict(const aems_design *d, const aems_crush_design_check *c,
                                aems_error *verdict);

/* The crush tuning of case c with the columns in (springs that are their tubes'
 * envelopes); the design d gives the LMS options (rtol, method). AEMS_EINVAL for a case
 * that cannot be tuned. */
int aems_pipeline_crush_springs(const aems_design *d, const aems_lms_case *c,
                             const aems_column_input *in, aems_crush_tuned *out,
                             aems_error *err);

/* 10. FE results read back (include/aems/feresults.h, `aems fe`): run OpenRadioss on the
 * decks in dir (o found by aems_openradioss_find; progress a FILE * or NULL), read dir's
 * results, write fe.json, fe_history.csv and fe_report.html. */
int aems_pipeline_openradioss(const aems_openradioss *o, const char *dir, int threads,
                              void *progress, aems_error *err);
int aems_pipeline_fe_read(const char *dir, aems_fe_results *r, aems_error *err);
int aems_pipeline_fe_write(const aems_fe_results *r, aems_error *err);

/* 11. The sled pulse and the OLC of a payload deceleration (include/aems/pulse.h,
 * `aems pulse`): the OLC on the AEMS_OLC_CFC_DEFAULT pulse, the sled curve filtered at
 * cfc_hz and resampled at dt_out_s. */
int aems_pipeline_pulse(const double *decel_g, size_t n, double dt_s, double v0_m_per_s,
                        double cfc_hz, double dt_out_s, aems_olc_result *olc,
                        aems_pulse *pulse, aems_error *err);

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


/* 12. Member crush decks and the mesh study (include/aems/fe_study.h, docs/fe-study.md,
 * `aems fe --members OUT`, `aems fe --mesh-study OUT`, issue 16 items 4 and 5). */
/* The member crush decks of a computed pipeline result (struct aems_pipeline_result, with
 * its crush check): OUT/members/<name>/aems_crash.k and OUT/members.json (folders created,
 * each file written atomically). element_size_m <= 0: the full deck's size. o: the deck
 * options (provenance). AEMS_EINVAL without a crush check or a closing speed. */
int aems_pipeline_member_decks(const struct aems_pipeline_result *r, const char *out_dir,
                               double element_size_m, const aems_export_options *o,
                               aems_member_decks *decks, aems_error *err);

/* The mesh study of a computed pipeline result: OUT/size-K/aems_crash.k (K = 1..3, element
 * sizes H/5, 2H/5, 4H/5 of the shortest H), the member crush decks (OUT/members/...) and the
 * manifests OUT/mesh_study.json and OUT/members.json. */
int aems_pipeline_mesh_study(const struct aems_pipeline_result *r, const char *out_dir,
                             const aems_export_options *o, aems_mesh_study *study,
                             aems_error *err);

/* `aems fe OUT` on such a folder: the mesh study (when OUT/mesh_study.json exists; ms->present
 * 0 otherwise), the member crush tests of OUT/members.json, then OUT/fe.json and
 * OUT/fe_report.html (aems_fe_study_write). AEMS_ENOTFOUND without members.json. */
int aems_pipeline_fe_study(const char *dir, aems_member_crush_set *mc, aems_mesh_study_set *ms,
                           aems_error *err);

#ifdef __cplusplus
}
#endif
#endif
