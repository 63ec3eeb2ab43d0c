/* column_input.c — the column-design input: the paper's steel and the
 * check that rejects any input the design cannot use, naming the member and field. */
#include "aems/column.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define SHARE_SUM_TOL 1e-6

int aems_column_find_member(const aems_column_input *in, const char *name)
{
    size_t n = in->n_members < AEMS_COLUMN_MAX_MEMBERS ? in->n_members : AEMS_COLUMN_MAX_MEMBERS;
    for (size_t i = 0; i < n; i++)
        if (!strncmp(in->members[i].name, name, AEMS_NAME_MAX))
            return (int)i;
    return -1;
}

const char *aems_column_warning_text(unsigned flag)
{
    switch (flag) {
    case AEMS_WARN_THICK_ETA1:
        return "t/b > 0.08 with eta = 1: the wall is thick; eta may rise towards Su/Sy";
    case AEMS_WARN_GAUGE_CLAMPED:
        return "t exceeds the thickest listed gauge: the snapped wall is thinner than sized";
    default:
        return "unknown warning";
    }
}

static int bad_number(double v, int positive)
{
    return !isfinite(v) || (positive ? !(v > 0.0) : v < 0.0);
}

static int check_material(const aems_material *m, aems_error *err)
{
    const struct { const char *name; double v; } f[] = {
        {"sy_Pa", m->sy_Pa}, {"su_Pa", m->su_Pa}, {"e_Pa", m->e_Pa},
        {"density_kg_per_m3", m->density_kg_per_m3},
    };
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        if (bad_number(f[i].v, 1))
            return aems_error_set(err, AEMS_EINVAL,
                                  "material: %s = %g: must be a finite number > 0", f[i].name,
                                  f[i].v);
    if (m->su_Pa < m->sy_Pa)
        return aems_error_set(err, AEMS_EINVAL,
                              "material: su_Pa = %g is below sy_Pa = %g: need Su >= Sy",
                              m->su_Pa, m->sy_Pa);
    if (!isfinite(m->nu) || !(m->nu > -1.0) || !(m->nu < 0.5))
        return aems_error_set(err, AEMS_EINVAL, "material: nu = %g: need -1 < nu < 0.5", m->nu);
    return AEMS_OK;
}

static int check_member(const aems_column_input *in, size_t i, aems_error *err)
{
    const aems_member_input *m = &in->members[i];
    if (!memchr(m->name, '\0', sizeof m->name) || !m->name[0])
        return aems_error_set(err, AEMS_EINVAL,
                              "member %zu: name is empty or longer than %d characters", i + 1,
                              AEMS_NAME_MAX - 1);
    for (size_t k = 0; k < i; k++)
        if (!strcmp(in->members[k].name, m->name))
            return aems_error_set(err, AEMS_EINVAL, "member %s: the name is used twice "
                                  "(members %zu and %zu)", m->name, k + 1, i + 1);
    if (m->region != 1 && m->region != 2)
        return aems_error_set(err, AEMS_EINVAL, "member %s: region = %d: must be 1 or 2",
                              m->name, m->region);
    const struct { const char *name; double v; } f[] = {
        {"b_m", m->b_m}, {"h_m", m->h_m}, {"l_m", m->l_m}, {"c_end", m->c_end}, {"eta", m->eta},
    };
    for (size_t k = 0; k < sizeof f / sizeof f[0]; k++)
        if (bad_number(f[k].v, 1))
            return aems_error_set(err, AEMS_EINVAL,
                                  "member %s: %s = %g: must be a finite number > 0", m->name,
                                  f[k].name, f[k].v);
    double eta_max = in->material.su_Pa / in->material.sy_Pa;
    if (m->eta < 1.0 || m->eta > eta_max * (1.0 + 1e-12))
        return aems_error_set(err, AEMS_EINVAL,
                              "member %s: eta = %g: need 1 <= eta <= Su/Sy = %g", m->name,
                              m->eta, eta_max);
    if (m->axis != AEMS_AXIS_WEAK && m->axis != AEMS_AXIS_STRONG)
        return aems_error_set(err, AEMS_EINVAL, "member %s: axis %d is not weak|strong",
                              m->name, (int)m->axis);
    if (bad_number(m->share, 0))
        return aems_error_set(err, AEMS_EINVAL,
                              "member %s: share = %g: must be a finite number in (0, 1] "
                              "(or 0 for equal shares)",
                              m->name, m->share);
    if (m->count < 1)
        return aems_error_set(err, AEMS_EINVAL, "member %s: count = %ld: must be >= 1",
                              m->name, m->count);
    if (bad_number(m->t_given_m, 0))
        return aems_error_set(err, AEMS_EINVAL,
                              "member %s: given t = %g m: must be a finite thickness > 0 "
                              "(or 0 to size it)",
                              m->name, m->t_given_m);
    double t_lim = 0.5 * fmin(m->b_m, m->h_m);
    if (m->t_given_m >= t_lim)
        return aems_error_set(err, AEMS_EINVAL,
                              "member %s: given t = %g mm is not below min(b, h)/2 = %g mm "
                              "(the tube would be solid)",
                              m->name, m->t_given_m * 1e3, t_lim * 1e3);
    return AEMS_OK;
}

