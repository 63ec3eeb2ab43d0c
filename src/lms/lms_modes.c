/* lms_modes.c — LMS stage, part 2: the spring modes of the spec (Z1, Z2, Z3, UNL, SEP,
 * LOCK), the affine system of a mode combination (eq. 1 with the forces of eq. 3 / Table 1),
 * the root functions of the current modes, the transitions, the rigid-stop impacts with
 * restitution e and the release of locks. No integrator here: lms_sim.c drives CVODE, and
 * between two events the system assembled here is linear with constant coefficients. */
#include <math.h>
#include <string.h>

#include "lms_internal.h"

/* Copy the tuning and start both springs virgin in Z1 with dm = Fm = 0. */
void lms_model_init(lms_model *m, const aems_lms_case *c, const aems_lms_tuning *t)
{
    memset(m, 0, sizeof *m);
    m->tun = *t;
    m->m1 = t->m1_kg;
    m->m2 = t->m2_kg;
    m->m = t->m_kg;
    m->e = c->e_restitution;
    m->v_lock = c->v_lock_m_per_s;
    m->v0 = c->v0_m_per_s;
    m->lmax = fmax(t->spring[0].lc_m, t->spring[1].lc_m);
    m->fpmax = fmax(t->spring[0].fp_N, t->spring[1].fp_N);
    m->tscale = m->lmax / m->v0;
    for (int j = 0; j < 2; j++)
        m->sp[j] = (lms_spring_state){.mode = AEMS_MODE_Z1};
    lms_model_build(m);
}

double lms_kinetic_energy(const lms_model *m, const double *y)
{
    return 0.5 * (m->m1 * y[2] * y[2] + m->m2 * y[3] * y[3]);
}

/* gradient of delta_j and of its rate in y */
static void delta_grad(int j, double w[4])
{
    w[0] = j == 0 ? 1.0 : 0.0;
    w[1] = j == 0 ? -1.0 : 1.0;
    w[2] = w[3] = 0.0;
}

static void rate_grad(int j, double w[4])
{
    w[0] = w[1] = 0.0;
    w[2] = j == 0 ? 1.0 : 0.0;
    w[3] = j == 0 ? -1.0 : 1.0;
}

static void add_root(lms_model *m, int kind, int j, int dir, int unit, const double w[4],
                     double w0)
{
    lms_root *r = &m->roots[m->n_roots++];
    memcpy(r->w, w, sizeof r->w);
    r->w0 = w0;
    r->dir = dir;
    r->kind = kind;
    r->spring = j;
    r->unit = unit;
}

/* Affine reaction N_j of a locked contact (spec "While locked"), as w.y + w0. */
static void reaction_affine(const lms_model *m, int j, double w[4], double *w0)
{
    int l1 = m->sp[0].mode == AEMS_MODE_LOCK, l2 = m->sp[1].mode == AEMS_MODE_LOCK;
    double g1[4], g2[4];
    delta_grad(0, g1);
    delta_grad(1, g2);
    for (int i = 0; i < 4; i++)
        w[i] = 0.0;
    if (l1 && l2) { /* both: a = 0, N_j = -F_j (F_j = Fs_j, the spring part) */
        *w0 = -m->tun.spring[j].fs_N;
    } else if (j == 1) { /* LOCK2 only: N2 = F1 - Fs2 */
        for (int i = 0; i < 4; i++)
            w[i] = m->beta[0] * g1[i];
        *w0 = m->alpha[0] - m->tun.spring[1].fs_N;
    } else { /* LOCK1 only: N1 = m1 F2 / m - Fs1 */
        double f = m->m1 / m->m;
        for (int i = 0; i < 4; i++)
            w[i] = f * m->beta[1] * g2[i];
        *w0 = f * m->alpha[1] - m->tun.spring[0].fs_N;
    }
}

/* Assemble the system of the current modes: F_j = alpha_j + beta_j delta_j, ydot = A y + c
 * (eq. 1, with the constraints of the locked contacts), and the root functions whose zero
 * crossings are the transitions out of the current modes (plus three metric-only roots). */
