/* aems — the crush stage: the mean crushing force of a thin-walled rectangular steel tube that
 * folds progressively under an axial load (issue 13; spec crush-model.md §1; docs/crush-model.md).
 *
 * Symbols: outer sides b, h; wall t; mean side C = (b + h)/2 (Wierzbicki & Abramowicz 1983,
 * J. Appl. Mech. 50:727, eqs. 7.1–7.4; Abramowicz & Jones treat square tubes of side c = C);
 * flow stress σ0; fully plastic moment per unit length M0 = σ0 t²/4.
 *
 *   mode         quasi-static mean force Pm                        δe/2H  ε̇
 *   symmetric    52.22 M0 (C/t)^(1/3)                              0.73   0.33 V/C
 *   mixed (B)    M0 [45.90 (C/t)^(1/3) + 1.75 (C/t)^(2/3) + 1.02]  0.77   0.39 V/C
 *   extensional  M0 [32.64 (C/t)^(1/2) + 8.16]                     0.77   0.25 V/C
 *
 * Sources: Abramowicz & Jones, Int. J. Impact Eng. 2(2) (1984) 179–208, eq. 33, and 4(4)
 * (1986) 243–270, eqs. 19, 22, 23, 30–31; 52.22 = 38.12/0.73, the super-folding element of
 * W&A 1983 with the effective crushing distance 0.73 of Abramowicz, Int. J. Impact Eng. 1(3)
 * (1983) 309–317. Fold half-wavelength H = 0.99 t^(1/3) C^(2/3) (W&A 1983). Dynamic force
 * (Cowper–Symonds on the whole Pm, A&J 1986): Pm,dyn = Pm [1 + (ε̇/D)^(1/q)], with D = 6844 s⁻¹,
 * q = 3.91 fitted by A&J to the ultimate stress of mild steel (σ0 = σu).
 *
 * Units: SI throughout (m, Pa, N, m/s, s⁻¹); the unit is part of every name. */
#ifndef AEMS_CRUSH_H
#define AEMS_CRUSH_H

#include <stddef.h>

#include "aems/column.h"
#include "aems/error.h"
#include "aems/lms.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Crushing mode. AEMS_CRUSH_AUTO chooses by C/t (aems_crush_mode_auto). */
typedef enum aems_crush_mode {
    AEMS_CRUSH_AUTO = 0,
    AEMS_CRUSH_SYMMETRIC = 1,  /* thin walls: all four lobes fold together (W&A 1983) */
    AEMS_CRUSH_MIXED = 2,      /* asymmetric mixed mode B (A&J 1984) */
    AEMS_CRUSH_EXTENSIONAL = 3 /* thick walls: lobes outward, walls stretched (A&J 1986) */
} aems_crush_mode;

/* Flow stress σ0 of the mean-force laws. */
typedef enum aems_flow_stress {
    AEMS_FLOW_ULTIMATE = 0, /* σ0 = σu: A&J's choice, reproduces their printed theory (default) */
    AEMS_FLOW_MEAN = 1,     /* σ0 = (σy + σu)/2 */
    AEMS_FLOW_YIELD = 2     /* σ0 = σy */
} aems_flow_stress;

/* The automatic mode rule switches from extensional to symmetric at the C/t where the two
 * quasi-static forces are equal, 32.64 x^(1/2) + 8.16 = 52.22 x^(1/3): x = 10.8015 (the force
 * is continuous there). It reproduces the mode of every A&J 1986 test of the spec (A9 at 7.0
 * and B2 at 8.95 extensional; C9 17.1, D3 20.0, E9 22.1, E10 22.4 symmetric). */
#define AEMS_CRUSH_CT_EXTENSIONAL_MAX 10.801488692104900
/* The C/t range of the tests the laws were checked on (A&J 1984, 1986: 7 to 32); outside it
 * the result is an extrapolation (aems_crush_result.extrapolated). */
#define AEMS_CRUSH_CT_TESTED_MIN 7.0
#define AEMS_CRUSH_CT_TESTED_MAX 32.0

/* A&J 1986's Cowper–Symonds constants for σ0 = σu (mild steel). */
#define AEMS_CRUSH_RATE_D_PER_S 6844.0
#define AEMS_CRUSH_RATE_Q 3.91

/* "auto", "symmetric", "mixed", "extensional" / "ultimate", "mean", "yield"; parse returns
 * AEMS_OK or AEMS_EINVAL. */
