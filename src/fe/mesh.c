/* mesh.c — the structured shell mesher of the FE model (docs/fe-model.md). The mesh is
 * implicit: a few numbers per part, every node and element computed from its index, so that
 * exporters stream models of any size in constant memory. Numbering: see mesh.h. */
#include "aems/mesh.h"
#include "aems/crush.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_PARTS (AEMS_LAYOUT_MAX_TUBES * 2 * AEMS_LAYOUT_MAX_SEGMENTS + 1)
/* Every node and element id (mass elements included) stays below 10^8, the I8 fields of the
 * LS-DYNA *NODE and *ELEMENT_SHELL cards: about 10^8 shells, a 12 GB keyword deck. */
#define AEMS_MESH_MAX_ID 99999990L

struct aems_mesh {
    aems_fe_input in;
    aems_layout layout;
    size_t n_parts;
    aems_mesh_part part[MAX_PARTS];
    int prev[MAX_PARTS];      /* member part: index of the part owning its ring 0, or -1 */
    long n_shell_nodes, n_nodes, n_elems;
    double ref_xyz[AEMS_REF_COUNT][3];
    long ref_id[AEMS_REF_COUNT];
    double joint_gap_m[AEMS_REF_COUNT]; /* the rigid spacers (aems_mesh_joint_gap) */
};

const aems_fe_input *aems_mesh_input(const aems_mesh *m) { return &m->in; }
const aems_layout *aems_mesh_layout(const aems_mesh *m) { return &m->layout; }

double aems_mesh_joint_gap(const aems_mesh *m, aems_ref_node which)
{
    return which >= 0 && which < AEMS_REF_COUNT ? m->joint_gap_m[which] : 0;
}

/* The rigid spacers of the contact (issue 16, Starter warnings 1167/343 of the shared run:
 * 104 initial penetrations, the k2 and k1 rings at the engine mount 0.25 mm apart on their
 * own mid-surfaces, inside the contact distance (t_a + t_b)/2). Where a rigid body joins two
 * contact surfaces, they are set apart along x by t_a + t_b, twice that distance: at the
 * engine mount the largest sum of the region-2 and region-1 walls that meet there, at the
 * front the bumper plate's thickness plus the thickest first member. The rigid body spans the
 * spacer, so no member length, mass or stiffness changes. */
static void joint_gaps(const aems_fe_input *in, const aems_layout *layout, double gap[])
{
    for (size_t t = 0; t < layout->n_tubes; t++) {
        const aems_layout_tube *tu = &layout->tube[t];
        double t0 = in->member[aems_fe_input_find(in, tu->segment[0].member)].t_m;
        if (layout->has_bumper)
            gap[AEMS_REF_BUMPER] = fmax(gap[AEMS_REF_BUMPER], layout->bumper_thickness_m + t0);
        for (size_t s = 1; s < tu->n_segments; s++)
            if (tu->segment[s - 1].region == 2 && tu->segment[s].region == 1)
                gap[AEMS_REF_ENGINE] = fmax(
                    gap[AEMS_REF_ENGINE],
                    in->member[aems_fe_input_find(in, tu->segment[s - 1].member)].t_m +
                        in->member[aems_fe_input_find(in, tu->segment[s].member)].t_m);
    }
}
size_t aems_mesh_part_count(const aems_mesh *m) { return m->n_parts; }
long aems_mesh_node_count(const aems_mesh *m) { return m->n_nodes; }
long aems_mesh_shell_node_count(const aems_mesh *m) { return m->n_shell_nodes; }
long aems_mesh_element_count(const aems_mesh *m) { return m->n_elems; }

const aems_mesh_part *aems_mesh_part_get(const aems_mesh *m, size_t i)
{
    return i < m->n_parts ? &m->part[i] : NULL;
}

void aems_mesh_free(aems_mesh *m)
{
    free(m);
}

/* Number of elements over a length for a target size: the fewest that keep each element no
 * longer than `size` (a tolerance keeps exact multiples exact). */
#define AEMS_MESH_MAX_DIVISIONS 1000000
static int divisions(double len, double size)
{
    double n = ceil(len / size - 1e-9);
    return n < 1 ? 1 : (int)n;
}

/* The element count a length needs, checked in double before any cast to int (issue 12,
 * F16: a member 1e-12 m long made 8.85e10 divisions across a section, an int overflow):
 * NaN or more than AEMS_MESH_MAX_DIVISIONS is -1, for the caller to refuse by name. */