void lms_model_build(lms_model *m)
{
    for (int j = 0; j < 2; j++) {
        const aems_spring_tuning *s = &m->tun.spring[j];
        const lms_spring_state *st = &m->sp[j];
        double a = 0.0, b = 0.0;
        switch (st->mode) {
        case AEMS_MODE_Z1: b = s->kp_N_per_m; break;
        case AEMS_MODE_Z2: a = s->fp_N - s->b_N_per_m * s->dp_m; b = s->b_N_per_m; break;
        case AEMS_MODE_Z3: a = s->fs_N; break;
        case AEMS_MODE_UNL: a = st->fm_N - s->kp_N_per_m * st->dm_m; b = s->kp_N_per_m; break;
        case AEMS_MODE_LOCK: a = s->fs_N; break;
        default: break; /* SEP: no force */
        }
        m->alpha[j] = a;
        m->beta[j] = b;
    }
    int l1 = m->sp[0].mode == AEMS_MODE_LOCK, l2 = m->sp[1].mode == AEMS_MODE_LOCK;
    /* a_i = k[i][0] F1 + k[i][1] F2 */
    double k[2][2] = {{-1.0 / m->m1, 0.0}, {1.0 / m->m2, -1.0 / m->m2}};
    if (l1 && l2) {
        k[0][0] = k[0][1] = k[1][0] = k[1][1] = 0.0;
    } else if (l2) {
        k[1][0] = k[1][1] = 0.0;
    } else if (l1) {
        k[0][0] = k[1][0] = 0.0;
        k[0][1] = k[1][1] = -1.0 / m->m;
    }
    double gf[2][4];
    for (int j = 0; j < 2; j++) {
        delta_grad(j, gf[j]);
        for (int i = 0; i < 4; i++)
            gf[j][i] *= m->beta[j];
    }
    memset(m->A, 0, sizeof m->A);
    m->A[0][2] = 1.0;
    m->A[1][3] = 1.0;
    for (int r = 0; r < 2; r++) {
        for (int i = 0; i < 4; i++)
            m->A[2 + r][i] = k[r][0] * gf[0][i] + k[r][1] * gf[1][i];
        m->c[2 + r] = k[r][0] * m->alpha[0] + k[r][1] * m->alpha[1];
    }
    m->c[0] = m->c[1] = 0.0;

    /* root functions of the current modes (lms_arm_roots then moves those at their
     * threshold off it) */
    m->n_roots = 0;
    for (int j = 0; j < 2; j++) {
        const aems_spring_tuning *s = &m->tun.spring[j];
        const lms_spring_state *st = &m->sp[j];
        double wd[4], wr[4], wn[4], n0;
        delta_grad(j, wd);
        rate_grad(j, wr);
        switch (st->mode) {
        case AEMS_MODE_Z1:
            add_root(m, LMS_R_YIELD, j, +1, LMS_U_POS, wd, -s->dp_m);
            add_root(m, LMS_R_Z1_SEP, j, -1, LMS_U_POS, wd, 0.0);
            add_root(m, LMS_R_MET_DMAX, j, -1, LMS_U_VEL, wr, 0.0);
            break;
        case AEMS_MODE_Z2:
            add_root(m, LMS_R_Z2_Z3, j, +1, LMS_U_POS, wd, -s->ds_m);
            add_root(m, LMS_R_UNLOAD, j, -1, LMS_U_VEL, wr, 0.0);
            break;
        case AEMS_MODE_Z3:
            add_root(m, LMS_R_FULL, j, +1, LMS_U_POS, wd, -s->lc_m);
            add_root(m, LMS_R_UNLOAD, j, -1, LMS_U_VEL, wr, 0.0);
            break;
        case AEMS_MODE_UNL:
            add_root(m, LMS_R_RELOAD, j, +1, LMS_U_POS, wd, -st->dm_m);
            add_root(m, LMS_R_UNL_SEP, j, -1, LMS_U_POS, wd, -st->d0_m);
            add_root(m, LMS_R_MET_DMAX, j, -1, LMS_U_VEL, wr, 0.0);
            break;
        case AEMS_MODE_SEP:
            add_root(m, LMS_R_CONTACT, j, +1, LMS_U_POS, wd, -st->d0_m);
            break;
        case AEMS_MODE_LOCK:
            reaction_affine(m, j, wn, &n0);
            add_root(m, LMS_R_RELEASE, j, -1, LMS_U_FORCE, wn, n0);
            break;
        default: break;
        }
    }
    const double wv1[4] = {0, 0, 1, 0}, wv2[4] = {0, 0, 0, 1}, w0[4] = {0, 0, 0, 0};
    add_root(m, LMS_R_MET_V1, 0, -1, LMS_U_VEL, wv1, 0.0);
    add_root(m, LMS_R_MET_V2, 1, +1, LMS_U_VEL, wv2, 0.0);
    m->n_live = m->n_roots;
    while (m->n_roots < LMS_NG) /* padding: the constant 1, never zero */
        add_root(m, LMS_R_NONE, 0, 0, LMS_U_POS, w0, 1.0);
    m->n_roots = LMS_NG;
}

