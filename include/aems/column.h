/* aems — the column-design stage: thin-walled hollow rectangular columns sized from the LMS
 * peak forces (paper §2.5–2.6, eqs. 16–24, Table 5), as defined in docs/column-design.md
 * (after the project spec).
 *
 * Members: each energy-absorbing member (k1p = k1′, k1ppp = k1‴ in region 1, interior;
 * k2p = k2′, k2pp = k2″ in region 2, foremost) is a hollow rectangular column of outer width
 * b, outer height h, wall t, length l, end factor C and strain-hardening factor η. A member
 * may stand for `count` identical columns (left and right rails: count 2).
 *
 * Forward (eq. 17): P̄cr = (A* /η) [Sy − (Sy l / (2π ε))² / (C E)], ε = sqrt(I/A*), with the
 * intermediate-column check l/ε ≤ l/ε1 = sqrt(2π² C E / Sy) (eqs. 22–23).
 * Inverse (eqs. 18–20): A* = η P̄cr / (Sy (1 − a Sy/E)), a = (l/ε)²/(4π² C), then t from A*
 * (smaller root of eq. 19 for the exact section, fixed-point iteration on ε(t)).
 * Targets: Σ over a region's members of count_i P̄cr,i = F̄p,j, split by shares.
 * Matching (eq. 24): P̄cr2/P̄cr1 (count-weighted means of the member loads) against F̄p2/F̄p1.
 *
 * The targets F̄p,1 and F̄p,2 come in as plain numbers (N): the caller copies them from
 * aems_lms_tuning (spring[0].fp_N, spring[1].fp_N); this stage never reaches into the LMS.
 * Units: SI throughout (m, m², m⁴, N, Pa, kg/m³).
 * The section model, axis and gauge enums are aems/section.h's, the design file's too
 * (issue 11: one vocabulary); names are at most AEMS_NAME_MAX (error.h) like every name. */
#ifndef AEMS_COLUMN_H
#define AEMS_COLUMN_H

#include <stddef.h>

#include "aems/error.h"
#include "aems/section.h"