static int checked_divisions(double len, double size)
{
    double n = ceil(len / size - 1e-9);
    if (!(n <= AEMS_MESH_MAX_DIVISIONS))
        return -1;
    return divisions(len, size);
}

/* Check the design against the layout: every segment names a design member of the same
 * region, every member is placed, counts equal the layout's instances, tubes run region 2
 * then region 1, members along a tube share b and h. */
static int match_layout(const aems_fe_input *in, const aems_layout *l, aems_error *err)
{
    int instances[AEMS_FE_MAX_MEMBERS] = {0};
    for (size_t t = 0; t < l->n_tubes; t++) {
        const aems_layout_tube *tu = &l->tube[t];
        int first = -1;
        for (size_t s = 0; s < tu->n_segments; s++) {
            const aems_layout_segment *sg = &tu->segment[s];
            int i = aems_fe_input_find(in, sg->member);
            if (i < 0)
                return aems_error_set(err, AEMS_EDESIGN,
                                      "layout %s, tube %s: member %s is not in the design",
                                      l->name, tu->name, sg->member);
            const aems_fe_member *mb = &in->member[i];
            if (mb->region != sg->region)
                return aems_error_set(err, AEMS_EDESIGN,
                                      "layout %s, tube %s: member %s is in region %d in the "
                                      "layout but region %d in the design", l->name, tu->name,
                                      sg->member, sg->region, mb->region);
            if (s > 0 && sg->region > tu->segment[s - 1].region)
                return aems_error_set(err, AEMS_EDESIGN,
                                      "layout %s, tube %s: member %s (region 2) behind a region-1"
                                      " member; tubes run region 2 then region 1 front to rear",
                                      l->name, tu->name, sg->member);
            if (first < 0)
                first = i;
            else if (mb->b_m != in->member[first].b_m || mb->h_m != in->member[first].h_m)
                return aems_error_set(err, AEMS_EDESIGN,
                                      "tube %s: member %s is %g x %g m but %s is %g x %g m; the "
                                      "members of one tube must share b and h", tu->name,
                                      mb->name, mb->b_m, mb->h_m, in->member[first].name,
                                      in->member[first].b_m, in->member[first].h_m);
            instances[i] += tu->mirror ? 2 : 1;
        }
        if (l->has_bumper && tu->segment[0].region != 2)
            return aems_error_set(err, AEMS_EDESIGN,
                                  "layout %s, tube %s: a tube joined to the bumper must start "
                                  "with a region-2 member, not %s", l->name, tu->name,
                                  tu->segment[0].member);
    }
    for (size_t i = 0; i < in->n_members; i++) {
        /* the input does not fit the layout: unusable input (AEMS_EINVAL), at the member */
        if (instances[i] == 0)
            return aems_error_member(err, in->member[i].name,
                                     aems_error_set(err, AEMS_EINVAL,
                                                    "member %s is not placed by layout %s",
                                                    in->member[i].name, l->name));
        if (instances[i] != in->member[i].count)
            return aems_error_member(err, in->member[i].name,
                                     aems_error_set(err, AEMS_EINVAL,
                                                    "member %s: the design has count n = %d but "
                                                    "layout %s places %d instance(s)",
                                                    in->member[i].name, in->member[i].count,
                                                    l->name, instances[i]));
    }
    return AEMS_OK;
}

/* Fill the CG position `cg` (NAN components take the defaults x0, 0, zmean). */
static void default_point(const double given[3], double x, double zmean, double out[3])
{
    out[0] = isnan(given[0]) ? x : given[0];
    out[1] = isnan(given[1]) ? 0.0 : given[1];
    out[2] = isnan(given[2]) ? zmean : given[2];
}

