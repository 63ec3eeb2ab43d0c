/* gauge.c — snapping a sized wall thickness to the sheet gauges a plant can buy (spec
 * "Inverse": the report keeps both the exact and the snapped thickness). */
#include "aems/column.h"

#include <math.h>

/* Relative slack so that a thickness that is a gauge up to rounding (1.2e-3 / 0.05e-3 =
 * 23.999999999999996) snaps onto that gauge, not the next one up. */
#define GAUGE_SLACK 1e-9

int aems_gauge_check(const aems_gauge_rule *g, aems_error *err)
{
    if (g->round != AEMS_ROUND_NEAREST && g->round != AEMS_ROUND_UP)
        return aems_error_set(err, AEMS_EINVAL, "gauge: rounding %d is not nearest|up",
                              (int)g->round);
    switch (g->kind) {
    case AEMS_GAUGE_NONE:
        return AEMS_OK;
    case AEMS_GAUGE_STEP:
        if (!isfinite(g->step_m) || !(g->step_m > 0.0))
            return aems_error_set(err, AEMS_EINVAL,
                                  "gauge: step = %g m: must be a finite thickness > 0 "
                                  "(e.g. 5e-5 for 0.05 mm)",
                                  g->step_m);
        return AEMS_OK;
    case AEMS_GAUGE_LIST:
        if (g->n_list == 0 || g->n_list > AEMS_GAUGE_LIST_MAX)
            return aems_error_set(err, AEMS_EINVAL,
                                  "gauge: the list holds %zu thicknesses: need 1 to %d",
                                  g->n_list, AEMS_GAUGE_LIST_MAX);
        for (size_t i = 0; i < g->n_list; i++)
            if (!isfinite(g->list_m[i]) || !(g->list_m[i] > 0.0))
                return aems_error_set(err, AEMS_EINVAL,
                                      "gauge: list entry %zu = %g m: must be a finite "
                                      "thickness > 0",
                                      i + 1, g->list_m[i]);
        return AEMS_OK;
    default:
        return aems_error_set(err, AEMS_EINVAL, "gauge: kind %d is not none|step|list",
                              (int)g->kind);
    }
}

/* Step: the multiple k·step nearest t (or the first ≥ t), at least one step. */
static double snap_step(const aems_gauge_rule *g, double t)
{
    double x = t / g->step_m;
    double k = g->round == AEMS_ROUND_UP ? ceil(x * (1.0 - GAUGE_SLACK)) : floor(x + 0.5);
    if (k < 1.0)
        k = 1.0;
    return k * g->step_m;
}

/* List: the nearest entry (a tie goes to the thicker), or the thinnest entry ≥ t. */
static double snap_list(const aems_gauge_rule *g, double t, int *clamped)
{
    double best = NAN, thickest = g->list_m[0];
    for (size_t i = 0; i < g->n_list; i++) {
        double v = g->list_m[i];
        thickest = fmax(thickest, v);
        if (g->round == AEMS_ROUND_UP) {
            if (v >= t * (1.0 - GAUGE_SLACK) && (isnan(best) || v < best))
                best = v;
        } else if (isnan(best) || fabs(v - t) < fabs(best - t) ||
                   (fabs(v - t) == fabs(best - t) && v > best)) {
            best = v;
        }
    }
    if (isnan(best))
        best = thickest;
    if (clamped)
        *clamped = t > thickest * (1.0 + GAUGE_SLACK);
    return best;
}

double aems_gauge_snap(const aems_gauge_rule *g, double t_m, int *clamped)
{
    if (clamped)
        *clamped = 0;
    switch (g->kind) {
    case AEMS_GAUGE_STEP: return snap_step(g, t_m);
    case AEMS_GAUGE_LIST: return snap_list(g, t_m, clamped);
    default: return t_m;
    }
}
