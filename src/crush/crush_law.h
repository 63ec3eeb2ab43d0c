/* crush_law.h — private to src/crush: the dynamic mean crushing force of one member at many
 * walls t and one closing speed V (the crush tuning's root solve evaluates it ~25 times a
 * region, issue 13 item 5). What does not depend on t — the checks of everything but t, C,
 * σ0 and the rate factor of each mode at V — is done once; each Pm,dyn is the one
 * aems_crush_compute gives, bit for bit (the same functions on the same values), and a t
 * that the checks would refuse goes through aems_crush_compute itself (same error). */
#ifndef AEMS_CRUSH_LAW_H
#define AEMS_CRUSH_LAW_H

#include "aems/crush.h"

typedef struct crush_law {
    aems_crush_member m;     /* the member (its t_m is not used) */
    aems_crush_options opt;
    double v_m_per_s;
    int checked;             /* every check of aems_crush_check except t's passed */
    double c_m;              /* C = (b + h)/2 */
    double s0_Pa;            /* σ0 */
    double half_m;           /* min(b, h)/2 */
    double rate_factor[4];   /* per aems_crush_mode at V; NAN until a wall needs it */
} crush_law;

/* The law of member m (opt NULL: auto mode, flow ultimate) at closing speed v. */
void crush_law_init(crush_law *law, const aems_crush_member *m, const aems_crush_options *opt,
                    double v_m_per_s);

/* Pm,dyn at wall t: aems_crush_compute(m with t, opt, v)'s pm_dynamic_N and return code. */
int crush_law_pm_dynamic(crush_law *law, double t_m, double *pm_dynamic_N, aems_error *err);

#endif
