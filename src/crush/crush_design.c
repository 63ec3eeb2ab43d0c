/* crush_design.c — the crush model of a column design (issue 13 items 3–4, spec
 * crush-model.md §2, docs/crush-model.md): what a region's tubes deliver against its LMS
 * spring, and the "crush" tuning, in which each spring is the envelope of its own tubes.
 *
 * Envelope energy over Lc (eq. 9 rearranged): E = (Lc/2) [q (F̄p − F̄s) + (2 − p) F̄s]. In the
 * crush tuning F̄p,j = Σ n P̄cr(t_i) (eq. 17) and F̄s,j = Σ n Pm,dyn(t_i) (A&J), with each t_i
 * from its share of F̄p,j (eq. 17 inverse), so E is increasing in the one unknown F̄p,j
 * (t_i, P̄cr and Pm all grow with it, and 2 − p − q > 0): it is solved by bracketing
 * (Illinois regula falsi on (0, F̄p,max]). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aems/crush.h"
#include "crush_law.h"

void aems_crush_design_options_default(aems_crush_design_options *o)
{
    memset(o, 0, sizeof *o);
    o->crush.mode = AEMS_CRUSH_AUTO;
    o->crush.flow = AEMS_FLOW_ULTIMATE;
    o->rate_d_per_s = AEMS_CRUSH_RATE_D_PER_S;
    o->rate_q = AEMS_CRUSH_RATE_Q;
    o->tolerance = 0.10;
}

/* E = (Lc/2) [q (Fp − Fs) + (2 − p) Fs] */
static double envelope_energy_J(double lc_m, double p, double q, double fp_N, double fs_N)
{
    return 0.5 * lc_m * (q * (fp_N - fs_N) + (2.0 - p) * fs_N);
}

static aems_crush_member crush_member(const aems_member_input *m, const aems_material *mat,
                                      const aems_crush_design_options *o, double t_m)
{
    aems_crush_member cm;
    aems_crush_member_init(&cm);
    cm.b_m = m->b_m;
    cm.h_m = m->h_m;
    cm.t_m = t_m;
    cm.l_m = m->l_m;
    cm.sy_Pa = mat->sy_Pa;
    cm.su_Pa = mat->su_Pa;
    cm.e_Pa = mat->e_Pa;
    cm.rate_d_per_s = o->rate_d_per_s;
    cm.rate_q = o->rate_q;
    return cm;
}

/* The crush model's error rc, prefixed with the member's name. */
static int member_crush_error(const aems_member_input *m, int rc, aems_error *err)
{
    if (rc != AEMS_OK && err) {
        char msg[AEMS_ERROR_MSG_MAX];
        snprintf(msg, sizeof msg, "%s", err->message);
        aems_error_set(err, rc, "member %s: crush model: %.900s", m->name, msg);
    }
    return rc;
}

static int member_crush(const aems_member_input *m, const aems_material *mat,
                        const aems_crush_design_options *o, double t_m, double v,
                        aems_crush_result *r, aems_error *err)
{
    aems_crush_member cm = crush_member(m, mat, o, t_m);
    return member_crush_error(m, aems_crush_compute(&cm, &o->crush, v, r, err), err);
}