const char *aems_crush_mode_name(int mode);
int aems_crush_mode_parse(const char *s, aems_crush_mode *out);
const char *aems_flow_stress_name(int flow);
int aems_flow_stress_parse(const char *s, aems_flow_stress *out);

/* ---- the laws (each one formula of the table above) ---- */

/* Mean side C = (b + h)/2 (W&A 1983). */
double aems_crush_mean_side_m(double b_m, double h_m);
/* M0 = σ0 t²/4, fully plastic bending moment per unit length (N m / m = N). */
double aems_crush_m0_N(double sigma0_Pa, double t_m);
/* Quasi-static mean crushing force of each mode (N). */
double aems_crush_pm_symmetric_N(double sigma0_Pa, double t_m, double c_m);
double aems_crush_pm_mixed_N(double sigma0_Pa, double t_m, double c_m);
double aems_crush_pm_extensional_N(double sigma0_Pa, double t_m, double c_m);
/* The mode the automatic rule gives for C/t (never AEMS_CRUSH_AUTO). */
aems_crush_mode aems_crush_mode_auto(double c_over_t);
/* Effective crushing distance δe/2H of a mode: 0.73 symmetric, 0.77 mixed and extensional. */
double aems_crush_effective_ratio(aems_crush_mode mode);
/* Fold half-wavelength H = 0.99 t^(1/3) C^(2/3) (m). */
double aems_crush_fold_half_wavelength_m(double t_m, double c_m);
/* Mean strain rate ε̇ = k V/C, k = 0.33 symmetric, 0.39 mixed, 0.25 extensional (s⁻¹). */
double aems_crush_strain_rate_per_s(aems_crush_mode mode, double v_m_per_s, double c_m);
/* Cowper–Symonds factor 1 + (ε̇/D)^(1/q) (1 at ε̇ = 0). */
double aems_crush_rate_factor(double strain_rate_per_s, double d_per_s, double q);

/* ---- one member ---- */

typedef struct aems_crush_member {
    double b_m, h_m;     /* outer sides */
    double t_m;          /* wall, 0 < t < min(b, h)/2 */
    double l_m;          /* length (0: unknown, usable stroke not computed) */
    double sy_Pa;        /* yield stress (0: unknown; needed by flow mean and yield) */
    double su_Pa;        /* ultimate stress, ≥ σy */
    double e_Pa;         /* elastic modulus (0: unknown; not used by the mean-force laws) */
    double rate_d_per_s; /* Cowper–Symonds D (> 0) */
    double rate_q;       /* Cowper–Symonds q (> 0) */
} aems_crush_member;

/* A member with the A&J rate constants and everything else zero. */
void aems_crush_member_init(aems_crush_member *m);

typedef struct aems_crush_options {
    aems_crush_mode mode;  /* AEMS_CRUSH_AUTO (default) or a forced mode */
    aems_flow_stress flow; /* AEMS_FLOW_ULTIMATE (default) */
} aems_crush_options;

typedef struct aems_crush_result {
    aems_crush_mode mode;          /* the mode used (never AUTO) */
    int mode_forced;               /* 1 if the options forced it */
    double c_m;                    /* C = (b + h)/2 */
    double c_over_t;               /* C/t */
    int extrapolated;              /* C/t outside the tested 7..32 */
    double flow_stress_Pa;         /* σ0 */
    double m0_N;                   /* M0 */
    double pm_static_N;            /* quasi-static Pm of the mode used */
    double pm_symmetric_N, pm_mixed_N, pm_extensional_N; /* each mode, for comparison */
    double closing_speed_m_per_s;  /* V */
    double strain_rate_per_s;      /* ε̇ */
    double rate_factor;            /* 1 + (ε̇/D)^(1/q) */
    double pm_dynamic_N;           /* Pm,dyn = Pm × rate factor */
    double fold_half_wavelength_m; /* H */
    double effective_crush_ratio;  /* δe/2H */
    double fold_stroke_m;          /* δe = ratio × 2H, crush per fold */
    double usable_stroke_m;        /* ratio × l (0 when l is unknown) */
    double folds;                  /* l / 2H (0 when l is unknown) */
} aems_crush_result;

/* Check a member and closing speed: b, h, t, σu, D, q finite and > 0, t < min(b, h)/2, l, σy,
 * E finite and ≥ 0, σu ≥ σy, σy > 0 when the flow stress uses it, V finite and ≥ 0, mode and
 * flow known. AEMS_EINVAL with a message naming the field (b, h, t, l, sy, su, e, rate D,
 * rate q, v, mode, flow). */
