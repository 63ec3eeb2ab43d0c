/* grow.h — the one growth rule of aems's dynamic arrays: the capacity doubles from a first
 * size when the array is full (amortised O(1) appends). */
#ifndef AEMS_GROW_H
#define AEMS_GROW_H

#include <stdlib.h>

/* Array p (elem bytes an element, *cap elements allocated) with room for element index n:
 * p itself while n < *cap, else p reallocated to 2 * *cap elements (`first` when *cap is 0)
 * and *cap updated. NULL when out of memory: p is then still valid and *cap unchanged. */
static inline void *grow_array(void *p, size_t *cap, size_t n, size_t elem, size_t first)
{
    if (n < *cap)
        return p;
    size_t c = *cap ? 2 * *cap : first;
    void *q = realloc(p, c * elem);
    if (q)
        *cap = c;
    return q;
}

#endif
