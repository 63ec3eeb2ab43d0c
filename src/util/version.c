/* version.c — the library's version at run time (include/aems/version.h), for `aems
 * --version`, summary.json and the report footer. */
#include "aems/version.h"

const char *aems_version(void)
{
    return AEMS_VERSION_STRING;
}
