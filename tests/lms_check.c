/* lms_check.c — see lms_check.h. */
#include "lms_check.h"
#include "aems/pipeline.h"

#include <math.h>
#include <stdio.h>

const lms_reference_row lms_reference_rows[4] = {
    {0.5, 1.0, 0.4383695, 0.1890444, 29.11371, 31.24649, 31.107932},
    {0.5, 1.2, 0.3692526, 0.1204983, 34.93645, 33.59507, 33.520525},
    {0.0, 1.0, 0.4373427, 0.1880125, 29.11371, 31.32647, 31.107932},
    {0.0, 1.2, 0.3686178, 0.1196726, 34.93645, 33.62705, 33.520525},
};

const lms_check_case lms_check_cases[LMS_CHECK_N_CASES] = {
    {"T2 r1.6 g1.0 e0.5", 0, 1.6, 1.0, 0.5, 0.25},
    {"T2 r1.6 g1.2 e0.5", 0, 1.6, 1.2, 0.5, 0.25},
    {"T2 r1.6 g1.0 e0", 0, 1.6, 1.0, 0.0, 0.25},
    {"T2 r1.6 g1.2 e0", 0, 1.6, 1.2, 0.0, 0.25},
    {"T2 r0.3 g0.6 e0.5 (both full, bouncing)", 0, 0.3, 0.6, 0.5, 0.25},
    {"T2 r0.3 g0.6 e0 (locks, release)", 0, 0.3, 0.6, 0.0, 0.25},
    {"T2 r3 g0.6 e0.5 (UNL -> Z3)", 0, 3.0, 0.6, 0.5, 0.25},
    {"T2 r1.6 g3 e0.5 (Z2 -> UNL -> Z2)", 0, 1.6, 3.0, 0.5, 0.25},
    {"T2 r3 g8 e0.5 (Z2 -> UNL -> Z2)", 0, 3.0, 8.0, 0.5, 0.25},
    {"T2 r1.77 g1 e0.5 (CM2)", 0, 1.77, 1.0, 0.5, 0.25},
    {"T2 r1.2 g0.7 rho0.05 (ping-pong)", 0, 1.2, 0.7, 0.5, 0.05},
    {"T4 validation", 1, 1.6, 1.2, 0.5, 0.25},
};

void lms_check_make_case(const lms_check_case *t, aems_lms_case *c)
{
    if (t->validation) {
        aems_lms_case_validation(c);
    } else {
        aems_lms_case_preliminary(c, t->r, t->gamma);
        c->e_restitution = t->e;
        c->rho = t->rho;
    }
}

static int differs(double got, double want, double tol, const char *what, char *msg, size_t n)
{
    if (fabs(got - want) <= tol)
        return 0;
    snprintf(msg, n, "%s: got %.12g, want %.12g (tol %g)", what, got, want, tol);
    return 1;
}

int lms_check_reference_row(const lms_reference_row *row, const aems_lms_metrics *m,
                            double tol_m, double tol_g, double tol_ty_ms, double tol_tf_ms,
                            char *msg, size_t n)
{
    if (differs(m->x1_max_m, row->x1_m, tol_m, "x1_max (m)", msg, n) ||
        differs(m->d_max_m[0], row->d1_m, tol_m, "d1_max (m)", msg, n) ||
        differs(m->peak_decel_g, row->peak_g, tol_g, "peak deceleration (g)", msg, n) ||
        differs(m->t_yield_s[0] * 1e3, row->t_yield1_ms, tol_ty_ms, "t_yield,1 (ms)", msg, n) ||
        differs(m->t_full_s[1] * 1e3, row->t_full2_ms, tol_tf_ms, "t_full,2 (ms)", msg, n))
        return -1;
    if (m->crash_mode != 1) {
        snprintf(msg, n, "crash mode CM%d, want CM1", m->crash_mode);
        return -1;
    }
    return 0;
}

double lms_check_history_error(const aems_lms_result *r, const lms_exact_result *x, double *t_at)
{
    double worst = 0.0, at = 0.0;
    for (size_t i = 0; i < r->n_history; i++) {
        const aems_lms_sample *s = &r->history[i];
        if (s->is_event)
            continue;
        size_t k = (size_t)llround(s->t_s / x->dt_s);
        if (fabs((double)k * x->dt_s - s->t_s) > 1e-12 || k >= x->n_y)
            continue;
        double d = fmax(fabs(s->x1_m - x->y[k][0]), fabs(s->x2_m - x->y[k][1]));
        if (d > worst) {
            worst = d;
            at = s->t_s;
        }
    }
    if (t_at)
        *t_at = at;
    return worst;
}

