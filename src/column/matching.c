/* matching.c — the column design over a set of members grouped in regions: each member's
 * target from its region's LMS peak force (Σ count P̄cr = F̄p,j, split by shares), its
 * thickness (eqs. 17–23), its gauge, and the critical-load matching criterion (eq. 24). */
#include "aems/column.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Means over one region for one set of thicknesses (exact: 0, snapped: 1). */
static int region_means(const aems_member_result *mr, size_t n, int snapped,
                        aems_matching_values *v, long columns[2], aems_error *err)
{
    double sum_n[2] = {0, 0}, sum_p[2] = {0, 0}, sum_a[2] = {0, 0}, sum_t[2] = {0, 0};
    for (size_t i = 0; i < n; i++) {
        const aems_member_result *m = &mr[i];
        if (m->region != 1 && m->region != 2)
            return aems_error_set(err, AEMS_EINVAL, "member %s: region = %d: must be 1 or 2",
                                  m->name, m->region);
        if (m->count < 1)
            return aems_error_set(err, AEMS_EINVAL, "member %s: count = %ld: must be >= 1",
                                  m->name, m->count);
        int j = m->region - 1;
        double c = (double)m->count;
        sum_n[j] += c;
        sum_p[j] += c * (snapped ? m->pcr_snapped_N : m->pcr_N);
        sum_a[j] += c * (snapped ? m->area_snapped_m2 : m->area_m2);
        sum_t[j] += c * (snapped ? m->t_snapped_m : m->t_m);
        columns[j] += m->count;
    }
    for (int j = 0; j < 2; j++) {
        if (sum_n[j] == 0.0)
            return aems_error_set(err, AEMS_EINVAL, "region %d has no member: eq. 24 needs both",
                                  j + 1);
        v->pcr_total_N[j] = sum_p[j];
        v->pcr_mean_N[j] = sum_p[j] / sum_n[j];
        v->a_mean_m2[j] = sum_a[j] / sum_n[j];
        v->t_mean_m[j] = sum_t[j] / sum_n[j];
        if (!(v->pcr_mean_N[j] > 0.0) || !isfinite(v->pcr_mean_N[j]))
            return aems_error_set(err, AEMS_EINVAL,
                                  "region %d: mean critical load %g N: must be finite and > 0",
                                  j + 1, v->pcr_mean_N[j]);
    }
    return AEMS_OK;
}

/* Eq. 24: P̄cr2/P̄cr1 (≅ Ā*2/Ā*1 ≅ t̄2/t̄1) against F̄p2/F̄p1, for exact and snapped walls. */
int aems_matching_compute(const aems_member_result *members, size_t n_members,
                          const double fp_N[2], double tolerance, aems_matching_result *out,
                          aems_error *err)
{
    memset(out, 0, sizeof *out);
    if (!isfinite(fp_N[0]) || !isfinite(fp_N[1]) || !(fp_N[0] > 0.0) || !(fp_N[1] > 0.0))
        return aems_error_set(err, AEMS_EINVAL,
                              "matching: targets fp1_N = %g, fp2_N = %g: both must be finite "
                              "and > 0",
                              fp_N[0], fp_N[1]);
    if (!isfinite(tolerance) || tolerance < 0.0)
        return aems_error_set(err, AEMS_EINVAL, "matching: tolerance = %g: must be >= 0",
                              tolerance);
    out->fp2_over_fp1 = fp_N[1] / fp_N[0];
    out->tolerance = tolerance;
    for (int s = 0; s < 2; s++) {
        aems_matching_values *v = s ? &out->snapped : &out->exact;
        long columns[2] = {0, 0};
        int rc = region_means(members, n_members, s, v, columns, err);
        if (rc != AEMS_OK)
            return rc;
        v->pcr2_over_pcr1 = v->pcr_mean_N[1] / v->pcr_mean_N[0];
        v->a2_over_a1 = v->a_mean_m2[1] / v->a_mean_m2[0];
        v->t2_over_t1 = v->t_mean_m[1] / v->t_mean_m[0];
        v->deviation = v->pcr2_over_pcr1 / out->fp2_over_fp1 - 1.0;
        v->pass = fabs(v->deviation) <= tolerance;
        out->equal_counts = columns[0] == columns[1];
    }
    out->pass = out->snapped.pass;
    return AEMS_OK;
}

/* Fill the thickness-dependent fields of a member result at t (exact) or t_snapped. */
static int evaluate(const aems_member_input *m, const aems_column_input *in, double t,
                    int snapped, aems_member_result *r, aems_error *err)
{
    aems_column_props p;
    int rc = aems_column_forward(m, in->section, &in->material, t, &p, err);
    if (rc != AEMS_OK)
        return rc;
    double fp = in->fp_N[m->region - 1];
    if (snapped) {
        r->t_snapped_m = t;
        r->area_snapped_m2 = p.area_m2;
        r->radius_snapped_m = p.radius_m;
        r->slenderness_snapped = p.slenderness;
        r->pcr_snapped_N = p.pcr_N;
        r->fp_share_snapped = (double)m->count * p.pcr_N / fp;
        /* Mass of the tube as meshed (mid-surface shells of thickness t): the exact wall
         * area whatever the section model. */
        double bi = m->b_m - 2.0 * t, hi = m->h_m - 2.0 * t;
        double wall = m->b_m * m->h_m - bi * hi;
        r->mass_kg = (double)m->count * in->material.density_kg_per_m3 * wall * m->l_m;
    } else {
        r->t_m = t;
        r->area_m2 = p.area_m2;
        r->radius_m = p.radius_m;
        r->slenderness = p.slenderness;
        r->slenderness_limit = p.slenderness_limit;
        r->pcr_N = p.pcr_N;
        r->fp_share = (double)m->count * p.pcr_N / fp;
    }
    return AEMS_OK;
}

