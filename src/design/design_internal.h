/* design_internal.h — shared between the design loader and its checks (internal). */
#ifndef AEMS_DESIGN_INTERNAL_H
#define AEMS_DESIGN_INTERNAL_H

#include "aems/design.h"

/* Cross-field rules of a whole design; one report() call per problem with the file line
 * where known (0 otherwise). A NaN value is one already reported as unusable: the rules that
 * need it are skipped. members_incomplete: a <member> could not be read (already reported),
 * so the per-region counts and share sums are skipped. Returns the number of problems. */
int aems_design_check_all(const aems_design *d, int members_incomplete,
                          void (*report)(void *ctx, int line, const char *msg), void *ctx);

/* Every sweep axis that is not swept gets one point, the case's value; sets d->swept. */
void aems_design_fixed_axes(aems_design *d);

#endif
