/* fe_results_internal.h — helpers shared by the files of the feresults stage. */
#ifndef AEMS_FE_RESULTS_INTERNAL_H
#define AEMS_FE_RESULTS_INTERNAL_H

#include <stddef.h>

#include "aems/error.h"
#include "aems/feresults.h"

/* The whole file at `path`, NUL-ended (malloc'ed; *len without the NUL), or NULL with
 * AEMS_EIO (AEMS_ENOTFOUND when it does not exist) in err. */
char *fe_read_text(const char *path, size_t *len, aems_error *err);

/* path = dir + "/" + name; 0, or -1 if it does not fit. */
int fe_join(char *path, size_t size, const char *dir, const char *name);

/* Whether `path` is a regular file. */
int fe_is_file(const char *path);

/* LS-DYNA's ASCII output in DIR as one time-history table in the shape the OpenRadioss
 * mapping reads (fe_lsascii.c): nodout's nodes (group NODOUT, DX.. AX), matsum's part IE,
 * glstat's energies as "INTERNAL ENERGY", "KINETIC ENERGY", "HOURGLASS ENERGY", "CONTACT
 * ENERGY", rwforc's normal force as a group "RWALL (rwforc)" FNX = -|normal force| (the
 * wall force on the vehicle, whatever LS-DYNA's sign). AEMS_ENOTFOUND without DIR/nodout;
 * AEMS_EPARSE when a file's output times are not nodout's. rows[kind] = rows read. */
int fe_lsdyna_history(const char *dir, aems_th *th, char *th_file, size_t size, size_t *rows,
                      aems_error *err);

/* With DIR/secforc: each member's mean section force over its region's crush, and with
 * DIR/design.json the crush model's Pm,dyn per member. len/tscale/force: deck unit -> m, s, N. */
int fe_secforc_members(const char *dir, aems_fe_results *r, double len, double tscale,
                       double force, size_t *rows, aems_error *err);

#endif
