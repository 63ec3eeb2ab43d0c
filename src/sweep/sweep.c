/* sweep.c — the AEMS sweep runner (include/aems/sweep.h): every grid point simulated with
 * the LMS stage on a pool of threads (each with its own aems_lms_solver and buffers), the
 * payload deceleration filtered with SAE J211 CFC 60 and clipped at 3 ms, the rule-1
 * companion run at r + Δr when that r is not on the grid, then the selection. In the crush
 * tuning the pool runs chunks of a γ row in order, each point warm-started (issue 13
 * item 5). */
#include "aems/sweep.h"

#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "aems/filter.h"
#include "aems/pulse.h"
#include "sweep_pool.h"

void aems_sweep_config_default(aems_sweep_config *c)
{
    memset(c, 0, sizeof *c);
    aems_lms_case_preliminary(&c->base, 1.6, 1.2);
    aems_sweep_rules_default(&c->rules);
    aems_lms_options_default(&c->lms);
    c->lms.method = AEMS_SWEEP_METHOD;
    c->cfc_class = 60.0;
    c->cfc_dt_s = AEMS_DECEL_DT_S;
    c->clip_duration_s = AEMS_CLIP_DURATION_S;
    c->olc_cfc_class = AEMS_OLC_CFC_DEFAULT;
    c->threads = 0;
    aems_crush_design_options_default(&c->crush); /* used only with crush_columns set */
}

int aems_sweep_config_preliminary(aems_sweep_config *c, aems_error *err)
{
    aems_sweep_config_default(c);
    int rc = aems_sweep_grid_range(&c->r, 0.3, 3.0, 0.1, err);
    if (rc == AEMS_OK)
        rc = aems_sweep_grid_range(&c->gamma, 0.6, 1.6, 0.1, err);
    if (rc != AEMS_OK)
        aems_sweep_config_free(c);
    return rc;
}

void aems_sweep_config_free(aems_sweep_config *c)
{
    if (!c)
        return;
    aems_sweep_grid_free(&c->r);
    aems_sweep_grid_free(&c->gamma);
    aems_sweep_grid_free(&c->rho);
    aems_sweep_grid_free(&c->v0);
}

/* One axis as the runner sees it: the grid's values, or the base value alone. */
typedef struct axis {
    const double *v;
    size_t n;
    double base;
} axis;

static axis make_axis(const aems_sweep_grid *g, double base)
{
    axis a = {g->v, g->n, base};
    if (a.n == 0) {
        a.n = 1;
        a.v = NULL;
    }
    return a;
}

static double axis_value(const axis *a, size_t i)
{
    return a->v ? a->v[i] : a->base;
}

typedef struct run_ctx {
    const aems_sweep_config *cfg;
    aems_sweep_result *res;
    axis r, gamma, rho, v0;
    long *r_plus_dr;            /* per r index: index of r + dr on the grid, or -1 */
    aems_lms_options opts;      /* main run: metrics + uniform a1 for the filter */
    aems_lms_options opts_dr;   /* rule-1 companion: metrics only */
    aems_cfc_coeffs cfc;
    aems_cfc_coeffs olc_cfc;    /* the OLC's filter (olc_cfc_class), when olc_paired */
    int olc_paired;             /* 1: the OLC's and rule 5's filters run as a pair */
    long *companions;           /* per point: 1 if a companion run was made */
    atomic_size_t points_done;  /* crush tuning: points of the finished chunks */
} run_ctx;

typedef struct thread_state {
    aems_lms_solver *solver;
    aems_lms_result lms;
    aems_crush_tuned *crush;    /* crush tuning: this thread's tuned springs */
    int warm_kept;              /* crush tuning: the last point's warm start was kept */
    double *decel;              /* filtered deceleration in g, cap entries */
    double *olc_pulse;          /* the OLC's filtered copy, cap entries */
    size_t cap;
} thread_state;

static void thread_fini(void *state);