int aems_crush_check_design(const aems_column_input *ci, const aems_column_result *cr,
                            const aems_lms_case *c, const aems_lms_tuning *t,
                            const double v_m_per_s[2], const aems_crush_design_options *o,
                            aems_crush_design_check *out, aems_error *err)
{
    aems_crush_design_options def;
    if (!o) {
        aems_crush_design_options_default(&def);
        o = &def;
    }
    memset(out, 0, sizeof *out);
    out->tolerance = o->tolerance;
    for (int j = 0; j < 2; j++) {
        aems_crush_region_check *g = &out->region[j];
        g->closing_speed_m_per_s = v_m_per_s[j];
        g->fp_N = t->spring[j].fp_N;
        g->fs_N = t->spring[j].fs_N;
        g->e_J = t->spring[j].e_J;
        g->lc_m = c->spring[j].lc_m;
        g->p = c->spring[j].p;
        g->q = c->spring[j].q;
        g->usable_stroke_m = INFINITY;
    }
    for (size_t i = 0; i < cr->n_members && i < ci->n_members; i++) {
        const aems_member_result *mr = &cr->members[i];
        aems_crush_member_check *mc = &out->members[i];
        int j = mr->region - 1;
        if (j < 0 || j > 1)
            return aems_error_set(err, AEMS_EINVAL, "member %s: region %d", mr->name,
                                  mr->region);
        snprintf(mc->name, sizeof mc->name, "%s", mr->name);
        mc->region = mr->region;
        mc->count = mr->count;
        mc->t_m = mr->t_snapped_m;
        mc->pcr_N = mr->pcr_snapped_N;
        int rc = member_crush(&ci->members[i], &ci->material, o, mc->t_m, v_m_per_s[j],
                              &mc->crush, err);
        if (rc != AEMS_OK)
            return rc;
        mc->pcr_over_pm = mc->pcr_N / mc->crush.pm_dynamic_N;
        if ((rc = aems_crush_bending_screen(&ci->members[i], &ci->material, mc->t_m,
                                            &mc->bending, err)) != AEMS_OK) {
            char msg[AEMS_ERROR_MSG_MAX];
            snprintf(msg, sizeof msg, "%s", err ? err->message : "");
            return aems_error_set(err, rc, "member %s: bending screen: %.900s", mr->name, msg);
        }
        out->any_bending |= mc->bending.bending_likely;
        out->any_extrapolated |= mc->crush.extrapolated;
        aems_crush_region_check *g = &out->region[j];
        g->sum_pcr_N += (double)mc->count * mc->pcr_N;
        g->sum_pm_static_N += (double)mc->count * mc->crush.pm_static_N;
        g->sum_pm_dynamic_N += (double)mc->count * mc->crush.pm_dynamic_N;
        g->usable_stroke_m = fmin(g->usable_stroke_m, mc->crush.usable_stroke_m);
        out->n_members++;
    }
    for (int j = 0; j < 2; j++) {
        aems_crush_region_check *g = &out->region[j];
        g->fs_deviation = g->sum_pm_dynamic_N / g->fs_N - 1.0;
        g->implied_s = g->fp_N / g->sum_pm_dynamic_N;
        g->e_tubes_J = envelope_energy_J(g->lc_m, g->p, g->q, g->sum_pcr_N, g->sum_pm_dynamic_N);
        g->force_ok = fabs(g->fs_deviation) <= o->tolerance;
        g->stroke_ok = g->lc_m <= g->usable_stroke_m;
        if (!g->force_ok && out->n_warnings < AEMS_CRUSH_MAX_WARNINGS)
            snprintf(out->warnings[out->n_warnings++], sizeof out->warnings[0],
                     "region %d: tubes' Pm,dyn %.2f kN %s F̄s,%d %.2f kN by %.1f %% (tol. %.0f %%)",
                     j + 1, g->sum_pm_dynamic_N / 1e3, g->fs_deviation < 0 ? "below" : "above",
                     j + 1, g->fs_N / 1e3, 100.0 * fabs(g->fs_deviation), 100.0 * o->tolerance);
        if (!g->stroke_ok && out->n_warnings < AEMS_CRUSH_MAX_WARNINGS)
            snprintf(out->warnings[out->n_warnings++], sizeof out->warnings[0],
                     "region %d: Lc%d %.1f mm exceeds the tubes' usable stroke %.1f mm",
                     j + 1, j + 1, g->lc_m * 1e3, g->usable_stroke_m * 1e3);
    }
    for (size_t i = 0; i < out->n_members; i++) {
        const aems_crush_member_check *mc = &out->members[i];
        if (mc->bending.bending_likely && out->n_warnings < AEMS_CRUSH_MAX_WARNINGS)
            snprintf(out->warnings[out->n_warnings++], sizeof out->warnings[0],
                     "member %s: global bending before the first fold: Euler load %.2f kN "
                     "below the first-fold load %.2f kN (l %.1f mm > l_cr %.1f mm)",
                     mc->name, mc->bending.p_global_N / 1e3, mc->bending.p_fold_N / 1e3,
                     ci->members[i].l_m * 1e3, mc->bending.critical_length_m * 1e3);
    }
    if (out->any_extrapolated && out->n_warnings < AEMS_CRUSH_MAX_WARNINGS)
        snprintf(out->warnings[out->n_warnings++], sizeof out->warnings[0],
                 "crush laws extrapolated: a member's C/t is outside the tested %g..%g",
                 AEMS_CRUSH_CT_TESTED_MIN, AEMS_CRUSH_CT_TESTED_MAX);
    return AEMS_OK;
}

