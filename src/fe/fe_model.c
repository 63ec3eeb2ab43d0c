/* fe_model.c — the FE model input (checks) and the mass bookkeeping of the FE model (docs/fe-model.md). */
#include "aems/mesh.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

int aems_fe_input_find(const aems_fe_input *in, const char *name)
{
    for (size_t i = 0; i < in->n_members; i++)
        if (!strcmp(in->member[i].name, name))
            return (int)i;
    return -1;
}

static int positive(double v)
{
    return isfinite(v) && v > 0;
}

/* A name that every deck format takes as a label: letters, digits, '_' and '-'. */
static int good_name(const char *s)
{
    if (!s[0])
        return 0;
    for (; *s; s++)
        if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') ||
              *s == '_' || *s == '-'))
            return 0;
    return 1;
}

/* An invalid-input error about member `member` (its name as the error's subject). */
__attribute__((format(printf, 3, 4)))
static int member_error(aems_error *err, const char *member, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    aems_error_vset(err, AEMS_EINVAL, fmt, ap);
    va_end(ap);
    return aems_error_member(err, member, AEMS_EINVAL);
}

int aems_fe_input_check(const aems_fe_input *in, aems_error *err)
{
    if (!positive(in->m1_kg))
        return aems_error_set(err, AEMS_EINVAL, "m1_kg = %g: the payload mass must be > 0",
                              in->m1_kg);
    if (!positive(in->m2_kg))
        return aems_error_set(err, AEMS_EINVAL, "m2_kg = %g: the engine mass must be > 0",
                              in->m2_kg);
    if (!positive(in->v0_m_per_s))
        return aems_error_set(err, AEMS_EINVAL, "v0_m_per_s = %g: the impact speed must be > 0",
                              in->v0_m_per_s);
    if (!positive(in->element_size_m) || in->element_size_m < 1e-4) {
        aems_error_set(err, AEMS_EINVAL, "element size %g m: must be at least 1e-4 m (0.1 mm)",
                       in->element_size_m);
        aems_error_set_subject(err, AEMS_SUBJECT_ELEMENT, "element-size", NULL);
        return AEMS_EINVAL;
    }
    if (!isfinite(in->gap_m) || in->gap_m < 0)
        return aems_error_set(err, AEMS_EINVAL, "gap_m = %g must be >= 0", in->gap_m);
    if (!positive(in->t_end_s))
        return aems_error_set(err, AEMS_EINVAL, "t_end_s = %g must be > 0", in->t_end_s);
    if (in->units < AEMS_UNITS_DEFAULT || in->units > AEMS_UNITS_MM_S_TONNE)
        return aems_error_set(err, AEMS_EINVAL, "units = %d is not a unit system", (int)in->units);
    for (const char *c = in->title; *c; c++)
        if (*c < 32 || *c > 126) {
            aems_error_set(err, AEMS_EINVAL, "title: character %zu (byte 0x%02x) is not "
                           "printable ASCII, which is all a deck title may hold",
                           (size_t)(c - in->title) + 1, (unsigned)(unsigned char)*c);
            aems_error_set_subject(err, AEMS_SUBJECT_ELEMENT, "title", NULL);
            return AEMS_EINVAL;
        }
    if (in->motion != AEMS_FE_MOTION_AXIAL && in->motion != AEMS_FE_MOTION_FREE)
        return aems_error_set(err, AEMS_EINVAL, "motion = %d is neither axial (0) nor free (1)",
                              (int)in->motion);
    if (in->n_members < 1 || in->n_members > AEMS_FE_MAX_MEMBERS)
        return aems_error_set(err, AEMS_EINVAL, "n_members = %zu must be in 1..%d",
                              in->n_members, AEMS_FE_MAX_MEMBERS);
    for (size_t i = 0; i < in->n_members; i++) {
        const aems_fe_member *m = &in->member[i];
        if (!good_name(m->name))
            return member_error(err, m->name,
                                "member %zu: name '%s' must be letters, digits, '_' or '-'", i,
                                m->name);
        if (aems_fe_input_find(in, m->name) != (int)i)
            return member_error(err, m->name, "member %s: name given twice", m->name);
        if (m->region != 1 && m->region != 2)
            return member_error(err, m->name, "member %s: region %d must be 1 or 2",
                                m->name, m->region);
        if (!positive(m->b_m) || !positive(m->h_m) || !positive(m->l_m))
            return member_error(err, m->name,
                                "member %s: b = %g m, h = %g m, l = %g m must be > 0", m->name,
                                m->b_m, m->h_m, m->l_m);
        if (!positive(m->t_m) || 2 * m->t_m >= fmin(m->b_m, m->h_m))
            return member_error(err, m->name,
                                "member %s: thickness t = %g m must be > 0 and < min(b, h)/2 "
                                "= %g m", m->name, m->t_m, fmin(m->b_m, m->h_m) / 2);
        if (m->count < 1 || m->count > 2)
            return member_error(err, m->name, "member %s: count %d must be 1 or 2",
                                m->name, m->count);
    }
    const aems_fe_material *mat = &in->material;
    if (!positive(mat->density_kg_m3) || !positive(mat->e_Pa) || !positive(mat->sy_Pa))
        return aems_error_set(err, AEMS_EINVAL,
                              "material: density %g kg/m3, E %g Pa, Sy %g Pa must be > 0",
                              mat->density_kg_m3, mat->e_Pa, mat->sy_Pa);
    if (!isfinite(mat->nu) || mat->nu <= -1 || mat->nu >= 0.5)
        return aems_error_set(err, AEMS_EINVAL, "material: Poisson ratio %g must be in (-1, 0.5)",
                              mat->nu);
    if (!isfinite(mat->su_Pa) || mat->su_Pa < mat->sy_Pa)
        return aems_error_set(err, AEMS_EINVAL, "material: Su = %g Pa must be >= Sy = %g Pa",
                              mat->su_Pa, mat->sy_Pa);
    int rate_none = mat->rate_d_per_s == 0 && mat->rate_q == 0;
    if (!rate_none && !(positive(mat->rate_d_per_s) && positive(mat->rate_q)))
        return aems_error_set(err, AEMS_EINVAL, "material: Cowper-Symonds D = %g 1/s and q = %g "
                              "must both be > 0 (or both 0: no strain rate)",
                              mat->rate_d_per_s, mat->rate_q);
    if (mat->n_curve == 0) {
        if (!isfinite(mat->etan_Pa) || mat->etan_Pa < 0 || mat->etan_Pa >= mat->e_Pa)
            return aems_error_set(err, AEMS_EINVAL,
                                  "material: tangent modulus %g Pa must be in [0, E)",
                                  mat->etan_Pa);
    } else {
        if (mat->n_curve < 2 || mat->n_curve > 8)
            return aems_error_set(err, AEMS_EINVAL,
                                  "material: plastic curve has %zu points, give 2..8",
                                  mat->n_curve);
        if (mat->curve_eps[0] != 0.0 || mat->curve_sig_Pa[0] != mat->sy_Pa)
            return aems_error_set(err, AEMS_EINVAL,
                                  "material: plastic curve must start at (0, Sy = %g Pa), not "
                                  "(%g, %g)", mat->sy_Pa, mat->curve_eps[0], mat->curve_sig_Pa[0]);
        for (size_t k = 1; k < mat->n_curve; k++)
            if (!(mat->curve_eps[k] > mat->curve_eps[k - 1]) ||
                !(mat->curve_sig_Pa[k] >= mat->curve_sig_Pa[k - 1]) ||
                !isfinite(mat->curve_sig_Pa[k]))
                return aems_error_set(err, AEMS_EINVAL,
                                      "material: plastic curve point %zu (%g, %g Pa) must have "
                                      "increasing strain and non-decreasing stress", k,
                                      mat->curve_eps[k], mat->curve_sig_Pa[k]);
    }
    return AEMS_OK;
}

