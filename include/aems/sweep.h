/* aems — the AEMS sweep (paper §3.1; spec lms-model.md "Choosing r and γ"; docs/sweep.md).
 *
 * A sweep runs the LMS stage (aems/lms.h) over a grid of absorbable-energy ratios r and
 * adjustment factors γ, optionally also mass ratios ρ and impact speeds V0, and reports per
 * point every LMS metric, the SAE J211 CFC 60 filtered peak payload deceleration, the 3 ms
 * clip, the crash mode and the first feasibility rule the point fails. It then picks r and γ:
 * among the feasible points the lowest raw peak payload deceleration, on a tie the larger r.
 *
 * Feasibility rules (each threshold is a field of aems_sweep_rules):
 *   1. CM1, and still CM1 at r + dr (robust to the crash-mode change);
 *   2. the interior structure k1 does not reach full crush (delta1 < k1_crush_max_frac Lc1
 *      and no t_full,1 within t_end; a fraction > 1 switches the rule off);
 *   3. kinetic energy lost in rigid-stop impacts <= impact_loss_max_rel * 1/2 m V0^2;
 *   4. kinetic energy left at t_end <= ke_end_max_rel * 1/2 m V0^2;
 *   5. CFC 60 filtered payload deceleration peak <= cfc_peak_max_g;
 *   6. (optional, off by default) occupant load criterion (OLC, Euro NCAP TB 027, on the
 *      CFC olc_cfc_class pulse, 180 by default) <= olc_max_g; a point whose occupant does
 *      not travel 300 mm within t_end has no OLC and fails the rule when it is on.
 *
 * Points are stored in a fixed order whatever the number of threads: r varies fastest, then
 * γ, then ρ, then V0: index = ((iv0 * n_rho + irho) * n_gamma + igamma) * n_r + ir. The
 * springs are re-tuned at every point (aems_lms_tune uses the point's r, γ, ρ and V0). */
#ifndef AEMS_SWEEP_H
#define AEMS_SWEEP_H

#include <stddef.h>
#include <stdio.h>

#include "aems/error.h"
#include "aems/crush.h"
#include "aems/lms.h"

