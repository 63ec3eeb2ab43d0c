/* aems — the payload pulse for the occupant: the occupant load criterion (OLC) and the pulse
 * handed to a sled model as an LS-DYNA include (issue 14 items 1–2, docs/pulse.md).
 *
 * A pulse is the vehicle's (the payload m1's) deceleration, uniformly sampled from t = 0 with
 * interval dt_s, in g (positive = slowing down), starting at speed v0. */
#ifndef AEMS_PULSE_H
#define AEMS_PULSE_H

#include <stddef.h>
#include <stdio.h>

#include "aems/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The OLC's virtual occupant (Euro NCAP Technical Bulletin TB 027): it moves freely at v0
 * until it has travelled 65 mm relative to the vehicle (t1), then decelerates uniformly so
 * that it reaches the vehicle's speed at t2 after a further 235 mm relative travel. */
#define AEMS_OLC_FREE_TRAVEL_M 0.065
#define AEMS_OLC_RESTRAINT_TRAVEL_M 0.235
/* The filter TB 027 applies to the vehicle pulse before the OLC (SAE J211 CFC 180). */
#define AEMS_OLC_CFC_DEFAULT 180.0

typedef struct aems_olc_result {
    int found;            /* 0: the occupant did not travel 300 mm within the record */
    double olc_g;         /* (v0 − v(t2)) / (t2 − t1) / g; NAN when not found */
    double t1_s, t2_s;    /* end of free flight, end of the restraint phase */
    double v_t2_m_per_s;  /* the vehicle's speed at t2 */
    double cfc_hz;        /* the filter applied (0 = none) */
} aems_olc_result;

/* The OLC of a pulse (decel_g[k] at t = k dt_s) starting at v0 (> 0). The vehicle speed is
 * the trapezoid integral of the pulse, the occupant's relative travel the exact integral of
 * that piecewise-linear speed; t1 and t2 are solved on it to rounding. cfc_hz > 0 filters the
 * pulse first (SAE J211 phaseless, aems_cfc_filter); 0 uses it as given. AEMS_EINVAL for
 * n < 2, a non-positive dt_s or v0, or a non-finite sample. A record too short for 300 mm of
 * relative travel is not an error: out->found = 0. */
int aems_olc_compute(const double *decel_g, size_t n, double dt_s, double v0_m_per_s,
                     double cfc_hz, aems_olc_result *out, aems_error *err);

/* What the sled curve holds. */
typedef enum aems_pulse_kind {
    AEMS_PULSE_VELOCITY = 0,     /* the vehicle's speed (prescribed, VAD 0) */
    AEMS_PULSE_DECELERATION = 1  /* the vehicle's deceleration, and the speed curve too */
} aems_pulse_kind;

/* A pulse ready to write: times, vehicle speed and deceleration resampled on one grid. */
typedef struct aems_pulse {
    size_t n;
    double dt_s;
    double *v_m_per_s;           /* vehicle speed at k dt_s (owned) */
    double *decel_g;             /* deceleration at k dt_s (owned) */
    double cfc_hz;               /* filter of the deceleration (0 = raw) */
    double v0_m_per_s;
} aems_pulse;

void aems_pulse_init(aems_pulse *p);
void aems_pulse_free(aems_pulse *p);

/* Resample a pulse given at interval dt_in_s onto interval dt_out_s (linear interpolation
 * of the speed and the deceleration; dt_out_s <= 0 keeps dt_in_s), filtered with CFC
 * cfc_hz first when > 0; the speed is v0 minus the trapezoid integral of the (filtered)
 * deceleration. */
int aems_pulse_make(const double *decel_g, size_t n, double dt_in_s, double v0_m_per_s,
                    double cfc_hz, double dt_out_s, aems_pulse *out, aems_error *err);

/* Unit system of the include: "mm-ms-kg" (time ms, speed mm/ms, acceleration mm/ms²; the
 * LS-DYNA decks' default), "si" (s, m/s, m/s²) or "mm-s-tonne" (s, mm/s, mm/s²). */
typedef struct aems_pulse_write_options {
    int kind;                    /* aems_pulse_kind */
    const char *units;           /* NULL: "mm-ms-kg" */
    long sled_pid;               /* the sled's rigid part in the stub (default 1) */
    long curve_id;               /* the speed curve's LCID (default 9001; deceleration +1) */
    const char *title;           /* one line for the header, or NULL */
} aems_pulse_write_options;

/* The LS-DYNA include: `*DEFINE_CURVE_TITLE` (card 1: LCID SIDR SFA SFO OFFA OFFO DATTYP
 * LCINT, 8 fields of 10; then abscissa/ordinate pairs, 2E20.0) with the speed, and with
 * AEMS_PULSE_DECELERATION a second curve of the acceleration; then a
 * `*BOUNDARY_PRESCRIBED_MOTION_RIGID` stub (PID DOF VAD LCID SF VID DEATH BIRTH) that
 * prescribes the sled part's x velocity (DOF 1, VAD 0) from the speed curve. */
int aems_pulse_write_lsdyna(const aems_pulse *p, const aems_pulse_write_options *opt,
                            FILE *out, aems_error *err);

/* The same pulse as CSV: t_s, v_m_per_s, decel_g with a header naming the filter. */
int aems_pulse_write_csv(const aems_pulse *p, FILE *out, aems_error *err);

#ifdef __cplusplus
}
#endif
#endif
