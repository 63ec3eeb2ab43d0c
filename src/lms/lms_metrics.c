/* lms_metrics.c — LMS stage, part 3: the metrics of the spec ("Metrics over [0, t_end]") and
 * the crash mode. The driver calls lms_metrics_point at every step end, every root and on
 * both sides of every event; extrema of the piecewise-affine quantities lie at such points
 * because the metric-only roots (delta-dot = 0, v1 = 0, v2 = 0) stop the integrator there. */
#include <math.h>

#include "lms_internal.h"

/* Start the metrics of a run: maxima at their initial values, times unset (NAN). */
void lms_metrics_begin(aems_lms_metrics *mt, const lms_model *m)
{
    *mt = (aems_lms_metrics){0};
    mt->x1_max_m = 0.0;
    mt->peak_decel_g = 0.0;
    mt->t_peak_decel_s = 0.0;
    for (int j = 0; j < 2; j++) {
        mt->t_yield_s[j] = NAN;
        mt->t_full_s[j] = NAN;
    }
    mt->t_v1_zero_s = NAN;
    mt->engine_rebound_m = NAN;
    mt->olc_g = NAN; /* the pipeline's and the sweep's (aems/pulse.h) */
    mt->ke0_J = m->tun.ke0_J;
}

/* Fold the state y at time t (in the current mode combination) into the running extrema.
 * engine_rebound_m holds min x2 after t_full,2 until lms_metrics_end. */
void lms_metrics_point(aems_lms_metrics *mt, const lms_model *m, double t, const double *y)
{
    if (y[0] > mt->x1_max_m)
        mt->x1_max_m = y[0];
    for (int j = 0; j < 2; j++) {
        double d = lms_delta(j, y);
        if (d > mt->d_max_m[j])
            mt->d_max_m[j] = d;
    }
    double a1, a2;
    lms_model_accel(m, y, &a1, &a2);
    double g = -a1 / AEMS_G_M_PER_S2;
    if (g > mt->peak_decel_g) {
        mt->peak_decel_g = g;
        mt->t_peak_decel_s = t;
    }
    if (isfinite(mt->t_full_s[1]) && !(y[1] >= mt->engine_rebound_m))
        mt->engine_rebound_m = y[1];
}

/* First yield (Z1 -> Z2) and first full crush (arrival at Lc) of each spring. */
void lms_metrics_event(aems_lms_metrics *mt, double t, int spring, int from, int to, int arrival)
{
    if (from == AEMS_MODE_Z1 && to == AEMS_MODE_Z2 && isnan(mt->t_yield_s[spring]))
        mt->t_yield_s[spring] = t;
    if (arrival && isnan(mt->t_full_s[spring]))
        mt->t_full_s[spring] = t;
}

/* Close the run at t_end: kinetic energy, work, stored energy, absorbed energy, impact
 * losses, the energy balance 1/2 m V0^2 = KE + W1 + W2 + losses, the engine rebound and the
 * crash mode (CM2 if k1 leaves Z1 before k2 reaches full crush, else CM1). */
void lms_metrics_end(aems_lms_metrics *mt, const lms_model *m, const aems_lms_case *c,
                     const double *y, const double *work_J)
{
    mt->ke_end_J = lms_kinetic_energy(m, y);
    for (int j = 0; j < 2; j++) {
        mt->work_J[j] = work_J[j];
        mt->stored_J[j] = lms_stored_energy(m, j, y);
        mt->absorbed_J[j] = work_J[j] - mt->stored_J[j];
    }
    mt->impact_loss_J = m->impact_loss_J;
    mt->impact_dv1_m_per_s = m->impact_dv1;
    mt->n_impacts = m->n_impacts;
    double ke0 = m->tun.ke0_J;
    mt->energy_balance_rel =
        fabs(ke0 - (mt->ke_end_J + work_J[0] + work_J[1] + m->impact_loss_J)) / ke0;
    if (isfinite(mt->t_full_s[1]))
        mt->engine_rebound_m = c->spring[1].lc_m - mt->engine_rebound_m;
    int cm2 = isfinite(mt->t_yield_s[0]) &&
              (isnan(mt->t_full_s[1]) || mt->t_yield_s[0] < mt->t_full_s[1]);
    mt->crash_mode = cm2 ? 2 : 1;
}