/* Shares of one region: all unset (equal split) or all set and summing to 1. */
static int check_shares(const aems_column_input *in, int region, aems_error *err)
{
    size_t n = 0, n_set = 0;
    double sum = 0.0;
    char list[256] = "";
    size_t used = 0;
    for (size_t i = 0; i < in->n_members; i++) {
        const aems_member_input *m = &in->members[i];
        if (m->region != region)
            continue;
        n++;
        if (m->share > 0.0) {
            n_set++;
            sum += m->share;
        }
        if (used < sizeof list) {
            int w = snprintf(list + used, sizeof list - used, "%s%s %g", used ? ", " : "",
                             m->name, m->share);
            used += w > 0 ? (size_t)w : 0;
        }
    }
    if (n == 0)
        return aems_error_set(err, AEMS_EINVAL,
                              "region %d has no member: each region needs at least one", region);
    if (n_set != 0 && n_set != n)
        return aems_error_set(err, AEMS_EINVAL,
                              "shares of region %d (%s): give a share to every member of the "
                              "region or to none (equal shares)",
                              region, list);
    if (n_set == n && fabs(sum - 1.0) > SHARE_SUM_TOL)
        return aems_error_set(err, AEMS_EINVAL,
                              "shares of region %d sum to %.9g (%s): they must sum to 1",
                              region, sum, list);
    return AEMS_OK;
}

int aems_column_input_check(const aems_column_input *in, aems_error *err)
{
    int rc;
    if ((rc = check_material(&in->material, err)))
        return rc;
    if (in->section != AEMS_SECTION_EXACT && in->section != AEMS_SECTION_THIN)
        return aems_error_set(err, AEMS_EINVAL, "section model %d is not thin|exact",
                              (int)in->section);
    if ((rc = aems_gauge_check(&in->gauge, err)))
        return rc;
    if (bad_number(in->tolerance, 0))
        return aems_error_set(err, AEMS_EINVAL,
                              "matching tolerance = %g: must be a finite number >= 0 "
                              "(0.01 = 1 %%)",
                              in->tolerance);
    for (int j = 0; j < 2; j++)
        if (bad_number(in->fp_N[j], 1))
            return aems_error_set(err, AEMS_EINVAL,
                                  "target peak force of region %d fp%d_N = %g: must be a "
                                  "finite load > 0 N (F̄p,%d of the LMS tuning)",
                                  j + 1, j + 1, in->fp_N[j], j + 1);
    if (in->n_members < 1 || in->n_members > AEMS_COLUMN_MAX_MEMBERS)
        return aems_error_set(err, AEMS_EINVAL, "%zu members: need 1 to %d", in->n_members,
                              AEMS_COLUMN_MAX_MEMBERS);
    for (size_t i = 0; i < in->n_members; i++)
        if ((rc = check_member(in, i, err))) {
            const char *name = in->members[i].name;
            if (memchr(name, '\0', sizeof in->members[i].name) && name[0])
                aems_error_set_subject(err, AEMS_SUBJECT_MEMBER, name, NULL);
            return rc;
        }
    for (int region = 1; region <= 2; region++)
        if ((rc = check_shares(in, region, err)))
            return rc;
    return AEMS_OK;
}
