/* aems — the FE model: its input (a plain struct the pipeline fills from the LMS case and the
 * column design), the structured shell mesher and the mass bookkeeping (docs/fe-model.md,
 * after the project spec fe-model.md; paper §2.4, Fig. 3b, Fig. 4, Tables 3 and 5).
 *
 * The mesh is implicit: building it stores only a few numbers per part, and every node and
 * element is computed on demand from its index (O(1) per call), so writers stream any size of
 * model with memory independent of the element count.
 *
 * Numbering (deterministic, documented in docs/fe-model.md):
 * - Parts, ids 1.. in this order: for each layout tube (layout order), for each instance
 *   (0: +y as in the layout, 1: the mirror at -y), for each segment front to rear: one member
 *   part; then the bumper plate (if the layout has one). Rigid-body "parts" of the decks
 *   (engine, body) carry no shells and follow the shell parts in the decks.
 * - Nodes 1..: contiguous per part in part order; a member part owns its rings front to rear.
 *   At the engine mount (region 2 -> region 1) both members have their own ring, on their own
 *   mid-surface, at the same x; the engine rigid body holds both (aems_mesh_tie_ring). Only
 *   between two members of the same region is the ring shared: the later member then starts
 *   at its ring 1 (its ring 0 is the previous member's last ring). Within a ring, nodes go
 *   round the section (see aems_mesh_ring_node). After all shell nodes: the reference nodes
 *   (engine CG, body CG, bumper reference), see aems_mesh_ref_node.
 * - Elements 1..: contiguous per part in part order, row by row front to rear.
 * All coordinates here are SI (m); exporters scale to the deck's unit system. */
#ifndef AEMS_MESH_H
#define AEMS_MESH_H

#include <stddef.h>

#include "aems/error.h"
#include "aems/layout.h"
#include "aems/units.h"

