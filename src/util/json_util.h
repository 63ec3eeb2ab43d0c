/* json_util.h — cJSON helpers shared by the stages that write JSON (internal to aems). */
#ifndef AEMS_JSON_UTIL_H
#define AEMS_JSON_UTIL_H

#include <math.h>

#include <cjson/cJSON.h>

/* A cJSON number, or JSON null when v is NAN or infinite (a time that never came). */
static inline cJSON *json_num(double v)
{
    return isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
}

static inline void json_add_num(cJSON *o, const char *k, double v)
{
    cJSON_AddItemToObject(o, k, json_num(v));
}

#endif