double lms_root_value(const lms_root *r, const double *y)
{
    return r->w[0] * y[0] + r->w[1] * y[1] + r->w[2] * y[2] + r->w[3] * y[3] + r->w0;
}

/* Contact reaction N_j of a locked spring (0 if not locked). */
double lms_lock_reaction(const lms_model *m, int j, const double *y)
{
    if (m->sp[j].mode != AEMS_MODE_LOCK)
        return 0.0;
    double w[4], w0;
    reaction_affine(m, j, w, &w0);
    return w[0] * y[0] + w[1] * y[1] + w[2] * y[2] + w[3] * y[3] + w0;
}

/* Force transmitted by spring j: the mode's affine law; when locked, Fs + N. */
double lms_spring_force(const lms_model *m, int j, const double *y)
{
    double f = m->alpha[j] + m->beta[j] * lms_delta(j, y);
    if (m->sp[j].mode == AEMS_MODE_LOCK)
        f += lms_lock_reaction(m, j, y);
    return f;
}

void lms_model_accel(const lms_model *m, const double *y, double *a1, double *a2)
{
    const double *r2 = m->A[2], *r3 = m->A[3];
    *a1 = r2[0] * y[0] + r2[1] * y[1] + r2[2] * y[2] + r2[3] * y[3] + m->c[2];
    *a2 = r3[0] * y[0] + r3[1] * y[1] + r3[2] * y[2] + r3[3] * y[3] + m->c[3];
}

/* Elastic energy U_j = F^2 / (2 kp) recoverable from spring j (0 in SEP; Fs^2/(2 kp) when
 * locked: the reaction N is a rigid contact and stores nothing). */
double lms_stored_energy(const lms_model *m, int j, const double *y)
{
    const aems_spring_tuning *s = &m->tun.spring[j];
    if (m->sp[j].mode == AEMS_MODE_SEP)
        return 0.0;
    double f = m->sp[j].mode == AEMS_MODE_LOCK ? s->fs_N : m->alpha[j] + m->beta[j] * lms_delta(j, y);
    return f * f / (2.0 * s->kp_N_per_m);
}

/* Exact work of the current (affine) force law of spring j from crush da to db:
 * integral of (alpha + beta delta) d delta. */
double lms_work_increment(const lms_model *m, int j, double da, double db)
{
    return (db - da) * (m->alpha[j] + 0.5 * m->beta[j] * (db + da));
}

static void set_unl(lms_model *m, int j, double dm, double fm)
{
    const aems_spring_tuning *s = &m->tun.spring[j];
    m->sp[j].mode = AEMS_MODE_UNL;
    m->sp[j].dm_m = dm;
    m->sp[j].fm_N = fm;
    m->sp[j].d0_m = dm - fm / s->kp_N_per_m;
}