int aems_mesh_build(const aems_fe_input *in, const aems_layout *layout, aems_mesh **out,
                    aems_error *err)
{
    *out = NULL;
    int rc = aems_fe_input_check(in, err);
    if (rc)
        return rc;
    if ((rc = aems_layout_check(layout, err)))
        return rc;
    if ((rc = match_layout(in, layout, err)))
        return rc;
    aems_mesh *m = calloc(1, sizeof *m);
    if (!m)
        return aems_error_set(err, AEMS_ENOMEM, "mesh: out of memory");
    m->in = *in;
    m->layout = *layout;
    const double size = in->element_size_m;
    joint_gaps(in, layout, m->joint_gap_m);
    const double gap_b = m->joint_gap_m[AEMS_REF_BUMPER], gap_e = m->joint_gap_m[AEMS_REF_ENGINE];
    long node = 1, elem = 1;
    double ymin = INFINITY, ymax = -INFINITY, zmin = INFINITY, zmax = -INFINITY;
    double x_engine = 0, x_body = 0, zsum = 0;
    int n_engine = 0, n_body = 0, n_inst = 0;
    for (size_t t = 0; t < layout->n_tubes; t++) {
        const aems_layout_tube *tu = &layout->tube[t];
        const aems_fe_member *m0 = &in->member[aems_fe_input_find(in, tu->segment[0].member)];
        /* One section grid per tube (rings of equal n_circ), sized on its thickest member. */
        double tmax = 0, lmin = INFINITY;
        const char *shortest = m0->name;
        for (size_t s = 0; s < tu->n_segments; s++) {
            const aems_fe_member *mb = &in->member[aems_fe_input_find(in, tu->segment[s].member)];
            tmax = fmax(tmax, mb->t_m);
            if (mb->l_m < lmin)
                shortest = mb->name;
            lmin = fmin(lmin, mb->l_m);
        }
        double eff = fmin(fmin(size, lmin), fmin(m0->b_m - tmax, m0->h_m - tmax));
        int nb = checked_divisions(m0->b_m - tmax, eff), nh = checked_divisions(m0->h_m - tmax, eff);
        if (nb < 0 || nh < 0) {
            free(m);
            aems_error_set(err, AEMS_EINVAL,
                                  "member %s: l = %g m is the shortest of tube %s and sets its "
                                  "element size; its section (%g x %g m) would need %.3g x %.3g "
                                  "elements (at most %d each way): make the member longer",
                                  shortest, lmin, tu->name, m0->b_m, m0->h_m,
                                  ceil((m0->b_m - tmax) / eff), ceil((m0->h_m - tmax) / eff),
                                  AEMS_MESH_MAX_DIVISIONS);
            aems_error_set_subject(err, AEMS_SUBJECT_MEMBER, shortest, "l");
            return AEMS_EINVAL;
        }
        for (int inst = 0; inst < (tu->mirror ? 2 : 1); inst++) {
            double yc = inst ? -tu->y_m : tu->y_m;
            double x = in->gap_m + gap_b; /* the bumper plate at gap, the tubes behind it */
            int prev = -1;
            n_inst++;
            zsum += tu->z_m;
            for (size_t s = 0; s < tu->n_segments; s++) {
                int mi = aems_fe_input_find(in, tu->segment[s].member);
                const aems_fe_member *mb = &in->member[mi];
                aems_mesh_part *p = &m->part[m->n_parts];
                p->id = (int)m->n_parts + 1;
                p->kind = AEMS_PART_MEMBER;
                snprintf(p->name, sizeof p->name, "%s", mb->name);
                /* +y is the vehicle's right side (x rearwards, z up). */
                if (tu->mirror)
                    snprintf(p->label, sizeof p->label, "%s_%s", mb->name,
                             inst ? "left" : "right");
                else if (mb->count > 1)
                    snprintf(p->label, sizeof p->label, "%s_%s", mb->name, tu->name);
                else
                    snprintf(p->label, sizeof p->label, "%s", mb->name);
                p->member = mi;
                p->instance = inst;
                p->tube = (int)t;
                p->region = mb->region;
                p->thickness_m = mb->t_m;
                p->nb = nb;
                p->nh = nh;
                p->n_circ = 2 * (nb + nh);
                p->n_rows = checked_divisions(mb->l_m, eff);
                if (p->n_rows < 0) {
                    free(m);
                    aems_error_set(err, AEMS_EINVAL,
                                          "member %s: l = %g m at element size %g m would need "
                                          "%.3g rows of elements (at most %d)", mb->name,
                                          mb->l_m, eff, ceil(mb->l_m / eff),
                                          AEMS_MESH_MAX_DIVISIONS);
                    aems_error_set_subject(err, AEMS_SUBJECT_MEMBER, mb->name, "l");
                    return AEMS_EINVAL;
                }
                if (s > 0 && tu->segment[s - 1].region == 2 && mb->region == 1) {
                    x_engine += x + gap_e / 2; /* the engine CG: the middle of the spacer */
                    n_engine++;
                    x += gap_e;
                }
                p->x0_m = x;
                p->x1_m = x + mb->l_m;
                p->yc_m = yc;
                p->zc_m = tu->z_m;
                p->bm_m = mb->b_m - mb->t_m;
                p->hm_m = mb->h_m - mb->t_m;
                /* A new region starts with its own ring (the engine ties both). */
                if (s > 0 && tu->segment[s - 1].region != mb->region)
                    prev = -1;
                long rings = p->n_rows + (prev < 0 ? 1 : 0);
                p->node_first = node;
                p->node_count = rings * p->n_circ;
                p->elem_first = elem;
                p->elem_count = (long)p->n_rows * p->n_circ;
                node += p->node_count;
                elem += p->elem_count;
                m->prev[m->n_parts] = prev;
                prev = (int)m->n_parts++;
                x = p->x1_m;
            }
            const aems_layout_segment *first = &tu->segment[0];
            const aems_layout_segment *last = &tu->segment[tu->n_segments - 1];
            if (first->region == 1) {        /* no region 2: the engine drives the front */
                x_engine += in->gap_m + gap_b;
                n_engine++;
            } else if (last->region == 2) {  /* no region 1: the engine sits at the rear */
                x_engine += x;
                n_engine++;
            }
            if (last->region == 1) {
                x_body += x;
                n_body++;
            }
            ymin = fmin(ymin, yc - m0->b_m / 2);
            ymax = fmax(ymax, yc + m0->b_m / 2);
            zmin = fmin(zmin, tu->z_m - m0->h_m / 2);
            zmax = fmax(zmax, tu->z_m + m0->h_m / 2);
        }
    }
    if (layout->has_bumper) {
        aems_mesh_part *p = &m->part[m->n_parts];
        double w = ymax - ymin + 2 * layout->bumper_margin_m;
        double h = zmax - zmin + 2 * layout->bumper_margin_m;
        double eff = fmin(size, fmin(w, h));
        p->id = (int)m->n_parts + 1;
        p->kind = AEMS_PART_BUMPER;
        snprintf(p->name, sizeof p->name, "bumper");
        snprintf(p->label, sizeof p->label, "bumper");
        p->member = -1;
        p->tube = -1;
        p->region = 0;
        p->thickness_m = layout->bumper_thickness_m;
        p->nb = checked_divisions(w, eff);
        p->n_rows = checked_divisions(h, eff);
        if (p->nb < 0 || p->n_rows < 0) {
            free(m);
            return aems_error_set(err, AEMS_EINVAL,
                                  "layout %s: the bumper (%g x %g m) at element size %g m would "
                                  "need %.3g x %.3g elements (at most %d each way)",
                                  layout->name, w, h, eff, ceil(w / eff), ceil(h / eff),
                                  AEMS_MESH_MAX_DIVISIONS);
        }
        p->x0_m = p->x1_m = in->gap_m;
        p->yc_m = (ymin + ymax) / 2;
        p->zc_m = (zmin + zmax) / 2;
        p->bm_m = w;
        p->hm_m = h;
        p->node_first = node;
        p->node_count = (long)(p->nb + 1) * (p->n_rows + 1);
        p->elem_first = elem;
        p->elem_count = (long)p->nb * p->n_rows;
        node += p->node_count;
        elem += p->elem_count;
        m->prev[m->n_parts] = -1;
        m->n_parts++;
    }
    if (elem - 1 > AEMS_MESH_MAX_ID || node + AEMS_REF_COUNT > AEMS_MESH_MAX_ID) {
        long ne = elem - 1, nn = node - 1;
        free(m);
        aems_error_set(err, AEMS_EINVAL,
                       "element size %g m gives %ld shells and %ld nodes; ids must stay below "
                       "%ld (8 digits): use a larger element size", size, ne, nn,
                       (long)AEMS_MESH_MAX_ID);
        aems_error_set_subject(err, AEMS_SUBJECT_ELEMENT, "element-size", NULL);
        return AEMS_EINVAL;
    }
    m->n_shell_nodes = node - 1;
    m->n_elems = elem - 1;
    double zmean = zsum / n_inst;
    default_point(layout->engine_cg_m, n_engine ? x_engine / n_engine : in->gap_m, zmean,
                  m->ref_xyz[AEMS_REF_ENGINE]);
    default_point(layout->body_cg_m, n_body ? x_body / n_body : in->gap_m, zmean,
                  m->ref_xyz[AEMS_REF_BODY]);
    m->ref_id[AEMS_REF_ENGINE] = node++;
    m->ref_id[AEMS_REF_BODY] = node++;
    if (layout->has_bumper) {
        const aems_mesh_part *b = &m->part[m->n_parts - 1];
        m->ref_xyz[AEMS_REF_BUMPER][0] = b->x0_m;
        m->ref_xyz[AEMS_REF_BUMPER][1] = b->yc_m;
        m->ref_xyz[AEMS_REF_BUMPER][2] = b->zc_m;
        m->ref_id[AEMS_REF_BUMPER] = node++;
    }
    m->n_nodes = node - 1;
    *out = m;
    return AEMS_OK;
}

