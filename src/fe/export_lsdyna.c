/* export_lsdyna.c — the LS-DYNA keyword deck (.k) of the FE model, also read by OpenRadioss'
 * Starter (docs/fe-model.md). Fixed-width fields: 10 characters for most cards, *NODE as
 * I8,3E16 and *ELEMENT_SHELL with I8 ids. The mesher keeps every id below
 * 10^8 so that I8 always fits; coordinates are fixed point with the decimals that fit E16,
 * so no value needs the long format.
 * Control cards and output requests come from templates/lsdyna/main.k. */
#include "aems/export.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aems/template.h"
#include "aems/version.h"
#include "export_common.h"
#include "fe_format.h"

#define W 10

/* Ids of everything that is not a shell or node (docs/fe-model.md, "LS-DYNA ids"). */
typedef struct dyna {
    const aems_mesh *m;
    const aems_fe_input *in;
    aems_unit_scale u;
    aems_fe_mass_balance mb;
    fe_out *o;
    const aems_export_options *opt; /* NULL: no provenance lines */
    int bad;                 /* a field did not fit */
    int iw, rw, dec;         /* id width 8, coordinate width 16, decimals that fit */
    long pid_engine, pid_body, pid_bumper;
    long set_all, set_engine, set_body, set_bumper, set_members;
    long set_wall;           /* the rigid wall's nodes */
    long rb_bumper;          /* id of the bumper's nodal rigid body */
    aems_fe_rigid_body rb_engine, rb_body;
    long set_section0;       /* + part id: the part set of a member's cross section */
    long mid_steel, mid_rigid;
} dyna;

/* After formatting len bytes into fe_out_reserve's room: keep them, or (bad: a field did not
 * fit) drop them and mark the deck, which done() then refuses. */
static void keep_or_mark(dyna *d, size_t len, int bad)
{
    if (bad)
        d->bad = 1;
    else
        fe_out_commit(d->o, len);
}

/* An integer and a real field, right-aligned in w columns. */
static void fi(dyna *d, long v, int w)
{
    keep_or_mark(d, (size_t)w, fe_fmt_int(fe_out_reserve(d->o, (size_t)w), v, w));
}

static void fr(dyna *d, double v, int w)
{
    keep_or_mark(d, (size_t)w, fe_fmt_real(fe_out_reserve(d->o, (size_t)w), v, w));
}

static void nl(dyna *d)
{
    fe_out_put(d->o, "\n", 1);
}

static void str(dyna *d, const char *s)
{
    fe_out_str(d->o, s);
}

/* Finish a block: flush the buffer so the template engine's output stays in order. */
static int done(dyna *d, const char *what, aems_error *err)
{
    if (fe_out_flush(d->o))
        return aems_error_set(err, AEMS_EIO, "LS-DYNA deck: write error in %s", what);
    if (d->bad)
        return aems_error_set(err, AEMS_EINVAL, "LS-DYNA deck: a value of %s does not fit its "
                              "field", what);
    return AEMS_OK;
}

/* The provenance lines (design file, aems run's verdict), fe_provenance. */
static int blk_provenance(FILE *f, void *user, aems_error *err)
{
    dyna *d = user;
    fe_out_init(d->o, f);
    char text[512];
    fe_provenance(text, sizeof text, "$", d->opt);
    str(d, text);
    return done(d, "the provenance", err);
}

static int blk_mass_balance(FILE *f, void *user, aems_error *err)
{
    dyna *d = user;
    fe_out_init(d->o, f);
    char line[256];
    const aems_fe_mass_balance *b = &d->mb;
    fe_mass_balance_comment(line, sizeof line, "$", b);
    str(d, line);
    return done(d, "the mass balance", err);
}

