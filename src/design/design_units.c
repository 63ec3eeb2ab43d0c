/* design_units.c — the units a design file may use, and their factors to SI. The schema
 * (schema/aems-design.xsd) lists the same units; tests/test_design_units.c checks that the
 * two lists agree. */
#include "design_units.h"

#include <string.h>

#include "aems/lms.h"

typedef struct unit_def {
    int dim;
    const char *name;
    double mul, div; /* value in unit * mul / div = value in SI (div: 0.09 m from 90 mm
                      * exactly as the literal 0.09, since x / 1000 is correctly rounded) */
} unit_def;

static const unit_def units[] = {
    {AEMS_DIM_RATIO, "1", 1.0, 1.0},
    {AEMS_DIM_RATIO, "%", 1.0, 100.0},
    {AEMS_DIM_LENGTH, "m", 1.0, 1.0},
    {AEMS_DIM_LENGTH, "cm", 1.0, 100.0},
    {AEMS_DIM_LENGTH, "mm", 1.0, 1000.0},
    {AEMS_DIM_MASS, "kg", 1.0, 1.0},
    {AEMS_DIM_MASS, "g", 1.0, 1000.0},
    {AEMS_DIM_MASS, "t", 1000.0, 1.0},
    {AEMS_DIM_SPEED, "m/s", 1.0, 1.0},
    {AEMS_DIM_SPEED, "km/h", 1.0, 3.6},
    {AEMS_DIM_SPEED, "mm/ms", 1.0, 1.0},
    {AEMS_DIM_SPEED, "mm/s", 1.0, 1000.0},
    {AEMS_DIM_TIME, "s", 1.0, 1.0},
    {AEMS_DIM_TIME, "ms", 1.0, 1000.0},
    {AEMS_DIM_TIME, "us", 1.0, 1e6},
    {AEMS_DIM_STRESS, "Pa", 1.0, 1.0},
    {AEMS_DIM_STRESS, "kPa", 1e3, 1.0},
    {AEMS_DIM_STRESS, "MPa", 1e6, 1.0},
    {AEMS_DIM_STRESS, "GPa", 1e9, 1.0},
    {AEMS_DIM_STRESS, "N/mm2", 1e6, 1.0},
    {AEMS_DIM_DENSITY, "kg/m3", 1.0, 1.0},
    {AEMS_DIM_DENSITY, "g/cm3", 1e3, 1.0},
    {AEMS_DIM_DENSITY, "t/mm3", 1e12, 1.0},
    {AEMS_DIM_DENSITY, "kg/mm3", 1e9, 1.0},
    {AEMS_DIM_ACCEL, "m/s2", 1.0, 1.0},
    {AEMS_DIM_ACCEL, "g", AEMS_G_M_PER_S2, 1.0},
    {AEMS_DIM_RATE, "1/s", 1.0, 1.0},
    {AEMS_DIM_RATE, "1/ms", 1e3, 1.0},
};

static const char *const si[AEMS_DIM_COUNT] = {"1",  "m",     "kg",   "m/s", "s",
                                               "Pa", "kg/m3", "m/s2", "1/s"};
static const char *const dim_names[AEMS_DIM_COUNT] = {"ratio", "length", "mass", "speed",
                                                      "time", "stress", "density",
                                                      "acceleration", "strain rate"};
static const char *const lists[AEMS_DIM_COUNT] = {
    "none, 1, %", "m, cm, mm", "kg, g, t", "m/s, km/h, mm/ms, mm/s", "s, ms, us",
    "Pa, kPa, MPa, GPa, N/mm2", "kg/m3, g/cm3, t/mm3, kg/mm3", "g, m/s2", "1/s, 1/ms"};

/* Look the unit up for its dimension: the one table above is the whole truth. */
static const unit_def *find(aems_dim dim, const char *unit)
{
    static const unit_def none = {AEMS_DIM_RATIO, "", 1.0, 1.0};
    if (dim < 0 || dim >= AEMS_DIM_COUNT)
        return NULL;
    if (!unit)
        return dim == AEMS_DIM_RATIO ? &none : NULL;
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (units[i].dim == (int)dim && strcmp(units[i].name, unit) == 0)
            return &units[i];
    return NULL;
}

double aems_unit_factor(aems_dim dim, const char *unit)
{
    const unit_def *u = find(dim, unit);
    return u ? u->mul / u->div : 0.0;
}

int aems_unit_to_si(aems_dim dim, const char *unit, double value, double *si)
{
    const unit_def *u = find(dim, unit);
    if (!u)
        return -1;
    *si = u->mul == 1.0 ? value / u->div : value * u->mul / u->div;
    return 0;
}

const char *aems_dim_si_unit(aems_dim dim)
{
    return (dim >= 0 && dim < AEMS_DIM_COUNT) ? si[dim] : "?";
}

const char *aems_dim_name(aems_dim dim)
{
    return (dim >= 0 && dim < AEMS_DIM_COUNT) ? dim_names[dim] : "?";
}

const char *aems_dim_units_list(aems_dim dim)
{
    return (dim >= 0 && dim < AEMS_DIM_COUNT) ? lists[dim] : "?";
}

int aems_dim_units(aems_dim dim, const char **names, int max)
{
    int n = 0;
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (units[i].dim == (int)dim) {
            if (n < max)
                names[n] = units[i].name;
            n++;
        }
    return n;
}
