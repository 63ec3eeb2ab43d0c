/* design_units.h — unit conversion of design-file quantities to SI (internal to aems). */
#ifndef AEMS_DESIGN_UNITS_H
#define AEMS_DESIGN_UNITS_H

typedef enum aems_dim {
    AEMS_DIM_RATIO = 0,   /* dimensionless: no unit, "1" or "%" */
    AEMS_DIM_LENGTH,      /* m */
    AEMS_DIM_MASS,        /* kg */
    AEMS_DIM_SPEED,       /* m/s */
    AEMS_DIM_TIME,        /* s */
    AEMS_DIM_STRESS,      /* Pa */
    AEMS_DIM_DENSITY,     /* kg/m^3 */
    AEMS_DIM_ACCEL,       /* m/s^2 (g = 9.81 m/s^2, the LMS model's g) */
    AEMS_DIM_RATE,        /* 1/s (strain rate: Cowper–Symonds D) */
    AEMS_DIM_COUNT
} aems_dim;

/* The factor that turns a value in `unit` of dimension `dim` into SI; 0 if the unit is
 * unknown for that dimension. unit NULL means "no unit attribute": accepted (factor 1)
 * only for dimensionless quantities. */
double aems_unit_factor(aems_dim dim, const char *unit);

/* value (in unit) to SI in *si; -1 if the unit is unknown for dim. Divides by the unit's
 * denominator rather than multiplying by its inverse, so that 90 mm gives exactly 0.09. */
int aems_unit_to_si(aems_dim dim, const char *unit, double value, double *si);

/* The SI unit of a dimension ("m", "kg", ... ; "1" for ratios). */
const char *aems_dim_si_unit(aems_dim dim);

/* A short name of the dimension ("length", "mass", ...). */
const char *aems_dim_name(aems_dim dim);

/* The units accepted for a dimension, comma-separated ("m, cm, mm"). */
const char *aems_dim_units_list(aems_dim dim);

/* Every known unit of a dimension: fills up to max names, returns how many there are. */
int aems_dim_units(aems_dim dim, const char **names, int max);

#endif