/* *MAT_PIECEWISE_LINEAR_PLASTICITY for the members, *MAT_ELASTIC for the bumper plate. */
static int blk_materials(FILE *f, void *user, aems_error *err)
{
    dyna *d = user;
    const aems_fe_material *mat = &d->in->material;
    fe_out_init(d->o, f);
    str(d, "*MAT_PIECEWISE_LINEAR_PLASTICITY\n"
           "$#     mid        ro         e        pr      sigy      etan      fail      tdel\n");
    fi(d, d->mid_steel, W);
    fr(d, mat->density_kg_m3 * d->u.density, W);
    fr(d, mat->e_Pa * d->u.stress, W);
    fr(d, mat->nu, W);
    fr(d, mat->sy_Pa * d->u.stress, W);
    fr(d, mat->n_curve ? 0.0 : mat->etan_Pa * d->u.stress, W);
    fr(d, 0.0, W);
    fr(d, 0.0, W);
    nl(d);
    /* Cowper–Symonds on the curve (LCSR 0, VP 0): C = D in 1/(deck time), P = q */
    str(d, "$#       c         p      lcss      lcsr        vp\n");
    fr(d, mat->rate_d_per_s / d->u.time, W), fr(d, mat->rate_q, W), fi(d, 0, W), fi(d, 0, W);
    fr(d, 0.0, W);
    nl(d);
    str(d, "$#    eps1      eps2      eps3      eps4      eps5      eps6      eps7      eps8\n");
    for (size_t k = 0; k < 8; k++)
        fr(d, k < mat->n_curve ? mat->curve_eps[k] : 0.0, W);
    nl(d);
    str(d, "$#     es1       es2       es3       es4       es5       es6       es7       es8\n");
    for (size_t k = 0; k < 8; k++)
        fr(d, k < mat->n_curve ? mat->curve_sig_Pa[k] * d->u.stress : 0.0, W);
    nl(d);
    if (d->pid_bumper) {
        /* the bumper plate's shells: elastic steel, every node held by the bumper's nodal
         * rigid body (blk_constraints), so the material only sets their mass and time step;
         * *MAT_ELASTIC is LAW1 in OpenRadioss (NIP 1 in its section: no warning 1084) */
        str(d, "*MAT_ELASTIC\n"
               "$#     mid        ro         e        pr        da        db  not used\n");
        fi(d, d->mid_rigid, W);
        fr(d, mat->density_kg_m3 * d->u.density, W);
        fr(d, mat->e_Pa * d->u.stress, W);
        fr(d, mat->nu, W);
        fr(d, 0.0, W), fr(d, 0.0, W), fi(d, 0, W);
        nl(d);
    }
    return done(d, "the materials", err);
}

