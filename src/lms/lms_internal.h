/* lms_internal.h — private to the LMS stage (src/lms_*.c): the model state between events,
 * the affine system of the current mode combination, root functions, and the metrics
 * tracker. Nothing here is public API (see include/aems/lms.h). */
#ifndef AEMS_LMS_INTERNAL_H
#define AEMS_LMS_INTERNAL_H

#include "aems/lms.h"

/* Most root functions of a mode combination (Z1 + Z1 + the two velocity roots). The model
 * pads its array with the constant 1 (never zero); CVODE is given only the live ones
 * (n_live), because its rootfinding loops over every function at every step. */
#define LMS_NG 8

/* State of one spring between events (spec "Spring envelope and modes"). */
typedef struct lms_spring_state {
    int mode;    /* aems_spring_mode */
    double dm_m; /* last envelope point reached: crush */
    double fm_N; /* ... and its force */
    double d0_m; /* crush at which the force is 0 on the unloading line, dm - Fm/kp */
} lms_spring_state;

/* What crossing a root function means. */
typedef enum lms_root_kind {
    LMS_R_NONE = 0,
    LMS_R_YIELD,    /* Z1: delta rises to deltap -> Z2 */
    LMS_R_Z1_SEP,   /* Z1: delta falls to 0 -> SEP (d0 = 0) */
    LMS_R_Z2_Z3,    /* Z2: delta rises to deltas -> Z3 */
    LMS_R_UNLOAD,   /* Z2/Z3: delta-dot crosses 0 downwards -> UNL with (dm, Fm) = (delta, F) */
    LMS_R_FULL,     /* Z3 (or UNL with dm = Lc): delta rises to Lc -> rigid-stop impact */
    LMS_R_RELOAD,   /* UNL: delta rises to dm -> envelope (Z2, Z3 or full) */
    LMS_R_UNL_SEP,  /* UNL: delta falls to d0 -> SEP */
    LMS_R_CONTACT,  /* SEP: delta rises to d0 -> UNL (Z1 if dm <= deltap) */
    LMS_R_RELEASE,  /* LOCK: contact reaction N falls below 0 -> UNL with (Lc, Fs) */
    LMS_R_MET_DMAX, /* metric only (no transition): delta-dot = 0 downwards in Z1/UNL */
    LMS_R_MET_V1,   /* metric only: v1 = 0 downwards (x1 maximum, t(v1 = 0)) */
    LMS_R_MET_V2    /* metric only: v2 = 0 upwards (x2 minimum, engine rebound) */
} lms_root_kind;

/* Unit family of a root function, for the zero-at-start tolerances of the spec. */
enum { LMS_U_POS = 0, LMS_U_VEL = 1, LMS_U_FORCE = 2 };

/* g(y) = w . y + w0, an affine function of y = (x1, x2, v1, v2). */
typedef struct lms_root {
    double w[4], w0;
    int dir;    /* CVodeSetRootDirection: +1 rising, -1 falling, 0 unused slot */
    int kind;   /* lms_root_kind */
    int spring; /* 0 or 1 */
    int unit;   /* LMS_U_* */
} lms_root;

/* The model between events: tuned constants, the spring states, and the affine system of
 * the current mode combination (ydot = A y + c; forces F_j = alpha_j + beta_j delta_j). */
typedef struct lms_model {
    aems_lms_tuning tun;
    double m1, m2, m;
    double e, v_lock, v0;
    double lmax, fpmax, tscale; /* scales of the zero-at-start rule: max Lc, max Fp, Lc/V0 */
    lms_spring_state sp[2];
    /* system of the current modes (lms_model_build) */
    double alpha[2], beta[2];
    double A[4][4], c[4];
    lms_root roots[LMS_NG];
    int n_roots; /* slots filled (LMS_NG: the live ones, then padding) */
    int n_live;  /* root functions of the current modes: the first n_live slots */
    /* bookkeeping shared with the driver */
    double impact_loss_J, impact_dv1;
    int n_impacts;
} lms_model;

/* Callback that records a transition (time, spring 0/1, from, to, impact loss; arrival = 1
 * when the spring has just reached its full crush Lc, i.e. the rigid stop was hit). */
typedef void (*lms_event_fn)(void *ctx, double t, int spring, int from, int to, double loss_J,
                             int arrival);

/* fmax and fmin inline, with the results of the x86-64 libm (maxsd/minsd: for ordered
 * operands x > y ? x : y, so fmax(+0, -0) is -0; the other operand when one is a NaN): gcc
 * calls libm for fmax/fmin, which cost 6 % of a sweep point in the per-sample loops
 * (issue 13 item 5). Bitwise the libm's values, so no result changes. */
static inline double lms_fmax(double x, double y)
{
    if (x > y)
        return x;
    if (x <= y)
        return y;
    return x != x ? y : x;
}
static inline double lms_fmin(double x, double y)
{
    if (x < y)
        return x;
    if (x >= y)
        return y;
    return x != x ? y : x;
}