/* Rigid-stop impacts (spec "Full crush"): Newton restitution e at the contacts in
 * arriving_mask (bit j = spring j reached Lc_j) and at every locked contact, the fastest
 * closing contact first, until none closes faster than v_lock; then each such contact locks
 * (relative velocity set to exactly 0) or rebounds into UNL with (dm, Fm) = (Lc, Fs). */
void lms_impact(lms_model *m, double *y, double t, int arriving_mask, lms_event_fn ev, void *ctx)
{
    int from[2] = {m->sp[0].mode, m->sp[1].mode};
    /* the contacts at their stop: the arriving ones, the locked ones, and one that sits at
     * Lc within the position tolerance having just rebounded from it (UNL with dm = Lc) or
     * just reaching it (Z3, then an arrival too): with both strokes used up the impacts
     * alternate in the loop below instead of as a Zeno sequence of events */
    int set = arriving_mask;
    for (int j = 0; j < 2; j++) {
        const aems_spring_tuning *s = &m->tun.spring[j];
        int md = m->sp[j].mode, bit = 1 << j;
        int at_lc = fabs(lms_delta(j, y) - s->lc_m) <= 1e-10 * m->lmax;
        if (md == AEMS_MODE_LOCK) {
            set |= bit;
        } else if (at_lc && md == AEMS_MODE_Z3) {
            arriving_mask |= bit;
            set |= bit;
        } else if (at_lc && md == AEMS_MODE_UNL && m->sp[j].dm_m >= s->lc_m * (1.0 - 1e-12)) {
            set |= bit;
        }
    }
    double ke_start = lms_kinetic_energy(m, y);
    double dv1 = 0.0;
    const double e = m->e;
    int it;
    /* An arrival is a contact resting on its stop within the integrator's resolution (the
     * end of a bouncing sequence) and locks when it closes at <= v_lock, or when the force
     * that presses it into the stop would not let its rebound (e times the closing speed)
     * rise above the position tolerance: apex (e v)^2 / (2 a) <= 1e-10 max Lc. Without the
     * second test a contact pressed hard enough bounces at a steady ~1e-5 m/s: the events'
     * arming (lms_arm_roots) moves each arrival out by 1e-3 of the position tolerance, and
     * the force feeds each flight that much energy; an exact integrator resolves those
     * bounces until the stroke has crept by the whole tolerance. */
    int resting = 0;
    double a1, a2;
    lms_model_accel(m, y, &a1, &a2);
    const double close[2] = {y[2] - y[3], y[3]}, press[2] = {a1 - a2, a2};
    for (int j = 0; j < 2; j++) {
        if (!(arriving_mask & (1 << j)))
            continue;
        double v = close[j], apex = press[j] > 0.0 ? (e * v) * (e * v) / (2.0 * press[j]) : INFINITY;
        if (v <= m->v_lock || apex <= 1e-10 * m->lmax)
            resting |= 1 << j;
    }
    for (it = 0; it < 100; it++) {
        double c1 = (set & 1) ? y[2] - y[3] : -INFINITY;
        double c2 = (set & 2) ? y[3] : -INFINITY;
        if (fmax(c1, c2) <= m->v_lock)
            break;
        double v1_old = y[2];
        if (c2 >= c1) {
            y[3] = -e * y[3]; /* contact 2: m2 against the barrier */
        } else {              /* contact 1: m1 against m2, momentum conserved */
            y[2] -= (1.0 + e) * (m->m2 / m->m) * c1;
            y[3] += (1.0 + e) * (m->m1 / m->m) * c1;
        }
        dv1 += fabs(y[2] - v1_old);
        m->n_impacts++;
    }
    if (it == 100) { /* past the cap: both plastic */
        dv1 += fabs(y[2]);
        y[2] = y[3] = 0.0;
    }
    /* lock or rebound, contact 2 first (the barrier) */
    if (set & 2) {
        if (fabs(y[3]) <= m->v_lock || (resting & 2)) {
            m->sp[1].mode = AEMS_MODE_LOCK;
            if (set & 1 && (fabs(y[2] - y[3]) <= m->v_lock || (resting & 1))) {
                dv1 += fabs(y[2]);
                y[2] = 0.0;
            }
            y[3] = 0.0;
        } else {
            set_unl(m, 1, m->tun.spring[1].lc_m, m->tun.spring[1].fs_N);
        }
    }
    if (set & 1) {
        double rel = y[2] - y[3];
        if (fabs(rel) <= m->v_lock || (resting & 1)) {
            if (m->sp[1].mode != AEMS_MODE_LOCK || !(set & 2)) {
                double v = (m->m1 * y[2] + m->m2 * y[3]) / m->m;
                dv1 += fabs(y[2] - v);
                y[2] = y[3] = v;
            }
            m->sp[0].mode = AEMS_MODE_LOCK;
        } else {
            set_unl(m, 0, m->tun.spring[0].lc_m, m->tun.spring[0].fs_N);
        }
    }
    double loss = ke_start - lms_kinetic_energy(m, y);
    m->impact_loss_J += loss;
    m->impact_dv1 += dv1;
    lms_model_build(m);
    int first = 1;
    for (int j = 0; j < 2; j++) {
        if (!(set & (1 << j)))
            continue;
        int arr = (arriving_mask >> j) & 1;
        if (arr || m->sp[j].mode != from[j]) {
            /* the whole loss of the impact sequence goes on its first event */
            ev(ctx, t, j, from[j], m->sp[j].mode, first ? loss : 0.0, arr);
            first = 0;
        }
    }
}