int aems_crush_check(const aems_crush_member *m, const aems_crush_options *opt,
                     double v_m_per_s, aems_error *err);

/* Everything for one member at closing speed V (opt NULL: auto mode, flow ultimate). */
int aems_crush_compute(const aems_crush_member *m, const aems_crush_options *opt,
                       double v_m_per_s, aems_crush_result *out, aems_error *err);

/* ---- progressive folding or global bending (spec §3): a screening ---- */

/* Whether the column buckles globally before its first fold forms. A necessary condition
 * for progressive folding, not a sufficient one: A&J 1984 saw asymmetric modes tilt short
 * columns into global bending after some folds, and their 1997 critical length (Int. J.
 * Impact Eng. 19(5-6) 415-437, for dynamic loads much shorter) is not implemented: the
 * member crush tests settle it (docs/crush-model.md "Global bending").
 *
 *   plate buckling of the widest wall  σcr = 4π²E/(12(1 − ν²)) (t/w)², w = max(b, h) − t
 *     (long plate, simply supported edges, k = 4: Timoshenko & Gere, Theory of Elastic
 *     Stability, 2nd ed. 1961, §9.2)
 *   first-fold (crippling) stress      σf = √(σcr σy) if σcr < σy, else σy
 *     (von Kármán, Sechler & Donnell 1932 effective width b_e/b = √(σcr/σy))
 *   global (Euler) buckling            σE = C π² E/λ² (paper eq. 21), λ = l/ε, weak axis,
 *     exact section (Johnson's parabola, eq. 16, is not used: it lies below the squash load
 *     at any length and would flag every thick wall, whose first fold forms past yield)
 *   global bending likely              σE < σf (the same A: P_global < P_fold)
 *   critical length                    l_cr = ε π √(C E/σf) */
typedef struct aems_crush_bending {
    double plate_buckling_Pa; /* σcr */
    double fold_stress_Pa;    /* σf */
    double p_fold_N;          /* A σf: the load that forms the first fold */
    double slenderness;       /* λ = l/ε (weak axis) */
    double p_global_N;        /* A σE: the load that buckles the column globally */
    double ratio;             /* p_global / p_fold (< 1: global bending first) */
    double critical_length_m; /* the l at which p_global = p_fold */
    int bending_likely;       /* ratio < 1 */
} aems_crush_bending;

/* The screening for member m (b, h, l, C) of material mat (σy, E, ν) at wall t.
 * AEMS_EINVAL naming the field when b, h, l, t, C, σy, E are not finite and > 0, t ≥
 * min(b, h)/2 or ν outside [0, 0.5). */
int aems_crush_bending_screen(const aems_member_input *m, const aems_material *mat, double t_m,
                              aems_crush_bending *out, aems_error *err);

/* ---- the crush model of a column design (issue 13 item 3, spec §2) ---- */

/* What of the crush check counts in a design's verdict (<crush><verdict> of the design
 * file). The default: none, the check only warns (the verdict stays eq. 24's). */
typedef enum aems_crush_verdict {
    AEMS_CRUSH_VERDICT_WARN = 0,  /* "warn": warnings only */
    AEMS_CRUSH_VERDICT_FORCE = 1, /* "force": a region whose tubes miss F̄s,j fails */
    AEMS_CRUSH_VERDICT_ALL = 2    /* "all": also Lc_j beyond the usable stroke, and a member
                                     that would bend globally before it folds */
} aems_crush_verdict;

/* "warn", "force", "all"; parse returns AEMS_OK or AEMS_EINVAL. */
const char *aems_crush_verdict_name(int v);
int aems_crush_verdict_parse(const char *s, aems_crush_verdict *out);

/* Material and law settings of the crush model for a whole design. */
typedef struct aems_crush_design_options {
    aems_crush_options crush; /* mode rule and flow stress */
    double rate_d_per_s;      /* Cowper–Symonds D (default 6844 s⁻¹) */
    double rate_q;            /* q (default 3.91) */
    double tolerance;         /* a region whose Σ n Pm,dyn misses F̄s,j by more: a warning
                                 (default 0.10) */
} aems_crush_design_options;

/* Auto mode, flow ultimate, A&J's rate constants, 10 % tolerance. */
void aems_crush_design_options_default(aems_crush_design_options *o);

