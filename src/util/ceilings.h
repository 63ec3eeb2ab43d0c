/* ceilings.h — the largest value an input quantity may have, by kind, in SI (issue 12 F12):
 * generous bounds for a road vehicle's front structure, not design limits, so that no
 * accepted number overflows a later stage (a deck's fixed field, a float-to-int cast, a
 * mass balance, a law that gives inf). The design loader and the crush stage's own inputs
 * (aems crush) both check them. */
#ifndef AEMS_UTIL_CEILINGS_H
#define AEMS_UTIL_CEILINGS_H

#define AEMS_CEILING_LENGTH_M 100.0     /* a front structure is about a metre long */
#define AEMS_CEILING_MASS_KG 1e6        /* a heavy truck is 4e4 kg */
#define AEMS_CEILING_SPEED_M_PER_S 1000.0 /* crash tests run at about 15 m/s */
#define AEMS_CEILING_TIME_S 1000.0      /* a crash lasts about 0.1 s */
#define AEMS_CEILING_STRESS_PA 1e12     /* steels yield below 2e9 Pa */
#define AEMS_CEILING_DENSITY_KG_PER_M3 1e5 /* steel is 7850 kg/m^3 */
#define AEMS_CEILING_ACCEL_M_PER_S2 1e7 /* about 1e6 g */

#endif
