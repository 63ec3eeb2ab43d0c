/* export_abaqus.c — the Abaqus/Explicit crash deck (.inp) and the Abaqus-syntax mesh block
 * shared with the CalculiX decks (docs/fe-model.md). The mesh goes to its own file (all nodes
 * in one *NODE block, S4R shells, sets) so that meshio can read it; the point masses, which
 * meshio cannot read, stay in the main deck (templates/abaqus/main.inp). */
#include "aems/export.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aems/template.h"
#include "aems/version.h"
#include "export_common.h"
#include "fe_format.h"

static void node_line(fe_out *o, long id, const double xyz[3], double scale, int dec)
{
    char *p = fe_out_reserve(o, 128), *q = p;
    q += fe_put_int(q, id);
    for (int k = 0; k < 3; k++) {
        *q++ = ',';
        *q++ = ' ';
        q += fe_put_fixed(q, xyz[k] * scale, dec);
    }
    *q++ = '\n';
    fe_out_commit(o, (size_t)(q - p));
}

/* Id lists, 16 per line. */
typedef struct inp_list {
    fe_out *o;
    int n;
} inp_list;

static void il_add(inp_list *l, long id)
{
    char *p = fe_out_reserve(l->o, 32), *q = p;
    if (l->n)
        *q++ = ',', *q++ = ' ';
    q += fe_put_int(q, id);
    if (++l->n == 16) {
        *q++ = '\n';
        l->n = 0;
    }
    fe_out_commit(l->o, (size_t)(q - p));
}

static void il_end(inp_list *l)
{
    if (l->n)
        fe_out_put(l->o, "\n", 1);
    l->n = 0;
}

