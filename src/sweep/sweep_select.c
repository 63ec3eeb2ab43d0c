/* sweep_select.c — the AEMS choice of r and γ (spec lms-model.md "Choosing r and γ"): the
 * five feasibility rules, the objective (lowest raw peak payload deceleration, tie → larger
 * r), the runner-up, the reason, and the crash-mode change per γ row. Also the result
 * table's allocation. Pure bookkeeping on a point table: no simulation here. */
#include "aems/sweep.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void aems_sweep_rules_default(aems_sweep_rules *r)
{
    r->dr = 0.1;
    r->k1_crush_max_frac = 1.0;
    r->impact_loss_max_rel = 0.05;
    r->ke_end_max_rel = 0.01;
    r->cfc_peak_max_g = 30.0;
    r->olc_max_g = 0.0; /* rule 6 off */
}

/* rule 6 is on for a finite threshold > 0 */
static int olc_rule_on(const aems_sweep_rules *r)
{
    return r->olc_max_g > 0.0 && isfinite(r->olc_max_g);
}

void aems_sweep_rule_describe(const aems_sweep_rules *r, int k, char *buf, size_t len)
{
    switch (k) {
    case 1:
        snprintf(buf, len, "rule 1: CM1 and still CM1 at r + %g", r->dr);
        break;
    case 2:
        if (r->k1_crush_max_frac > 1.0)
            snprintf(buf, len, "rule 2: off (k1 may reach full crush)");
        else if (r->k1_crush_max_frac == 1.0)
            snprintf(buf, len, "rule 2: interior structure k1 not fully crushed");
        else
            snprintf(buf, len, "rule 2: k1 crush < %g Lc1", r->k1_crush_max_frac);
        break;
    case 3:
        snprintf(buf, len, "rule 3: impact (bottoming-out) loss <= %g %% of 1/2 m V0^2",
                 100.0 * r->impact_loss_max_rel);
        break;
    case 4:
        snprintf(buf, len, "rule 4: kinetic energy left at t_end <= %g %% of 1/2 m V0^2",
                 100.0 * r->ke_end_max_rel);
        break;
    case 5:
        snprintf(buf, len, "rule 5: CFC 60 peak payload deceleration <= %g g",
                 r->cfc_peak_max_g);
        break;
    case 6:
        if (olc_rule_on(r))
            snprintf(buf, len, "rule 6: occupant load criterion (OLC) <= %g g", r->olc_max_g);
        else
            snprintf(buf, len, "rule 6: off (no OLC limit)");
        break;
    default:
        snprintf(buf, len, "rule %d: unknown", k);
    }
}

void aems_sweep_result_init(aems_sweep_result *r)
{
    memset(r, 0, sizeof *r);
    r->chosen = r->runner_up = -1;
}

void aems_sweep_result_free(aems_sweep_result *r)
{
    if (!r)
        return;
    free(r->points);
    free(r->mode_change);
    aems_sweep_result_init(r);
}

int aems_sweep_result_alloc(aems_sweep_result *r, size_t n_r, size_t n_gamma, size_t n_rho,
                            size_t n_v0, aems_error *err)
{
    aems_sweep_result_free(r);
    if (!n_r || !n_gamma || !n_rho || !n_v0)
        return aems_error_set(err, AEMS_EINVAL, "sweep: empty grid (%zu r x %zu gamma x %zu "
                              "rho x %zu V0)", n_r, n_gamma, n_rho, n_v0);
    double total = (double)n_r * (double)n_gamma * (double)n_rho * (double)n_v0;
    if (total > 1e9)
        return aems_error_set(err, AEMS_EINVAL, "sweep: %.0f points is too many (max 1e9)",
                              total);
    size_t n = n_r * n_gamma * n_rho * n_v0, nm = n_gamma * n_rho * n_v0;
    r->points = calloc(n, sizeof *r->points);
    r->mode_change = calloc(nm, sizeof *r->mode_change);
    if (!r->points || !r->mode_change) {
        aems_sweep_result_free(r);
        return aems_error_set(err, AEMS_ENOMEM, "sweep: out of memory for %zu points", n);
    }
    r->n_r = n_r;
    r->n_gamma = n_gamma;
    r->n_rho = n_rho;
    r->n_v0 = n_v0;
    r->n_points = n;
    r->n_mode_change = nm;
    return AEMS_OK;
}

size_t aems_sweep_index(const aems_sweep_result *res, size_t ir, size_t igamma, size_t irho,
                        size_t iv0)
{
    return ((iv0 * res->n_rho + irho) * res->n_gamma + igamma) * res->n_r + ir;
}