#ifdef __cplusplus
extern "C" {
#endif

struct cJSON;

/* ---- grids ---------------------------------------------------------------------------- */

/* A list of parameter values, owned (aems_sweep_grid_free). n = 0: "use the base case". */
typedef struct aems_sweep_grid {
    size_t n;
    double *v;
} aems_sweep_grid;

/* Replace g by the range a, a + step, ..., up to b: the count is rounded (b is included when
 * (b - a)/step is within 1e-9 of a whole number) and value i is a + i*step (no accumulated
 * sums), the last one snapped to b. AEMS_EINVAL if step <= 0, b < a or not finite. */
int aems_sweep_grid_range(aems_sweep_grid *g, double a, double b, double step,
                          aems_error *err);

/* Replace g by a copy of the n values v. */
int aems_sweep_grid_list(aems_sweep_grid *g, const double *v, size_t n, aems_error *err);

/* Replace g by the grid written in text: comma-separated items, each a number or a range
 * "A:B:STEP" ("0.3:3.0:0.1", "0.05,0.1,0.15", "0.6:1.0:0.1,1.2"). `name` ("--r", "r", ...)
 * is used in the error message, which quotes the offending item. */
int aems_sweep_grid_parse(aems_sweep_grid *g, const char *text, const char *name,
                          aems_error *err);

void aems_sweep_grid_free(aems_sweep_grid *g);

/* ---- configuration --------------------------------------------------------------------- */

/* The five feasibility rules' thresholds (defaults: aems_sweep_rules_default). */
typedef struct aems_sweep_rules {
    double dr;                   /* rule 1: robustness margin Δr (default 0.1); 0 = CM1 only */
    double k1_crush_max_frac;    /* rule 2: delta1_max / Lc1 must stay below (default 1: no
                                  * full crush of k1); > 1 or INFINITY: rule 2 off */
    double impact_loss_max_rel;  /* rule 3: impact loss / (1/2 m V0^2) (default 0.05) */
    double ke_end_max_rel;       /* rule 4: KE at t_end / (1/2 m V0^2) (default 0.01) */
    double cfc_peak_max_g;       /* rule 5: CFC 60 peak deceleration in g (default 30) */
    /* --- additive fields (issue 14) --- */
    double olc_max_g;            /* rule 6: OLC in g; 0 (the default) or INFINITY: rule off */
} aems_sweep_rules;

#define AEMS_SWEEP_N_RULES 6

/* Δr 0.1, k1 crush fraction 1, 5 % impact loss, 1 % KE left, 30 g CFC 60 peak, no OLC
 * limit. */
void aems_sweep_rules_default(aems_sweep_rules *r);

/* Refuse a threshold that is NAN or negative (INFINITY switches rules 2-5 off), or a Δr
 * that is not finite; the message names the rule. */
int aems_sweep_rules_check(const aems_sweep_rules *r, aems_error *err);

/* One line naming rule k (1..5) with its threshold, e.g. "rule 5: CFC 60 peak <= 30 g". */
void aems_sweep_rule_describe(const aems_sweep_rules *r, int k, char *buf, size_t len);

/* Progress report, called from worker threads (serialised by the sweep) after points
 * complete: done of total points. Keep it cheap; it may be called often. */
typedef void (*aems_sweep_progress_fn)(size_t done, size_t total, void *user);

typedef struct aems_sweep_config {
    aems_lms_case base;        /* every case field; r, gamma, rho, v0 overridden by the grids */
    aems_sweep_grid r, gamma;  /* n = 0: the base value */
    aems_sweep_grid rho, v0;   /* n = 0: the base value (m/s for v0) */
    aems_sweep_rules rules;
    aems_lms_options lms;      /* integration options (history is forced on: CFC needs it);
                                * method AEMS_SWEEP_METHOD unless set otherwise */
    double cfc_class;          /* SAE J211 channel class (default 60) */
    double cfc_dt_s;           /* uniform resampling interval for the filter (default 1e-4) */
    double clip_duration_s;    /* cumulative duration of the clip (default 3e-3, FMVSS 208) */
    int threads;               /* worker threads; <= 0: one per online core */
    aems_sweep_progress_fn progress; /* NULL: no progress reports */
    void *progress_user;
    /* --- additive fields (issue 13) --- */
    const aems_column_input *crush_columns; /* non-NULL: crush tuning, each point's springs
                                             * the envelopes of these members (caller-owned);
                                             * a γ row's points run in fixed chunks of 128 r
                                             * values, each warm-started from the points
                                             * before it (docs/crush-model.md, "Speed") */
    aems_crush_design_options crush;        /* its settings (aems_crush_design_options_default) */
    /* --- additive fields (issue 14) --- */
    double olc_cfc_class;      /* SAE J211 class of the OLC's pulse (default 180, TB 027; 60
                                * selectable; 0: unfiltered) */
} aems_sweep_config;

/* The sweep's integration method: the exact-flow Taylor series (aems/lms.h), ~8x cheaper per
 * point than CVODE and closer to the exact solution (nm instead of ~10 nm); CVODE Adams
 * (AEMS_LMS_ADAMS) gives the same choice, modes and feasibility on the paper's grids
 * (tests/test_sweep.c) and stays one option away (aems sweep --method adams). */
#define AEMS_SWEEP_METHOD AEMS_LMS_TAYLOR

/* Defaults: base = aems_lms_case_preliminary(1.6, 1.2) (paper Table 2, t_end 0.1 s), empty
 * grids, default rules, aems_lms_options_default with method AEMS_SWEEP_METHOD and history
 * at cfc_dt_s, CFC 60 at 10 kHz, 3 ms clip, OLC on CFC 180, threads 0 (all cores), no
 * progress. */
void aems_sweep_config_default(aems_sweep_config *c);

/* aems_sweep_config_default plus the paper's Table 2 grid: r 0.3:3.0:0.1, γ 0.6:1.6:0.1. */
int aems_sweep_config_preliminary(aems_sweep_config *c, aems_error *err);

/* Free the grids (the config itself is caller-owned). */
void aems_sweep_config_free(aems_sweep_config *c);

/* ---- results --------------------------------------------------------------------------- */

/* failed_rule values besides 1..AEMS_SWEEP_N_RULES */
#define AEMS_SWEEP_FEASIBLE 0
#define AEMS_SWEEP_RUN_FAILED (-1) /* the LMS run failed (status holds the code) */

/* One grid point: the inputs, every LMS metric (metrics.olc_g: the OLC on the CFC
 * olc_cfc_class pulse, NAN when not reached) and the sweep's own measures. */
typedef struct aems_sweep_point {
    double r, gamma, rho, v0_m_per_s;
    int status;                 /* AEMS_OK, or the LMS run's error code */
    aems_lms_metrics metrics;   /* every LMS metric (metrics.crash_mode: 1 or 2; 0 if failed) */
    aems_lms_stats stats;       /* solver statistics of the run */
    double ke0_J;               /* 1/2 m V0^2 */
    double fp_N[2];             /* tuned peak forces Fp1, Fp2 */
    double cfc_peak_g;          /* peak of the CFC-filtered payload deceleration */
    double clip3ms_g;           /* 3 ms clip of the CFC-filtered payload deceleration */
    double k1_crush_frac;       /* delta1_max / Lc1 */
    double impact_loss_rel;     /* impact_loss_J / ke0_J */
    double ke_end_rel;          /* ke_end_J / ke0_J */
    int crash_mode_dr;          /* crash mode at r + dr (rule 1); 0 = not needed or failed */
    unsigned fail_mask;         /* bit k-1 set when rule k fails (all six evaluated) */
    int failed_rule;            /* first failed rule 1..6, AEMS_SWEEP_FEASIBLE, or _RUN_FAILED */
    /* --- additive fields (issue 13 item 5; 0 in the paper tuning) --- */
    double v_close_m_per_s[2];  /* crush tuning: closing speeds the point's springs are tuned at */
    int crush_rounds;           /* crush tuning: rounds of the start that was kept */
    int crush_warm;             /* crush tuning: 1 if the warm start was kept, 0 the cold one */
} aems_sweep_point;

/* For each (γ, ρ, V0) row: the smallest r on the grid whose point is CM2 (NAN if none). */
typedef struct aems_sweep_mode_change {
    double gamma, rho, v0_m_per_s;
    double r_first_cm2;
} aems_sweep_mode_change;

typedef struct aems_sweep_result {
    size_t n_r, n_gamma, n_rho, n_v0; /* grid dimensions (>= 1 each) */
    size_t n_points;                  /* n_r n_gamma n_rho n_v0 */
    aems_sweep_point *points;         /* index order above */
    size_t n_feasible;
    size_t n_run_failed;              /* points whose LMS run failed */
    size_t rule_fail_count[AEMS_SWEEP_N_RULES]; /* points failing rule k (each rule alone) */
    long chosen, runner_up;           /* indices into points, -1 when none */
    char reason[512];                 /* why chosen, or why nothing is feasible */
    aems_sweep_mode_change *mode_change;
    size_t n_mode_change;             /* n_gamma n_rho n_v0 */
    char first_run_error[AEMS_ERROR_MSG_MAX]; /* message of the first failed point, or "" */
    long lms_runs;                    /* simulations done, including rule-1 companions */
    int threads_used;
    double elapsed_s;                 /* wall time of the runs (not part of any output file) */
    int method;                       /* aems_lms_method every point was run with */
    double rtol;                      /* and its tolerance */
} aems_sweep_result;

void aems_sweep_result_init(aems_sweep_result *r);
void aems_sweep_result_free(aems_sweep_result *r);

/* Allocate a result for the given grid dimensions (all points zeroed, chosen = -1). Used by
 * aems_sweep_run and by anyone who builds a point table by hand (tests). */
int aems_sweep_result_alloc(aems_sweep_result *r, size_t n_r, size_t n_gamma, size_t n_rho,
                            size_t n_v0, aems_error *err);

/* Run every point of the grid on cfg->threads threads (each with its own LMS solver), then
 * aems_sweep_select. The points are the same, byte for byte, for any number of threads.
 * AEMS_OK when the sweep ran, even if no point is feasible (then res->chosen = -1 and
 * res->reason names the rule that removed the most points); a failed LMS run is recorded
 * in its point, not fatal. Errors: bad configuration (AEMS_EINVAL), AEMS_ENOMEM. */
int aems_sweep_run(const aems_sweep_config *cfg, aems_sweep_result *res, aems_error *err);

/* Evaluate the rules on every point (fail_mask, failed_rule, counts), choose the point and
 * the runner-up, write the reason and the mode-change list. Needs the points' metrics,
 * crash_mode_dr and the derived *_rel / k1_crush_frac / cfc_peak_g fields. */
int aems_sweep_select(aems_sweep_result *res, const aems_sweep_rules *rules, aems_error *err);

/* Index of a point from its grid coordinates. */
size_t aems_sweep_index(const aems_sweep_result *res, size_t ir, size_t igamma, size_t irho,
                        size_t iv0);

/* ---- output ---------------------------------------------------------------------------- */

/* CSV: a header line with units, then one row per point in index order. Atomic (aems/io.h). */
int aems_sweep_write_csv(const aems_sweep_result *res, const char *path, aems_error *err);

/* The same CSV to an open stream. */
int aems_sweep_write_csv_stream(const aems_sweep_result *res, FILE *fp, aems_error *err);

/* The summary as JSON: { "chosen": {...}, "runner_up": {...}, "points", "feasible",
 * "mode_change": [{"gamma", "rho", "v0_m_per_s", "r_first_cm2"}], "reason", ... }.
 * NULL on allocation failure. The caller deletes it (cJSON_Delete). */
struct cJSON *aems_sweep_summary_json(const aems_sweep_result *res,
                                      const aems_sweep_rules *rules);

/* The crash-mode map as text, one block per (ρ, V0): a row per γ, a column per r, each cell
 * one character: '2' CM2, '1' CM1 but infeasible, '+' feasible, 'C' chosen, 'R' runner-up,
 * 'x' run failed. A legend and the axis values are printed with it. */
int aems_sweep_write_map(const aems_sweep_result *res, FILE *fp);

#ifdef __cplusplus
}
#endif
#endif
