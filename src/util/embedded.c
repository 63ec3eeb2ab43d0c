/* embedded.c — look up a file compiled into the library (see tools/embed.sh). */
#include "embedded.h"

#include <string.h>

const aems_embedded_file *aems_embedded_find(const char *path)
{
    for (const aems_embedded_file *f = aems_embedded_files; f->path; f++)
        if (strcmp(f->path, path) == 0)
            return f;
    return NULL;
}
