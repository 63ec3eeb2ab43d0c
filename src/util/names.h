/* names.h — the lookups of a name table (an enum's names in value order), shared by the
 * vocabularies of src/util/section.c and the crush stage's mode and flow-stress names. */
#ifndef AEMS_NAMES_H
#define AEMS_NAMES_H

#include <string.h>

/* names[v] for v in [0, n), else `outside`. */
static inline const char *name_of(const char *const *names, int n, int v, const char *outside)
{
    return v >= 0 && v < n ? names[v] : outside;
}

/* The index of s in names[0..n), or -1 (also for s NULL). */
static inline int name_index(const char *const *names, int n, const char *s)
{
    for (int i = 0; s && i < n; i++)
        if (!strcmp(s, names[i]))
            return i;
    return -1;
}

#endif