static int thread_init(void **state, void *c, aems_error *err)
{
    (void)c;
    thread_state *t = calloc(1, sizeof *t);
    if (!t)
        return aems_error_set(err, AEMS_ENOMEM, "sweep: out of memory for a thread");
    aems_lms_result_init(&t->lms);
    int rc = aems_lms_solver_new(&t->solver, err);
    if (rc != AEMS_OK) {
        free(t);
        return rc;
    }
    if (((const run_ctx *)c)->cfg->crush_columns && !(t->crush = malloc(sizeof *t->crush))) {
        thread_fini(t);
        return aems_error_set(err, AEMS_ENOMEM, "sweep: out of memory for a thread");
    }
    *state = t;
    return AEMS_OK;
}

static void thread_fini(void *state)
{
    thread_state *t = state;
    if (!t)
        return;
    aems_lms_solver_free(t->solver);
    aems_lms_result_free(&t->lms);
    free(t->crush);
    free(t->decel);
    free(t->olc_pulse);
    free(t);
}

/* The CFC-filtered payload deceleration (g) of the last run: its peak and its clip, and the
 * OLC on its own filter class (rule 6). With the OLC's class > 0 and a finite record, the
 * OLC's filter (CFC 180) and rule 5's CFC 60 run side by side (aems_cfc_filter_pair: the same
 * bits as each filter alone, in less time); the OLC then reads its filtered copy, unless that
 * overflowed, when it filters its own copy of the record as it does without the pair. */
static int filtered_measures(run_ctx *x, thread_state *t, aems_sweep_point *p, aems_error *err)
{
    size_t n = t->lms.n_a1;
    const double dt = x->cfg->cfc_dt_s;
    p->cfc_peak_g = p->clip3ms_g = NAN;
    if (n == 0)
        return AEMS_OK;
    if (n > t->cap) {
        double *d = realloc(t->decel, n * sizeof *d);
        if (d)
            t->decel = d;
        double *o = d && x->olc_paired ? realloc(t->olc_pulse, n * sizeof *o) : NULL;
        if (o)
            t->olc_pulse = o;
        if (!d || (x->olc_paired && !o))
            return aems_error_set(err, AEMS_ENOMEM, "sweep: out of memory for %zu samples", n);
        t->cap = n;
    }
    aems_decel_from_a1(t->lms.a1_m_per_s2, n, t->decel);
    int paired = x->olc_paired && n >= 2 && aems_all_finite(t->decel, n);
    double pk = -INFINITY;
    if (paired)
        aems_cfc_filter_pair(&x->olc_cfc, &x->cfc, t->decel, t->olc_pulse, t->decel, n, &pk);
    aems_olc_result olc;
    aems_error e;
    int rc;
    if (paired && aems_all_finite(t->olc_pulse, n)) {
        rc = aems_olc_compute(t->olc_pulse, n, dt, p->v0_m_per_s, 0.0, &olc, &e);
    } else {
        if (paired) /* t->decel is filtered already: the record again, for the OLC's copy */
            aems_decel_from_a1(t->lms.a1_m_per_s2, n, t->olc_pulse);
        rc = aems_olc_compute(paired ? t->olc_pulse : t->decel, n, dt, p->v0_m_per_s,
                              x->cfg->olc_cfc_class, &olc, &e);
    }
    if (rc == AEMS_ENOMEM)
        return aems_error_set(err, rc, "%s", e.message);
    p->metrics.olc_g = rc == AEMS_OK ? olc.olc_g : NAN;
    if (paired)
        aems_decel_measures_filtered(t->decel, n, dt, x->cfg->clip_duration_s, pk,
                                     &p->cfc_peak_g, &p->clip3ms_g);
    else
        aems_decel_measures(&x->cfc, t->decel, n, dt, x->cfg->clip_duration_s, &p->cfc_peak_g,
                            &p->clip3ms_g);
    return AEMS_OK;
}