/* crush delta_j and its rate from the state */
static inline double lms_delta(int j, const double *y) { return j == 0 ? y[0] - y[1] : y[1]; }
static inline double lms_delta_dot(int j, const double *y) { return j == 0 ? y[2] - y[3] : y[3]; }

/* lms_modes.c */
void lms_model_init(lms_model *m, const aems_lms_case *c, const aems_lms_tuning *t);
void lms_model_build(lms_model *m);
double lms_spring_force(const lms_model *m, int j, const double *y);
double lms_lock_reaction(const lms_model *m, int j, const double *y);
void lms_model_accel(const lms_model *m, const double *y, double *a1, double *a2);
double lms_root_value(const lms_root *r, const double *y);
double lms_stored_energy(const lms_model *m, int j, const double *y);
double lms_work_increment(const lms_model *m, int j, double da, double db);
int lms_fire_root(lms_model *m, double *y, double t, const lms_root *r, lms_event_fn ev,
                  void *ctx);
void lms_impact(lms_model *m, double *y, double t, int arriving_mask, lms_event_fn ev,
                void *ctx);
int lms_settle(lms_model *m, double *y, double t, lms_event_fn ev, void *ctx);
void lms_arm_roots(lms_model *m, const double *y);
double lms_kinetic_energy(const lms_model *m, const double *y);

/* lms_nvec.c: fast ops for a serial N_Vector of length 4 (0 ok, -1 not applicable) */
struct _generic_N_Vector;
int lms_nvec_speedup(struct _generic_N_Vector *v);

/* lms_nls.c: the exact corrector solver for CVODE's Adams method (NULL: out of memory) */
struct _generic_SUNNonlinearSolver;
struct _SUNContext;
struct _generic_SUNNonlinearSolver *lms_nls_new(const lms_model *m, struct _generic_N_Vector *tmpl,
                                                struct _SUNContext *ctx);

/* How the run loop (lms_sim.c) drives an integrator between events: CVODE (lms_sim.c) or the
 * exact-flow Taylor series (lms_taylor.c). The model's modes and roots are set before
 * restart; advance moves to the next return: a step, a root, or t_end. */
enum { LMS_ADV_STEP = 0, LMS_ADV_ROOT = 1, LMS_ADV_END = 2 };
typedef struct lms_integrator {
    void *ctx;
    int (*restart)(void *ctx, double t, const double *y);          /* 0, or a flag < 0 */
    int (*advance)(void *ctx, double *t, double *y, int *rootsfound); /* LMS_ADV_*, or < 0 */
    int (*interp)(void *ctx, double t, double *y);                  /* 0, or -1 */
    void (*add_stats)(void *ctx, aems_lms_stats *st);               /* the segment's counts */
    char *(*flag_name)(int flag);              /* malloc'ed name of a failure flag, or NULL */
    const char *const *what;                   /* what failed, set by the callbacks */
} lms_integrator;

/* lms_taylor.c: the exact-flow Taylor integrator (AEMS_LMS_TAYLOR). Its state lives in an
 * lms_taylor (no allocation); lms_taylor_integrator fills the callbacks for the run loop. */
#define LMS_TAYLOR_TERMS 32 /* most terms of a step's series */
typedef struct lms_taylor {
    const lms_model *m;
    double rtol, t_end;
    long max_steps;
    double t, y[4];      /* where the next step starts */
    double omega;        /* bound of the segment's fastest angular frequency (rad/s) */
    double t0, h;        /* the last step: start and length */
    double e[LMS_TAYLOR_TERMS][4]; /* its series: y(t0 + s h) = sum_k e[k] s^k */
    int n;               /* terms */
    int masked[LMS_NG];  /* roots returned at t: on their far side there */
    int combo[LMS_NG];   /* the segment's roots: which crush/velocity combination their w is
                          * (lms_taylor.c TL_COMBO), -1 for another (a lock's reaction) */
    long steps, terms, root_evals, seg_steps;
    const char *what;    /* what failed, for the message */
} lms_taylor;
void lms_taylor_integrator(lms_taylor *tl, const lms_model *m, const aems_lms_options *o,
                           double t_end, lms_integrator *out);

/* The state y = sum_k c[k] s^k of a series of n >= 1 terms at s, by Horner's rule: the one
 * evaluation of both integrators' series (lms_taylor's steps, lms_sim's a1 sampling). */
static inline void lms_series_eval(const double (*c)[4], int n, double s, double *y)
{
    for (int i = 0; i < 4; i++)
        y[i] = c[n - 1][i];
    for (int k = n - 2; k >= 0; k--)
        for (int i = 0; i < 4; i++)
            y[i] = y[i] * s + c[k][i];
}

/* lms_metrics.c */
void lms_metrics_begin(aems_lms_metrics *mt, const lms_model *m);
void lms_metrics_point(aems_lms_metrics *mt, const lms_model *m, double t, const double *y);
void lms_metrics_event(aems_lms_metrics *mt, double t, int spring, int from, int to,
                       int arrival);
void lms_metrics_end(aems_lms_metrics *mt, const lms_model *m, const aems_lms_case *c,
                     const double *y, const double *work_J);

#endif