#ifdef __cplusplus
extern "C" {
#endif

#define AEMS_FE_MAX_MEMBERS 16
#define AEMS_FE_MAX_CURVE 16
#define AEMS_FE_TITLE_MAX 80

/* A sized energy-absorbing member: a thin-walled rectangular tube b x h (outer), wall t. */
typedef struct aems_fe_member {
    char name[AEMS_NAME_MAX]; /* "k1p", "k1ppp", "k2p", "k2pp" or a layout's own name */
    int region;               /* 1 (interior) or 2 (foremost) */
    double b_m, h_m;          /* outer width (along y) and height (along z) */
    double l_m;               /* length (the crushable length Lc of its region by default) */
    double t_m;               /* wall thickness (t_snapped_m of the column design) */
    int count;                /* n identical members; must equal the layout's instances */
} aems_fe_member;

/* Elastic-plastic material of the members (and the density of the rigid parts). */
/* Cowper–Symonds constants of mild steel on the yield stress (issue 16: D = 40.4 1/s, q = 5),
 * the FE decks' default. */
#define AEMS_FE_RATE_D_MILD_STEEL_PER_S 40.4
#define AEMS_FE_RATE_Q_MILD_STEEL 5.0

typedef struct aems_fe_material {
    char name[AEMS_NAME_MAX];
    double density_kg_m3;
    double e_Pa, nu;
    double sy_Pa, su_Pa;
    double etan_Pa;           /* tangent modulus, used when n_curve == 0 */
    size_t n_curve;           /* plastic curve points (effective plastic strain, stress) */
    double curve_eps[AEMS_FE_MAX_CURVE];   /* first must be 0, increasing */
    double curve_sig_Pa[AEMS_FE_MAX_CURVE]; /* first must be sy_Pa, non-decreasing */
    /* Cowper–Symonds strain rate on the flow stress, σ = σ0 [1 + (ε̇/D)^(1/q)]: D in 1/s and
     * q, both > 0, or both 0 for none (aems_pipeline_fe_input: mild steel D 40.4, q 5) */
    double rate_d_per_s, rate_q;
} aems_fe_material;

/* How the engine and body rigid bodies may move (issue 16 item 1; design file
 * <export><motion>): AXIAL holds them (and the bumper) to x translation, the LMS's own 1-D
 * assumption and the default (0, so a zeroed input is axial); FREE lets them pitch, yaw and
 * move sideways (the real car). */
typedef enum aems_fe_motion {
    AEMS_FE_MOTION_AXIAL = 0,
    AEMS_FE_MOTION_FREE = 1
} aems_fe_motion;

/* Assumed extent (x, y, z) of the engine and of the body (payload) lumped masses, each taken
 * as a uniform box centred on its CG node: the rotational inertia of the rigid bodies, which
 * the LMS does not have (docs/fe-model.md "Rigid bodies"). A 4-cylinder engine block with its
 * gearbox about 0.6 x 0.7 x 0.6 m; the body behind the front structure about 3.0 x 1.7 x
 * 1.3 m (a compact car's cabin and rear). */
#define AEMS_FE_ENGINE_BOX_X_M 0.6
#define AEMS_FE_ENGINE_BOX_Y_M 0.7
#define AEMS_FE_ENGINE_BOX_Z_M 0.6
#define AEMS_FE_BODY_BOX_X_M 3.0
#define AEMS_FE_BODY_BOX_Y_M 1.7
#define AEMS_FE_BODY_BOX_Z_M 1.3

/* Everything the FE model needs besides the layout. */
typedef struct aems_fe_input {
    char title[AEMS_FE_TITLE_MAX];
    double m1_kg;             /* LMS payload (body) mass */
    double m2_kg;             /* LMS engine mass */
    double v0_m_per_s;        /* impact speed (towards the wall, i.e. along -x) */
    size_t n_members;
    aems_fe_member member[AEMS_FE_MAX_MEMBERS];
    aems_fe_material material;
    double element_size_m;    /* target shell edge length */
    double gap_m;             /* distance of the front (bumper plane) from the wall x = 0 */
    double t_end_s;           /* termination time of the crash run */
    aems_unit_system units;
    aems_fe_motion motion;    /* AXIAL (default) or FREE */
    int trigger;              /* 1: crush-initiation dents in each tube's front member
                               * (aems_mesh_trigger_ring); 0 (default): none */
} aems_fe_input;

/* Check every field (finite, positive sizes, 2t < min(b, h), regions, unique names,
 * curve monotone, masses). The message names the member/field and its value. */
int aems_fe_input_check(const aems_fe_input *in, aems_error *err);

/* Index of the member called `name`, or -1. */
int aems_fe_input_find(const aems_fe_input *in, const char *name);

/* ---- the mesh ------------------------------------------------------------------------ */

typedef struct aems_mesh aems_mesh;

typedef enum aems_part_kind {
    AEMS_PART_MEMBER = 1,     /* a deformable member tube (one instance) */
    AEMS_PART_BUMPER = 2      /* the rigid bumper plate */
} aems_part_kind;

/* One shell part. Nodes owned: node_first .. node_first + node_count - 1; elements:
 * elem_first .. elem_first + elem_count - 1 (ids, 1-based). */
typedef struct aems_mesh_part {
    int id;                   /* part id, 1.. in the documented order */
    aems_part_kind kind;
    char name[AEMS_NAME_MAX]; /* member name ("k2p") or "bumper" */
    char label[2 * AEMS_NAME_MAX]; /* unique label: "k2p", or "k2p_right" (+y) / "k2p_left" (-y) when mirrored, or "k2p_<tube>" */
    int member;               /* index into aems_fe_input.member, -1 for the bumper */
    int instance;             /* 0, or 1 for the mirrored copy */
    int tube;                 /* layout tube index, -1 for the bumper */
    int region;               /* 1, 2, or 0 for the bumper */
    double thickness_m;
    long node_first, node_count;
    long elem_first, elem_count;
    /* Member parts: the grid. A ring has n_circ nodes (closed, = 2 (nb + nh)); there are
     * n_rows element rows along x, so rings 0..n_rows; ring 0 at x0_m, ring n_rows at x1_m. */
    int nb, nh, n_circ, n_rows;
    double x0_m, x1_m;        /* front and rear x of the member (gap included) */
    double yc_m, zc_m;        /* centre of the section */
    double bm_m, hm_m;        /* mid-surface width b - t and height h - t */
    /* Bumper: n_rows x nb elements in the plane x = x0_m, y from yc-bm/2, z from zc-hm/2. */
} aems_mesh_part;

/* Reference nodes (after all shell nodes, in this order). */
typedef enum aems_ref_node {
    AEMS_REF_ENGINE = 0,      /* engine CG: carries the engine lumped mass */
    AEMS_REF_BODY = 1,        /* body CG: carries the body lumped mass */
    AEMS_REF_BUMPER = 2,      /* bumper rigid-body reference (centre of the plate) */
    AEMS_REF_COUNT = 3
} aems_ref_node;

/* Build the (implicit) mesh of `in` on `layout`. Checks both, the match between the design
 * members and the layout segments (every member used, regions equal, count == instances),
 * element size against the members (aspect ratio <= 2, at least 1 element per face). */
int aems_mesh_build(const aems_fe_input *in, const aems_layout *layout, aems_mesh **out,
                    aems_error *err);
void aems_mesh_free(aems_mesh *m);

/* The input and layout the mesh was built from (copies owned by the mesh). */
const aems_fe_input *aems_mesh_input(const aems_mesh *m);
const aems_layout *aems_mesh_layout(const aems_mesh *m);

size_t aems_mesh_part_count(const aems_mesh *m);
const aems_mesh_part *aems_mesh_part_get(const aems_mesh *m, size_t i); /* i = id - 1 */
long aems_mesh_node_count(const aems_mesh *m);    /* all nodes, reference nodes included */
long aems_mesh_shell_node_count(const aems_mesh *m);
long aems_mesh_element_count(const aems_mesh *m); /* all shells */

/* The k-th node owned by part p (0 <= k < node_count): its id and SI coordinates. */
void aems_mesh_part_node(const aems_mesh *m, const aems_mesh_part *p, long k, long *id,
                         double xyz[3]);

/* The k-th element of part p (0 <= k < elem_count): its id and its 4 node ids, numbered so
 * that the normal points out of the tube (bumper: along -x, towards the wall). */
void aems_mesh_part_element(const aems_mesh *m, const aems_mesh_part *p, long k, long *id,
                            long nodes[4]);

/* Node id of node j (0 <= j < n_circ) of ring r (0 <= r <= n_rows) of member part p; rings
 * include a ring shared with a same-region member in front. j = 0 is the corner (y-, z-) of the mid-surface and j
 * runs along +y on the bottom face, then +z, -y, -z (counter-clockwise seen from +x).
 * Use it for the end-ring node sets (r = 0: front, r = n_rows: rear). */
long aems_mesh_ring_node(const aems_mesh *m, const aems_mesh_part *p, int r, int j);

/* The ring of member part p that the rigid body `which` holds, or -1: the engine holds the
 * rings at the engine-mount plane (the rear ring of the last region-2 member and the front
 * ring of the first region-1 member of each tube; a tube without region 2 gives its front
 * ring, one without region 1 its rear ring), the body the rear ring of each tube's last
 * member when it is in region 1, the bumper the front ring of each tube. */
int aems_mesh_tie_ring(const aems_mesh *m, const aems_mesh_part *p, aems_ref_node which);

/* The rigid spacer along x where a rigid body joins two contact surfaces (no initial
 * penetration): AEMS_REF_ENGINE, between the region-2 and region-1 members of a tube (the
 * largest t2 + t1, 0 without such a joint); AEMS_REF_BUMPER, between the bumper plate (at
 * x = gap) and the tubes' front (bumper thickness + the thickest first member, 0 without a
 * bumper); 0 for the body. */
double aems_mesh_joint_gap(const aems_mesh *m, aems_ref_node which);

/* The optional trigger (aems_fe_input.trigger, issue 16): in the first member of each tube,
 * the ring nearest H/2 behind its front (H = 0.99 t^(1/3) C^(2/3), the fold half-wavelength;
 * at least ring 1, at most n_rows - 1) has its face nodes (corners excluded) moved by one
 * wall thickness t: inwards on the h faces (the y sides), outwards on the b faces (the z
 * sides), the alternating dents that start the progressive (symmetric) folding mode at the
 * front. Returns that ring, or -1 (trigger off, not a front member, or fewer than 2 rows). */
int aems_mesh_trigger_ring(const aems_mesh *m, const aems_mesh_part *p);

/* SI coordinates of any node id (1..node_count); returns AEMS_EINVAL for a bad id. */
int aems_mesh_node_xyz(const aems_mesh *m, long id, double xyz[3]);

/* Reference node: its id and SI coordinates. */
long aems_mesh_ref_node(const aems_mesh *m, aems_ref_node which, double xyz[3]);

/* Closed-form properties of one member instance (design member index i). */
typedef struct aems_member_info {
    double area_m2;           /* FE section area: t * mid-perimeter = 2t(b + h) - 4t^2 */
    double length_m;          /* l */
    double mass_kg;           /* density * area * l, one instance */
    double shell_area_m2;     /* mid-surface area 2 (b - t + h - t) l, one instance */
    int count;                /* instances in the mesh */
} aems_member_info;
int aems_mesh_member_info(const aems_mesh *m, int member, aems_member_info *out);

/* ---- mass bookkeeping (fe_model.c) -------------------------------------------------- */

/* How the LMS total mass m1 + m2 is split in the FE model (paper Table 3). Shells of
 * region 1 belong to the body (m1); shells of region 2 and the bumper to the engine (m2);
 * the lumped masses on the CG reference nodes make up the rest. */
typedef struct aems_fe_mass_balance {
    double lms_m1_kg, lms_m2_kg;  /* the LMS masses */
    double shells_region1_kg;     /* all instances of region-1 members */
    double shells_region2_kg;
    double bumper_kg;             /* rigid bumper plate */
    double body_lumped_kg;        /* m1 - shells_region1 */
    double engine_lumped_kg;      /* m2 - shells_region2 - bumper */
    double structure_kg;          /* shells + bumper */
    double total_kg;              /* lumped + structure, equals m1 + m2 */
} aems_fe_mass_balance;

/* The balance of a mesh; AEMS_EDESIGN when a lumped mass would be negative (the structure
 * is heavier than its LMS mass), naming the mass and the excess. */
int aems_fe_mass_balance_compute(const aems_mesh *m, aems_fe_mass_balance *out,
                                 aems_error *err);

/* Mass properties of the engine or the body rigid body (fe_model.c), for the decks' rigid
 * bodies with inertia (LS-DYNA *CONSTRAINED_NODAL_RIGID_BODY_INERTIA, Abaqus *MASS + *ROTARY
 * INERTIA). The lumped mass is that of the mass balance; the tied rings' nodes carry a quarter
 * of each shell next to them (the solvers' lumped shell mass), which a rigid body with given
 * mass properties no longer counts, so tm_kg = lumped + tied. The inertia is about the CG node
 * in global axes: the lumped mass as a uniform box of box_m (AEMS_FE_*_BOX_*) plus the tied
 * nodes as point masses. */
typedef struct aems_fe_rigid_body {
    long ref_node;                /* the CG node */
    double xyz_m[3];              /* its position */
    double lumped_kg;             /* the mass balance's lumped mass */
    double tied_kg;               /* the tied rings' nodal share of the shell mass */
    double tm_kg;                 /* lumped + tied: the rigid body's whole mass */
    double box_m[3];              /* the assumed extent of the lumped mass */
    double box_inertia_kg_m2[3];  /* Ixx, Iyy, Izz of the lumped mass alone: m (b^2 + c^2)/12 */
    double inertia_kg_m2[6];      /* IXX IXY IXZ IYY IYZ IZZ about the CG node (box + tied) */
} aems_fe_rigid_body;

/* The engine (AEMS_REF_ENGINE) or body (AEMS_REF_BODY) rigid body of a mesh. */
int aems_fe_rigid_body_compute(const aems_mesh *m, aems_ref_node which, aems_fe_rigid_body *out,
                               aems_error *err);

#ifdef __cplusplus
}
#endif
#endif