/* Position of node j of ring r of a member part (its own section and x spacing), with the
 * trigger's dents on its trigger ring. */
static void ring_xyz(const aems_mesh *m, const aems_mesh_part *p, int r, int j, double xyz[3])
{
    xyz[0] = r == p->n_rows ? p->x1_m : p->x0_m + (p->x1_m - p->x0_m) * r / p->n_rows;
    double y0 = p->yc_m - p->bm_m / 2, z0 = p->zc_m - p->hm_m / 2;
    double db = p->bm_m / p->nb, dh = p->hm_m / p->nh;
    int nb = p->nb, nh = p->nh;
    if (j < nb) {                      /* bottom face, +y */
        xyz[1] = y0 + db * j;
        xyz[2] = z0;
    } else if (j < nb + nh) {          /* right face (y+), +z */
        xyz[1] = y0 + p->bm_m;
        xyz[2] = z0 + dh * (j - nb);
    } else if (j < 2 * nb + nh) {      /* top face, -y */
        xyz[1] = y0 + p->bm_m - db * (j - nb - nh);
        xyz[2] = z0 + p->hm_m;
    } else {                           /* left face (y-), -z */
        xyz[1] = y0;
        xyz[2] = z0 + p->hm_m - dh * (j - 2 * nb - nh);
    }
    if (r == aems_mesh_trigger_ring(m, p)) { /* dents: face nodes, corners excluded */
        double d = p->thickness_m;
        if ((j > nb && j < nb + nh) || j > 2 * nb + nh)  /* y sides: inwards */
            xyz[1] += xyz[1] > p->yc_m ? -d : d;
        else if ((j > 0 && j < nb) || (j > nb + nh && j < 2 * nb + nh)) /* z sides: out */
            xyz[2] += xyz[2] > p->zc_m ? d : -d;
    }
}