/* Apply the transition of root r (the spring's mode must still be the one that built r).
 * Returns 1 when the transition is an arrival at the rigid stop (the caller gathers those
 * and calls lms_impact), 0 when applied, -1 for a metric-only root. */
int lms_fire_root(lms_model *m, double *y, double t, const lms_root *r, lms_event_fn ev,
                  void *ctx)
{
    int j = r->spring;
    const aems_spring_tuning *s = &m->tun.spring[j];
    lms_spring_state *st = &m->sp[j];
    int from = st->mode;
    double d = lms_delta(j, y);
    switch (r->kind) {
    case LMS_R_YIELD: st->mode = AEMS_MODE_Z2; break;
    case LMS_R_Z1_SEP: st->mode = AEMS_MODE_SEP; st->d0_m = 0.0; break;
    case LMS_R_Z2_Z3: st->mode = AEMS_MODE_Z3; break;
    case LMS_R_UNLOAD: set_unl(m, j, d, m->alpha[j] + m->beta[j] * d); break;
    case LMS_R_FULL: return 1;
    case LMS_R_RELOAD:
        if (st->dm_m < s->ds_m)
            st->mode = AEMS_MODE_Z2;
        else if (st->dm_m < s->lc_m * (1.0 - 1e-12))
            st->mode = AEMS_MODE_Z3;
        else
            return 1;
        break;
    case LMS_R_UNL_SEP: st->mode = AEMS_MODE_SEP; break;
    case LMS_R_CONTACT: st->mode = st->dm_m <= s->dp_m ? AEMS_MODE_Z1 : AEMS_MODE_UNL; break;
    case LMS_R_RELEASE: set_unl(m, j, s->lc_m, s->fs_N); break;
    default: return -1;
    }
    lms_model_build(m);
    ev(ctx, t, j, from, st->mode, 0.0, 0);
    return 0;
}

/* Zero tolerance of the k-th time derivative of a root function of the given unit family:
 * the spec's position 1e-10 max Lc, velocity 1e-6 V0, force 1e-9 max Fp, carried to higher
 * derivatives with the time scale max Lc / V0. */
static double zero_tol(const lms_model *m, int unit, int k)
{
    double base;
    switch (unit) {
    case LMS_U_POS:
        if (k == 0)
            return 1e-10 * m->lmax;
        base = 1e-6 * m->v0;
        k -= 1;
        break;
    case LMS_U_VEL: base = 1e-6 * m->v0; break;
    default: base = 1e-9 * m->fpmax; break;
    }
    for (int i = 0; i < k; i++)
        base /= m->tscale;
    return base;
}

