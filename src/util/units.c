/* units.c — the unit systems of the decks (include/aems/units.h): their SI factors, their
 * names and the parser of the design file's and `aems export --units` names. */
#include "aems/units.h"

#include <stddef.h>
#include <strings.h>

/* Factors from SI to each consistent unit system; derived factors follow from L, T, M. */
aems_unit_scale aems_units_scale(aems_unit_system u)
{
    aems_unit_scale s;
    switch (u) {
    case AEMS_UNITS_MM_MS_KG:
        s.length = 1e3, s.time = 1e3, s.mass = 1.0;
        s.name = "mm-ms-kg";
        s.description = "length mm, time ms, mass kg, force kN, stress GPa, energy J";
        break;
    case AEMS_UNITS_MM_S_TONNE:
        s.length = 1e3, s.time = 1.0, s.mass = 1e-3;
        s.name = "mm-s-tonne";
        s.description = "length mm, time s, mass tonne, force N, stress MPa, energy mJ";
        break;
    case AEMS_UNITS_SI:
    case AEMS_UNITS_DEFAULT:
    default:
        s.length = 1.0, s.time = 1.0, s.mass = 1.0;
        s.name = "SI";
        s.description = "length m, time s, mass kg, force N, stress Pa, energy J";
        break;
    }
    s.velocity = s.length / s.time;
    s.force = s.mass * s.length / (s.time * s.time);
    s.stress = s.force / (s.length * s.length);
    s.density = s.mass / (s.length * s.length * s.length);
    s.energy = s.force * s.length;
    return s;
}

/* The accepted names, the long forms with their force and stress units as aliases. */
int aems_units_parse(const char *s, aems_unit_system *out, aems_error *err)
{
    static const struct { const char *name; aems_unit_system u; } names[] = {
        {"si", AEMS_UNITS_SI}, {"m-s-kg", AEMS_UNITS_SI}, {"m-s-kg-N", AEMS_UNITS_SI},
        {"mm-ms-kg", AEMS_UNITS_MM_MS_KG}, {"mm-ms-kg-kN-GPa", AEMS_UNITS_MM_MS_KG},
        {"mm-s-tonne", AEMS_UNITS_MM_S_TONNE}, {"mm-s-t", AEMS_UNITS_MM_S_TONNE},
        {"mm-s-tonne-N-MPa", AEMS_UNITS_MM_S_TONNE}, {"mm-s-t-N-MPa", AEMS_UNITS_MM_S_TONNE},
    };
    for (size_t i = 0; s && i < sizeof names / sizeof names[0]; i++)
        if (!strcasecmp(s, names[i].name)) {
            *out = names[i].u;
            return AEMS_OK;
        }
    return aems_error_set(err, AEMS_EINVAL,
                          "units '%s' unknown: use si, mm-ms-kg (mm, ms, kg, kN, GPa) or "
                          "mm-s-tonne (mm, s, tonne, N, MPa)", s ? s : "(null)");
}

/* The short design-file name of each system, "default" for each format's own. */
const char *aems_units_name(aems_unit_system u)
{
    switch (u) {
    case AEMS_UNITS_DEFAULT: return "default";
    case AEMS_UNITS_SI: return "si";
    case AEMS_UNITS_MM_MS_KG: return "mm-ms-kg";
    case AEMS_UNITS_MM_S_TONNE: return "mm-s-tonne";
    }
    return NULL;
}
