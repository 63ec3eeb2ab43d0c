/* fe_results_internal.h — helpers shared by the files of the feresults stage. */
#ifndef AEMS_FE_RESULTS_INTERNAL_H
#define AEMS_FE_RESULTS_INTERNAL_H

#include <stddef.h>

#include "aems/error.h"

/* The whole file at `path`, NUL-ended (malloc'ed; *len without the NUL), or NULL with
 * AEMS_EIO (AEMS_ENOTFOUND when it does not exist) in err. */
char *fe_read_text(const char *path, size_t *len, aems_error *err);

/* path = dir + "/" + name; 0, or -1 if it does not fit. */
int fe_join(char *path, size_t size, const char *dir, const char *name);

/* Whether `path` is a regular file. */
int fe_is_file(const char *path);

#endif