/* Area of one quad (planar, so half the norm of the cross product of the diagonals is
 * exact). */
static double quad_area(const aems_mesh *m, const long n[4])
{
    double x[4][3], d1[3], d2[3];
    for (int c = 0; c < 4; c++)
        aems_mesh_node_xyz(m, n[c], x[c]);
    for (int c = 0; c < 3; c++)
        d1[c] = x[2][c] - x[0][c], d2[c] = x[3][c] - x[1][c];
    double cx = d1[1] * d2[2] - d1[2] * d2[1], cy = d1[2] * d2[0] - d1[0] * d2[2],
           cz = d1[0] * d2[1] - d1[1] * d2[0];
    return 0.5 * sqrt(cx * cx + cy * cy + cz * cz);
}

/* Mid-surface area of a part as meshed. Rows between two rings of the part's own section
 * are perimeter x row length; the first row of a member that shares the ring of a
 * same-region member in front (a ring on that member's section) is summed quad by quad; the
 * bumper is its plate. O(ring) per part. */
static double part_area_m2(const aems_mesh *m, const aems_mesh_part *p)
{
    if (p->kind == AEMS_PART_BUMPER)
        return p->bm_m * p->hm_m;
    double row = (p->x1_m - p->x0_m) / p->n_rows, perimeter = 2 * (p->bm_m + p->hm_m);
    long id, n[4];
    if (aems_mesh_ring_node(m, p, 0, 0) >= p->node_first)
        return perimeter * row * p->n_rows;
    double first = 0;
    for (long k = 0; k < p->n_circ; k++) {
        aems_mesh_part_element(m, p, k, &id, n);
        first += quad_area(m, n);
    }
    return first + perimeter * row * (p->n_rows - 1);
}

