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

#include "aems/error.h"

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

#ifdef __cplusplus
}
#endif
#endif