int aems_crush_check_verdict(const aems_crush_design_check *c, aems_crush_verdict counts,
                             aems_error *verdict)
{
    if (counts == AEMS_CRUSH_VERDICT_WARN)
        return AEMS_OK;
    for (int j = 0; j < 2; j++) {
        const aems_crush_region_check *g = &c->region[j];
        if (!g->force_ok)
            return aems_error_set(verdict, AEMS_EDESIGN,
                                  "crush check: region %d's tubes give Σ n Pm,dyn = %.2f kN, "
                                  "%.1f %% %s F̄s,%d = %.2f kN (tolerance %.3g %%)",
                                  j + 1, g->sum_pm_dynamic_N / 1e3,
                                  100.0 * fabs(g->fs_deviation),
                                  g->fs_deviation < 0 ? "below" : "above", j + 1, g->fs_N / 1e3,
                                  100.0 * c->tolerance);
    }
    if (counts != AEMS_CRUSH_VERDICT_ALL)
        return AEMS_OK;
    for (int j = 0; j < 2; j++) {
        const aems_crush_region_check *g = &c->region[j];
        if (!g->stroke_ok)
            return aems_error_set(verdict, AEMS_EDESIGN,
                                  "crush check: region %d: Lc%d = %.1f mm exceeds the tubes' "
                                  "usable stroke %.1f mm",
                                  j + 1, j + 1, g->lc_m * 1e3, g->usable_stroke_m * 1e3);
    }
    for (size_t i = 0; i < c->n_members; i++)
        if (c->members[i].bending.bending_likely)
            return aems_error_set(verdict, AEMS_EDESIGN,
                                  "crush check: member %s would bend globally before its first "
                                  "fold (Euler load %.2f kN below the first-fold load %.2f kN)",
                                  c->members[i].name, c->members[i].bending.p_global_N / 1e3,
                                  c->members[i].bending.p_fold_N / 1e3);
    return AEMS_OK;
}

/* ---- crush tuning ---- */

/* A region of the root solve. Each member's column law and crush law at the region's
 * closing speed are set up once (region_laws): the ~25 evaluations of a solve repeat only
 * what depends on F̄p (issue 13 item 5), and give what aems_column_inverse,
 * aems_column_forward and aems_crush_compute give, bit for bit. */
typedef struct region_ctx {
    const aems_column_input *ci;
    const aems_crush_design_options *o;
    int region;           /* 1 or 2 */
    double share[AEMS_COLUMN_MAX_MEMBERS];
    double v;             /* closing speed */
    double lc, p, q;
    int column_rc[AEMS_COLUMN_MAX_MEMBERS]; /* aems_column_law_init's: not OK, the plain calls */
    aems_column_law column[AEMS_COLUMN_MAX_MEMBERS];
    crush_law crush[AEMS_COLUMN_MAX_MEMBERS];
    double t[AEMS_COLUMN_MAX_MEMBERS];      /* the walls of the last region_at */
} region_ctx;

static void region_laws(region_ctx *x)
{
    const aems_column_input *ci = x->ci;
    for (size_t i = 0; i < ci->n_members && i < AEMS_COLUMN_MAX_MEMBERS; i++) {
        const aems_member_input *m = &ci->members[i];
        if (m->region != x->region)
            continue;
        x->column_rc[i] = aems_column_law_init(&x->column[i], m, ci->section, &ci->material,
                                               NULL);
        aems_crush_member cm = crush_member(m, &ci->material, x->o, 0.0);
        crush_law_init(&x->crush[i], &cm, &x->o->crush, x->v);
    }
}