/* One member of a sized column design at its gauge thickness. */
typedef struct aems_crush_member_check {
    char name[AEMS_NAME_MAX];
    int region;
    long count;
    double t_m;                /* the gauge t_snapped */
    double pcr_N;              /* P̄cr at t_snapped (eq. 17) */
    aems_crush_result crush;   /* at the region's closing speed */
    double pcr_over_pm;        /* P̄cr / Pm,dyn: the member's own s */
    aems_crush_bending bending; /* global bending before the first fold? (spec §3) */
} aems_crush_member_check;

/* One region: what its tubes deliver against its LMS spring. */
typedef struct aems_crush_region_check {
    double closing_speed_m_per_s; /* V used for the rate factor */
    double fp_N, fs_N;            /* the LMS spring's F̄p,j and F̄s,j */
    double lc_m, p, q;            /* the spring's Lc, p, q */
    double e_J;                   /* the spring's absorbable energy E_j */
    double sum_pcr_N;             /* Σ n P̄cr (tubes' peak) */
    double sum_pm_static_N;       /* Σ n Pm */
    double sum_pm_dynamic_N;      /* Σ n Pm,dyn (tubes' mean) */
    double fs_deviation;          /* Σ n Pm,dyn / F̄s,j − 1 */
    double implied_s;             /* F̄p,j / Σ n Pm,dyn */
    double usable_stroke_m;       /* min over the members of δe/2H × l */
    double e_tubes_J;             /* (Lc/2)[q(Σ n P̄cr − Σ n Pm,dyn) + (2 − p) Σ n Pm,dyn] */
    int force_ok;                 /* |fs_deviation| ≤ tolerance */
    int stroke_ok;                /* Lc_j ≤ usable stroke */
} aems_crush_region_check;

#define AEMS_CRUSH_MAX_WARNINGS 8
typedef struct aems_crush_design_check {
    double tolerance;
    size_t n_members;
    aems_crush_member_check members[AEMS_COLUMN_MAX_MEMBERS];
    aems_crush_region_check region[2];
    int any_extrapolated;         /* a member's C/t outside the tested 7..32 */
    int any_bending;              /* a member's bending screen flags global bending */
    int n_warnings;
    char warnings[AEMS_CRUSH_MAX_WARNINGS][256]; /* one line each, no newline */
} aems_crush_design_check;

/* The crush model of a sized column design: each member at its gauge t and its region's
 * closing speed v_m_per_s[j] (the paper tuning: V0 for both), each region against the LMS
 * spring of `t` (F̄s,j, F̄p,j, E_j) and case `c` (Lc, p, q). Warnings for a region whose
 * tubes miss F̄s,j by more than the tolerance, or whose Lc_j exceeds the usable stroke. */
int aems_crush_check_design(const aems_column_input *ci, const aems_column_result *cr,
                            const aems_lms_case *c, const aems_lms_tuning *t,
                            const double v_m_per_s[2], const aems_crush_design_options *o,
                            aems_crush_design_check *out, aems_error *err);

/* The crush check as part of the verdict: AEMS_OK when nothing that `counts` makes count
 * fails (always with AEMS_CRUSH_VERDICT_WARN); AEMS_EDESIGN with a message naming the first
 * failing region or member otherwise (verdict nullable). */
int aems_crush_check_verdict(const aems_crush_design_check *c, aems_crush_verdict counts,
                             aems_error *verdict);

/* ---- the "crush" tuning (spec §2): LMS springs that are their tubes' envelopes ---- */

#define AEMS_CRUSH_TUNE_MAX_ITERATIONS 30
/* The rounds have settled when no closing speed changes by more than this (m/s). */
#define AEMS_CRUSH_TUNE_TOL_M_PER_S 1e-6

typedef struct aems_crush_tuned {
    aems_lms_case lms;             /* the case with s_j = F̄p,j / Σ n Pm,dyn from the tubes */
    aems_lms_tuning tuning;        /* its tuning: F̄p,j = Σ n P̄cr, F̄s,j = Σ n Pm,dyn */
    aems_column_input columns;     /* members sized (t_given cleared), fp_N = F̄p,j */
    double t_m[AEMS_COLUMN_MAX_MEMBERS]; /* exact walls at the solution */
    double v_m_per_s[2];           /* closing speed of each region at the solution */
    double energy_residual_rel[2]; /* |E_env(F̄p,j) − E_j| / E_j of the root solve */
    int iterations;                /* tune → simulate → V rounds until V settled */
    int converged;                 /* 1 if |ΔV| ≤ 1e-6 m/s within the cap */
    /* --- additive fields (issue 13 item 5) --- */
    double v_next_m_per_s[2];      /* closing speeds the last round's run gave (settled: within
                                    * 1e-6 m/s of v_m_per_s, and closer to the fixed point by
                                    * the rounds' contraction, ~0.01) */
} aems_crush_tuned;

