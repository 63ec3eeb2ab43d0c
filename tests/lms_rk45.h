/* lms_rk45.h — "the paper's approach", for the benchmark's comparison (issue #2 item 7): the
 * LMS model integrated with an explicit Runge-Kutta 4(5) pair and event functions, as the
 * paper did with Python's solve_ivp(method="RK45", rtol=1e-3, atol=1e-3) (about 25 ms a run).
 * It reproduces solve_ivp's RK45: the Dormand-Prince 5(4) tableau, its error norm (RMS of
 * err / (atol + rtol max(|y|, |y_new|))), step controller (safety 0.9, factor 0.2..10,
 * exponent -1/5), initial step (select_initial_step, order 4), 4th-order dense output, and
 * event location by Brent's method on the dense output of the step; every transition is a
 * terminal event and the integration restarts (a new solve_ivp call) in the new modes. The
 * mode logic is the model's own (src/lms_modes.c, the same as the CVODE path), so that the two
 * integrators can be compared at equal model semantics against the exact reference. */
#ifndef AEMS_TESTS_LMS_RK45_H
#define AEMS_TESTS_LMS_RK45_H

#include <stddef.h>

#include "aems/lms.h"

typedef struct lms_rk45_result {
    aems_lms_metrics metrics;
    double (*y)[4];     /* state at t_k = k dt_s (before an event at that instant) */
    size_t n_y;
    double dt_s;
    long steps;         /* accepted steps */
    long rhs_evals;
    long events;
} lms_rk45_result;

/* Simulate case c over [0, t_end] with rtol and atol (solve_ivp's scalars; the paper: both
 * 1e-3). dt_s > 0 records the state every dt_s (free with lms_rk45_free). 0, or -1 when a
 * step underflows, the events chatter or memory runs out. */
int lms_rk45_run(const aems_lms_case *c, double rtol, double atol, double dt_s,
                 lms_rk45_result *r);

void lms_rk45_free(lms_rk45_result *r);

#endif