/* Bit k-1 set when rule k fails. NAN metrics fail their rule (a comparison with NAN is
 * false). Rule 2 with a fraction of exactly 1 (the default) also fails on a recorded full
 * crush of k1 (the crush maximum may then sit a rounding error below Lc1); a fraction above
 * 1, or INFINITY, turns rule 2 off (the crush cannot exceed Lc1). */
static unsigned fail_mask(const aems_sweep_rules *rules, const aems_sweep_point *p)
{
    unsigned m = 0;
    int cm1_dr = rules->dr > 0.0 ? p->crash_mode_dr == 1 : 1;
    if (!(p->metrics.crash_mode == 1 && cm1_dr))
        m |= 1u << 0;
    if (rules->k1_crush_max_frac <= 1.0 &&
        (isfinite(p->metrics.t_full_s[0]) || !(p->k1_crush_frac < rules->k1_crush_max_frac)))
        m |= 1u << 1;
    if (!(p->impact_loss_rel <= rules->impact_loss_max_rel))
        m |= 1u << 2;
    if (!(p->ke_end_rel <= rules->ke_end_max_rel))
        m |= 1u << 3;
    if (!(p->cfc_peak_g <= rules->cfc_peak_max_g))
        m |= 1u << 4;
    if (olc_rule_on(rules) && !(p->metrics.olc_g <= rules->olc_max_g))
        m |= 1u << 5; /* also an OLC not reached within t_end (NAN) */
    return m;
}

/* Relative tolerance under which two peak decelerations count as a tie: equal-E1 points such
 * as (r 1.0, γ 1.0) and (r 1.4, γ 1.2) have the same Fp1 up to rounding. */
#define TIE_REL 1e-9

static int ties(double a, double b)
{
    return fabs(a - b) <= TIE_REL * fmax(fabs(a), fabs(b));
}

/* Is point i better than point j: lower raw peak, then larger r, then lower index. */
static int better(const aems_sweep_point *pts, size_t i, size_t j)
{
    double pi = pts[i].metrics.peak_decel_g, pj = pts[j].metrics.peak_decel_g;
    if (!ties(pi, pj))
        return pi < pj;
    if (pts[i].r != pts[j].r)
        return pts[i].r > pts[j].r;
    return i < j;
}

int aems_sweep_rules_check(const aems_sweep_rules *r, aems_error *err)
{
    if (!isfinite(r->dr) || r->dr < 0.0)
        return aems_error_set(err, AEMS_EINVAL, "rule 1: dr = %g: must be finite and >= 0",
                              r->dr);
    const double v[4] = {r->k1_crush_max_frac, r->impact_loss_max_rel, r->ke_end_max_rel,
                         r->cfc_peak_max_g};
    const char *names[4] = {"rule 2: k1 crush fraction", "rule 3: impact loss fraction",
                            "rule 4: end kinetic energy fraction", "rule 5: CFC peak (g)"};
    for (int k = 0; k < 4; k++)
        if (isnan(v[k]) || v[k] < 0.0)
            return aems_error_set(err, AEMS_EINVAL, "%s = %g: must be >= 0 (inf: rule off)",
                                  names[k], v[k]);
    if (isnan(r->olc_max_g) || r->olc_max_g < 0.0)
        return aems_error_set(err, AEMS_EINVAL, "rule 6: OLC (g) = %g: must be >= 0 (0 or "
                              "inf: rule off)", r->olc_max_g);
    return AEMS_OK;
}

/* "r 1.6, gamma 1.2" plus rho and V0 when those axes are swept. */
static void point_name(const aems_sweep_result *res, const aems_sweep_point *p, char *buf,
                       size_t len)
{
    int n = snprintf(buf, len, "r %g, gamma %g", p->r, p->gamma);
    if (n > 0 && (size_t)n < len && res->n_rho > 1)
        n += snprintf(buf + n, len - (size_t)n, ", rho %g", p->rho);
    if (n > 0 && (size_t)n < len && res->n_v0 > 1)
        snprintf(buf + n, len - (size_t)n, ", V0 %g m/s", p->v0_m_per_s);
}

