/* aems — the design: everything one `aems run` needs, read from an XML design file
 * (schema/aems-design.xsd, docs/design-file.md) or built in (the paper's validation case).
 *
 * A design composes the inputs of every stage as plain data, in SI units:
 *   - the LMS crash case (aems_lms_case of aems/lms.h) and the integration options;
 *   - the sweep of r and gamma (optionally rho and V0) with the selection criteria, when the
 *     file gives ranges instead of fixed values (paper §3.1, spec "Choosing r and gamma");
 *   - the column design: material, section model, axis, gauge rule, matching tolerance and
 *     the energy-absorbing members (paper §2.5–2.6, eqs. 16–24);
 *   - the FE export: layout name (meshes/), formats, element size, unit system, wall gap;
 *   - output settings.
 * The pipeline (aems/pipeline.h) maps these onto each stage's own input structs. */
#ifndef AEMS_DESIGN_H
#define AEMS_DESIGN_H

#include <stddef.h>
#include <stdio.h>

#include "aems/error.h"
#include "aems/lms.h"
#include "aems/section.h"
#include "aems/units.h"

#ifdef __cplusplus
extern "C" {
#endif

#define AEMS_DESIGN_TEXT_MAX 256
#define AEMS_DESIGN_MAX_MEMBERS 16
#define AEMS_DESIGN_MAX_GAUGES 64
#define AEMS_DESIGN_MAX_VALUES 1024 /* largest number of values in one sweep axis */

/* One sweep axis: either an arithmetic range from..to by step (inclusive, n points) or an
 * explicit list. A fixed (not swept) quantity has n = 1. */
typedef struct aems_design_axis {
    int swept;          /* 1 if the file gave a range or a list for this quantity */
    int is_range;       /* 1: from/to/step given; 0: values[] given */
    double from, to, step;
    size_t n;           /* number of points (range: floor((to-from)/step + 1e-9) + 1) */
    double values[AEMS_DESIGN_MAX_VALUES]; /* the points, in order (SI) */
} aems_design_axis;

/* The feasibility rules and objective of the sweep (spec "Choosing r and gamma"). */
typedef struct aems_design_criteria {
    double robust_dr;              /* rule 1: still CM1 at r + dr (default 0.1) */
    int allow_k1_full;             /* rule 2 off when 1 (default 0: k1 must not bottom out) */
    double max_impact_loss_frac;   /* rule 3: impact losses / (1/2 m V0^2) (default 0.05) */
    double max_ke_end_frac;        /* rule 4: KE(t_end) / (1/2 m V0^2) (default 0.01) */
    double max_decel_filtered_g;   /* rule 5: CFC-filtered peak payload deceleration (30 g) */
    double cfc_hz;                 /* filter class (default 60, SAE J211 CFC 60) */
} aems_design_criteria;

/* The sweep: when any axis is swept, the pipeline runs it and takes r and gamma from the
 * chosen point; otherwise the case's r and gamma are used as given. */
typedef struct aems_design_sweep {
    aems_design_axis r, gamma, rho, v0_m_per_s;
    aems_design_criteria criteria;
    int threads;                   /* 0 = all cores */
} aems_design_sweep;

/* Column material (paper Table 5: Sy 180 MPa, E 210 GPa). */
#define AEMS_DESIGN_MAX_FLOW 8     /* flow-curve points: LS-DYNA's EPS1..8 / ES1..8 */
typedef struct aems_design_material {
    char name[AEMS_NAME_MAX];
    double sy_Pa;                  /* yield strength Sy */
    double su_Pa;                  /* ultimate strength Su (0 = not given) */
    double e_Pa;                   /* elastic modulus E */
    double nu;                     /* Poisson ratio */
    double density_kg_per_m3;
    /* --- additive fields (issue 16): the FE decks' material --- */
    size_t n_flow;                 /* <flow-curve> points, 0: the decks' 3-point curve
                                    * (0, Sy), (0.2, Su), (1, Su) */
    double flow_eps[AEMS_DESIGN_MAX_FLOW];   /* effective plastic strain, from 0, rising */
    double flow_sig_Pa[AEMS_DESIGN_MAX_FLOW]; /* flow stress, from Sy, non-decreasing */
    double fe_rate_d_per_s;        /* <rate-d> of <material>: Cowper–Symonds D of the decks'
                                    * flow stress; 0 = not given (mild steel's 40.4 1/s) */
    double fe_rate_q;              /* <rate-q>; 0 = not given (5) */
} aems_design_material;

/* The sheet-gauge rule (column-design spec "Inverse"). */
typedef struct aems_design_gauge {
    int mode;                      /* aems_gauge_kind (section.h) */
    int rounding;                  /* aems_gauge_round (section.h) */
    double step_m;
    size_t n_list;
    double list_m[AEMS_DESIGN_MAX_GAUGES]; /* ascending */
} aems_design_gauge;

/* One energy-absorbing member (a thin-walled rectangular column, n identical copies). */
typedef struct aems_design_member {
    char name[AEMS_NAME_MAX]; /* k1p, k1ppp, k2p, k2pp or a layout's own name */
    int region;                    /* 1 interior (k1), 2 foremost (k2) */
    int count;                     /* n identical members (default 1) */
    double b_m, h_m;               /* outer width and height */
    double l_m;                    /* length; the design file may omit it: Lc of the region */
    double share;                  /* share of the region's F̄p carried by all n copies */
    int axis;                      /* aems_axis (section.h; default: the columns' axis) */
    double t_m;                    /* given thickness (forward evaluation), 0 = size it */
    int line;                      /* line of the <member> element in the file (0: built in) */
} aems_design_member;

/* The column design stage input (eqs. 16–24). */
typedef struct aems_design_columns {
    aems_design_material material;
    int section;                   /* aems_section_model (section.h; default exact) */
    int axis;                      /* aems_axis (section.h; default weak) */
    double end_condition_c;        /* C (default 1) */
    double eta;                    /* strain-hardening factor (default 1) */
    double matching_tolerance;     /* relative, default 0.01 */
    aems_design_gauge gauge;
    size_t n_members;
    aems_design_member members[AEMS_DESIGN_MAX_MEMBERS];
} aems_design_columns;

/* FE export settings (fe-model spec). */
enum {
    AEMS_FORMAT_LSDYNA = 1 << 0,
    AEMS_FORMAT_ABAQUS = 1 << 1,
    AEMS_FORMAT_CALCULIX = 1 << 2,
    AEMS_FORMAT_VTU = 1 << 3,
    AEMS_FORMAT_ALL = 0xF
};

typedef struct aems_design_export {
    char layout[AEMS_DESIGN_TEXT_MAX]; /* layout name in meshes/ (default "front-half"), or a
                                    * layout file (a '/' or ".xml"; a design file's relative
                                    * path is resolved against its folder) */
    unsigned formats;              /* AEMS_FORMAT_* bits (default all) */
    double element_size_m;         /* shell element size; 0 = not given: H/5 of the member with
                                    * the shortest fold half-wavelength, floored to 0.1 mm
                                    * (issue 16; the built-in case gives 0.01 m) */
    aems_unit_system units;        /* unit system of the decks, parsed at load time (units.h;
                                    * AEMS_UNITS_DEFAULT: each format its own) */
    double wall_gap_m;             /* gap between the bumper and the rigid wall (1 mm) */
    /* --- additive fields (issue 14) --- */
    char templates_dir[AEMS_DESIGN_TEXT_MAX]; /* deck templates ("": the embedded ones;
                                    * `aems run --templates DIR`) */
    /* --- additive field (issue 16) --- */
    int motion;                    /* aems_fe_motion of aems/mesh.h: <motion>axial|free</motion>,
                                    * 0 axial (default), 1 free */
    int trigger;                   /* <trigger>none|dents</trigger>: 0 none (default), 1 the
                                    * front members' dents (aems_mesh_trigger_ring) */
} aems_design_export;

typedef struct aems_design_output {
    double history_dt_s;           /* interval of lms_history.csv (default 1e-4 s) */
} aems_design_output;

/* The crush model's settings (issue 13, docs/crush-model.md): <crush> of the design file. */
typedef struct aems_design_crush {
    int verdict;                   /* aems_crush_verdict of aems/crush.h: 0 warn (default),
                                      1 force, 2 all */
    double tolerance;              /* a region whose Σ n Pm,dyn misses F̄s,j by more fails the
                                      force check (default 0.10) */
    double rate_d_per_s;           /* Cowper–Symonds D of the mean-force law (default 6844) */
    double rate_q;                 /* q (default 3.91): A&J 1986's fit to σu of mild steel */
} aems_design_crush;

/* Where the file gave an element outside <member> (its first occurrence), so that a later
 * stage's error about, say, "title" or "element-size" is reported at that line. */
#define AEMS_DESIGN_MAX_WHERE 64
typedef struct aems_design_where {
    char element[32];              /* element name ("title", "cfc", "element-size") */
    int line;                      /* 1-based line in the design file */
} aems_design_where;

/* A whole design. Plain data, no pointers: copy it freely. */
typedef struct aems_design {
    char title[AEMS_DESIGN_TEXT_MAX];
    char source[AEMS_DESIGN_TEXT_MAX]; /* the file it came from, or "built-in" */
    aems_lms_case lms;             /* r and gamma: given, or the sweep's start values */
    aems_lms_options lms_options;
    int swept;                     /* 1 if any sweep axis is swept */
    aems_design_sweep sweep;
    aems_design_columns columns;
    aems_design_export export_;
    aems_design_output output;
    /* --- additive fields (issue 13) --- */
    int spring_tuning;             /* aems_design_tuning: <springs tuning="paper|crush"> */
    aems_design_crush crush;       /* <crush>: the crush check and its rate law */
    /* --- where each element outside <member> stands (issue 12 F11); empty if built in --- */
    aems_design_where where[AEMS_DESIGN_MAX_WHERE];
    size_t n_where;
} aems_design;

/* The line of element `element` (outside <member>) in d's design file; 0 when unknown (built
 * in, or not given in the file). */
int aems_design_line_of(const aems_design *d, const char *element);

/* How the LMS springs are tuned (docs/crush-model.md). */
typedef enum aems_design_tuning {
    AEMS_DESIGN_TUNING_PAPER = 0,  /* F̄s,j = F̄p,j / s_j with s_j of the file (default) */
    AEMS_DESIGN_TUNING_CRUSH = 1   /* each spring the envelope of its tubes (crush model) */
} aems_design_tuning;

/* The defaults a design file starts from (spec defaults: e 0.5, v_lock 1e-5 m/s, t_end
 * 0.1 s, exact section, weak axis, C 1, eta 1, 1 % matching tolerance, no gauge rule, layout
 * "front-half", all formats, 10 mm elements, "default" deck units, 1 mm wall gap, 0.1 ms history,
 * the sweep criteria of the spec); vehicle, springs, r, gamma, material and members empty. */
void aems_design_init(aems_design *d);

/* The built-in default: the paper's validation case (Table 4 with e = 0.5, t_end 0.2 s) and
 * its FE design (Table 5: b 90 mm, h 150 mm, t 1.5/1.2/1.0/1.0 mm, Sy 180 MPa, E 210 GPa,
 * C 1, `thin` section, `strong` axis), identical to examples/paper-validation.xml. */
void aems_design_default(aems_design *d);

/* One error found in a design file. */
typedef struct aems_design_diag {
    int line;                      /* 1-based line, 0 if unknown */
    char subject[AEMS_ERROR_SUBJECT_MAX]; /* the element it is about, "" if unknown */
    char message[512];             /* names the element and attribute */
} aems_design_diag;

/* Every error found in one file (not only the first). */
typedef struct aems_design_diags {
    size_t n;                      /* errors recorded */
    size_t n_total;                /* errors found (more than n when the list overflowed) */
    aems_design_diag items[64];
} aems_design_diags;

/* Read, validate (against the embedded schema/aems-design.xsd) and convert a design file.
 * Parsing is safe for untrusted input: no network, no entity substitution, no DTD loading,
 * no XInclude; a DOCTYPE is rejected; files larger than AEMS_DESIGN_FILE_MAX are rejected.
 * On failure returns AEMS_EPARSE (or AEMS_EIO when the file cannot be read), *d is left
 * unspecified, every error is in diags (nullable) and err (nullable) holds the first: its
 * message, file, line and element (aems_error_print renders "FILE:LINE: error: MESSAGE"). */
#define AEMS_DESIGN_FILE_MAX (4u << 20)
int aems_design_load_file(const char *path, aems_design *d, aems_design_diags *diags,
                          aems_error *err);

/* The same from a buffer; `name` is used as FILE in messages (fuzzing, tests). */
int aems_design_load_memory(const char *name, const char *data, size_t len, aems_design *d,
                            aems_design_diags *diags, aems_error *err);

/* Write every error of diags to `out` as "FILE:LINE: error: MESSAGE" lines
 * (aems_error_print_parts: control characters of FILE escaped). */
void aems_design_diags_print(const aems_design_diags *diags, const char *file, FILE *out);

/* Check a design as a whole (the loader calls it; so may code that builds one by hand):
 * the LMS case, the axes, members, shares of each region summing to 1, member lengths. */
int aems_design_check(const aems_design *d, aems_error *err);


#ifdef __cplusplus
}
#endif
#endif