/* Walls (x->t), Σ n P̄cr and Σ n Pm,dyn of a region at peak force fp. */
static int region_at(region_ctx *x, double fp, double *sum_pcr, double *sum_pm,
                     aems_error *err)
{
    const aems_column_input *ci = x->ci;
    *sum_pcr = *sum_pm = 0.0;
    for (size_t i = 0; i < ci->n_members; i++) {
        const aems_member_input *m = &ci->members[i];
        if (m->region != x->region)
            continue;
        double t, load = x->share[i] * fp / (double)m->count, pm;
        aems_column_props props;
        int rc = x->column_rc[i]
                     ? aems_column_inverse(m, ci->section, &ci->material, load, &t, NULL, err)
                     : aems_column_law_inverse(&x->column[i], load, &t, NULL, err);
        if (rc != AEMS_OK || (rc = aems_column_law_forward(&x->column[i], t, &props, err)))
            return rc;
        if ((rc = crush_law_pm_dynamic(&x->crush[i], t, &pm, err)))
            return member_crush_error(m, rc, err);
        x->t[i] = t;
        *sum_pcr += (double)m->count * props.pcr_N;
        *sum_pm += (double)m->count * pm;
    }
    return AEMS_OK;
}

/* The envelope's energy at fp; *sp, *sm get Σ n P̄cr and Σ n Pm,dyn. */
static int region_energy(region_ctx *x, double fp, double *e, double *sp, double *sm,
                         aems_error *err)
{
    int rc = region_at(x, fp, sp, sm, err);
    *e = envelope_energy_J(x->lc, x->p, x->q, *sp, *sm);
    return rc;
}

/* The shares and F̄p,max of a region depend only on its members, the section model and the
 * material, never on the case or the closing speed: a sweep solves thousands of cases on the
 * same columns, so each thread keeps the last region's key and values (the scan of
 * aems_column_max_load costs ~400 evaluations of eq. 17 per member). A hit returns exactly
 * what the computation would. */
typedef struct region_key {
    aems_section_model section;
    aems_material material;
    size_t n_members;
    aems_member_input members[AEMS_COLUMN_MAX_MEMBERS];
} region_key;

typedef struct region_cache {
    int valid;
    region_key key;
    double share[AEMS_COLUMN_MAX_MEMBERS];
    double fp_max;
} region_cache;

static void region_key_of(const region_ctx *x, region_key *k)
{
    memset(k, 0, sizeof *k); /* padding too: the key is compared with memcmp */
    k->section = x->ci->section;
    k->material = x->ci->material;
    k->n_members = x->ci->n_members;
    for (size_t i = 0; i < x->ci->n_members && i < AEMS_COLUMN_MAX_MEMBERS; i++)
        if (x->ci->members[i].region == x->region)
            k->members[i] = x->ci->members[i];
}

/* Shares and F̄p,max of region x (x->share filled); AEMS_OK or the error of a region that
 * has no member or a member that carries no load (never cached). */
static int region_limits(region_ctx *x, double *fp_max_out, aems_error *err)
{
    static _Thread_local region_cache cache[2];
    region_cache *rc = &cache[x->region - 1];
    region_key key;
    region_key_of(x, &key);
    if (rc->valid && !memcmp(&rc->key, &key, sizeof key)) {
        memcpy(x->share, rc->share, sizeof x->share);
        *fp_max_out = rc->fp_max;
        return AEMS_OK;
    }
    const aems_column_input *ci = x->ci;
    size_t n = 0;
    double fp_max = INFINITY;
    for (size_t i = 0; i < ci->n_members; i++)
        n += ci->members[i].region == x->region;
    if (!n)
        return aems_error_set(err, AEMS_EINVAL, "region %d has no member", x->region);
    for (size_t i = 0; i < ci->n_members; i++) {
        const aems_member_input *m = &ci->members[i];
        if (m->region != x->region)
            continue;
        x->share[i] = m->share > 0.0 ? m->share : 1.0 / (double)n;
        double pmax = aems_column_max_load(m, ci->section, &ci->material, NULL);
        if (!(pmax > 0))
            return aems_error_set(err, AEMS_EDESIGN, "member %s: carries no load (slender)",
                                  m->name);
        fp_max = fmin(fp_max, pmax * (double)m->count / x->share[i]);
    }
    rc->valid = 1;
    rc->key = key;
    memcpy(rc->share, x->share, sizeof rc->share);
    rc->fp_max = fp_max;
    *fp_max_out = fp_max;
    return AEMS_OK;
}