/* The case of point i: the base case with the point's r, γ, ρ and V0. */
static void point_case(const run_ctx *x, size_t i, aems_lms_case *c, size_t *ir)
{
    size_t n_r = x->r.n, n_g = x->gamma.n, n_h = x->rho.n;
    *ir = i % n_r;
    size_t ig = (i / n_r) % n_g, ih = (i / n_r / n_g) % n_h, iv = i / n_r / n_g / n_h;
    *c = x->cfg->base;
    c->r = axis_value(&x->r, *ir);
    c->gamma = axis_value(&x->gamma, ig);
    c->rho = axis_value(&x->rho, ih);
    c->v0_m_per_s = axis_value(&x->v0, iv);
}

/* Run case cs with options o into t->lms. Crush tuning: first replace the springs' s_j by
 * its tubes' envelopes (closing speeds iterated with LMS runs on the thread's solver, with
 * the options o plus the events); the last of those runs is the run of the tuned case, so
 * it is not repeated (the history of events changes no metric, no a1 sample: the steps are
 * the same, tests/test_crush.c compares the points with a tune-then-run sweep). */
static int run_case(const run_ctx *x, thread_state *t, const double *v_start,
                    const aems_lms_options *o, aems_lms_case *cs, aems_error *e)
{
    if (!x->cfg->crush_columns)
        return aems_lms_solver_run(t->solver, cs, o, &t->lms, e);
    int rc = aems_crush_tune_on(t->solver, &t->lms, v_start, cs, x->cfg->crush_columns,
                                &x->cfg->crush, o, t->crush, e);
    if (rc == AEMS_OK)
        *cs = t->crush->lms;
    return rc;
}

/* The settled closing speeds of the points before this one in its chunk of a γ row (crush
 * tuning), all of one crash mode: the warm start of the next point's rounds. */
#define WARM_KEEP 3
typedef struct warm_state {
    int n;                 /* points kept (0: the next point starts cold) */
    int mode;              /* their crash mode */
    double r[WARM_KEEP];   /* [0] the latest */
    double v[WARM_KEEP][2];
} warm_state;

/* The warm start's rounds before it gives up for a cold start: from a start within ~1e-2
 * m/s of the settled speeds the rounds (contracting by ~0.007 each) settle in 3. */
#define WARM_ROUNDS 3

/* The start at r: the Lagrange polynomial through the kept points' speeds, extrapolated
 * (equal steps: 2 v1 - v2, 3 v1 - 3 v2 + v3), so a smooth row starts within the
 * iteration tolerance of the settled speeds. */
static void warm_guess(const warm_state *w, double r, double v[2])
{
    v[0] = v[1] = 0.0;
    for (int a = 0; a < w->n; a++) {
        double l = 1.0;
        for (int b = 0; b < w->n; b++)
            if (b != a)
                l *= (r - w->r[b]) / (w->r[a] - w->r[b]);
        v[0] += l * w->v[a][0];
        v[1] += l * w->v[a][1];
    }
}

/* The crush-tuned run of point case cs (r = cs->r). With points kept in w, first a warm
 * start from their extrapolated speeds; it is kept when it settles within WARM_ROUNDS rounds
 * on the kept points' crash mode. Otherwise, or without w, the cold start from V0 (what a
 * tune-then-run of the point alone gives, bit for bit): near a crash-mode change, where the
 * two modes could each have a settled state, the point is the cold start's. A warm result
 * differs from the cold one within the iteration tolerance (|ΔV| <= 1e-6 m/s at either
 * end; tests/test_crush.c, docs/sweep.md). */
static int run_crush_point(const run_ctx *x, thread_state *t, const warm_state *w,
                           aems_lms_case *cs, aems_error *e)
{
    t->warm_kept = 0;
    if (w && w->n > 0) {
        double v[2];
        warm_guess(w, cs->r, v);
        if (isfinite(v[0]) && isfinite(v[1]) && v[0] > 0.0 && v[1] > 0.0) {
            int rc = aems_crush_tune_fast(t->solver, &t->lms, v, WARM_ROUNDS, cs,
                                          x->cfg->crush_columns, &x->cfg->crush, &x->opts,
                                          t->crush, e);
            if (rc == AEMS_ENOMEM)
                return rc;
            if (rc == AEMS_OK && t->crush->converged &&
                t->lms.metrics.crash_mode == w->mode) {
                *cs = t->crush->lms;
                t->warm_kept = 1;
                return AEMS_OK;
            }
            aems_error_clear(e);
        }
    }
    int rc = aems_crush_tune_fast(t->solver, &t->lms, NULL, 0, cs, x->cfg->crush_columns,
                                  &x->cfg->crush, &x->opts, t->crush, e);
    if (rc == AEMS_OK)
        *cs = t->crush->lms;
    return rc;
}