long aems_mesh_ring_node(const aems_mesh *m, const aems_mesh_part *p, int r, int j)
{
    size_t idx = (size_t)(p - m->part);
    if (r == 0 && m->prev[idx] >= 0) {
        const aems_mesh_part *q = &m->part[m->prev[idx]];
        return aems_mesh_ring_node(m, q, q->n_rows, j);
    }
    int r_own = m->prev[idx] >= 0 ? r - 1 : r;
    return p->node_first + (long)r_own * p->n_circ + j;
}

void aems_mesh_part_node(const aems_mesh *m, const aems_mesh_part *p, long k, long *id,
                         double xyz[3])
{
    *id = p->node_first + k;
    if (p->kind == AEMS_PART_BUMPER) {
        long i = k % (p->nb + 1), r = k / (p->nb + 1);
        xyz[0] = p->x0_m;
        xyz[1] = p->yc_m - p->bm_m / 2 + p->bm_m * i / p->nb;
        xyz[2] = p->zc_m - p->hm_m / 2 + p->hm_m * r / p->n_rows;
        return;
    }
    int first_ring = m->prev[p - m->part] >= 0 ? 1 : 0;
    ring_xyz(m, p, (int)(k / p->n_circ) + first_ring, (int)(k % p->n_circ), xyz);
}

void aems_mesh_part_element(const aems_mesh *m, const aems_mesh_part *p, long k, long *id,
                            long nodes[4])
{
    *id = p->elem_first + k;
    if (p->kind == AEMS_PART_BUMPER) {
        long i = k % p->nb, r = k / p->nb, w = p->nb + 1, b = p->node_first;
        /* (y, z) grid; order (i,r) (i,r+1) (i+1,r+1) (i+1,r): normal z x y = -x */
        nodes[0] = b + r * w + i;
        nodes[1] = b + (r + 1) * w + i;
        nodes[2] = b + (r + 1) * w + i + 1;
        nodes[3] = b + r * w + i + 1;
        return;
    }
    int r = (int)(k / p->n_circ), j = (int)(k % p->n_circ), j1 = (j + 1) % p->n_circ;
    nodes[0] = aems_mesh_ring_node(m, p, r, j);
    nodes[1] = aems_mesh_ring_node(m, p, r, j1);
    nodes[2] = aems_mesh_ring_node(m, p, r + 1, j1);
    nodes[3] = aems_mesh_ring_node(m, p, r + 1, j);
}

