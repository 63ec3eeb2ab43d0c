/* aems — the consistent unit systems of the FE decks: one enum, its names and its SI
 * factors. Known from load time on: the design loader parses <export><units> into an
 * aems_unit_system (design.h), the FE stage scales by it (mesh.h, export.h). Its own header
 * (issue 11), so that the design layer does not include the mesh's. */
#ifndef AEMS_UNITS_H
#define AEMS_UNITS_H

#include "aems/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Consistent unit systems of the decks. AEMS_UNITS_DEFAULT lets each format use its own
 * default: LS-DYNA/OpenRadioss mm-ms-kg-kN-GPa, Abaqus mm-s-tonne-N-MPa, VTU SI. */
typedef enum aems_unit_system {
    AEMS_UNITS_DEFAULT = 0,
    AEMS_UNITS_SI,        /* m, s, kg, N, Pa */
    AEMS_UNITS_MM_MS_KG,  /* mm, ms, kg, kN, GPa */
    AEMS_UNITS_MM_S_TONNE /* mm, s, tonne, N, MPa */
} aems_unit_system;

/* Factors from SI to a unit system: value_in_units = value_SI * factor. */
typedef struct aems_unit_scale {
    double length, time, mass;   /* m -> L, s -> T, kg -> M */
    double velocity, force, stress, density, energy;
    const char *name;            /* "SI", "mm-ms-kg", "mm-s-tonne" */
    const char *description;     /* "length mm, time ms, mass kg, force kN, stress GPa" */
} aems_unit_scale;

/* The scale of a unit system (AEMS_UNITS_DEFAULT is taken as SI here). */
aems_unit_scale aems_units_scale(aems_unit_system u);

/* Parse "si", "mm-ms-kg" (also "mm-ms-kg-kN-GPa"), "mm-s-tonne" (also "mm-s-t-N-MPa").
 * Returns AEMS_EINVAL with the accepted names in the message. */
int aems_units_parse(const char *s, aems_unit_system *out, aems_error *err);

/* The design file's name of a unit system: "default", "si", "mm-ms-kg", "mm-s-tonne"
 * (summary.json and the report echo it); NULL for a value that is none. */
const char *aems_units_name(aems_unit_system u);

#ifdef __cplusplus
}
#endif
#endif