/* Solve E(F̄p) = E_j by bracketing on (0, F̄p,max); *sp, *sm and x->t are the region at
 * the solution (its last evaluation). */
static int solve_region(region_ctx *x, double e_target, double *fp_out, double *sp,
                        double *sm, aems_error *err)
{
    double fp_max = 0.0;
    int rc0 = region_limits(x, &fp_max, err);
    if (rc0 != AEMS_OK)
        return rc0;
    region_laws(x);
    double hi = fp_max * (1.0 - 1e-9), lo = 0.0, e_hi;
    int rc = region_energy(x, hi, &e_hi, sp, sm, err);
    if (rc != AEMS_OK)
        return rc;
    if (e_hi < e_target)
        return aems_error_set(err, AEMS_EDESIGN,
                              "crush tuning: region %d's tubes absorb at most %.1f J over Lc%d "
                              "%g m at the thickest wall, below E%d = %.1f J",
                              x->region, e_hi, x->region, x->lc, x->region, e_target);
    /* Illinois regula falsi on the bracket [lo, hi] (E(0) = 0, E(hi) ≥ E_j): superlinear
     * on this smooth increasing function, never leaves the bracket; bisection steps when it
     * stalls. Stops at |E − E_j| ≤ 1e-14 E_j or a bracket of 1e-15 F̄p. */
    double g_lo = -e_target, g_hi = e_hi - e_target, fp = hi;
    int side = 0;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; it++) {
        double e, w = hi - lo;
        fp = lo - g_lo * w / (g_hi - g_lo);
        if (!(fp > lo && fp < hi))
            fp = 0.5 * (lo + hi);
        if ((rc = region_energy(x, fp, &e, sp, sm, err)))
            return rc;
        double g = e - e_target;
        if (fabs(g) <= 1e-14 * e_target)
            break;
        if (g < 0) {
            lo = fp;
            g_lo = g;
            if (side == -1)
                g_hi *= 0.5;
            side = -1;
        } else {
            hi = fp;
            g_hi = g;
            if (side == 1)
                g_lo *= 0.5;
            side = 1;
        }
    }
    *fp_out = fp;
    return AEMS_OK;
}

/* E_1, E_2 of case c (eqs. 5–8: they do not depend on s_j, so one tuning serves every
 * round of a point). */
static int region_energies(const aems_lms_case *c, double e_J[2], aems_error *err)
{
    aems_lms_tuning base;
    int rc = aems_lms_tune(c, &base, err);
    e_J[0] = base.spring[0].e_J;
    e_J[1] = base.spring[1].e_J;
    return rc;
}

