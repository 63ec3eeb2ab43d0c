/* lms_tune.c — LMS stage, part 1: the built-in cases, their validation, and the spring
 * tuning of the paper's eqs. 5–10 with the loading envelope of Fig. 2b. */
#include "aems/lms.h"

#include <math.h>

/* The paper's preliminary study, Table 2: a case of its own (the sweep's default), not the
 * built-in validation case (aems_design_default): Lc1 = Lc2 = 0.25 m, t_end 0.1 s. */
void aems_lms_case_preliminary(aems_lms_case *c, double r, double gamma)
{
    c->v0_m_per_s = 10.0;
    c->m1_kg = 820.0;
    c->rho = 0.25;
    c->gamma = gamma;
    c->r = r;
    c->e_restitution = 0.5;
    c->v_lock_m_per_s = 1e-5;
    c->t_end_s = 0.1;
    c->spring[0] = (aems_spring_params){.lc_m = 0.25, .p = 0.01, .q = 0.015, .s = 3.0};
    c->spring[1] = (aems_spring_params){.lc_m = 0.25, .p = 0.02, .q = 0.025, .s = 3.0};
}

static int check_positive(double v, const char *name, aems_error *err)
{
    if (!isfinite(v) || v <= 0.0)
        return aems_error_set(err, AEMS_EINVAL, "%s = %g: must be a finite number > 0", name, v);
    return AEMS_OK;
}

/* Reject any case the tuning or the integrator cannot honour, naming the field. */
int aems_lms_case_check(const aems_lms_case *c, aems_error *err)
{
    int rc;
    if ((rc = check_positive(c->v0_m_per_s, "v0 (m/s)", err)) ||
        (rc = check_positive(c->m1_kg, "m1 (kg)", err)) ||
        (rc = check_positive(c->rho, "rho", err)) ||
        (rc = check_positive(c->gamma, "gamma", err)) ||
        (rc = check_positive(c->r, "r", err)) ||
        (rc = check_positive(c->v_lock_m_per_s, "v_lock (m/s)", err)) ||
        (rc = check_positive(c->t_end_s, "t_end (s)", err)))
        return rc;
    if (!isfinite(c->e_restitution) || c->e_restitution < 0.0 || c->e_restitution > 1.0)
        return aems_error_set(err, AEMS_EINVAL, "e = %g: restitution must lie in [0, 1]",
                              c->e_restitution);
    for (int j = 0; j < 2; j++) {
        const aems_spring_params *s = &c->spring[j];
        if (!isfinite(s->lc_m) || s->lc_m <= 0.0) /* check_positive's message, named here:
                                                    * the sweep checks every round's case */
            return aems_error_set(err, AEMS_EINVAL, "lc%d (m) = %g: must be a finite number > 0",
                                  j + 1, s->lc_m);
        if (!isfinite(s->p) || !isfinite(s->q) || !(s->p > 0.0) || !(s->p < s->q) ||
            !(s->q < 1.0))
            return aems_error_set(err, AEMS_EINVAL,
                                  "spring k%d: p = %g, q = %g: need 0 < p < q < 1", j + 1, s->p,
                                  s->q);
        if (!isfinite(s->s) || !(s->s > 1.0))
            return aems_error_set(err, AEMS_EINVAL, "spring k%d: s = %g: need s > 1", j + 1,
                                  s->s);
    }
    return AEMS_OK;
}

/* Tune one spring for its absorbable energy e_J (eqs. 9 and 10). */
static void tune_spring(const aems_spring_params *p, double e_J, aems_spring_tuning *t)
{
    t->e_J = e_J;
    t->d_factor = p->q * (p->s - 1.0) - p->p + 2.0;
    t->fs_N = 2.0 * e_J / (p->lc_m * t->d_factor); /* eq. 9 */
    t->fp_N = p->s * t->fs_N;
    t->dp_m = p->p * p->lc_m;
    t->ds_m = p->q * p->lc_m;
    t->lc_m = p->lc_m;
    t->kp_N_per_m = t->fp_N / t->dp_m; /* eq. 10 */
    t->b_N_per_m = (t->fs_N - t->fp_N) / (t->ds_m - t->dp_m);
}

/* Eqs. 5–10: split E = 1/2 gamma m V0^2 into E1 = E/(1 + r), E2 = r E1 and tune both springs. */
int aems_lms_tune(const aems_lms_case *c, aems_lms_tuning *t, aems_error *err)
{
    int rc = aems_lms_case_check(c, err);
    if (rc != AEMS_OK)
        return rc;
    t->m1_kg = c->m1_kg;
    t->m2_kg = c->rho * c->m1_kg;
    t->m_kg = t->m1_kg + t->m2_kg;                                     /* eq. 6 */
    t->ke0_J = 0.5 * t->m_kg * c->v0_m_per_s * c->v0_m_per_s;
    t->e_total_J = c->gamma * t->ke0_J;                                /* eq. 5 */
    double e1_J = t->e_total_J / (1.0 + c->r);                        /* eq. 8a */
    tune_spring(&c->spring[0], e1_J, &t->spring[0]);
    tune_spring(&c->spring[1], c->r * e1_J, &t->spring[1]);           /* eq. 8b */
    t->fp2_over_fp1 = t->spring[1].fp_N / t->spring[0].fp_N;
    return AEMS_OK;
}

double aems_spring_envelope_force(const aems_spring_tuning *s, double d)
{
    if (d <= 0.0)
        return 0.0;
    if (d <= s->dp_m)
        return s->kp_N_per_m * d;                       /* Z1 */
    if (d <= s->ds_m)
        return s->fp_N + s->b_N_per_m * (d - s->dp_m);  /* Z2 */
    return s->fs_N;                                     /* Z3 */
}

/* Trapezoids of the piecewise-linear envelope, exact. */
double aems_spring_envelope_area(const aems_spring_tuning *s, double d)
{
    if (d <= 0.0)
        return 0.0;
    double a = 0.0;
    double d1 = fmin(d, s->dp_m);
    a += 0.5 * s->kp_N_per_m * d1 * d1;
    if (d > s->dp_m) {
        double d2 = fmin(d, s->ds_m);
        double f2 = s->fp_N + s->b_N_per_m * (d2 - s->dp_m);
        a += 0.5 * (s->fp_N + f2) * (d2 - s->dp_m);
    }
    if (d > s->ds_m)
        a += s->fs_N * (d - s->ds_m);
    return a;
}

const char *aems_spring_mode_name(int mode)
{
    static const char *const names[] = {"Z1", "Z2", "Z3", "UNL", "SEP", "LOCK"};
    if (mode < 0 || mode > AEMS_MODE_LOCK)
        return "?";
    return names[mode];
}

const char *aems_lms_method_name(int method)
{
    switch (method) {
    case AEMS_LMS_ADAMS: return "adams";
    case AEMS_LMS_BDF: return "bdf";
    case AEMS_LMS_TAYLOR: return "taylor";
    default: return NULL;
    }
}
