/* aems — the LMS stage: the 2-degree-of-freedom lumped-mass-spring frontal-impact model of
 * the paper (§2.1–2.3, eqs. 1–14), as defined in docs/lms-model.md (after the project spec).
 *
 * Masses: payload m1 (body), engine m2 = rho*m1. Springs (index j-1 in every array):
 *   spring[0] = k1, the interior structure between m1 and m2 (crush delta1 = x1 - x2);
 *   spring[1] = k2, the foremost structure between m2 and the rigid barrier (delta2 = x2).
 * x1, x2, v1, v2 are positive towards the barrier; x(0) = 0, v(0) = V0.
 * Units: SI throughout (m, s, kg, N, J); decelerations reported in g = 9.81 m/s^2. */
#ifndef AEMS_LMS_H
#define AEMS_LMS_H

#include <stddef.h>
#include <stdio.h>

#include "aems/error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define AEMS_G_M_PER_S2 9.81

/* The most samples one run records (history, uniform a1): 1e7, checked before the run. The
 * one definition: the LMS stage refuses more, the design loader says so at load time. */
#define AEMS_LMS_MAX_SAMPLES 1e7

/* Crush characteristics of one nonlinear spring (paper Fig. 2b, Table 2). */
typedef struct aems_spring_params {
    double lc_m; /* crushable length Lc */
    double p;    /* deltap / Lc, end of the elastic zone Z1 */
    double q;    /* deltas / Lc, end of the softening zone Z2 */
    double s;    /* Fp / Fs, peak to mean (plateau) force ratio */
} aems_spring_params;

/* One LMS crash case: everything the tuning and the simulation need. */
typedef struct aems_lms_case {
    double v0_m_per_s;        /* impact speed V0 */
    double m1_kg;             /* payload mass m1 */
    double rho;               /* engine-to-payload mass ratio, m2 = rho*m1 */
    double gamma;             /* adjustment factor: E = 1/2 gamma m V0^2 (eq. 5) */
    double r;                 /* absorbable-energy ratio E2/E1 (eq. 8) */
    double e_restitution;     /* Newton restitution at full crush (0..1) */
    double v_lock_m_per_s;    /* closing speed below which a full-crush contact locks */
    double t_end_s;           /* end of the simulated interval */
    aems_spring_params spring[2]; /* [0] = k1 interior, [1] = k2 foremost */
} aems_lms_case;

/* The paper's preliminary-study case (Table 2: as Table 4 but Lc 0.25/0.25) with the given
 * r and gamma, e = 0.5, v_lock 1e-5 and t_end 0.1 s. */
void aems_lms_case_preliminary(aems_lms_case *c, double r, double gamma);

/* Check every field of a case: finite, positive where a length/mass/speed, 0 < p < q < 1,
 * s > 1, 0 <= e <= 1. The message names the field and its value. */
int aems_lms_case_check(const aems_lms_case *c, aems_error *err);

/* The tuned spring (eqs. 7, 9, 10 and the envelope of Fig. 2b). */
typedef struct aems_spring_tuning {
    double e_J;          /* absorbable energy E_j (eq. 8a/8b) */
    double d_factor;     /* D_j = q(s - 1) - p + 2, the bracket of eq. 9 */
    double fs_N;         /* mean (plateau) force Fs_j (eq. 9) */
    double fp_N;         /* peak force Fp_j = s_j Fs_j */
    double kp_N_per_m;   /* elastic stiffness k_j = Fp_j / deltap_j (eq. 10) */
    double dp_m;         /* deltap_j = p_j Lc_j, end of Z1 */
    double ds_m;         /* deltas_j = q_j Lc_j, end of Z2 */
    double lc_m;         /* Lc_j, full crush */
    double b_N_per_m;    /* slope of Z2: (Fs - Fp) / (deltas - deltap) < 0 */
} aems_spring_tuning;

/* Result of the tuning (eqs. 5–10). */
typedef struct aems_lms_tuning {
    double m1_kg, m2_kg, m_kg;   /* m2 = rho m1, m = m1 + m2 (eq. 6) */
    double e_total_J;            /* E = 1/2 gamma m V0^2 (eq. 5) */
    double ke0_J;                /* initial kinetic energy 1/2 m V0^2 */
    aems_spring_tuning spring[2];
    double fp2_over_fp1;         /* the LMS side of the matching criterion (eq. 24) */
} aems_lms_tuning;

/* Tune both springs of a case (eqs. 5–10). Fails with AEMS_EINVAL on a bad case. */
int aems_lms_tune(const aems_lms_case *c, aems_lms_tuning *t, aems_error *err);

/* Loading envelope force F(delta) of a tuned spring (Z1, Z2, Z3; 0 for delta <= 0; the
 * plateau Fs beyond Lc). */
double aems_spring_envelope_force(const aems_spring_tuning *s, double delta_m);