/* aems_crush_tune_springs with the regions' energies e_J given. */
static int tune_springs_for(const aems_lms_case *c, const aems_column_input *ci,
                            const aems_crush_design_options *o, const double v_m_per_s[2],
                            const double e_J[2], aems_crush_tuned *out, aems_error *err)
{
    aems_crush_design_options def;
    if (!o) {
        aems_crush_design_options_default(&def);
        o = &def;
    }
    int rc;
    out->lms = *c;
    out->columns = *ci;
    for (size_t i = 0; i < ci->n_members; i++)
        out->columns.members[i].t_given_m = 0.0;
    for (int j = 0; j < 2; j++) {
        region_ctx x; /* not zeroed (4 kB): only the region's members' entries are used */
        x.ci = &out->columns;
        x.o = o;
        x.region = j + 1;
        x.v = v_m_per_s[j];
        x.lc = c->spring[j].lc_m;
        x.p = c->spring[j].p;
        x.q = c->spring[j].q;
        memset(x.share, 0, sizeof x.share); /* cached whole by region_limits */
        double fp = 0.0, sp, sm, e_j = e_J[j];
        if ((rc = solve_region(&x, e_j, &fp, &sp, &sm, err)))
            return rc;
        for (size_t i = 0; i < ci->n_members && i < AEMS_COLUMN_MAX_MEMBERS; i++)
            if (ci->members[i].region == j + 1)
                out->t_m[i] = x.t[i];
        if (!(sp > sm))
            return aems_error_set(err, AEMS_EDESIGN,
                                  "crush tuning: region %d: the tubes' mean force %.2f kN is not "
                                  "below their peak %.2f kN (s <= 1)", j + 1, sm / 1e3, sp / 1e3);
        out->lms.spring[j].s = sp / sm;
        out->columns.fp_N[j] = sp;
        out->v_m_per_s[j] = v_m_per_s[j];
        out->energy_residual_rel[j] =
            fabs(envelope_energy_J(x.lc, x.p, x.q, sp, sm) - e_j) / e_j;
    }
    return aems_lms_tune(&out->lms, &out->tuning, err);
}

int aems_crush_tune_springs(const aems_lms_case *c, const aems_column_input *ci,
                            const aems_crush_design_options *o, const double v_m_per_s[2],
                            aems_crush_tuned *out, aems_error *err)
{
    double e_J[2];
    int rc = region_energies(c, e_J, err);
    return rc != AEMS_OK ? rc : tune_springs_for(c, ci, o, v_m_per_s, e_J, out, err);
}

/* Closing speed of spring j when it starts to crush: the first sample at which it has left
 * Z1 (k2: v2 against the barrier; k1: v1 − v2). Keeps *v when the spring never yields. */
void aems_crush_closing_speeds(const aems_lms_result *r, double v[2])
{
    for (int j = 0; j < 2; j++)
        for (size_t i = 0; i < r->n_history; i++) {
            const aems_lms_sample *s = &r->history[i];
            if (s->mode[j] == AEMS_MODE_Z2 || s->mode[j] == AEMS_MODE_Z3) {
                v[j] = j == 1 ? s->v2_m_per_s : s->v1_m_per_s - s->v2_m_per_s;
                break;
            }
        }
}

int aems_crush_tune(const aems_lms_case *c, const aems_column_input *ci,
                    const aems_crush_design_options *o, const aems_lms_options *lo,
                    aems_crush_tuned *out, aems_error *err)
{
    aems_lms_solver *s;
    int rc = aems_lms_solver_new(&s, err);
    if (rc != AEMS_OK)
        return rc;
    aems_lms_result r;
    aems_lms_result_init(&r);
    aems_lms_options opt = *lo;
    opt.a1_dt_s = 0.0; /* the closing speeds need the events only */
    rc = aems_crush_tune_on(s, &r, NULL, c, ci, o, &opt, out, err);
    aems_lms_result_free(&r);
    aems_lms_solver_free(s);
    return rc;
}

/* The longest cycle of the closing speeds the rounds look for (measured on the 20 000-point
 * bench grid: the rounds that never settle end in cycles of 2 to 7 rounds, 97 % of them). */
#define CRUSH_CYCLE_MAX 8

/* The smallest period p (2 .. CRUSH_CYCLE_MAX) with which the round start speeds u[1 .. n]
 * have reached a cycle: u[n] within tol of u[n - p] (tol 0: equal, bit for bit, so every
 * later round repeats them), and u[n] more than 1e3 tol from u[n - 1] (a cycle of distinct
 * crash modes, not an approach to a fixed point, which ends at the tolerance); 0 if none. */
static int speeds_cycle(const double (*u)[2], int n, double tol)
{
    if (!(fmax(fabs(u[n][0] - u[n - 1][0]), fabs(u[n][1] - u[n - 1][1])) > 1e3 * tol))
        return 0;
    for (int p = 2; p <= CRUSH_CYCLE_MAX && n - p >= 1; p++)
        if (fabs(u[n][0] - u[n - p][0]) <= tol && fabs(u[n][1] - u[n - p][1]) <= tol)
            return p;
    return 0;
}

