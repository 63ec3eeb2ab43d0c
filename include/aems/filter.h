/* aems — signal processing for crash pulses: the SAE J211-1 channel-frequency-class (CFC)
 * filter and the FMVSS 208 "3 ms clip" (docs/sweep.md, spec lms-model.md "Choosing r and γ").
 *
 * All signals are uniformly sampled with interval dt_s (seconds); values in any unit (the
 * sweep uses g). The functions are pure: no state, no allocation unless stated. */
#ifndef AEMS_FILTER_H
#define AEMS_FILTER_H

#include <stddef.h>

#include "aems/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The sampling interval of the payload deceleration record that the CFC filter reads: 10 kHz
 * (SAE J211-1 wants at least 10 kHz for CFC 60). The one definition: the pipeline's and the
 * sweep's a1 samples and the design loader's size check use it. */
#define AEMS_DECEL_DT_S 1e-4

/* The duration of the FMVSS 208 clip (s): the "3 ms clip" of the sweep and the pipeline. */
#define AEMS_CLIP_DURATION_S 3e-3

/* Coefficients of the 2-pole Butterworth section of SAE J211-1:
 *   y_i = a0 x_i + a1 x_{i-1} + a2 x_{i-2} + b1 y_{i-1} + b2 y_{i-2}. */
typedef struct aems_cfc_coeffs {
    double a0, a1, a2, b1, b2;
    double wd_rad_per_s; /* 2 pi CFC 2.0775 */
    double wa;           /* tan(wd dt / 2), the prewarped cut-off */
} aems_cfc_coeffs;

/* The J211 coefficients for channel class `cfc` (60 for the payload: -3 dB at 100 Hz) and
 * sampling interval dt_s. AEMS_EINVAL if cfc or dt_s is not positive and finite, or if the
 * sampling is too coarse for the class (wd dt / 2 >= 0.45 pi; J211 wants >= 10 kHz here). */
int aems_cfc_coeffs_compute(double cfc, double dt_s, aems_cfc_coeffs *c, aems_error *err);

/* One causal pass of the 2-pole section over x[0..n) into y (y may equal x). The filter
 * starts in steady state at the first value it sees (x[0] forward, x[n-1] backward), which
 * for a pulse that starts at rest is the zero initial state. backward != 0 runs from the end
 * to the start. */
void aems_cfc_pass(const aems_cfc_coeffs *c, const double *x, double *y, size_t n,
                   int backward);

/* The J211 phaseless 4-pole filter: a forward pass then a backward pass of the 2-pole
 * section. y may equal x. Steady-state gain 1/(1 + (tan(w dt/2)/wa)^4), phase 0. */
int aems_cfc_filter(double cfc, double dt_s, const double *x, double *y, size_t n,
                    aems_error *err);

/* 1 when every x[0..n) is finite (0 if one is NaN or infinite): about one add a sample. */
int aems_all_finite(const double *x, size_t n);

/* The "clip" level of FMVSS 208 (S6.3): the highest level L that the signal, taken as the
 * piecewise-linear curve through its samples, is at or above for a cumulative duration of
 * at least duration_s (3 ms for the 3 ms clip). Exact for that curve. Returns NAN when the
 * record is shorter than duration_s, n < 2, or its scratch array (2n doubles, needed only for
 * a record with a non-finite sample or a long flat top) cannot be allocated. */
double aems_clip_level(const double *y, size_t n, double dt_s, double duration_s);

/* The payload deceleration in g of n uniform samples of the payload acceleration a1 (m/s^2):
 * decel_g[k] = -a1[k]/g (a non-finite sample stays non-finite). */
void aems_decel_from_a1(const double *a1_m_per_s2, size_t n, double *decel_g);

/* The payload deceleration measures of sweep rule 5 and summary.json: decel_g[0..n) (g,
 * interval dt_s, aems_decel_from_a1) filtered in place phaselessly with the CFC section c,
 * its peak (*peak_g) and its clip level over clip_s (*clip_g, AEMS_CLIP_DURATION_S for the
 * 3 ms clip). The one computation of the CFC peak and clip: the sweep and the pipeline both
 * call it. No samples, or a non-finite one (a run that went wrong), give no measures: both
 * NAN (rule 5 then fails) and decel_g is left as it was. */
void aems_decel_measures(const aems_cfc_coeffs *c, double *decel_g, size_t n, double dt_s,
                         double clip_s, double *peak_g, double *clip_g);

/* --- additive (issue 13 item 5) --- */

/* Two phaseless J211 filters of one record x[0..n) at once: ya with section ca, yb with cb
 * (ya and yb distinct; yb may be x), each aems_cfc_filter's output bit for bit, in less time
 * than the two one after the other (the two recursions overlap). *peak_b: yb's largest
 * value as its backward pass saw it, for aems_decel_measures_filtered. Both sections must be
 * the J211 section (a2 == a0, as aems_cfc_coeffs_compute makes them): 0; otherwise -1 and
 * nothing is written. */
int aems_cfc_filter_pair(const aems_cfc_coeffs *ca, const aems_cfc_coeffs *cb,
                         const double *x, double *ya, double *yb, size_t n, double *peak_b);

/* aems_decel_measures on a record already filtered (by aems_cfc_filter_pair, whose peak_b
 * is pk; the record must have been finite before the filter): the same peak and clip. */
void aems_decel_measures_filtered(const double *decel_g, size_t n, double dt_s, double clip_s,
                                  double pk, double *peak_g, double *clip_g);

#ifdef __cplusplus
}
#endif
#endif