/* One *PART and *SECTION_SHELL (ELFORM 2, NIP 5, the design thickness) per shell part. */
static int blk_parts(FILE *f, void *user, aems_error *err)
{
    dyna *d = user;
    fe_out_init(d->o, f);
    char title[256];
    for (size_t i = 0; i < aems_mesh_part_count(d->m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(d->m, i);
        if (p->kind == AEMS_PART_MEMBER)
            snprintf(title, sizeof title, "%s (member %s, region %d, t %.4g mm)\n", p->label,
                     p->name, p->region, p->thickness_m * 1e3);
        else
            snprintf(title, sizeof title, "%s (rigid, t %.4g mm)\n", p->label,
                     p->thickness_m * 1e3);
        str(d, "*PART\n");
        str(d, title);
        str(d, "$#     pid     secid       mid     eosid      hgid      grav    adpopt      tmid\n");
        fi(d, p->id, W), fi(d, p->id, W);
        fi(d, p->kind == AEMS_PART_MEMBER ? d->mid_steel : d->mid_rigid, W);
        for (int k = 0; k < 5; k++)
            fi(d, 0, W);
        nl(d);
        str(d, "*SECTION_SHELL\n"
               "$#   secid    elform      shrf       nip     propt   qr/irid     icomp     setyp\n");
        /* NIP 5 through the members' thickness; 1 for the rigid bumper (OpenRadioss maps
         * *MAT_RIGID to LAW1 and warns, ID 1084, when a LAW1 shell has more than 1 point) */
        fi(d, p->id, W), fi(d, 2, W), fr(d, 0.8333, W);
        fi(d, p->kind == AEMS_PART_MEMBER ? 5 : 1, W), fr(d, 1.0, W);
        fi(d, 0, W), fi(d, 0, W), fi(d, 1, W);
        nl(d);
        str(d, "$#      t1        t2        t3        t4      nloc     marea      idof    edgset\n");
        double t = p->thickness_m * d->u.length;
        fr(d, t, W), fr(d, t, W), fr(d, t, W), fr(d, t, W), fr(d, 0.0, W), fr(d, 0.0, W);
        fr(d, 0.0, W), fi(d, 0, W);
        nl(d);
    }
    return done(d, "the parts", err);
}

static void node_line(dyna *d, long id, const double xyz[3])
{
    size_t len = (size_t)(d->iw + 3 * d->rw + 1);
    char *p = fe_out_reserve(d->o, len);
    int bad = fe_fmt_int(p, id, d->iw);
    for (int k = 0; k < 3; k++)
        bad |= fe_fmt_fixed(p + d->iw + k * d->rw, xyz[k] * d->u.length, d->dec, d->rw);
    p[len - 1] = '\n';
    keep_or_mark(d, len, bad);
}

static int blk_nodes(FILE *f, void *user, aems_error *err)
{
    dyna *d = user;
    fe_out_init(d->o, f);
    str(d, "*NODE\n$#   nid               x               y               z\n");
    double xyz[3];
    long id;
    for (size_t i = 0; i < aems_mesh_part_count(d->m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(d->m, i);
        for (long k = 0; k < p->node_count; k++) {
            aems_mesh_part_node(d->m, p, k, &id, xyz);
            node_line(d, id, xyz);
        }
    }
    for (int r = 0; r < AEMS_REF_COUNT; r++)
        if ((id = aems_mesh_ref_node(d->m, (aems_ref_node)r, xyz)))
            node_line(d, id, xyz);
    return done(d, "*NODE", err);
}

static int blk_elements(FILE *f, void *user, aems_error *err)
{
    dyna *d = user;
    fe_out_init(d->o, f);
    str(d, "*ELEMENT_SHELL\n$#   eid     pid      n1      n2      n3      n4\n");
    const size_t len = (size_t)(6 * d->iw + 1);
    long id, n[4];
    for (size_t i = 0; i < aems_mesh_part_count(d->m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(d->m, i);
        for (long k = 0; k < p->elem_count; k++) {
            aems_mesh_part_element(d->m, p, k, &id, n);
            char *s = fe_out_reserve(d->o, len);
            int bad = fe_fmt_int(s, id, d->iw) | fe_fmt_int(s + d->iw, p->id, d->iw);
            for (int c = 0; c < 4; c++)
                bad |= fe_fmt_int(s + (2 + c) * d->iw, n[c], d->iw);
            s[len - 1] = '\n';
            keep_or_mark(d, len, bad);
        }
    }
    return done(d, "*ELEMENT_SHELL", err);
}

/* A *SET_NODE_LIST of ids, 8 per line in 10-character fields. */
typedef struct idlist {
    long v[8];
    int n;
} idlist;

static void list_add(dyna *d, idlist *l, long id)
{
    l->v[l->n++] = id;
    if (l->n == 8) {
        for (int k = 0; k < 8; k++)
            fi(d, l->v[k], W);
        nl(d);
        l->n = 0;
    }
}

static void list_end(dyna *d, idlist *l)
{
    if (l->n) {
        for (int k = 0; k < l->n; k++)
            fi(d, l->v[k], W);
        nl(d);
    }
    l->n = 0;
}

static void set_header(dyna *d, const char *kw, long sid, const char *what)
{
    str(d, kw);
    str(d, "\n$ ");
    str(d, what);
    str(d, "\n$#     sid       da1       da2       da3       da4    solver\n");
    fi(d, sid, W), fr(d, 0.0, W), fr(d, 0.0, W), fr(d, 0.0, W), fr(d, 0.0, W);
    nl(d);
}

/* Rings of every tube instance that the engine / body / bumper rigid bodies hold
 * (aems_mesh_tie_ring). */
static void tie_rings(dyna *d, idlist *l, aems_ref_node which)
{
    for (size_t i = 0; i < aems_mesh_part_count(d->m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(d->m, i);
        int ring = aems_mesh_tie_ring(d->m, p, which);
        if (ring >= 0)
            for (int j = 0; j < p->n_circ; j++)
                list_add(d, l, aems_mesh_ring_node(d->m, p, ring, j));
    }
}

/* Is shell node `id` held by a rigid body: a node of a tied ring (engine, body or bumper) or of
 * the bumper plate? Such nodes are secondary nodes of the rigid bodies, which OpenRadioss
 * removes from a rigid wall (Starter warning 446 in the shared run: 458 nodes removed, so the
 * bumper never met the wall); the wall takes the rigid bodies' main nodes instead. */
static int held_by_rigid_body(const dyna *d, const aems_mesh_part *p, long k)
{
    if (p->kind != AEMS_PART_MEMBER)
        return 1;
    int first_ring = aems_mesh_ring_node(d->m, p, 0, 0) < p->node_first ? 1 : 0;
    int ring = (int)(k / p->n_circ) + first_ring;
    for (int r = 0; r < AEMS_REF_COUNT; r++)
        if (aems_mesh_tie_ring(d->m, p, (aems_ref_node)r) == ring)
            return 1;
    return 0;
}

static int blk_sets(FILE *f, void *user, aems_error *err)
{
    dyna *d = user;
    fe_out_init(d->o, f);
    idlist l = {{0}, 0};
    set_header(d, "*SET_NODE_LIST", d->set_all, "ALL_NODES: every node (initial velocity)");
    for (long id = 1; id <= aems_mesh_node_count(d->m); id++)
        list_add(d, &l, id);
    list_end(d, &l);
    /* the rigid bodies' secondary nodes; their main node (PNODE) is the CG / reference node */
    set_header(d, "*SET_NODE_LIST", d->set_engine, "ENGINE: rings at the engine mount");
    tie_rings(d, &l, AEMS_REF_ENGINE);
    list_end(d, &l);
    set_header(d, "*SET_NODE_LIST", d->set_body, "BODY: rear rings");
    tie_rings(d, &l, AEMS_REF_BODY);
    list_end(d, &l);
    if (d->pid_bumper) {
        set_header(d, "*SET_NODE_LIST", d->set_bumper,
                   "BUMPER: the bumper plate's nodes + front rings of the tubes");
        const aems_mesh_part *b = aems_mesh_part_get(d->m, aems_mesh_part_count(d->m) - 1);
        for (long k = 0; k < b->node_count; k++)
            list_add(d, &l, b->node_first + k);
        tie_rings(d, &l, AEMS_REF_BUMPER);
        list_end(d, &l);
    }
    set_header(d, "*SET_NODE_LIST", d->set_wall,
               "WALL: the members' nodes outside the rigid bodies + the rigid bodies' main nodes");
    for (size_t i = 0; i < aems_mesh_part_count(d->m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(d->m, i);
        for (long k = 0; k < p->node_count; k++)
            if (!held_by_rigid_body(d, p, k))
                list_add(d, &l, p->node_first + k);
    }
    for (int r = 0; r < AEMS_REF_COUNT; r++) {
        long id = aems_mesh_ref_node(d->m, (aems_ref_node)r, NULL);
        if (id)
            list_add(d, &l, id);
    }
    list_end(d, &l);
    /* the self-contact's parts: every shell part, the bumper plate included (as the Abaqus
     * deck's general contact); aems_mesh_joint_gap keeps them apart at the rigid joints */
    set_header(d, "*SET_PART_LIST", d->set_members,
               "CONTACT: the members and the bumper plate (the self-contact)");
    for (size_t i = 0; i < aems_mesh_part_count(d->m); i++)
        list_add(d, &l, aems_mesh_part_get(d->m, i)->id);
    list_end(d, &l);
    /* one part set per member part, for its *DATABASE_CROSS_SECTION_PLANE */
    for (size_t i = 0; i < aems_mesh_part_count(d->m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(d->m, i);
        if (p->kind != AEMS_PART_MEMBER)
            continue;
        char what[2 * AEMS_NAME_MAX + 64];
        snprintf(what, sizeof what, "%s: the part of its cross section %d", p->label, p->id);
        set_header(d, "*SET_PART_LIST", d->set_section0 + p->id, what);
        list_add(d, &l, p->id);
        list_end(d, &l);
    }
    return done(d, "the sets", err);
}

/* One *DATABASE_CROSS_SECTION_PLANE_ID per member part (CSID = part id, so SECFORC's
 * section# is the part id): the plane x = the middle of the member's last element row (its
 * rear end, where the force reaches the engine or the body), normal +x, unbounded (LENL =
 * LENM = 0) but limited to the member's part set. Card layout: LS-DYNA's CSID/title, PSID
 * XCT YCT ZCT XCH YCH ZCH RADIUS, XHEV YHEV ZHEV LENL LENM ID ITYPE; OpenRadioss' LS-DYNA
 * reader maps it to /SECT (Radioss' "LS-DYNA Input Interface" page of the keyword). */
static int blk_cross_sections(FILE *f, void *user, aems_error *err)
{
    dyna *d = user;
    fe_out_init(d->o, f);
    for (size_t i = 0; i < aems_mesh_part_count(d->m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(d->m, i);
        if (p->kind != AEMS_PART_MEMBER)
            continue;
        double x = p->x1_m - 0.5 * (p->x1_m - p->x0_m) / p->n_rows;
        double L = d->u.length;
        char title[160];
        snprintf(title, sizeof title, "%.48s section force (rear element row)\n", p->label);
        str(d, "*DATABASE_CROSS_SECTION_PLANE_ID\n$#    csid                                                               title\n");
        fi(d, p->id, W);
        str(d, title);
        str(d, "$#    psid       xct       yct       zct       xch       ych       zch    radius\n");
        fi(d, d->set_section0 + p->id, W);
        fr(d, x * L, W), fr(d, p->yc_m * L, W), fr(d, p->zc_m * L, W);
        fr(d, (x + 0.1) * L, W), fr(d, p->yc_m * L, W), fr(d, p->zc_m * L, W), fr(d, 0.0, W);
        nl(d);
        str(d, "$#    xhev      yhev      zhev      lenl      lenm        id     itype\n");
        fr(d, x * L, W), fr(d, (p->yc_m + 0.1) * L, W), fr(d, p->zc_m * L, W);
        fr(d, 0.0, W), fr(d, 0.0, W), fi(d, 0, W), fi(d, 0, W);
        nl(d);
    }
    return done(d, "the cross sections", err);
}

/* The SPC card of a nodal rigid body in the axial motion (CMO 1: global directions, CON1 5:
 * y and z translation held, CON2 7: every rotation held; LS-DYNA's _SPC option, which
 * Radioss' LS-DYNA input page of *CONSTRAINED_NODAL_RIGID_BODY maps to /BCS). */
static void spc_card(dyna *d)
{
    str(d, "$#     cmo      con1      con2\n");
    fr(d, 1.0, W), fi(d, 5, W), fi(d, 7, W);
    nl(d);
}

/* Engine or body: *CONSTRAINED_NODAL_RIGID_BODY[_SPC]_INERTIA on the set of its tied rings,
 * PNODE = the CG node (massless, in no element: OpenRadioss takes it as the main node, so it
 * stays a rigid-wall node), the whole mass TM (lumped + the tied nodes' share; the nodal
 * masses are replaced by the given properties) and the inertia tensor about the CG
 * (aems_fe_rigid_body_compute). Card layout of LS-DYNA's keyword (pydyna's generated
 * ConstrainedNodalRigidBody[Spc]Inertia): PID CID NSID PNODE IPRT DRFLAG RRFLAG; [CMO CON1
 * CON2]; XC YC ZC TM IRCS NODEID; IXX IXY IXZ IYY IYZ IZZ; VTX VTY VTZ VRX VRY VRZ. Radioss'
 * page lists XCOG YCOG ZCOG TM node_ID on that card: NODEID and IRCS are left 0, so both
 * readings take the centre from XC YC ZC, the CG node's coordinates. VTX = -V0: LS-DYNA's
 * *INITIAL_VELOCITY (IRIGID 0) leaves the velocity of an _INERTIA body to this card. */
static void cnrb_inertia(dyna *d, long pid, long nsid, const aems_fe_rigid_body *rb,
                         const char *what)
{
    int axial = d->in->motion == AEMS_FE_MOTION_AXIAL;
    str(d, axial ? "*CONSTRAINED_NODAL_RIGID_BODY_SPC_INERTIA\n"
                 : "*CONSTRAINED_NODAL_RIGID_BODY_INERTIA\n");
    str(d, what);
    str(d, "$#     pid       cid      nsid     pnode      iprt    drflag    rrflag\n");
    fi(d, pid, W), fi(d, 0, W), fi(d, nsid, W), fi(d, rb->ref_node, W);
    for (int k = 0; k < 3; k++)
        fi(d, 0, W);
    nl(d);
    if (axial)
        spc_card(d);
    double L = d->u.length, I = d->u.mass * L * L;
    str(d, "$#      xc        yc        zc        tm      ircs    nodeid\n");
    fr(d, rb->xyz_m[0] * L, W), fr(d, rb->xyz_m[1] * L, W), fr(d, rb->xyz_m[2] * L, W);
    fr(d, rb->tm_kg * d->u.mass, W), fi(d, 0, W), fi(d, 0, W);
    nl(d);
    str(d, "$#     ixx       ixy       ixz       iyy       iyz       izz\n");
    for (int k = 0; k < 6; k++)
        fr(d, rb->inertia_kg_m2[k] * I, W);
    nl(d);
    str(d, "$#     vtx       vty       vtz       vrx       vry       vrz\n");
    fr(d, -d->in->v0_m_per_s * d->u.velocity, W);
    for (int k = 0; k < 5; k++)
        fr(d, 0.0, W);
    nl(d);
}

static int blk_constraints(FILE *f, void *user, aems_error *err)
{
    dyna *d = user;
    fe_out_init(d->o, f);
    cnrb_inertia(d, d->pid_engine, d->set_engine, &d->rb_engine,
                 "$ engine: rigid, its CG node + the engine-mount rings (mass, box inertia)\n");
    cnrb_inertia(d, d->pid_body, d->set_body, &d->rb_body,
                 "$ body: rigid, its CG node + the rear rings (mass, box inertia)\n");
    if (d->pid_bumper) {
        /* the bumper plate + front rings: a nodal rigid body whose main node is the bumper
         * reference node (mass and inertia from its nodes: the plate's shells) */
        int axial = d->in->motion == AEMS_FE_MOTION_AXIAL;
        str(d, axial ? "*CONSTRAINED_NODAL_RIGID_BODY_SPC\n" : "*CONSTRAINED_NODAL_RIGID_BODY\n");
        str(d, "$ bumper: rigid, the plate's nodes + the front rings, main node its centre\n"
               "$#     pid       cid      nsid     pnode      iprt    drflag    rrflag\n");
        fi(d, d->rb_bumper, W), fi(d, 0, W), fi(d, d->set_bumper, W);
        fi(d, aems_mesh_ref_node(d->m, AEMS_REF_BUMPER, NULL), W);
        for (int k = 0; k < 3; k++)
            fi(d, 0, W);
        nl(d);
        if (axial)
            spc_card(d);
    }
    return done(d, "the constraints", err);
}

/* No *ELEMENT_MASS any more: the lumped masses are in the rigid bodies' TM. A comment says so
 * (the placeholder stays for templates that use it). */
static int blk_masses(FILE *f, void *user, aems_error *err)
{
    dyna *d = user;
    fe_out_init(d->o, f);
    char line[200];
    snprintf(line, sizeof line, "$ lumped masses: engine %.6g kg, body %.6g kg, in the TM of their "
             "rigid bodies\n", d->mb.engine_lumped_kg, d->mb.body_lumped_kg);
    str(d, line);
    return done(d, "the masses", err);
}

/* A value placeholder holding one right-aligned fixed-width field. */
static int set_int(aems_template_vars *v, const char *name, long x, int *bad)
{
    char b[32] = {0};
    *bad |= fe_fmt_int(b, x, W);
    return aems_template_set(v, name, b);
}

static int set_real(aems_template_vars *v, const char *name, double x, int *bad)
{
    char b[32] = {0};
    *bad |= fe_fmt_real(b, x, W);
    return aems_template_set(v, name, b);
}

static int set_text(aems_template_vars *v, const char *name, const char *s)
{
    char b[32];
    snprintf(b, sizeof b, "%*s", W, s);
    return aems_template_set(v, name, b);
}

int aems_export_lsdyna(const aems_mesh *m, const char *path, const aems_export_options *o,
                       aems_error *err)
{
    dyna d;
    memset(&d, 0, sizeof d);
    d.m = m;
    d.opt = o;
    d.in = aems_mesh_input(m);
    aems_unit_system us = aems_export_units(d.in, "lsdyna");
    d.u = aems_units_scale(us);
    int rc = aems_fe_mass_balance_compute(m, &d.mb, err);
    if (rc)
        return rc;
    size_t np = aems_mesh_part_count(m);
    const aems_mesh_part *last = aems_mesh_part_get(m, np - 1);
    long npid = (long)np;
    d.pid_bumper = last->kind == AEMS_PART_BUMPER ? last->id : 0;
    d.pid_engine = npid + 1;
    d.pid_body = npid + 2;
    d.rb_bumper = npid + 3;
    d.set_all = 1, d.set_engine = 2, d.set_body = 3, d.set_bumper = 4, d.set_members = 5;
    d.set_wall = 6;
    if ((rc = aems_fe_rigid_body_compute(m, AEMS_REF_ENGINE, &d.rb_engine, err)) ||
        (rc = aems_fe_rigid_body_compute(m, AEMS_REF_BODY, &d.rb_body, err)))
        return rc;
    d.set_section0 = 10;
    d.mid_steel = 1, d.mid_rigid = 2;
    long max_id = aems_mesh_node_count(m) > aems_mesh_element_count(m)
                      ? aems_mesh_node_count(m) : aems_mesh_element_count(m);
    if (max_id > 99999999L)
        return aems_error_set(err, AEMS_EINVAL, "%s: id %ld does not fit the I8 fields of "
                              "*NODE / *ELEMENT_SHELL", path, max_id);
    d.iw = 8;
    d.rw = 16;
    d.dec = fe_fixed_decimals(fe_max_coordinate(m) * d.u.length, d.rw);

    aems_template_vars *v = aems_template_vars_new();
    d.o = malloc(sizeof *d.o);
    if (!v || !d.o) {
        aems_template_vars_free(v);
        free(d.o);
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
    }
    static const char *const len_name[] = {"m", "m", "mm", "mm"};
    static const char *const time_name[] = {"sec", "sec", "ms", "sec"};
    static const char *const mass_name[] = {"kg", "kg", "kg", "mtrc_ton"};
    int bad = 0;
    char title[FE_SAFE_TEXT_MAX + 1];
    fe_safe_text(title, sizeof title, d.in->title);
    rc = aems_template_set(v, "title", title);
    rc |= aems_template_set(v, "units_name", d.u.name);
    rc |= aems_template_set(v, "units_description", d.u.description);
    rc |= set_text(v, "units_length", len_name[us]);
    rc |= set_text(v, "units_time", time_name[us]);
    rc |= set_text(v, "units_mass", mass_name[us]);
    rc |= set_real(v, "t_end", d.in->t_end_s * d.u.time, &bad);
    /* history: t_end / 1000, at most AEMS_FE_HISTORY_DT_MAX_S (0.1 ms: CFC 60 wants >= 10 kHz) */
    double dt_hist = fmin(d.in->t_end_s / 1000, AEMS_FE_HISTORY_DT_MAX_S);
    rc |= set_real(v, "dt_history", dt_hist * d.u.time, &bad);
    rc |= aems_template_set(v, "aems_version", aems_version());
    rc |= set_real(v, "dt_plot", d.in->t_end_s * d.u.time / 50, &bad);
    rc |= set_int(v, "engine_node", aems_mesh_ref_node(m, AEMS_REF_ENGINE, NULL), &bad);
    rc |= set_int(v, "body_node", aems_mesh_ref_node(m, AEMS_REF_BODY, NULL), &bad);
    if (d.pid_bumper)
        rc |= set_int(v, "bumper_node", aems_mesh_ref_node(m, AEMS_REF_BUMPER, NULL), &bad);
    else
        rc |= aems_template_set(v, "bumper_node", "");
    rc |= set_int(v, "all_nodes_set", d.set_all, &bad);
    rc |= set_int(v, "wall_nodes_set", d.set_wall, &bad);
    rc |= set_real(v, "wall_friction", AEMS_FE_WALL_FRICTION, &bad);
    rc |= set_int(v, "member_parts_set", d.set_members, &bad);
    rc |= set_int(v, "wall_id", 1, &bad);
    rc |= set_int(v, "contact_id", 1, &bad);
    rc |= set_real(v, "vx", -d.in->v0_m_per_s * d.u.velocity, &bad);
    rc |= set_real(v, "wall_normal_head", 1.0, &bad);
    rc |= aems_template_set_block(v, "provenance", blk_provenance, &d);
    rc |= aems_template_set_block(v, "mass_balance", blk_mass_balance, &d);
    rc |= aems_template_set_block(v, "materials", blk_materials, &d);
    rc |= aems_template_set_block(v, "parts", blk_parts, &d);
    rc |= aems_template_set_block(v, "nodes", blk_nodes, &d);
    rc |= aems_template_set_block(v, "elements", blk_elements, &d);
    rc |= aems_template_set_block(v, "sets", blk_sets, &d);
    rc |= aems_template_set_block(v, "constraints", blk_constraints, &d);
    rc |= aems_template_set_block(v, "cross_sections", blk_cross_sections, &d);
    rc |= aems_template_set_block(v, "masses", blk_masses, &d);
    if (rc || bad) {
        aems_template_vars_free(v);
        free(d.o);
        return aems_error_set(err, rc ? AEMS_ENOMEM : AEMS_EINVAL,
                              "%s: cannot set the template values (a value does not fit 10 "
                              "columns?)", path);
    }
    rc = fe_render_template(o ? o->templates_dir : NULL, "lsdyna/main.k", v, path, NULL, NULL,
                            err);
    aems_template_vars_free(v);
    free(d.o);
    return rc;
}