/* Keep point p (just run) for the warm start of the next one: settled points of one crash
 * mode in a row; anything else (failed, not settled, a mode change) starts over. */
static void warm_keep(warm_state *w, const aems_sweep_point *p, const aems_crush_tuned *tu)
{
    if (p->status != AEMS_OK || !tu->converged) {
        w->n = 0;
        return;
    }
    if (w->n > 0 && w->mode != p->metrics.crash_mode)
        w->n = 0;
    for (int a = (w->n < WARM_KEEP ? w->n : WARM_KEEP - 1); a > 0; a--) {
        w->r[a] = w->r[a - 1];
        w->v[a][0] = w->v[a - 1][0];
        w->v[a][1] = w->v[a - 1][1];
    }
    w->r[0] = p->r;
    w->v[0][0] = tu->v_next_m_per_s[0]; /* closer to the fixed point than v_m_per_s */
    w->v[0][1] = tu->v_next_m_per_s[1];
    w->mode = p->metrics.crash_mode;
    if (w->n < WARM_KEEP)
        w->n++;
}

/* Simulate point i and fill its row. A failed LMS run is recorded in the row (status and,
 * for the lowest such index, its message later); only out-of-memory is fatal. */
static int run_point_warm(run_ctx *x, thread_state *t, size_t i, warm_state *w,
                          aems_error *err)
{
    aems_sweep_point *p = &x->res->points[i];
    aems_lms_case cs;
    size_t ir;
    point_case(x, i, &cs, &ir);
    memset(p, 0, sizeof *p);
    p->r = cs.r;
    p->gamma = cs.gamma;
    p->rho = cs.rho;
    p->v0_m_per_s = cs.v0_m_per_s;
    p->cfc_peak_g = p->clip3ms_g = NAN;
    aems_error e;
    aems_error_clear(&e);
    int rc = x->cfg->crush_columns ? run_crush_point(x, t, w, &cs, &e)
                                   : run_case(x, t, NULL, &x->opts, &cs, &e);
    if (rc == AEMS_ENOMEM)
        return aems_error_set(err, rc, "%s", e.message);
    if (rc != AEMS_OK) {
        p->status = rc;
        if (w)
            w->n = 0;
        return AEMS_OK;
    }
    p->status = AEMS_OK;
    p->metrics = t->lms.metrics;
    p->stats = t->lms.stats;
    p->ke0_J = t->lms.tuning.ke0_J;
    p->fp_N[0] = t->lms.tuning.spring[0].fp_N;
    p->fp_N[1] = t->lms.tuning.spring[1].fp_N;
    p->k1_crush_frac = p->metrics.d_max_m[0] / cs.spring[0].lc_m;
    p->impact_loss_rel = p->metrics.impact_loss_J / p->ke0_J;
    p->ke_end_rel = p->metrics.ke_end_J / p->ke0_J;
    if (x->cfg->crush_columns) {
        p->v_close_m_per_s[0] = t->crush->v_m_per_s[0];
        p->v_close_m_per_s[1] = t->crush->v_m_per_s[1];
        p->crush_rounds = t->crush->iterations;
        p->crush_warm = t->warm_kept;
        if (w)
            warm_keep(w, p, t->crush);
    }
    rc = filtered_measures(x, t, p, err);
    if (rc != AEMS_OK)
        return rc;
    /* rule 1 companion: only a CM1 point needs its mode at r + dr, and only when that r is
     * not a grid point (then the grid point's own run answers, after the pool) */
    if (p->metrics.crash_mode == 1 && x->cfg->rules.dr > 0.0 && x->r_plus_dr[ir] < 0) {
        point_case(x, i, &cs, &ir);
        cs.r += x->cfg->rules.dr;
        /* from the point's own settled closing speeds: r + dr is a neighbour */
        double v_start[2];
        if (x->cfg->crush_columns)
            memcpy(v_start, t->crush->v_m_per_s, sizeof v_start);
        rc = run_case(x, t, x->cfg->crush_columns ? v_start : NULL, &x->opts_dr, &cs, &e);
        if (rc == AEMS_ENOMEM)
            return aems_error_set(err, rc, "%s", e.message);
        p->crash_mode_dr = rc == AEMS_OK ? t->lms.metrics.crash_mode : 0;
        x->companions[i] = 1;
    }
    return AEMS_OK;
}