/* Exact area under the loading envelope from 0 to delta (J). At delta = Lc it equals E_j. */
double aems_spring_envelope_area(const aems_spring_tuning *s, double delta_m);

/* Discrete mode of a spring (spec table "Spring envelope and modes"). */
typedef enum aems_spring_mode {
    AEMS_MODE_Z1 = 0,  /* virgin elastic, kp delta */
    AEMS_MODE_Z2 = 1,  /* loading, softening, Fp + b (delta - deltap) */
    AEMS_MODE_Z3 = 2,  /* loading, plateau Fs */
    AEMS_MODE_UNL = 3, /* elastic unload/reload from (dm, Fm) with slope kp */
    AEMS_MODE_SEP = 4, /* slack, no force (zone Z0) */
    AEMS_MODE_LOCK = 5 /* fully crushed and held against the rigid stop */
} aems_spring_mode;

/* "Z1", "Z2", "Z3", "UNL", "SEP", "LOCK". */
const char *aems_spring_mode_name(int mode);

/* One sample of the time history. */
typedef struct aems_lms_sample {
    double t_s;
    double x1_m, x2_m;             /* displacements of m1 and m2 */
    double v1_m_per_s, v2_m_per_s; /* velocities */
    double a1_m_per_s2;            /* acceleration of m1 (negative = deceleration) */
    double a2_m_per_s2;
    double f_N[2];                 /* spring forces F1, F2 (when locked: Fs + contact N) */
    double ke_J;                   /* kinetic energy of both masses */
    double work_J[2];              /* work done on spring j so far (integral of F d delta) */
    double stored_J[2];            /* elastic energy stored in spring j, F^2/(2 kp) */
    unsigned char mode[2];         /* aems_spring_mode of each spring */
    unsigned char is_event;        /* 1 if the sample is at an event (taken after it) */
} aems_lms_sample;

/* One transition: spring j (1 or 2) went from one mode to another at time t. A rigid-stop
 * impact is recorded as an event too, with impact_loss_J > 0 (from Z3, or from UNL when the
 * spring comes back to its stop, to UNL (rebound) or LOCK). */
typedef struct aems_lms_event {
    double t_s;
    int spring;                    /* 1 or 2 */
    int from_mode, to_mode;        /* aems_spring_mode */
    double impact_loss_J;          /* kinetic energy lost in an impact at this event, else 0 */
} aems_lms_event;

/* Headline metrics over [0, t_end] (spec "Metrics"). Times that never happen are NAN. */
typedef struct aems_lms_metrics {
    double x1_max_m;               /* largest payload displacement */
    double d_max_m[2];             /* largest crush of k1 (delta1) and k2 (delta2) */
    double peak_decel_g;           /* max(-a1)/g over finite accelerations */
    double t_peak_decel_s;
    double t_yield_s[2];           /* first delta_j = deltap_j (NAN if never) */
    double t_full_s[2];            /* first delta_j = Lc_j (NAN if never) */
    double t_v1_zero_s;            /* first v1 = 0 (NAN if never) */
    double ke_end_J;               /* kinetic energy at t_end */
    double work_J[2];              /* spring work W_j at t_end */
    double stored_J[2];            /* stored elastic energy U_j at t_end */
    double absorbed_J[2];          /* W_j - U_j */
    double impact_loss_J;          /* kinetic energy lost in all rigid-stop impacts */
    double impact_dv1_m_per_s;     /* sum of |velocity jumps| of m1 in impacts */
    double energy_balance_rel;     /* |1/2 m V0^2 - (KE + W1 + W2 + losses)| / (1/2 m V0^2) */
    double engine_rebound_m;       /* Lc2 - min x2 after t_full,2 (NAN if k2 never full) */
    int crash_mode;                /* 1 = CM1 (desirable), 2 = CM2 (k1 yields before k2 is full) */
    /* --- additive fields (issue 2) --- */
    int n_impacts;                 /* rigid-stop impacts applied (each contact hit counts) */
    double ke0_J;                  /* 1/2 m V0^2, the reference of energy_balance_rel */
    /* --- additive fields (issue 14) --- */
    double olc_g;                  /* occupant load criterion of the payload pulse (Euro NCAP
                                    * TB 027, aems_olc_compute of aems/pulse.h, CFC 180 pulse
                                    * by default): filled by aems_pipeline_lms, aems run and
                                    * the sweep, not by aems_lms_simulate; NAN when not
                                    * computed or when the occupant does not travel 300 mm
                                    * relative to the vehicle within t_end */
} aems_lms_metrics;

