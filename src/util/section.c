/* section.c — the name tables of the section vocabulary (include/aems/section.h): the one
 * place where "exact", "weak", "step", "up" and the others are spelled. */
#include "aems/section.h"

#include <stddef.h>
#include <string.h>

#include "aems/error.h"
#include "names.h"

static const char *const SECTION_NAMES[] = {"exact", "thin"};
static const char *const AXIS_NAMES[] = {"weak", "strong"};
static const char *const GAUGE_KIND_NAMES[] = {"none", "step", "list"};
static const char *const GAUGE_ROUND_NAMES[] = {"nearest", "up"};

const char *aems_section_model_name(int model)
{
    return name_of(SECTION_NAMES, 2, model, "?");
}

int aems_section_model_parse(const char *s, aems_section_model *out)
{
    int i = name_index(SECTION_NAMES, 2, s);
    return i < 0 ? AEMS_EINVAL : (*out = (aems_section_model)i, AEMS_OK);
}

const char *aems_axis_name(int axis)
{
    return name_of(AXIS_NAMES, 2, axis, "?");
}

int aems_axis_parse(const char *s, aems_axis *out)
{
    int i = name_index(AXIS_NAMES, 2, s);
    return i < 0 ? AEMS_EINVAL : (*out = (aems_axis)i, AEMS_OK);
}

const char *aems_gauge_kind_name(int kind)
{
    return name_of(GAUGE_KIND_NAMES, 3, kind, "?");
}

const char *aems_gauge_round_name(int round)
{
    return name_of(GAUGE_ROUND_NAMES, 2, round, "?");
}

int aems_gauge_round_parse(const char *s, aems_gauge_round *out)
{
    int i = name_index(GAUGE_ROUND_NAMES, 2, s);
    return i < 0 ? AEMS_EINVAL : (*out = (aems_gauge_round)i, AEMS_OK);
}