static void write_reason(aems_sweep_result *res, const aems_sweep_rules *rules)
{
    char a[128], b[128], d[160];
    if (res->chosen < 0) {
        int worst = 0;
        for (int k = 1; k < AEMS_SWEEP_N_RULES; k++)
            if (res->rule_fail_count[k] > res->rule_fail_count[worst])
                worst = k;
        if (res->n_run_failed == res->n_points) {
            snprintf(res->reason, sizeof res->reason,
                     "no feasible point: all %zu LMS runs failed (first: %.400s)", res->n_points,
                     res->first_run_error);
            return;
        }
        aems_sweep_rule_describe(rules, worst + 1, d, sizeof d);
        snprintf(res->reason, sizeof res->reason,
                 "no feasible point among %zu: %s removed the most (%zu points); failing "
                 "rule 1..6: %zu, %zu, %zu, %zu, %zu, %zu; failed runs: %zu",
                 res->n_points, d, res->rule_fail_count[worst], res->rule_fail_count[0],
                 res->rule_fail_count[1], res->rule_fail_count[2], res->rule_fail_count[3],
                 res->rule_fail_count[4], res->rule_fail_count[5], res->n_run_failed);
        return;
    }
    const aems_sweep_point *c = &res->points[res->chosen];
    point_name(res, c, a, sizeof a);
    if (res->runner_up < 0) {
        snprintf(res->reason, sizeof res->reason,
                 "%s: the only feasible point of %zu, raw peak payload deceleration %.4g g",
                 a, res->n_points, c->metrics.peak_decel_g);
        return;
    }
    const aems_sweep_point *u = &res->points[res->runner_up];
    point_name(res, u, b, sizeof b);
    const char *tie = ties(c->metrics.peak_decel_g, u->metrics.peak_decel_g)
                          ? " (a tie on the peak: the larger r wins)" : "";
    snprintf(res->reason, sizeof res->reason,
             "%s: lowest raw peak payload deceleration (%.4g g) of the %zu feasible points of "
             "%zu; runner-up %s at %.4g g%s",
             a, c->metrics.peak_decel_g, res->n_feasible, res->n_points, b,
             u->metrics.peak_decel_g, tie);
}

int aems_sweep_select(aems_sweep_result *res, const aems_sweep_rules *rules, aems_error *err)
{
    int rc = aems_sweep_rules_check(rules, err);
    if (rc != AEMS_OK)
        return rc;
    res->n_feasible = res->n_run_failed = 0;
    memset(res->rule_fail_count, 0, sizeof res->rule_fail_count);
    res->chosen = res->runner_up = -1;
    for (size_t i = 0; i < res->n_points; i++) {
        aems_sweep_point *p = &res->points[i];
        if (p->status != AEMS_OK) {
            p->fail_mask = 0;
            p->failed_rule = AEMS_SWEEP_RUN_FAILED;
            res->n_run_failed++;
            continue;
        }
        p->fail_mask = fail_mask(rules, p);
        p->failed_rule = AEMS_SWEEP_FEASIBLE;
        for (int k = AEMS_SWEEP_N_RULES - 1; k >= 0; k--)
            if (p->fail_mask & (1u << k)) {
                res->rule_fail_count[k]++;
                p->failed_rule = k + 1;
            }
        if (p->failed_rule != AEMS_SWEEP_FEASIBLE)
            continue;
        res->n_feasible++;
        if (res->chosen < 0 || better(res->points, i, (size_t)res->chosen)) {
            res->runner_up = res->chosen;
            res->chosen = (long)i;
        } else if (res->runner_up < 0 || better(res->points, i, (size_t)res->runner_up)) {
            res->runner_up = (long)i;
        }
    }
    /* the crash-mode change of every (gamma, rho, V0) row: the smallest r that is CM2 */
    for (size_t iv = 0; iv < res->n_v0; iv++)
        for (size_t ih = 0; ih < res->n_rho; ih++)
            for (size_t ig = 0; ig < res->n_gamma; ig++) {
                size_t row = (iv * res->n_rho + ih) * res->n_gamma + ig;
                const aems_sweep_point *p0 = &res->points[row * res->n_r];
                aems_sweep_mode_change *mc = &res->mode_change[row];
                mc->gamma = p0->gamma;
                mc->rho = p0->rho;
                mc->v0_m_per_s = p0->v0_m_per_s;
                mc->r_first_cm2 = NAN;
                for (size_t ir = 0; ir < res->n_r; ir++) {
                    const aems_sweep_point *p = p0 + ir;
                    if (p->status == AEMS_OK && p->metrics.crash_mode == 2 &&
                        !(p->r >= mc->r_first_cm2))
                        mc->r_first_cm2 = p->r;
                }
            }
    write_reason(res, rules);
    return AEMS_OK;
}