#ifdef __cplusplus
extern "C" {
#endif

#define AEMS_COLUMN_MAX_MEMBERS 16
#define AEMS_GAUGE_LIST_MAX 64

/* Column material (one per design). */
typedef struct aems_material {
    double sy_Pa;             /* yield strength Sy */
    double su_Pa;             /* ultimate strength Su (upper bound of η: η ≤ Su/Sy) */
    double e_Pa;              /* elastic modulus E */
    double nu;                /* Poisson ratio (FE decks; not used by eq. 17) */
    double density_kg_per_m3; /* ρ (member mass, FE decks) */
} aems_material;


/* One energy-absorbing member (or `count` identical ones). */
typedef struct aems_member_input {
    char name[AEMS_NAME_MAX]; /* "k1p", "k1ppp", "k2p", "k2pp" or a layout's own name */
    int region;                      /* 1 (interior, k1) or 2 (foremost, k2) */
    double b_m;                      /* outer width b */
    double h_m;                      /* outer height h */
    double l_m;                      /* length l (crushable length Lc of its region by default) */
    double c_end;                    /* end-condition factor C (eqs. 17, 22) */
    double eta;                      /* strain-hardening factor η, 1 ≤ η ≤ Su/Sy */
    aems_axis axis;                  /* bending axis of ε */
    double share;                    /* part of the region's F̄p carried by this member group;
                                        0 = unset (all unset in a region: equal shares) */
    long count;                      /* n identical members, ≥ 1 */
    double t_given_m;                /* > 0: evaluate this thickness (forward); 0: size it */
} aems_member_input;

typedef struct aems_gauge_rule {
    aems_gauge_kind kind;
    aems_gauge_round round;
    double step_m;                       /* AEMS_GAUGE_STEP, e.g. 0.05e-3 */
    size_t n_list;                       /* AEMS_GAUGE_LIST */
    double list_m[AEMS_GAUGE_LIST_MAX];  /* any order, each > 0 */
} aems_gauge_rule;

/* Everything the column design needs. */
typedef struct aems_column_input {
    aems_material material;
    aems_section_model section;
    aems_gauge_rule gauge;
    double tolerance;          /* relative matching tolerance of eq. 24 (0.01 = 1 %) */
    double fp_N[2];            /* targets F̄p,1 (region 1) and F̄p,2 (region 2), from the LMS */
    size_t n_members;
    aems_member_input members[AEMS_COLUMN_MAX_MEMBERS];
} aems_column_input;

/* Index of the member called `name`, or −1. */
int aems_column_find_member(const aems_column_input *in, const char *name);

/* Check every field: finite and positive where a length/strength/modulus/density, region 1|2,
 * count ≥ 1, 1 ≤ η ≤ Su/Sy, names unique and non-empty, each region has a member, shares of a
 * region all set (summing to 1 within 1e-6) or all unset, given t < min(b,h)/2, gauge rule
 * usable, targets finite and > 0. AEMS_EINVAL with a message naming the member and field. */
int aems_column_input_check(const aems_column_input *in, aems_error *err);

/* ---- one column (the laws behind the design) ---- */

/* Section properties of the model: A* and I (for the member's axis) at thickness t. */
void aems_section_properties(aems_section_model model, aems_axis axis, double b_m, double h_m,
                             double t_m, double *area_m2, double *inertia_m4);

/* Slenderness limit l/ε1 = sqrt(2π² C E / Sy) (eq. 22). */
double aems_slenderness_limit(const aems_material *mat, double c_end);

/* Everything the forward law gives for one member at one thickness. */
typedef struct aems_column_props {
    double t_m;
    double area_m2;           /* A* */
    double inertia_m4;        /* I about the member's axis */
    double radius_m;          /* ε = sqrt(I/A*) */
    double slenderness;       /* l/ε */
    double slenderness_limit; /* l/ε1 (eq. 22) */
    int intermediate;         /* 1 if l/ε ≤ l/ε1 (eq. 23) */
    double pcr_N;             /* P̄cr (eq. 17); may be ≤ 0 for a very slender member */
} aems_column_props;

/* Forward: P̄cr of one member at thickness t (eqs. 17, 21–23). AEMS_EINVAL if t is not in
 * (0, min(b,h)/2) or an input is not finite/positive (message names the member). A slender
 * member is not an error here: props->intermediate says so. */
int aems_column_forward(const aems_member_input *m, aems_section_model model,
                        const aems_material *mat, double t_m, aems_column_props *props,
                        aems_error *err);

/* Inverse: the thickness at which one member carries pcr_N (eqs. 18–20); for `exact` the
 * smaller root with a fixed-point iteration on ε(t) to a relative change < 1e-12 (cap 100
 * iterations). *iterations (nullable) gets the count (0 for `thin`, ε independent of t).
 * AEMS_EDESIGN when the section cannot carry the load (no real root, t ≥ min(b,h)/2,
 * 1 − a Sy/E ≤ 0, or no convergence): the message names the member and the largest load it
 * can carry (aems_column_max_load). */
int aems_column_inverse(const aems_member_input *m, aems_section_model model,
                        const aems_material *mat, double pcr_N, double *t_m, int *iterations,
                        aems_error *err);

/* One member's column law with its argument checks done and its t-independent terms (l/ε1,
 * the thin model's ε and the 1 − a Sy/E of eq. 18) computed once, for callers that evaluate
 * the same member at many loads or walls (the crush tuning's root solve, issue 13 item 5).
 * aems_column_forward and aems_column_inverse are these calls, so the results are the same
 * bit for bit. The member and the material must outlive the law. */
typedef struct aems_column_law {
    const aems_member_input *m;
    const aems_material *mat;
    aems_section_model model;
    double t_lim_m;           /* min(b, h)/2 */
    double slenderness_limit; /* l/ε1 (eq. 22) */
    double thin_d;            /* 1 − a Sy/E of eq. 18 at the thin model's ε (independent of
                                 t: A* and I both ∝ t); ≤ 0: eq. 18 has no A* */
} aems_column_law;

/* Check the member and material as aems_column_forward/inverse do (same errors) and fill
 * the law. */
int aems_column_law_init(aems_column_law *law, const aems_member_input *m,
                         aems_section_model model, const aems_material *mat, aems_error *err);

/* aems_column_forward and aems_column_inverse of the law's member. */
int aems_column_law_forward(const aems_column_law *law, double t_m, aems_column_props *props,
                            aems_error *err);
int aems_column_law_inverse(const aems_column_law *law, double pcr_N, double *t_m,
                            int *iterations, aems_error *err);

/* The largest P̄cr a member's section can carry for any t in (0, min(b,h)/2) (N; ≤ 0 if the
 * member is so slender that it carries nothing). *t_at_max_m (nullable) gets that t. */
double aems_column_max_load(const aems_member_input *m, aems_section_model model,
                            const aems_material *mat, double *t_at_max_m);

/* ---- gauges ---- */

/* Check a gauge rule (step > 0 and finite; list non-empty, each entry finite and > 0). */
int aems_gauge_check(const aems_gauge_rule *g, aems_error *err);

/* The gauge for thickness t under the rule (never 0: at least the thinnest gauge). With
 * AEMS_GAUGE_NONE returns t. *clamped (nullable) is set to 1 when t lies beyond the
 * thickest gauge of a list (the result is then thinner than t even with _GAUGE_UP). */
double aems_gauge_snap(const aems_gauge_rule *g, double t_m, int *clamped);

/* ---- the design and its matching ---- */

/* Warning flags of a member result. */
enum {
    AEMS_WARN_THICK_ETA1 = 1u << 0,   /* t/b > 0.08 with η = 1 (η may rise towards Su/Sy) */
    AEMS_WARN_GAUGE_CLAMPED = 1u << 1 /* t exceeds the thickest listed gauge */
};
/* A one-line text for one warning flag. */
const char *aems_column_warning_text(unsigned flag);

typedef struct aems_member_result {
    char name[AEMS_NAME_MAX];
    int region;                 /* 1 or 2 */
    long count;
    double b_m, h_m, l_m;
    aems_axis axis;
    int sized;                  /* 1: t from the inverse; 0: the given thickness evaluated */
    double share;               /* the share used (input, or the equal default) */
    double target_pcr_N;        /* share F̄p,j / count: the load asked of one member */
    int iterations;             /* fixed-point iterations of the exact inverse (0 otherwise) */
    double t_m;                 /* exact thickness (sized or given) */
    double t_snapped_m;         /* the gauge */
    double area_m2;             /* A* at t */
    double radius_m;            /* ε at t */
    double slenderness;         /* l/ε at t */
    double slenderness_limit;   /* l/ε1 (eq. 22) */
    double area_snapped_m2, radius_snapped_m, slenderness_snapped; /* the same at t_snapped */
    int intermediate;           /* l/ε ≤ l/ε1 at t and at t_snapped (eq. 23) */
    double pcr_N;               /* P̄cr at t (eq. 17) */
    double pcr_snapped_N;       /* P̄cr at t_snapped */
    double fp_share;            /* count P̄cr / F̄p,j: part of the region's peak force carried */
    double fp_share_snapped;    /* the same with t_snapped */
    double mass_kg;             /* count ρ A* l at t_snapped (the bare tube, all count members) */
    unsigned warnings;          /* AEMS_WARN_* flags */
} aems_member_result;

/* Eq. 24 evaluated for one set of thicknesses. Means are count-weighted over a region. */
typedef struct aems_matching_values {
    double pcr_mean_N[2];       /* P̄cr1, P̄cr2: mean member load of each region */
    double pcr_total_N[2];      /* Σ count P̄cr of each region (to compare with F̄p,j) */
    double a_mean_m2[2];        /* Ā*1, Ā*2 */
    double t_mean_m[2];         /* t̄1, t̄2 */
    double pcr2_over_pcr1;      /* P̄cr2/P̄cr1 */
    double a2_over_a1;          /* Ā*2/Ā*1 (the paper's approximation) */
    double t2_over_t1;          /* t̄2/t̄1 (the paper's quicker approximation) */
    double deviation;           /* (P̄cr2/P̄cr1) / (F̄p2/F̄p1) − 1 */
    int pass;                   /* |deviation| ≤ tolerance */
} aems_matching_values;

typedef struct aems_matching_result {
    double fp2_over_fp1;        /* F̄p2/F̄p1 from the targets */
    double tolerance;
    aems_matching_values exact;   /* with the exact thicknesses t */
    aems_matching_values snapped; /* with the gauges t_snapped (what the FE decks get) */
    int pass;                   /* the verdict = snapped.pass */
    int equal_counts;           /* 1 if both regions hold the same number of columns (the
                                   mean-based criterion assumes it) */
} aems_matching_result;

typedef struct aems_column_result {
    aems_section_model section;
    double fp_N[2];
    size_t n_members;
    aems_member_result members[AEMS_COLUMN_MAX_MEMBERS];
    aems_matching_result matching;
    int all_intermediate;       /* every member passes eq. 23 */
    int pass;                   /* all_intermediate && matching.pass */
} aems_column_result;

/* Eq. 24 over member results (regions, counts): fills *out. AEMS_EINVAL if a region has no
 * member or a mean load is not > 0. */
int aems_matching_compute(const aems_member_result *members, size_t n_members,
                          const double fp_N[2], double tolerance, aems_matching_result *out,
                          aems_error *err);

/* Size (or evaluate) every member and check the matching. Returns AEMS_OK whenever a full
 * result exists, even if its verdict fails (see out->pass and aems_column_verdict);
 * AEMS_EINVAL for unusable input, AEMS_EDESIGN when a member's section cannot carry its
 * target (no real root, t ≥ min(b,h)/2). On error *out is left zeroed (n_members = 0). */
int aems_column_design(const aems_column_input *in, aems_column_result *out, aems_error *err);

/* The verdict of a result: AEMS_OK, or AEMS_EDESIGN with a message naming the first slender
 * member (its l/ε and l/ε1) or the matching deviation against the tolerance. */
int aems_column_verdict(const aems_column_result *r, aems_error *err);

#ifdef __cplusplus
}
#endif
#endif