/* Solver statistics of one run. */
typedef struct aems_lms_stats {
    long steps;        /* CVODE internal steps (Taylor: series steps), summed over segments */
    long rhs_evals;    /* right-hand-side evaluations (Taylor: series terms, one product with
                        * the system matrix each) */
    long root_evals;   /* root-function evaluations */
    long events;       /* transitions applied */
    long reinits;      /* restarts after events, CVodeReInit calls (segments - 1) */
} aems_lms_stats;

/* Integration method (aems_lms_options.method). The problem is not stiff: CVODE's Adams
 * with the fixed-point nonlinear solver is the default (no Jacobian, no matrix). TAYLOR is
 * aems's own exact-flow integrator (no SUNDIALS): inside a mode combination the motion is
 * linear with constant coefficients, so each step sums the Taylor series of the exact flow
 * to rounding (terms below 1e-3 rtol, at most 1e-16) and locates the events on it; it
 * reaches the exact reference's accuracy at a tenth of CVODE's cost, which the sweep
 * uses (docs/lms-model.md, "Speed"). Same model, events, metrics and results otherwise. */
typedef enum aems_lms_method {
    AEMS_LMS_ADAMS = 0, /* CV_ADAMS + SUNNonlinSol_FixedPoint */
    AEMS_LMS_BDF = 1,   /* CV_BDF + Newton with a dense matrix and the exact Jacobian */
    AEMS_LMS_TAYLOR = 2 /* exact-flow Taylor series steps, events on the series */
} aems_lms_method;

/* "adams", "bdf", "taylor" (the names aems lms and aems sweep --method read), or NULL for
 * a value that is no aems_lms_method. */
const char *aems_lms_method_name(int method);

/* Integration options. */
typedef struct aems_lms_options {
    double rtol;           /* CVODE relative tolerance (Taylor: series truncation 1e-3 rtol) */
    double atol_scale;     /* absolute tolerance = rtol * atol_scale * (max Lc for x, V0 for v) */
    double output_dt_s;    /* history output interval; <= 0: events and end points only */
    int record_history;    /* 0: metrics only (fast path for sweeps) */
    long max_steps;        /* CVODE mxstep per segment */
    /* --- additive fields (issue 2) --- */
    int method;            /* aems_lms_method (default AEMS_LMS_ADAMS) */
    double a1_dt_s;        /* > 0: also sample the payload acceleration a1 uniformly at
                            * t_k = k a1_dt_s, k = 0 .. floor(t_end/a1_dt_s), into
                            * result.a1_m_per_s2 (for the CFC 60 filter). Works with
                            * record_history = 0 and costs one interpolation per sample;
                            * 0 (default): off. At an event time the value after the event. */
    /* --- additive fields (issue 13) --- */
    int stop_when_crushing; /* 1: end the run at the first event after which both springs
                             * have been in Z2 or Z3 (the crush tuning's closing speeds need
                             * no more); the result then covers [0, that event] only, its
                             * metrics are of that part. 0 (default): run to t_end.
                             * AEMS_LMS_PAUSE_WHEN_CRUSHING: pause there instead
                             * (aems_lms_solver_paused, aems_lms_solver_resume). */
    /* --- additive fields (issue 12 F13) --- */
    /* Non-NULL (with record_history): each history sample is handed to history_sink as it
     * is made instead of being kept in the result (n_history stays 0), so a long history
     * costs no memory (`aems lms --csv` streams its rows). A non-zero return stops the run
     * with AEMS_EIO. NULL (default): samples are kept. */
    int (*history_sink)(const aems_lms_sample *s, void *user);
    void *history_sink_user;
} aems_lms_options;

/* rtol 1e-10 (the energy balance then closes to ~1e-9), atol_scale 1, output_dt 1e-4 s
 * (10 kHz), history on, max_steps 100000,
 * method Adams, a1_dt_s 0 (no uniform a1 array). */
void aems_lms_options_default(aems_lms_options *o);

/* Everything one run produces. Initialise with aems_lms_result_init, release with
 * aems_lms_result_free; a result may be reused across runs (its arrays are grown). */
typedef struct aems_lms_result {
    aems_lms_tuning tuning;
    aems_lms_metrics metrics;
    aems_lms_stats stats;
    /* history: a sample every output_dt_s (interpolated) and one after the events of each
     * root (is_event = 1), from t = 0 to t_end; empty when record_history = 0 */
    aems_lms_sample *history; size_t n_history, cap_history;
    aems_lms_event *events; size_t n_events, cap_events;
    /* --- additive fields (issue 2) --- */
    double *a1_m_per_s2;   /* uniform samples of a1 (m/s^2) when options.a1_dt_s > 0: */
    size_t n_a1, cap_a1;   /* a1_m_per_s2[k] at t = k * a1_dt_s; n_a1 = 0 when off */
    double a1_dt_s;        /* the interval used (copy of options.a1_dt_s) */
} aems_lms_result;

void aems_lms_result_init(aems_lms_result *r);
void aems_lms_result_free(aems_lms_result *r);