/* Size or evaluate one member and snap it. */
static int design_member(const aems_column_input *in, size_t i, double share,
                         aems_member_result *r, aems_error *err)
{
    const aems_member_input *m = &in->members[i];
    memset(r, 0, sizeof *r);
    memcpy(r->name, m->name, sizeof r->name);
    r->region = m->region;
    r->count = m->count;
    r->b_m = m->b_m;
    r->h_m = m->h_m;
    r->l_m = m->l_m;
    r->axis = m->axis;
    r->share = share;
    r->target_pcr_N = share * in->fp_N[m->region - 1] / (double)m->count;

    double t = m->t_given_m;
    int rc;
    r->sized = !(t > 0.0);
    if (r->sized &&
        (rc = aems_column_inverse(m, in->section, &in->material, r->target_pcr_N, &t,
                                  &r->iterations, err)))
        return rc;
    if ((rc = evaluate(m, in, t, 0, r, err)))
        return rc;

    int clamped = 0;
    double ts = aems_gauge_snap(&in->gauge, t, &clamped);
    double t_lim = 0.5 * fmin(m->b_m, m->h_m);
    if (ts >= t_lim)
        return aems_error_set(err, AEMS_EDESIGN,
                              "member %s: the gauge %g mm for t = %g mm is not below "
                              "min(b, h)/2 = %g mm: use a finer gauge rule or a larger section",
                              m->name, ts * 1e3, t * 1e3, t_lim * 1e3);
    if ((rc = evaluate(m, in, ts, 1, r, err)))
        return rc;
    r->intermediate = r->slenderness <= r->slenderness_limit &&
                      r->slenderness_snapped <= r->slenderness_limit;
    if (clamped)
        r->warnings |= AEMS_WARN_GAUGE_CLAMPED;
    if (fmax(t, ts) / m->b_m > 0.08 && m->eta == 1.0)
        r->warnings |= AEMS_WARN_THICK_ETA1;
    return AEMS_OK;
}

int aems_column_design(const aems_column_input *in, aems_column_result *out, aems_error *err)
{
    memset(out, 0, sizeof *out);
    int rc = aems_column_input_check(in, err);
    if (rc != AEMS_OK)
        return rc;
    int n_region[2] = {0, 0};
    for (size_t i = 0; i < in->n_members; i++)
        n_region[in->members[i].region - 1]++;
    for (size_t i = 0; i < in->n_members; i++) {
        const aems_member_input *m = &in->members[i];
        double share = m->share > 0.0 ? m->share : 1.0 / n_region[m->region - 1];
        if ((rc = design_member(in, i, share, &out->members[i], err))) {
            aems_error_set_subject(err, AEMS_SUBJECT_MEMBER, m->name, NULL);
            goto fail;
        }
    }
    out->n_members = in->n_members;
    out->section = in->section;
    out->fp_N[0] = in->fp_N[0];
    out->fp_N[1] = in->fp_N[1];
    if ((rc = aems_matching_compute(out->members, out->n_members, in->fp_N, in->tolerance,
                                    &out->matching, err)))
        goto fail;
    out->all_intermediate = 1;
    for (size_t i = 0; i < out->n_members; i++)
        out->all_intermediate &= out->members[i].intermediate;
    out->pass = out->all_intermediate && out->matching.pass;
    return AEMS_OK;
fail:
    memset(out, 0, sizeof *out);
    return rc;
}

int aems_column_verdict(const aems_column_result *r, aems_error *err)
{
    for (size_t i = 0; i < r->n_members; i++) {
        const aems_member_result *m = &r->members[i];
        if (m->intermediate)
            continue;
        double lr = fmax(m->slenderness, m->slenderness_snapped);
        double radius = fmin(m->radius_m, m->radius_snapped_m);
        aems_error_set(err, AEMS_EDESIGN,
                       "member %s: slenderness l/ε = %.4g exceeds the limit l/ε1 = "
                       "%.6g (eq. 23): the column would buckle globally; shorten l to "
                       "at most %.4g m or enlarge b, h",
                       m->name, lr, m->slenderness_limit, m->slenderness_limit * radius);
        aems_error_set_subject(err, AEMS_SUBJECT_MEMBER, m->name, "l");
        return AEMS_EDESIGN;
    }
    const aems_matching_result *mt = &r->matching;
    if (!mt->pass) {
        const aems_matching_values *v = &mt->snapped;
        return aems_error_set(err, AEMS_EDESIGN,
                              "matching (eq. 24): P̄cr2/P̄cr1 = %.5g (gauged walls) vs "
                              "F̄p2/F̄p1 = %.5g: deviation %+.2f %% is outside ±%.2f %%; "
                              "exact walls give %+.2f %%: use a finer gauge rule or adjust "
                              "the thicknesses",
                              v->pcr2_over_pcr1, mt->fp2_over_fp1, 100.0 * v->deviation,
                              100.0 * mt->tolerance, 100.0 * mt->exact.deviation);
    }
    return AEMS_OK;
}