/* Pool task of the paper tuning: point i. */
static int run_point(void *state, size_t i, void *c, aems_error *err)
{
    return run_point_warm(c, state, i, NULL, err);
}

/* Pool task of the crush tuning: chunk k, up to WARM_CHUNK consecutive r values of one γ
 * (ρ, V0) row run in order, each warm-started from the ones before it. The chunks are fixed
 * by the grid alone, so the points do not depend on the threads. */
#define WARM_CHUNK 128
static int run_chunk(void *state, size_t k, void *c, aems_error *err)
{
    run_ctx *x = c;
    size_t per_row = (x->r.n + WARM_CHUNK - 1) / WARM_CHUNK;
    size_t row = k / per_row, ir0 = (k % per_row) * WARM_CHUNK;
    size_t ir1 = ir0 + WARM_CHUNK < x->r.n ? ir0 + WARM_CHUNK : x->r.n;
    warm_state w;
    w.n = 0;
    for (size_t ir = ir0; ir < ir1; ir++) {
        int rc = run_point_warm(x, state, row * x->r.n + ir, &w, err);
        if (rc != AEMS_OK)
            return rc;
    }
    atomic_fetch_add(&x->points_done, ir1 - ir0);
    return AEMS_OK;
}

/* Progress of the chunked run in points, not chunks. */
static void chunk_progress(size_t done, size_t total, void *user)
{
    (void)done;
    (void)total;
    run_ctx *x = user;
    x->cfg->progress(atomic_load(&x->points_done), x->res->n_points, x->cfg->progress_user);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* One r value and its position on the axis, for the sorted lookup below. */
typedef struct r_entry {
    double v;
    long i;
} r_entry;

static int r_entry_cmp(const void *a, const void *b)
{
    const r_entry *x = a, *y = b;
    if (x->v != y->v)
        return x->v < y->v ? -1 : 1;
    return x->i < y->i ? -1 : (x->i > y->i);
}

/* For each r on the axis, the index of the grid value equal to r + dr (relative 1e-9), or -1;
 * where several match, the last on the axis. Sorted once and searched by bisection, so a
 * 10^6-value axis costs n log n, not n^2 (issue 12 F14). Returns AEMS_ENOMEM or AEMS_OK. */
static int find_r_plus_dr(const axis *r, double dr, long *out)
{
    for (size_t i = 0; i < r->n; i++)
        out[i] = -1;
    if (!(dr > 0.0) || r->n == 0)
        return AEMS_OK;
    r_entry *e = malloc(r->n * sizeof *e);
    if (!e)
        return AEMS_ENOMEM;
    for (size_t i = 0; i < r->n; i++) {
        e[i].v = axis_value(r, i);
        e[i].i = (long)i;
    }
    qsort(e, r->n, sizeof *e, r_entry_cmp);
    for (size_t i = 0; i < r->n; i++) {
        double target = axis_value(r, i) + dr;
        double tol = 1e-9 * fmax(1.0, fabs(target));
        size_t lo = 0, hi = r->n; /* first entry with v >= target - tol */
        while (lo < hi) {
            size_t mid = lo + (hi - lo) / 2;
            if (e[mid].v < target - tol)
                lo = mid + 1;
            else
                hi = mid;
        }
        for (size_t k = lo; k < r->n && e[k].v <= target + tol; k++)
            if (e[k].i > out[i])
                out[i] = e[k].i;
    }
    free(e);
    return AEMS_OK;
}

/* Refuse a configuration the runs cannot honour, naming the axis and value. */
static int check_config(const aems_sweep_config *cfg, aems_error *err)
{
    const aems_sweep_grid *g[4] = {&cfg->r, &cfg->gamma, &cfg->rho, &cfg->v0};
    const char *names[4] = {"r", "gamma", "rho", "V0 (m/s)"};
    for (int a = 0; a < 4; a++)
        for (size_t i = 0; i < g[a]->n; i++)
            if (!isfinite(g[a]->v[i]) || g[a]->v[i] <= 0.0)
                return aems_error_set(err, AEMS_EINVAL,
                                      "sweep: %s value %zu of %zu is %g: must be > 0", names[a],
                                      i + 1, g[a]->n, g[a]->v[i]);
    aems_lms_case c = cfg->base;
    if (cfg->r.n)
        c.r = cfg->r.v[0];
    if (cfg->gamma.n)
        c.gamma = cfg->gamma.v[0];
    if (cfg->rho.n)
        c.rho = cfg->rho.v[0];
    if (cfg->v0.n)
        c.v0_m_per_s = cfg->v0.v[0];
    int rc = aems_lms_case_check(&c, err);
    if (rc != AEMS_OK)
        return rc;
    if (!isfinite(cfg->clip_duration_s) || cfg->clip_duration_s < 0.0 ||
        cfg->clip_duration_s > c.t_end_s)
        return aems_error_set(err, AEMS_EINVAL,
                              "sweep: clip duration %g s: must lie in [0, t_end = %g s]",
                              cfg->clip_duration_s, c.t_end_s);
    if (!(cfg->olc_cfc_class == 0.0 || cfg->olc_cfc_class == 60.0 ||
          cfg->olc_cfc_class == 180.0))
        return aems_error_set(err, AEMS_EINVAL,
                              "sweep: OLC filter class %g: must be 180 (TB 027), 60 or 0 "
                              "(unfiltered)", cfg->olc_cfc_class);
    if (cfg->cfc_dt_s > AEMS_DECEL_DT_S * (1.0 + 1e-12))
        return aems_error_set(err, AEMS_EINVAL,
                              "sweep: CFC sampling interval %g s: J211 needs at least 10 kHz "
                              "(<= 1e-4 s)", cfg->cfc_dt_s);
    if (cfg->cfc_dt_s * 4.0 > c.t_end_s)
        return aems_error_set(err, AEMS_EINVAL,
                              "sweep: CFC sampling interval %g s leaves fewer than 4 samples "
                              "in t_end = %g s", cfg->cfc_dt_s, c.t_end_s);
    return AEMS_OK;
}

int aems_sweep_run(const aems_sweep_config *cfg, aems_sweep_result *res, aems_error *err)
{
    int rc = check_config(cfg, err);
    if (rc != AEMS_OK)
        return rc;
    rc = aems_sweep_rules_check(&cfg->rules, err); /* before the runs, not after */
    if (rc != AEMS_OK)
        return rc;
    run_ctx x;
    memset(&x, 0, sizeof x);
    x.cfg = cfg;
    x.res = res;
    x.r = make_axis(&cfg->r, cfg->base.r);
    x.gamma = make_axis(&cfg->gamma, cfg->base.gamma);
    x.rho = make_axis(&cfg->rho, cfg->base.rho);
    x.v0 = make_axis(&cfg->v0, cfg->base.v0_m_per_s);
    rc = aems_cfc_coeffs_compute(cfg->cfc_class, cfg->cfc_dt_s, &x.cfc, err);
    if (rc != AEMS_OK)
        return rc;
    /* the OLC filters its pulse (a class > 0) with the coefficients of that class at this
     * interval, which aems_cfc_filter would compute for each point: computed once here; a
     * class it refuses leaves the OLC to report that itself, point by point */
    x.olc_paired = cfg->olc_cfc_class > 0.0 &&
                   aems_cfc_coeffs_compute(cfg->olc_cfc_class, cfg->cfc_dt_s, &x.olc_cfc, NULL) ==
                       AEMS_OK;
    x.opts = cfg->lms;
    x.opts.record_history = 0;
    x.opts.a1_dt_s = cfg->cfc_dt_s;
    x.opts_dr = x.opts;
    x.opts_dr.a1_dt_s = 0.0;
    rc = aems_sweep_result_alloc(res, x.r.n, x.gamma.n, x.rho.n, x.v0.n, err);
    if (rc != AEMS_OK)
        return rc;
    x.r_plus_dr = malloc(x.r.n * sizeof *x.r_plus_dr);
    x.companions = calloc(res->n_points, sizeof *x.companions);
    if (!x.r_plus_dr || !x.companions) {
        free(x.r_plus_dr);
        free(x.companions);
        aems_sweep_result_free(res);
        return aems_error_set(err, AEMS_ENOMEM, "sweep: out of memory");
    }
    /* where r + dr is itself a grid value (Δr a multiple of the step), that point's run
     * decides rule 1; otherwise a companion run does */
    rc = find_r_plus_dr(&x.r, cfg->rules.dr, x.r_plus_dr);
    if (rc != AEMS_OK) {
        free(x.r_plus_dr);
        free(x.companions);
        aems_sweep_result_free(res);
        return aems_error_set(err, AEMS_ENOMEM, "sweep: out of memory");
    }
    const aems_pool_ops ops = {thread_init, thread_fini, run_point};
    const aems_pool_ops chunk_ops = {thread_init, thread_fini, run_chunk};
    double t0 = now_s();
    if (cfg->crush_columns) {
        size_t n_chunks = (x.r.n + WARM_CHUNK - 1) / WARM_CHUNK * (res->n_points / x.r.n);
        atomic_init(&x.points_done, 0);
        rc = aems_pool_run(n_chunks, cfg->threads, &chunk_ops, &x,
                           cfg->progress ? chunk_progress : NULL, &x, err);
    } else {
        rc = aems_pool_run(res->n_points, cfg->threads, &ops, &x, cfg->progress,
                           cfg->progress_user, err);
    }
    res->elapsed_s = now_s() - t0;
    res->threads_used = aems_pool_threads(
        cfg->threads, cfg->crush_columns ? (x.r.n + WARM_CHUNK - 1) / WARM_CHUNK * (res->n_points / x.r.n)
                                         : res->n_points);
    res->method = cfg->lms.method;
    res->rtol = cfg->lms.rtol;
    if (rc != AEMS_OK) {
        free(x.r_plus_dr);
        free(x.companions);
        aems_sweep_result_free(res);
        return rc;
    }
    res->lms_runs = (long)res->n_points;
    res->first_run_error[0] = '\0';
    for (size_t i = 0; i < res->n_points; i++) {
        aems_sweep_point *p = &res->points[i];
        res->lms_runs += x.companions[i];
        size_t ir = i % x.r.n;
        if (p->status == AEMS_OK && p->metrics.crash_mode == 1 && x.r_plus_dr[ir] >= 0) {
            const aems_sweep_point *q = p + (x.r_plus_dr[ir] - (long)ir);
            p->crash_mode_dr = q->status == AEMS_OK ? q->metrics.crash_mode : 0;
        }
        if (p->status != AEMS_OK && !res->first_run_error[0]) {
            /* rerun the first failure alone for its message (deterministic, cheap) */
            aems_lms_case cs;
            aems_lms_result tmp;
            aems_error e;
            aems_error_clear(&e);
            aems_lms_result_init(&tmp);
            point_case(&x, i, &cs, &ir);
            (void)aems_lms_simulate(&cs, &x.opts, &tmp, &e);
            aems_lms_result_free(&tmp);
            snprintf(res->first_run_error, sizeof res->first_run_error, "point %zu: %.900s", i,
                     e.message[0] ? e.message : aems_status_name(p->status));
        }
    }
    free(x.r_plus_dr);
    free(x.companions);
    return aems_sweep_select(res, &cfg->rules, err);
}