/* A reusable solver: owns the SUNDIALS context, CVODE memory and vectors, so that a sweep
 * thread pays their setup once. Not thread-safe: one solver per thread. */
typedef struct aems_lms_solver aems_lms_solver;

int aems_lms_solver_new(aems_lms_solver **out, aems_error *err);
void aems_lms_solver_free(aems_lms_solver *s);

/* Tune and simulate one case over [0, t_end]. A CVODE failure is AEMS_ESOLVER with the time,
 * the mode of each spring and the case parameters in the message; the result then holds no
 * partial history (n_history = 0). */
int aems_lms_solver_run(aems_lms_solver *s, const aems_lms_case *c, const aems_lms_options *o,
                        aems_lms_result *out, aems_error *err);

/* stop_when_crushing = AEMS_LMS_PAUSE_WHEN_CRUSHING: the run stops at the first event after
 * which both springs have been in Z2 or Z3 and aems_lms_solver_paused(s) is 1; the result's
 * history, events and a1 samples then cover [0, that event] (its metrics are not final).
 * aems_lms_solver_resume(s, out, err), with the same result, and the case and options of the
 * run unchanged, runs it on to t_end: the result is then the unpaused run's, bit for bit (the
 * same integration, stopped). Use: a caller that needs a run whole only if the part up to
 * the crush says so (the crush tuning's rounds, issue 13 item 5). Any other run on s discards
 * a paused one; a run that never pauses ends at t_end as usual (paused 0). Resume without a
 * paused run of out: AEMS_EINVAL. */
#define AEMS_LMS_PAUSE_WHEN_CRUSHING 2
int aems_lms_solver_paused(const aems_lms_solver *s);
int aems_lms_solver_resume(aems_lms_solver *s, aems_lms_result *out, aems_error *err);

/* Convenience: solver_new + solver_run + solver_free. */
int aems_lms_simulate(const aems_lms_case *c, const aems_lms_options *o, aems_lms_result *out,
                      aems_error *err);

/* The time history of r as CSV on fp, one row per sample (output interval plus every event),
 * header with units: t_s, x1_m, x2_m, v1_m_per_s, v2_m_per_s, a1_m_per_s2, a2_m_per_s2,
 * decel1_g, d1_m, d2_m, f1_N, f2_N, ke_J, work1_J, work2_J, stored1_J, stored2_J, mode1,
 * mode2, event, decel1_cfc60_g; numbers %.10g. decel1_cfc60_g is -a1/g through the SAE J211
 * CFC 60 filter (phaseless) of r's uniform a1 record (options.a1_dt_s, 10 kHz in aems run and
 * aems lms --csv), linearly interpolated at the row's time; empty when r has no a1 record.
 * The one writer of lms_history.csv (aems run) and of `aems lms --csv` (docs/lms-model.md).
 * AEMS_EIO when fp reports a write error. */
int aems_lms_history_write_csv(const aems_lms_result *r, FILE *fp, aems_error *err);

/* Its header line and one sample's row with its filtered deceleration (NAN: empty field). */
void aems_lms_history_write_csv_header(FILE *fp);
void aems_lms_history_write_csv_row(FILE *fp, const aems_lms_sample *s, double decel_cfc60_g);

/* The CFC 60 payload deceleration (g) of r's a1 record, in a new array (*decel_g, *n; the
 * caller frees it; NULL and 0 when r has no a1 record), sampled at k * r->a1_dt_s. */
int aems_lms_history_cfc60(const aems_lms_result *r, double **decel_g, size_t *n,
                           aems_error *err);

/* decel_g (n samples at k * dt_s) linearly interpolated at t_s; held at its first and last
 * value outside; NAN when there are no samples. */
double aems_lms_history_cfc_at(const double *decel_g, size_t n, double dt_s, double t_s);

/* A streamed history (`aems lms --csv`): aems_lms_history_spool_sink as
 * aems_lms_options.history_sink (user: the spool) writes each sample as it is made into an
 * unlinked temporary file in $TMPDIR (default /tmp; sizeof(aems_lms_sample) bytes a sample);
 * after the run, aems_lms_history_spool_write_csv writes the same CSV as
 * aems_lms_history_write_csv of the held history, the CFC 60 column included (r: the run's
 * result, for its a1 record). Memory stays independent of the number of rows. */
typedef struct aems_lms_history_spool aems_lms_history_spool;
int aems_lms_history_spool_open(aems_lms_history_spool **s, aems_error *err);
int aems_lms_history_spool_sink(const aems_lms_sample *p, void *user);
int aems_lms_history_spool_write_csv(aems_lms_history_spool *s, const aems_lms_result *r,
                                     FILE *fp, aems_error *err);
void aems_lms_history_spool_close(aems_lms_history_spool *s);

#ifdef __cplusplus
}
#endif
#endif