/* The rings held by a rigid body (aems_mesh_tie_ring). */
static void tie_rings(const aems_mesh *m, inp_list *l, aems_ref_node which)
{
    for (size_t i = 0; i < aems_mesh_part_count(m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        int ring = aems_mesh_tie_ring(m, p, which);
        if (ring >= 0)
            for (int j = 0; j < p->n_circ; j++)
                il_add(l, aems_mesh_ring_node(m, p, ring, j));
    }
}

static void write_part_nodes(fe_out *o, const aems_mesh *m, const aems_mesh_part *p, int whole,
                             double scale, int dec)
{
    double xyz[3];
    long id;
    if (whole && p->kind == AEMS_PART_MEMBER && aems_mesh_ring_node(m, p, 0, 0) < p->node_first)
        for (int j = 0; j < p->n_circ; j++) { /* a ring shared with the member in front */
            id = aems_mesh_ring_node(m, p, 0, j);
            aems_mesh_node_xyz(m, id, xyz);
            node_line(o, id, xyz, scale, dec);
        }
    for (long k = 0; k < p->node_count; k++) {
        aems_mesh_part_node(m, p, k, &id, xyz);
        node_line(o, id, xyz, scale, dec);
    }
}

int aems_inp_write_mesh(FILE *out, const aems_mesh *m, const aems_inp_mesh_options *opt,
                        aems_error *err)
{
    fe_out *o = malloc(sizeof *o);
    if (!o)
        return aems_error_set(err, AEMS_ENOMEM, "mesh block: out of memory");
    fe_out_init(o, out);
    const double scale = opt->length_scale;
    const int dec = fe_fixed_decimals(fe_max_coordinate(m) * scale, 18);
    const int only = opt->only_part;
    const char *et = opt->element_type ? opt->element_type : "S4R";
    size_t np = aems_mesh_part_count(m);
    if (only < 0 || (size_t)only > np) {
        free(o);
        return aems_error_set(err, AEMS_EINVAL, "mesh block: no part %d (1..%zu)", only, np);
    }
    char line[256];
    fe_out_str(o, "*NODE\n");
    double xyz[3];
    long id;
    for (size_t i = 0; i < np; i++)
        if (!only || (size_t)only == i + 1)
            write_part_nodes(o, m, aems_mesh_part_get(m, i), only != 0, scale, dec);
    if (opt->with_ref_nodes)
        for (int r = 0; r < AEMS_REF_COUNT; r++)
            if ((id = aems_mesh_ref_node(m, (aems_ref_node)r, xyz)))
                node_line(o, id, xyz, scale, dec);
    for (size_t i = 0; i < np; i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        if (only && (size_t)only != i + 1)
            continue;
        snprintf(line, sizeof line, "*ELEMENT, TYPE=%s, ELSET=%s\n", et, p->label);
        fe_out_str(o, line);
        long n[4];
        for (long k = 0; k < p->elem_count; k++) {
            aems_mesh_part_element(m, p, k, &id, n);
            char *s = fe_out_reserve(o, 128), *q = s;
            q += fe_put_int(q, id);
            for (int c = 0; c < 4; c++)
                *q++ = ',', *q++ = ' ', q += fe_put_int(q, n[c]);
            *q++ = '\n';
            fe_out_commit(o, (size_t)(q - s));
        }
    }
    /* Sets: ALL_NODES, element sets by region, end rings, ties, reference nodes. */
    inp_list l = {o, 0};
    if (!only) {
        snprintf(line, sizeof line, "*NSET, NSET=ALL_NODES, GENERATE\n1, %ld, 1\n",
                 opt->with_ref_nodes ? aems_mesh_node_count(m) : aems_mesh_shell_node_count(m));
        fe_out_str(o, line);
        static const char *const groups[] = {"MEMBERS", "REGION1", "REGION2"};
        for (int g = 0; g < 3; g++) {
            int any = 0;
            for (size_t i = 0; i < np; i++) {
                const aems_mesh_part *p = aems_mesh_part_get(m, i);
                if (p->kind != AEMS_PART_MEMBER || (g && p->region != g))
                    continue;
                if (!any) /* by part element set names, one a line (as meshio reads) */
                    snprintf(line, sizeof line, "*ELSET, ELSET=%s\n", groups[g]),
                        fe_out_str(o, line);
                any = 1;
                snprintf(line, sizeof line, "%s\n", p->label);
                fe_out_str(o, line);
            }
        }
    }
    for (size_t i = 0; i < np; i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        if (p->kind != AEMS_PART_MEMBER || (only && (size_t)only != i + 1))
            continue;
        for (int end = 0; end < 2; end++) {
            snprintf(line, sizeof line, "*NSET, NSET=%s_%s\n", p->label, end ? "REAR" : "FRONT");
            fe_out_str(o, line);
            for (int j = 0; j < p->n_circ; j++)
                il_add(&l, aems_mesh_ring_node(m, p, end ? p->n_rows : 0, j));
            il_end(&l);
        }
    }
    if (!only) {
        static const char *const ties[] = {"ENGINE_TIE", "BODY_TIE", "BUMPER_TIE"};
        int has_bumper = aems_mesh_ref_node(m, AEMS_REF_BUMPER, NULL) != 0;
        for (int t = 0; t < (has_bumper ? 3 : 2); t++) {
            snprintf(line, sizeof line, "*NSET, NSET=%s\n", ties[t]);
            fe_out_str(o, line);
            tie_rings(m, &l, (aems_ref_node)t);
            il_end(&l);
        }
        if (opt->with_ref_nodes) {
            static const char *const refs[] = {"ENGINE_REF", "BODY_REF", "BUMPER_REF"};
            for (int r = 0; r < AEMS_REF_COUNT; r++)
                if ((id = aems_mesh_ref_node(m, (aems_ref_node)r, NULL))) {
                    snprintf(line, sizeof line, "*NSET, NSET=%s\n%ld\n", refs[r], id);
                    fe_out_str(o, line);
                }
        }
    }
    int rc = fe_out_flush(o) ? aems_error_set(err, AEMS_EIO, "mesh block: write error") : AEMS_OK;
    free(o);
    return rc;
}

typedef struct abq {
    const aems_mesh *m;
    const aems_fe_input *in;
    aems_unit_scale u;
    aems_fe_mass_balance mb;
    fe_out *o;
    const aems_export_options *opt; /* NULL: no provenance lines */
} abq;

static int flush_blk(abq *a, const char *what, aems_error *err)
{
    if (fe_out_flush(a->o))
        return aems_error_set(err, AEMS_EIO, "Abaqus deck: write error in %s", what);
    return AEMS_OK;
}

static void putg(abq *a, double v)
{
    char b[48];
    fe_fmt_g(b, sizeof b, v);
    fe_out_str(a->o, b);
}

/* The provenance lines (design file, aems run's verdict), fe_provenance. */
static int blk_provenance(FILE *f, void *user, aems_error *err)
{
    abq *a = user;
    fe_out_init(a->o, f);
    char text[512];
    fe_provenance(text, sizeof text, "**", a->opt);
    fe_out_str(a->o, text);
    return flush_blk(a, "the provenance", err);
}

static int blk_mass_balance(FILE *f, void *user, aems_error *err)
{
    abq *a = user;
    fe_out_init(a->o, f);
    char line[400];
    const aems_fe_mass_balance *b = &a->mb;
    fe_mass_balance_comment(line, sizeof line, "**", b);
    fe_out_str(a->o, line);
    return flush_blk(a, "the mass balance", err);
}

static int blk_materials(FILE *f, void *user, aems_error *err)
{
    abq *a = user;
    const aems_fe_material *mat = &a->in->material;
    fe_out_init(a->o, f);
    fe_out_str(a->o, "*MATERIAL, NAME=STEEL\n*DENSITY\n");
    putg(a, mat->density_kg_m3 * a->u.density);
    fe_out_str(a->o, ",\n*ELASTIC\n");
    putg(a, mat->e_Pa * a->u.stress);
    fe_out_str(a->o, ", ");
    putg(a, mat->nu);
    fe_out_str(a->o, "\n*PLASTIC\n");
    if (mat->n_curve) {
        for (size_t k = 0; k < mat->n_curve; k++) {
            putg(a, mat->curve_sig_Pa[k] * a->u.stress);
            fe_out_str(a->o, ", ");
            putg(a, mat->curve_eps[k]);
            fe_out_str(a->o, "\n");
        }
    } else { /* linear hardening with the tangent modulus, to a plastic strain of 1 */
        double h = mat->etan_Pa * mat->e_Pa / (mat->e_Pa - mat->etan_Pa);
        putg(a, mat->sy_Pa * a->u.stress);
        fe_out_str(a->o, ", 0.\n");
        putg(a, (mat->sy_Pa + h) * a->u.stress);
        fe_out_str(a->o, ", 1.\n");
    }
    if (mat->rate_d_per_s > 0) { /* Cowper–Symonds: ε̇ = D (σ/σ0 − 1)^q */
        fe_out_str(a->o, "*RATE DEPENDENT, TYPE=POWER LAW\n");
        putg(a, mat->rate_d_per_s / a->u.time);
        fe_out_str(a->o, ", ");
        putg(a, mat->rate_q);
        fe_out_str(a->o, "\n");
    }
    return flush_blk(a, "the materials", err);
}

static int blk_sections(FILE *f, void *user, aems_error *err)
{
    abq *a = user;
    fe_out_init(a->o, f);
    char line[2 * AEMS_NAME_MAX + 64];
    for (size_t i = 0; i < aems_mesh_part_count(a->m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(a->m, i);
        snprintf(line, sizeof line, "*SHELL SECTION, ELSET=%s, MATERIAL=STEEL\n", p->label);
        fe_out_str(a->o, line);
        putg(a, p->thickness_m * a->u.length);
        fe_out_str(a->o, ", 5\n");
    }
    return flush_blk(a, "the sections", err);
}

static int blk_rigid(FILE *f, void *user, aems_error *err)
{
    abq *a = user;
    fe_out_init(a->o, f);
    fe_out_str(a->o, "** Engine and body: rigid bodies on their CG nodes tied to the rings.\n"
                     "*RIGID BODY, REF NODE=ENGINE_REF, TIE NSET=ENGINE_TIE\n"
                     "*RIGID BODY, REF NODE=BODY_REF, TIE NSET=BODY_TIE\n");
    if (aems_mesh_ref_node(a->m, AEMS_REF_BUMPER, NULL))
        fe_out_str(a->o, "** Bumper: rigid shells joined to the front rings.\n"
                         "*RIGID BODY, REF NODE=BUMPER_REF, ELSET=bumper, TIE NSET=BUMPER_TIE\n");
    return flush_blk(a, "the rigid bodies", err);
}

/* The lumped masses on the CG nodes: *MASS, and *ROTARY INERTIA (element ROTARYI) with the
 * box inertia of the lumped mass (aems_fe_rigid_body_compute; Abaqus adds the tied nodes'
 * own mass and inertia to the rigid body itself). Line: I11, I22, I33, I12, I13, I23. CalculiX
 * 2.20 does not read *ROTARY INERTIA (measured: "card image cannot be interpreted"), so the
 * CalculiX decks keep *MASS alone; this deck is for Abaqus/Explicit. */
static void mass_and_inertia(abq *a, const char *name, long eid, aems_ref_node which)
{
    char line[200];
    aems_fe_rigid_body rb;
    aems_error e;
    if (aems_fe_rigid_body_compute(a->m, which, &rb, &e))
        memset(&rb, 0, sizeof rb); /* the balance was checked before: cannot fail here */
    snprintf(line, sizeof line, "*ELEMENT, TYPE=MASS, ELSET=%s_MASS\n%ld, %ld\n*MASS, ELSET=%s_MASS\n",
             name, eid, rb.ref_node, name);
    fe_out_str(a->o, line);
    putg(a, rb.lumped_kg * a->u.mass);
    snprintf(line, sizeof line, ",\n*ELEMENT, TYPE=ROTARYI, ELSET=%s_INERTIA\n%ld, %ld\n"
             "*ROTARY INERTIA, ELSET=%s_INERTIA\n", name, eid + 2, rb.ref_node, name);
    fe_out_str(a->o, line);
    double I = a->u.mass * a->u.length * a->u.length;
    for (int k = 0; k < 3; k++) {
        putg(a, rb.box_inertia_kg_m2[k] * I);
        fe_out_str(a->o, ", ");
    }
    fe_out_str(a->o, "0., 0., 0.\n");
}

static int blk_masses(FILE *f, void *user, aems_error *err)
{
    abq *a = user;
    fe_out_init(a->o, f);
    long e0 = aems_mesh_element_count(a->m);
    fe_out_str(a->o, "** Lumped masses (see the mass balance) with the rotary inertia of a box "
                     "(docs/fe-model.md).\n");
    mass_and_inertia(a, "ENGINE", e0 + 1, AEMS_REF_ENGINE);
    mass_and_inertia(a, "BODY", e0 + 2, AEMS_REF_BODY);
    return flush_blk(a, "the masses", err);
}

/* Axial motion (the default): the engine, body and bumper reference nodes held to x
 * translation (degrees of freedom 2 to 6), as the LS-DYNA deck's _SPC rigid bodies. */
static int blk_motion(FILE *f, void *user, aems_error *err)
{
    abq *a = user;
    fe_out_init(a->o, f);
    if (a->in->motion == AEMS_FE_MOTION_AXIAL) {
        fe_out_str(a->o, "** Axial motion (the LMS's assumption): the rigid bodies move along x "
                         "only.\n*BOUNDARY\nENGINE_REF, 2, 6\nBODY_REF, 2, 6\n");
        if (aems_mesh_ref_node(a->m, AEMS_REF_BUMPER, NULL))
            fe_out_str(a->o, "BUMPER_REF, 2, 6\n");
    } else {
        fe_out_str(a->o, "** Free motion: the rigid bodies may pitch, yaw and move sideways.\n");
    }
    return flush_blk(a, "the motion", err);
}

/* The mesh include beside the deck (written after the deck's template checked out). */
typedef struct mesh_include {
    const aems_mesh *m;
    const char *path, *title, *deck, *units;
    double length;
} mesh_include;

static int write_mesh_include(void *user, aems_error *err)
{
    const mesh_include *mi = user;
    fe_file mf;
    int rc = fe_file_open(&mf, mi->path, err);
    if (rc)
        return rc;
    aems_inp_mesh_options mo = {mi->length, "S4R", 1, 0};
    fprintf(mf.fp, "** aems mesh of '%s' (units %s), included by %s\n", mi->title, mi->units,
            mi->deck);
    rc = aems_inp_write_mesh(mf.fp, mi->m, &mo, err);
    return fe_file_close(&mf, rc, err);
}

static int setg(aems_template_vars *v, const char *name, double x)
{
    char b[48];
    fe_fmt_g(b, sizeof b, x);
    return aems_template_set(v, name, b);
}

int aems_export_abaqus(const aems_mesh *m, const char *path, const char *mesh_name,
                       const aems_export_options *o, aems_error *err)
{
    abq a;
    memset(&a, 0, sizeof a);
    a.m = m;
    a.opt = o;
    a.in = aems_mesh_input(m);
    a.u = aems_units_scale(aems_export_units(a.in, "abaqus"));
    int rc = aems_fe_mass_balance_compute(m, &a.mb, err);
    if (rc)
        return rc;
    if (!mesh_name || !mesh_name[0] || strchr(mesh_name, '/') || strchr(mesh_name, ','))
        return aems_error_set(err, AEMS_EINVAL, "Abaqus mesh file name '%s' must be a plain "
                              "file name", mesh_name ? mesh_name : "");
    /* The mesh file beside the deck. */
    const char *slash = strrchr(path, '/');
    size_t dl = slash ? (size_t)(slash - path) + 1 : 0, n = dl + strlen(mesh_name) + 1;
    char *mesh_path = malloc(n);
    aems_template_vars *v = aems_template_vars_new();
    a.o = malloc(sizeof *a.o);
    if (!mesh_path || !v || !a.o) {
        free(mesh_path), aems_template_vars_free(v), free(a.o);
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
    }
    snprintf(mesh_path, n, "%.*s%s", (int)dl, path, mesh_name);
    int has_bumper = aems_mesh_ref_node(m, AEMS_REF_BUMPER, NULL) != 0;
    char title[FE_SAFE_TEXT_MAX + 1];
    fe_safe_text(title, sizeof title, a.in->title);
    rc = aems_template_set(v, "title", title);
    rc |= aems_template_set(v, "units_name", a.u.name);
    rc |= aems_template_set(v, "units_description", a.u.description);
    rc |= aems_template_set(v, "mesh_file", mesh_name);
    rc |= aems_template_setf(v, "wall_ref_node", "%ld", aems_mesh_node_count(m) + 1);
    rc |= setg(v, "wall_minus", -5.0 * a.u.length);
    rc |= setg(v, "wall_plus", 5.0 * a.u.length);
    rc |= setg(v, "vx", -a.in->v0_m_per_s * a.u.velocity);
    rc |= setg(v, "t_end", a.in->t_end_s * a.u.time);
    rc |= setg(v, "dt_history", fmin(a.in->t_end_s / 1000, AEMS_FE_HISTORY_DT_MAX_S) * a.u.time);
    rc |= aems_template_set(v, "aems_version", aems_version());
    rc |= setg(v, "dt_plot", a.in->t_end_s * a.u.time / 50);
    rc |= aems_template_set(v, "front_elset", has_bumper ? "bumper,\nMEMBERS," : "MEMBERS,");
    rc |= setg(v, "wall_friction", AEMS_FE_WALL_FRICTION);
    rc |= aems_template_set_block(v, "motion", blk_motion, &a);
    rc |= aems_template_set_block(v, "provenance", blk_provenance, &a);
    rc |= aems_template_set_block(v, "mass_balance", blk_mass_balance, &a);
    rc |= aems_template_set_block(v, "materials", blk_materials, &a);
    rc |= aems_template_set_block(v, "sections", blk_sections, &a);
    rc |= aems_template_set_block(v, "rigid_bodies", blk_rigid, &a);
    rc |= aems_template_set_block(v, "masses", blk_masses, &a);
    if (rc) {
        rc = aems_error_set(err, AEMS_ENOMEM, "%s: cannot set the template values", path);
    } else { /* the mesh first, then the deck that includes it */
        mesh_include mi = {m, mesh_path, title, slash ? slash + 1 : path, a.u.name, a.u.length};
        rc = fe_render_template(o ? o->templates_dir : NULL, "abaqus/main.inp", v, path,
                                write_mesh_include, &mi, err);
    }
    aems_template_vars_free(v);
    free(a.o);
    free(mesh_path);
    return rc;
}