/* The LMS total m1 + m2 split over the FE model (paper Table 3): shells of region 1 are the
 * body's, shells of region 2 and the bumper the engine's, lumped masses make up the rest.
 * Shell masses are those of the mesh as the solver sees it (rho t x meshed area), equal to
 * rho A l unless two members of one region with different walls share a ring. */
int aems_fe_mass_balance_compute(const aems_mesh *m, aems_fe_mass_balance *out, aems_error *err)
{
    const aems_fe_input *in = aems_mesh_input(m);
    memset(out, 0, sizeof *out);
    out->lms_m1_kg = in->m1_kg;
    out->lms_m2_kg = in->m2_kg;
    for (size_t i = 0; i < aems_mesh_part_count(m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        double kg = in->material.density_kg_m3 * p->thickness_m * part_area_m2(m, p);
        if (p->kind == AEMS_PART_BUMPER)
            out->bumper_kg += kg;
        else if (p->region == 1)
            out->shells_region1_kg += kg;
        else
            out->shells_region2_kg += kg;
    }
    (void)err;
    out->body_lumped_kg = in->m1_kg - out->shells_region1_kg;
    out->engine_lumped_kg = in->m2_kg - out->shells_region2_kg - out->bumper_kg;
    out->structure_kg = out->shells_region1_kg + out->shells_region2_kg + out->bumper_kg;
    out->total_kg = out->body_lumped_kg + out->engine_lumped_kg + out->structure_kg;
    /* the masses come from the design's <m1> and <rho> (m2 = rho m1): name them, so that
     * the error is reported at their line */
    if (out->body_lumped_kg <= 0) {
        aems_error_set(err, AEMS_EDESIGN,
                       "body lumped mass would be %.6g kg: the region-1 shells weigh %.6g kg, "
                       "more than m1 = %.6g kg", out->body_lumped_kg, out->shells_region1_kg,
                       in->m1_kg);
        aems_error_set_subject(err, AEMS_SUBJECT_ELEMENT, "m1", NULL);
        return AEMS_EDESIGN;
    }
    if (out->engine_lumped_kg <= 0) {
        aems_error_set(err, AEMS_EDESIGN,
                       "engine lumped mass would be %.6g kg: region-2 shells %.6g kg + bumper "
                       "%.6g kg exceed m2 = %.6g kg", out->engine_lumped_kg,
                       out->shells_region2_kg, out->bumper_kg, in->m2_kg);
        aems_error_set_subject(err, AEMS_SUBJECT_ELEMENT, "rho", NULL);
        return AEMS_EDESIGN;
    }
    return AEMS_OK;
}

/* Add a point mass kg at xyz to an inertia tensor about c (IXX IXY IXZ IYY IYZ IZZ; the
 * products as LS-DYNA's *CONSTRAINED_NODAL_RIGID_BODY_INERTIA takes them, the tensor's
 * off-diagonal terms -sum m x y). */
static void add_point(double I[6], const double c[3], const double xyz[3], double kg)
{
    double x = xyz[0] - c[0], y = xyz[1] - c[1], z = xyz[2] - c[2];
    I[0] += kg * (y * y + z * z);
    I[1] -= kg * x * y;
    I[2] -= kg * x * z;
    I[3] += kg * (x * x + z * z);
    I[4] -= kg * y * z;
    I[5] += kg * (x * x + y * y);
}

/* The engine or body rigid body: the mass balance's lumped mass as a uniform box on the CG
 * node, plus the tied rings' nodes, each with a quarter of every shell of the end row next to
 * it (the lumped shell mass of an explicit solver's 4-node shell). */
int aems_fe_rigid_body_compute(const aems_mesh *m, aems_ref_node which, aems_fe_rigid_body *out,
                               aems_error *err)
{
    memset(out, 0, sizeof *out);
    if (which != AEMS_REF_ENGINE && which != AEMS_REF_BODY)
        return aems_error_set(err, AEMS_EINVAL, "rigid body %d: only the engine and the body "
                              "carry given mass properties", (int)which);
    aems_fe_mass_balance mb;
    int rc = aems_fe_mass_balance_compute(m, &mb, err);
    if (rc)
        return rc;
    const aems_fe_input *in = aems_mesh_input(m);
    out->ref_node = aems_mesh_ref_node(m, which, out->xyz_m);
    int engine = which == AEMS_REF_ENGINE;
    out->lumped_kg = engine ? mb.engine_lumped_kg : mb.body_lumped_kg;
    out->box_m[0] = engine ? AEMS_FE_ENGINE_BOX_X_M : AEMS_FE_BODY_BOX_X_M;
    out->box_m[1] = engine ? AEMS_FE_ENGINE_BOX_Y_M : AEMS_FE_BODY_BOX_Y_M;
    out->box_m[2] = engine ? AEMS_FE_ENGINE_BOX_Z_M : AEMS_FE_BODY_BOX_Z_M;
    const double *b = out->box_m, M = out->lumped_kg;
    out->box_inertia_kg_m2[0] = M * (b[1] * b[1] + b[2] * b[2]) / 12;
    out->box_inertia_kg_m2[1] = M * (b[0] * b[0] + b[2] * b[2]) / 12;
    out->box_inertia_kg_m2[2] = M * (b[0] * b[0] + b[1] * b[1]) / 12;
    out->inertia_kg_m2[0] = out->box_inertia_kg_m2[0];
    out->inertia_kg_m2[3] = out->box_inertia_kg_m2[1];
    out->inertia_kg_m2[5] = out->box_inertia_kg_m2[2];
    for (size_t i = 0; i < aems_mesh_part_count(m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        int ring = aems_mesh_tie_ring(m, p, which);
        if (ring < 0)
            continue;
        int row = ring == 0 ? 0 : p->n_rows - 1;
        double rho_t = in->material.density_kg_m3 * p->thickness_m;
        for (int j = 0; j < p->n_circ; j++) {
            long id, n[4];
            aems_mesh_part_element(m, p, (long)row * p->n_circ + j, &id, n);
            double kg = rho_t * quad_area(m, n) / 4, xyz[3];
            for (int c = ring == 0 ? 0 : 2, e = c + 2; c < e; c++) { /* its two ring nodes */
                aems_mesh_node_xyz(m, n[c], xyz);
                out->tied_kg += kg;
                add_point(out->inertia_kg_m2, out->xyz_m, xyz, kg);
            }
        }
    }
    out->tm_kg = out->lumped_kg + out->tied_kg;
    /* products of inertia that are rounding noise of a symmetric layout are zero */
    double trace = out->inertia_kg_m2[0] + out->inertia_kg_m2[3] + out->inertia_kg_m2[5];
    for (int k = 1; k < 5; k += (k == 2 ? 2 : 1))
        if (fabs(out->inertia_kg_m2[k]) < 1e-12 * trace)
            out->inertia_kg_m2[k] = 0;
    return AEMS_OK;
}
