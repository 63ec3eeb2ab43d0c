/* aems — the vocabulary of a member's section, one enum and one name table each, shared by
 * the design file (design.h) and the column design (column.h) since issue 11: the section
 * model, the bending axis, the sheet-gauge rule and its rounding. */
#ifndef AEMS_SECTION_H
#define AEMS_SECTION_H

#ifdef __cplusplus
extern "C" {
#endif

/* Section model: one law used both forward and inverse, so the inverse round-trips. */
typedef enum aems_section_model {
    AEMS_SECTION_EXACT = 0, /* A* = bh − (b−2t)(h−2t); I of the hollow rectangle (default) */
    AEMS_SECTION_THIN = 1   /* A* = 2t(b+h); thin-wall I (the paper's Table 5) */
} aems_section_model;

/* Bending axis for ε = sqrt(I/A*). */
typedef enum aems_axis {
    AEMS_AXIS_WEAK = 0,   /* bending about the axis of the smaller I (default, conservative) */
    AEMS_AXIS_STRONG = 1  /* the larger I: what reproduces the paper's Table 5 */
} aems_axis;

/* Sheet gauges available for the wall thickness. */
typedef enum aems_gauge_kind {
    AEMS_GAUGE_NONE = 0, /* no snapping: t_snapped = t */
    AEMS_GAUGE_STEP = 1, /* multiples of step_m */
    AEMS_GAUGE_LIST = 2  /* one of list_m[0..n_list) */
} aems_gauge_kind;

/* How a thickness snaps to a gauge. */
typedef enum aems_gauge_round {
    AEMS_ROUND_NEAREST = 0, /* the nearest gauge (default) */
    AEMS_ROUND_UP = 1       /* the next gauge ≥ t (never thinner than sized) */
} aems_gauge_round;

/* The names of the design file and of every output: "exact"/"thin", "weak"/"strong",
 * "none"/"step"/"list", "nearest"/"up"; "?" for a value that is none. parse returns AEMS_OK
 * (0) or AEMS_EINVAL. */
const char *aems_section_model_name(int model);
int aems_section_model_parse(const char *s, aems_section_model *out);
const char *aems_axis_name(int axis);
int aems_axis_parse(const char *s, aems_axis *out);
const char *aems_gauge_kind_name(int kind);
const char *aems_gauge_round_name(int round);
int aems_gauge_round_parse(const char *s, aems_gauge_round *out);

#ifdef __cplusplus
}
#endif
#endif