/* A warm start past its rounds goes on while its changes shrink geometrically (the last
 * one below WARM_RATIO of the one before) fast enough to settle before the cap: slowly
 * contracting rounds (0.3-0.6 a round near some crash-mode changes) settle from a warm start
 * in fewer rounds than a cold start needs (measured on the bench grid: 3 + 13-19 rounds). */
#define WARM_RATIO 0.7
static int warm_goes_on(double dv, double dv_before, int it)
{
    double q = dv / dv_before;
    if (!(q > 0.0 && q < WARM_RATIO))
        return 0;
    double left = ceil(log(AEMS_CRUSH_TUNE_TOL_M_PER_S / dv) / log(q));
    return it + left < AEMS_CRUSH_TUNE_MAX_ITERATIONS;
}

/* The closing-speed rounds from v_start. max_rounds < AEMS_CRUSH_TUNE_MAX_ITERATIONS is a
 * warm start (aems_crush_tune_fast): its first round runs whole and it gives up (converged
 * 0) after max_rounds rounds unless warm_goes_on, without the cycle rule (a flipping mode is
 * the cold start's case). A cycle of 2 .. CRUSH_CYCLE_MAX rounds ends when the newest speeds
 * repeat those of one period before within cycle_tol (0: bit for bit), with the result the
 * cap's round would give. */
static int tune_rounds(aems_lms_solver *solver, aems_lms_result *r, const double *v_start,
                       int max_rounds, double cycle_tol, const aems_lms_case *c,
                       const aems_column_input *ci, const aems_crush_design_options *o,
                       const aems_lms_options *lo, aems_crush_tuned *out, aems_error *err)
{
    const int warm = max_rounds < AEMS_CRUSH_TUNE_MAX_ITERATIONS;
    double v[2] = {v_start ? v_start[0] : c->v0_m_per_s, v_start ? v_start[1] : c->v0_m_per_s};
    /* u[k]: the speeds round k starts from (u[it + 1]: those round it gives) */
    double u[AEMS_CRUSH_TUNE_MAX_ITERATIONS + 2][2];
    u[1][0] = v[0];
    u[1][1] = v[1];
    /* A round needs the run only until both springs crush (their closing speeds); the
     * last round's run is the result's, whole and with lo's a1 samples. A round runs whole
     * when the last two changes of the speeds predict this one settles (they shrink
     * geometrically, by ~0.007 a round on the Table 2 grid); a part run that settles after
     * all is run again whole. Either way each round's speeds, and the result, are those of
     * whole runs: the part is the same integration, stopped. A warm start expects to
     * settle in its first round, so that one runs whole, and a later one after a change
     * of at most 3e-5 m/s (the rounds contract by 0.007-0.03: the next is <= 1e-6). A
     * round run whole pauses when both springs crush (`pausing`) and goes on to t_end only
     * when it is the result (settled, or the cycle's round the cap ends on): a prediction
     * that fails costs the part, not the whole run. */
    aems_lms_options whole = *lo, part, pausing;
    whole.record_history = 1;
    whole.output_dt_s = 0.0; /* events and end points: the yield is an event */
    whole.stop_when_crushing = 0;
    part = whole;
    part.a1_dt_s = 0.0;
    part.stop_when_crushing = 1;
    pausing = whole;
    pausing.stop_when_crushing = AEMS_LMS_PAUSE_WHEN_CRUSHING;
    int rc = AEMS_OK, ran_whole = 0;
    double dv1 = NAN, dv2 = NAN; /* the changes of the last two rounds */
    double e_J[2];
    out->converged = 0;
    if ((rc = region_energies(c, e_J, err)))
        return rc;
    for (int it = 1; it <= AEMS_CRUSH_TUNE_MAX_ITERATIONS; it++) {
        if ((rc = tune_springs_for(c, ci, o, v, e_J, out, err)))
            return rc;
        out->iterations = it;
        ran_whole = dv1 * dv1 / dv2 <= 1e-5 || it == AEMS_CRUSH_TUNE_MAX_ITERATIONS ||
                    (warm && (it == 1 || dv1 <= 3e-5));
        const aems_lms_options *ro =
            !ran_whole ? &part : it == AEMS_CRUSH_TUNE_MAX_ITERATIONS ? &whole : &pausing;
        if ((rc = aems_lms_solver_run(solver, &out->lms, ro, r, err)))
            return rc;
        double vn[2] = {v[0], v[1]};
        aems_crush_closing_speeds(r, vn);
        out->v_next_m_per_s[0] = vn[0];
        out->v_next_m_per_s[1] = vn[1];
        double dv = fmax(fabs(vn[0] - v[0]), fabs(vn[1] - v[1]));
        if (dv <= AEMS_CRUSH_TUNE_TOL_M_PER_S) {
            out->converged = 1;
            break;
        }
        u[it + 1][0] = vn[0];
        u[it + 1][1] = vn[1];
        int period = 0;
        if (warm) {
            if (it >= max_rounds && !warm_goes_on(dv, dv1, it))
                return AEMS_OK; /* not settled: the caller starts cold */
        } else if (it < AEMS_CRUSH_TUNE_MAX_ITERATIONS &&
                   (period = speeds_cycle((const double (*)[2])u, it + 1, cycle_tol)) > 0) {
            /* A cycle reached (the crash mode changes from round to round and comes back
             * after `period` rounds, issue 13 item 5): every later round repeats the rounds
             * b = it + 1 - period .. it, so the cap's last round starts from the speeds
             * u[b + (cap - b) mod period]; of the rounds that started from them (within
             * cycle_tol) take the newest, and stop there, as the cap would. */
            const int cap = AEMS_CRUSH_TUNE_MAX_ITERATIONS, b = it + 1 - period;
            int j = b + (cap - b) % period;
            while (j + period <= it + 1)
                j += period;
            if (j != it) {
                if ((rc = tune_springs_for(c, ci, o, u[j], e_J, out, err)))
                    return rc;
                const double *next = j + 1 <= it + 1 ? u[j + 1] : u[j + 1 - period];
                out->v_next_m_per_s[0] = next[0]; /* the speeds its round leads to */
                out->v_next_m_per_s[1] = next[1];
                ran_whole = 0;
            }
            out->iterations = AEMS_CRUSH_TUNE_MAX_ITERATIONS;
            break;
        }
        v[0] = vn[0];
        v[1] = vn[1];
        dv2 = dv1;
        dv1 = dv;
    }
    if (!ran_whole)
        rc = aems_lms_solver_run(solver, &out->lms, &whole, r, err);
    else if (aems_lms_solver_paused(solver))
        rc = aems_lms_solver_resume(solver, r, err);
    return rc;
}