/* Sign (+1/-1) of the first time derivative of g beyond tolerance, 0 if none up to the 3rd:
 * ydot = A y + c and y^(k+1) = A y^(k) in the current mode combination. */
static int first_derivative_sign(const lms_model *m, const lms_root *r, const double *y)
{
    double d[4], nd[4];
    for (int i = 0; i < 4; i++) {
        d[i] = m->c[i];
        for (int k = 0; k < 4; k++)
            d[i] += m->A[i][k] * y[k];
    }
    for (int order = 1; order <= 3; order++) {
        double g = r->w[0] * d[0] + r->w[1] * d[1] + r->w[2] * d[2] + r->w[3] * d[3];
        if (fabs(g) > zero_tol(m, r->unit, order))
            return g > 0 ? 1 : -1;
        for (int i = 0; i < 4; i++) {
            nd[i] = 0.0;
            for (int k = 0; k < 4; k++)
                nd[i] += m->A[i][k] * d[k];
        }
        memcpy(d, nd, sizeof d);
    }
    return 0;
}

/* Arm the root functions that sit at their threshold at the start of a segment (within the
 * zero tolerance, with their first non-zero derivative not pointing across — lms_settle has
 * fired the others): move the threshold by less than the tolerance so that the function
 * starts strictly on its near side, at 1e-3 of the tolerance. CVODE's rootfinding treats an
 * exact zero specially and rejects one that persists at a root it returns ("root found at
 * and very near t", CV_ILL_INPUT); this keeps every function away from an exact zero, and
 * the later crossing moves by at most 1e-3 of the tolerance. */
void lms_arm_roots(lms_model *m, const double *y)
{
    for (int i = 0; i < m->n_roots; i++) {
        lms_root *r = &m->roots[i];
        if (r->kind == LMS_R_NONE || r->dir == 0)
            continue;
        double g = lms_root_value(r, y), tol = zero_tol(m, r->unit, 0);
        if (fabs(g) > tol)
            continue;
        if (r->kind < LMS_R_MET_DMAX && first_derivative_sign(m, r, y) == r->dir)
            continue; /* would fire: lms_settle handles it */
        r->w0 -= g + r->dir * 1e-3 * tol;
    }
}

/* The zero-at-start rule and the release of locks, after a transition or at t = 0: a
 * transition whose function is at its threshold (within tolerance) fires at once if its first
 * non-zero derivative points across, or if it is already past it; lock releases come after
 * the other transitions, the most negative reaction first, recomputing after each. Returns
 * AEMS_OK, or AEMS_ESOLVER if the transitions do not settle within 64 rounds. */
int lms_settle(lms_model *m, double *y, double t, lms_event_fn ev, void *ctx)
{
    for (int round = 0; round < 64; round++) {
        int pick = -1, pick_release = -1;
        double most_negative = 0.0;
        for (int i = 0; i < m->n_roots; i++) {
            const lms_root *r = &m->roots[i];
            if (r->kind == LMS_R_NONE || r->kind >= LMS_R_MET_DMAX)
                continue;
            double g = lms_root_value(r, y), tol = zero_tol(m, r->unit, 0);
            int fire = r->dir * g > tol || (fabs(g) <= tol && first_derivative_sign(m, r, y) == r->dir);
            if (!fire)
                continue;
            if (r->kind == LMS_R_RELEASE) {
                if (pick_release < 0 || g < most_negative) {
                    pick_release = i;
                    most_negative = g;
                }
            } else if (pick < 0) {
                pick = i;
            }
        }
        if (pick < 0)
            pick = pick_release;
        if (pick < 0)
            return AEMS_OK;
        lms_root r = m->roots[pick];
        if (lms_fire_root(m, y, t, &r, ev, ctx) == 1)
            lms_impact(m, y, t, 1 << r.spring, ev, ctx);
    }
    return AEMS_ESOLVER;
}