int aems_mesh_node_xyz(const aems_mesh *m, long id, double xyz[3])
{
    if (id < 1 || id > m->n_nodes)
        return AEMS_EINVAL;
    if (id > m->n_shell_nodes) {
        for (int r = 0; r < AEMS_REF_COUNT; r++)
            if (m->ref_id[r] == id) {
                memcpy(xyz, m->ref_xyz[r], sizeof m->ref_xyz[r]);
                return AEMS_OK;
            }
        return AEMS_EINVAL;
    }
    size_t lo = 0, hi = m->n_parts; /* last part with node_first <= id */
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (m->part[mid].node_first <= id)
            lo = mid;
        else
            hi = mid;
    }
    long kid;
    aems_mesh_part_node(m, &m->part[lo], id - m->part[lo].node_first, &kid, xyz);
    return AEMS_OK;
}

long aems_mesh_ref_node(const aems_mesh *m, aems_ref_node which, double xyz[3])
{
    if (which < 0 || which >= AEMS_REF_COUNT || m->ref_id[which] == 0)
        return 0;
    if (xyz)
        memcpy(xyz, m->ref_xyz[which], sizeof m->ref_xyz[which]);
    return m->ref_id[which];
}

int aems_mesh_member_info(const aems_mesh *m, int member, aems_member_info *out)
{
    if (member < 0 || (size_t)member >= m->in.n_members)
        return AEMS_EINVAL;
    const aems_fe_member *mb = &m->in.member[member];
    double bm = mb->b_m - mb->t_m, hm = mb->h_m - mb->t_m;
    out->area_m2 = mb->t_m * 2 * (bm + hm);
    out->length_m = mb->l_m;
    out->mass_kg = m->in.material.density_kg_m3 * out->area_m2 * mb->l_m;
    out->shell_area_m2 = 2 * (bm + hm) * mb->l_m;
    out->count = 0;
    for (size_t i = 0; i < m->n_parts; i++)
        if (m->part[i].member == member)
            out->count++;
    return AEMS_OK;
}

/* Whether part index i is the first / last member of its tube instance. */
static int first_in_tube(const aems_mesh *m, size_t i)
{
    const aems_mesh_part *p = &m->part[i], *q = i ? &m->part[i - 1] : NULL;
    return !q || q->kind != AEMS_PART_MEMBER || q->tube != p->tube || q->instance != p->instance;
}

static int last_in_tube(const aems_mesh *m, size_t i)
{
    const aems_mesh_part *p = &m->part[i], *q = i + 1 < m->n_parts ? &m->part[i + 1] : NULL;
    return !q || q->kind != AEMS_PART_MEMBER || q->tube != p->tube || q->instance != p->instance;
}

int aems_mesh_trigger_ring(const aems_mesh *m, const aems_mesh_part *p)
{
    if (!m->in.trigger || p->kind != AEMS_PART_MEMBER || p->n_rows < 2 ||
        !first_in_tube(m, (size_t)(p - m->part)))
        return -1;
    const aems_fe_member *mb = &m->in.member[p->member];
    double H = aems_crush_fold_half_wavelength_m(mb->t_m, 0.5 * (mb->b_m + mb->h_m));
    double row = (p->x1_m - p->x0_m) / p->n_rows;
    int r = (int)lround(0.5 * H / row);
    return r < 1 ? 1 : r > p->n_rows - 1 ? p->n_rows - 1 : r;
}

int aems_mesh_tie_ring(const aems_mesh *m, const aems_mesh_part *p, aems_ref_node which)
{
    if (p->kind != AEMS_PART_MEMBER)
        return -1;
    size_t i = (size_t)(p - m->part);
    int first = first_in_tube(m, i), last = last_in_tube(m, i);
    switch (which) {
    case AEMS_REF_ENGINE:
        if (p->region == 1 && (first || m->part[i - 1].region == 2))
            return 0;
        if (p->region == 2 && (last || m->part[i + 1].region == 1))
            return p->n_rows;
        return -1;
    case AEMS_REF_BODY:
        return last && p->region == 1 ? p->n_rows : -1;
    case AEMS_REF_BUMPER:
        return first && m->layout.has_bumper ? 0 : -1;
    default:
        return -1;
    }
}
