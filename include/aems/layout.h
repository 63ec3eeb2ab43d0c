/* aems — vehicle layouts for the FE model (docs/layout-format.md, meshes/ folder).
 *
 * A layout is geometry that is not design data: where the tubes run, which members (by the
 * column-design names k1p, k1ppp, k2p, k2pp, ...) each tube is made of from front to rear,
 * whether a tube is mirrored left/right, the bumper plate and the positions of the engine and
 * body centres of gravity. Sizes (b, h, t, l) come from the design (aems_fe_input, mesh.h).
 *
 * Axes (docs/fe-model.md): x along the vehicle, rearwards from the barrier; y lateral; z up.
 * Layout x positions are measured from the front face of the structure (the bumper plane);
 * the exporter shifts the whole vehicle by the gap to the wall. SI units (m). */
#ifndef AEMS_LAYOUT_H
#define AEMS_LAYOUT_H

#include <stddef.h>

#include "aems/error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define AEMS_LAYOUT_MAX_TUBES 8
#define AEMS_LAYOUT_MAX_SEGMENTS 8 /* members along one tube */

/* One member placed along a tube (a segment of the tube, front to rear). */
typedef struct aems_layout_segment {
    char member[AEMS_NAME_MAX]; /* design member name, e.g. "k2p" */
    int region;                 /* 1 or 2 (must match the design's member) */
} aems_layout_segment;

/* One thin-walled rectangular tube running along +x from the bumper plane. */
typedef struct aems_layout_tube {
    char name[AEMS_NAME_MAX];   /* "lower", "upper", ... */
    double y_m;                 /* lateral position of the section centre (instance 0) */
    double z_m;                 /* height of the section centre */
    int mirror;                 /* 1: a second instance at -y_m (count n = 2 per member); +y is the right side */
    size_t n_segments;
    aems_layout_segment segment[AEMS_LAYOUT_MAX_SEGMENTS];
} aems_layout_tube;

typedef struct aems_layout {
    char name[AEMS_NAME_MAX];
    size_t n_tubes;
    aems_layout_tube tube[AEMS_LAYOUT_MAX_TUBES];
    int has_bumper;             /* 1: a rigid plate of shells joins the front rings */
    double bumper_thickness_m;  /* shell thickness of the bumper plate */
    double bumper_margin_m;     /* plate overhang beyond the outer faces of the tubes */
    /* Centre of gravity of the engine (at the engine-mount plane unless given) and of the
     * body (at the rear rings unless given). NAN = the default position: x of the plane,
     * y = 0, z = mean of the tube centres. */
    double engine_cg_m[3];
    double body_cg_m[3];
} aems_layout;

/* Read a layout XML file (libxml2, no network, no entities, no DTD, DOCTYPE rejected). The
 * message names the file, line and attribute of the first problem. */
int aems_layout_read_file(const char *path, aems_layout *out, aems_error *err);

/* Parse a layout from memory; `name` is used in messages (a file name). */
int aems_layout_read_memory(const char *data, size_t size, const char *name, aems_layout *out,
                            aems_error *err);

/* The embedded layout "meshes/<name>.xml": "front-half" (the paper's front-half vehicle,
 * default), "front-half-mirrored" (the same with left and right rails) or "single-column"
 * (one member k1p on its own, for validation). */
int aems_layout_builtin(const char *name, aems_layout *out, aems_error *err);

/* A layout by built-in name, or a layout XML file when ref holds a '/' or ends in ".xml"
 * (`aems export --layout`, `aems run --layout`, a design file's <layout>). */
int aems_layout_load(const char *ref, aems_layout *out, aems_error *err);

/* Check a layout: names set and unique, regions 1|2, at least one tube and segment,
 * finite positions, positive bumper thickness when there is a bumper. */
int aems_layout_check(const aems_layout *l, aems_error *err);

#ifdef __cplusplus
}
#endif
#endif