int aems_crush_tune_on(aems_lms_solver *solver, aems_lms_result *scratch,
                       const double *v_start, const aems_lms_case *c,
                       const aems_column_input *ci, const aems_crush_design_options *o,
                       const aems_lms_options *lo, aems_crush_tuned *out, aems_error *err)
{
    return tune_rounds(solver, scratch, v_start, AEMS_CRUSH_TUNE_MAX_ITERATIONS, 0.0, c, ci, o,
                       lo, out, err);
}

int aems_crush_tune_fast(aems_lms_solver *solver, aems_lms_result *scratch,
                         const double *v_start, int warm_rounds, const aems_lms_case *c,
                         const aems_column_input *ci, const aems_crush_design_options *o,
                         const aems_lms_options *lo, aems_crush_tuned *out, aems_error *err)
{
    if (!v_start)
        return tune_rounds(solver, scratch, NULL, AEMS_CRUSH_TUNE_MAX_ITERATIONS,
                           AEMS_CRUSH_TUNE_TOL_M_PER_S, c, ci, o, lo, out, err);
    if (warm_rounds < 1)
        warm_rounds = 1;
    if (warm_rounds >= AEMS_CRUSH_TUNE_MAX_ITERATIONS)
        warm_rounds = AEMS_CRUSH_TUNE_MAX_ITERATIONS - 1;
    return tune_rounds(solver, scratch, v_start, warm_rounds, 0.0, c, ci, o, lo, out, err);
}
