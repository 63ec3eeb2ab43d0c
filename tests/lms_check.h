/* lms_check.h — checks shared by the LMS tests and the benchmark: the spec's reference rows,
 * the distance of a history from the exact reference, and the comparison of event
 * sequences. */
#ifndef AEMS_TESTS_LMS_CHECK_H
#define AEMS_TESTS_LMS_CHECK_H

#include <stddef.h>

#include "aems/lms.h"
#include "lms_exact.h"
#include "lms_rk45.h"

/* The spec's reference values (Table 2 inputs, r 1.6, t_end 0.1 s; all CM1). */
typedef struct lms_reference_row {
    double e, gamma;
    double x1_m, d1_m, peak_g, t_yield1_ms, t_full2_ms;
} lms_reference_row;
extern const lms_reference_row lms_reference_rows[4];

/* The cases the integrators are checked on against the exact reference: every mode and
 * transition of the spec (Table 2 inputs, t_end 0.1 s, unless the Table 4 validation case). */
typedef struct lms_check_case {
    const char *name;
    int validation; /* the Table 4 validation case (t_end 0.2 s) instead of Table 2 */
    double r, gamma, e, rho;
} lms_check_case;
#define LMS_CHECK_N_CASES 12
extern const lms_check_case lms_check_cases[LMS_CHECK_N_CASES];
void lms_check_make_case(const lms_check_case *t, aems_lms_case *c);

/* Metrics against a row with the given tolerances (m, g, ms, ms) and crash mode CM1: 0, or -1
 * with the first difference described in msg. */
int lms_check_reference_row(const lms_reference_row *row, const aems_lms_metrics *m,
                            double tol_m, double tol_g, double tol_ty_ms, double tol_tf_ms,
                            char *msg, size_t n);

/* Largest |x - x_exact| of both masses over the uniform (non-event) history samples, and the
 * time where it is (t_at may be NULL). */
double lms_check_history_error(const aems_lms_result *r, const lms_exact_result *x, double *t_at);

/* The same for the RK45 reproduction of the paper's approach (same uniform times). */
double lms_check_rk45_error(const lms_rk45_result *r, const lms_exact_result *x);

/* Metrics m against the reference q: crushes and x1_max within tol_m, peak deceleration within
 * tol_g, t_yield and t_full within tol_t_s (and never where never), impact losses and KE at
 * t_end within tol_rel of 1/2 m V0^2, the same crash mode. 0, or -1 with msg. */
int lms_check_metrics(const aems_lms_metrics *m, const aems_lms_metrics *q, double tol_m,
                      double tol_g, double tol_t_s, double tol_rel, char *msg, size_t n);

/* The event sequences agree: same spring and modes, until the first difference, which may
 * only be inside a bounce tail below 1 mJ; times within tol_fast_s for fast crossings (first
 * yields Z1 -> Z2, Z2 -> Z3 and impacts above 1e-3 of 1/2 m V0^2), else tol_slow_s; impact
 * losses within tol_loss_J. 0, or -1 with the difference described in msg. */
int lms_check_events(const aems_lms_result *r, const lms_exact_result *x, double tol_fast_s,
                     double tol_slow_s, double tol_loss_J, char *msg, size_t n);

#endif
