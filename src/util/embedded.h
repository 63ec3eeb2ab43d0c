/* embedded.h — files compiled into the library (schema/, templates/, meshes/), looked up by
 * their repository path, e.g. "templates/lsdyna/deck.k". Internal to aems. */
#ifndef AEMS_EMBEDDED_H
#define AEMS_EMBEDDED_H

#include <stddef.h>

typedef struct aems_embedded_file {
    const char *path;           /* repository-relative path */
    const unsigned char *data;  /* the bytes, followed by one NUL */
    size_t size;                /* without the NUL */
} aems_embedded_file;

/* The table written by tools/embed.sh, ended by an entry with path NULL. */
extern const aems_embedded_file aems_embedded_files[];

/* The embedded file at `path`, or NULL. */
const aems_embedded_file *aems_embedded_find(const char *path);

#endif