double lms_check_rk45_error(const lms_rk45_result *r, const lms_exact_result *x)
{
    double worst = 0.0;
    for (size_t k = 0; k < r->n_y && k < x->n_y; k++)
        worst = fmax(worst, fmax(fabs(r->y[k][0] - x->y[k][0]), fabs(r->y[k][1] - x->y[k][1])));
    return worst;
}

int lms_check_metrics(const aems_lms_metrics *m, const aems_lms_metrics *q, double tol_m,
                      double tol_g, double tol_t_s, double tol_rel, char *msg, size_t n)
{
    if (differs(m->x1_max_m, q->x1_max_m, tol_m, "x1_max (m)", msg, n) ||
        differs(m->d_max_m[0], q->d_max_m[0], tol_m, "d1_max (m)", msg, n) ||
        differs(m->d_max_m[1], q->d_max_m[1], tol_m, "d2_max (m)", msg, n) ||
        differs(m->peak_decel_g, q->peak_decel_g, tol_g, "peak deceleration (g)", msg, n) ||
        differs(m->impact_loss_J, q->impact_loss_J, tol_rel * m->ke0_J, "impact loss (J)", msg, n) ||
        differs(m->ke_end_J, q->ke_end_J, tol_rel * m->ke0_J, "KE at t_end (J)", msg, n))
        return -1;
    if (m->crash_mode != q->crash_mode) {
        snprintf(msg, n, "crash mode CM%d, reference CM%d", m->crash_mode, q->crash_mode);
        return -1;
    }
    for (int j = 0; j < 2; j++) {
        const double a[2] = {m->t_yield_s[j], m->t_full_s[j]}, b[2] = {q->t_yield_s[j], q->t_full_s[j]};
        for (int k = 0; k < 2; k++) {
            const char *what = k ? "t_full (s)" : "t_yield (s)";
            if (isnan(a[k]) != isnan(b[k])) {
                snprintf(msg, n, "%s of spring %d: %g, reference %g", what, j + 1, a[k], b[k]);
                return -1;
            }
            if (!isnan(b[k]) && differs(a[k], b[k], tol_t_s, what, msg, n))
                return -1;
        }
    }
    return 0;
}

int lms_check_events(const aems_lms_result *r, const lms_exact_result *x, double tol_fast_s,
                     double tol_slow_s, double tol_loss_J, char *msg, size_t n)
{
    size_t m = r->n_events < x->n_events ? r->n_events : x->n_events, k;
    for (k = 0; k < m; k++) {
        const aems_lms_event *a = &r->events[k], *b = &x->events[k];
        if (a->spring != b->spring || a->from_mode != b->from_mode || a->to_mode != b->to_mode)
            break;
        if (a->impact_loss_J > 0.0 && a->impact_loss_J < 1e-3)
            continue; /* the tail of a bouncing sequence: bounces below 1 mJ */
        int fast = a->impact_loss_J > 1e-3 * r->metrics.ke0_J ||
                   (a->from_mode == AEMS_MODE_Z1 && a->to_mode == AEMS_MODE_Z2) ||
                   (a->from_mode == AEMS_MODE_Z2 && a->to_mode == AEMS_MODE_Z3);
        char what[64];
        snprintf(what, sizeof what, "event %zu time (s)", k);
        if (differs(a->t_s, b->t_s, fast ? tol_fast_s : tol_slow_s, what, msg, n))
            return -1;
        snprintf(what, sizeof what, "event %zu impact loss (J)", k);
        if (differs(a->impact_loss_J, b->impact_loss_J, tol_loss_J, what, msg, n))
            return -1;
    }
    if (k < m && k > 0 && !(r->events[k - 1].impact_loss_J < 1e-3 || x->events[k - 1].impact_loss_J < 1e-3)) {
        snprintf(msg, n, "event %zu differs (spring or modes) outside a bounce tail", k);
        return -1;
    }
    if (k < m && k == 0) {
        snprintf(msg, n, "the first event differs");
        return -1;
    }
    return 0;
}