/* Solve the region's F̄p,j by bracketing so that the envelope with F̄s,j = Σ n Pm,dyn(t_i) and
 * F̄p,j = Σ n P̄cr(t_i) (each t_i from its share of F̄p,j, eq. 17 inverse) absorbs E_j, for
 * closing speeds v[2] (no LMS run). AEMS_EDESIGN when no wall carries E_j. */
int aems_crush_tune_springs(const aems_lms_case *c, const aems_column_input *ci,
                            const aems_crush_design_options *o, const double v_m_per_s[2],
                            aems_crush_tuned *out, aems_error *err);

/* The crush tuning: start both closing speeds at V0; solve the springs; simulate (lms options
 * `lo`, history not needed); take each region's closing speed when it starts to crush (k2: v2
 * at its yield, k1: v1 − v2 at its yield; a spring that never yields keeps its V) and repeat
 * until the speeds change by ≤ 1e-6 m/s (at most AEMS_CRUSH_TUNE_MAX_ITERATIONS rounds). */
/* Closing speed of each region when it starts to crush, from a run's history (events are
 * samples): k2 v2, k1 v1 − v2 at the first sample after its yield; v[j] is kept when spring j
 * never yields. */
void aems_crush_closing_speeds(const aems_lms_result *r, double v_m_per_s[2]);

int aems_crush_tune(const aems_lms_case *c, const aems_column_input *ci,
                    const aems_crush_design_options *o, const aems_lms_options *lo,
                    aems_crush_tuned *out, aems_error *err);

/* The same on a caller's solver and result (a sweep thread's), so that no solver is built
 * per call; `scratch` is overwritten: it holds the last LMS run, which is the run of the
 * tuned case out->lms with the options `lo` (their a1 samples too) plus a history of the
 * events (aems_crush_tune runs without a1 samples). v_start (nullable: V0 for both) starts
 * the closing-speed iteration, e.g. at a neighbouring case's settled speeds. A cycle of the
 * speeds of 2 to 8 rounds reached bit for bit (crash modes that change from round to round
 * and come back) ends the rounds early with the result, and the count, the cap would give. */
int aems_crush_tune_on(aems_lms_solver *solver, aems_lms_result *scratch,
                       const double *v_start, const aems_lms_case *c,
                       const aems_column_input *ci,
                       const aems_crush_design_options *o, const aems_lms_options *lo,
                       aems_crush_tuned *out, aems_error *err);

/* The crush-tuned sweep's rounds (issue 13 item 5), the same as aems_crush_tune_on's with two
 * changes that keep the result within the iteration tolerance of aems_crush_tune_on's:
 * - v_start non-NULL: a warm start (e.g. speeds extrapolated from the settled neighbouring
 *   points), its first round run whole, warm_rounds (1 .. cap - 1) rounds, and more only
 *   while the changes shrink by less than 0.7 a round fast enough to settle before the cap
 *   (slowly contracting rounds near a crash-mode change). Settled
 *   (out->converged 1): the result, settled from that start. Not settled within warm_rounds:
 *   AEMS_OK with out->converged 0 and a result not to be used (the caller starts cold: a
 *   flipping crash mode, a far start).
 * - v_start NULL: the cold start from V0, but a cycle of the speeds (2 to 8 rounds) ends
 *   when its newest speeds repeat those one period before within
 *   AEMS_CRUSH_TUNE_TOL_M_PER_S instead of bit for bit (which takes ~2x the rounds): the
 *   result is the round the cap would end on, within the tolerance. */
int aems_crush_tune_fast(aems_lms_solver *solver, aems_lms_result *scratch,
                         const double *v_start, int warm_rounds, const aems_lms_case *c,
                         const aems_column_input *ci, const aems_crush_design_options *o,
                         const aems_lms_options *lo, aems_crush_tuned *out, aems_error *err);

#ifdef __cplusplus
}
#endif
#endif
