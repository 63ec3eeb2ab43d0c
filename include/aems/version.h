/* aems — the version of the library and of the `aems` command (the one definition: the
 * Makefile reads it from here for aems.pc). */
#ifndef AEMS_VERSION_H
#define AEMS_VERSION_H

#define AEMS_VERSION_STRING "0.1.0"

#ifdef __cplusplus
extern "C" {
#endif

/* The version of the linked library, "MAJOR.MINOR.PATCH" (AEMS_VERSION_STRING at its build). */
const char *aems_version(void);

#ifdef __cplusplus
}
#endif
#endif
