/* doe_util.c — small helpers of the DOE stage: reading the design document, bounded JSON
 * files in and atomic JSON files out. */
#include "doe_internal.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>

#include "aems/doe.h"
#include "aems/design.h"
#include "aems/io.h"
#include "file_read.h"

xmlDocPtr doe_read_doc(const char *path, aems_error *err)
{
    /* through aems_file_read, as the loader reads it: a regular file of at most
     * AEMS_DESIGN_FILE_MAX bytes (the file could have been swapped for a FIFO since) */
    char *buf;
    size_t len;
    aems_read_info info;
    xmlDocPtr doc = NULL;
    if (aems_file_read(path, AEMS_DESIGN_FILE_MAX, &buf, &len, &info) == AEMS_READ_OK) {
        doc = xmlReadMemory(buf, (int)len, path, NULL,
                            XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
        free(buf);
    }
    if (!doc)
        aems_error_set(err, AEMS_EPARSE, "%s: error: cannot parse the design file again",
                       path);
    return doc;
}

xmlNodePtr doe_child(xmlNodePtr n, const char *name)
{
    for (xmlNodePtr c = n ? n->children : NULL; c; c = c->next)
        if (c->type == XML_ELEMENT_NODE && !xmlStrcmp(c->name, (const xmlChar *)name))
            return c;
    return NULL;
}

void doe_point_folder(long id, char *buf, size_t size)
{
    snprintf(buf, size, "points/%04ld", id);
}

cJSON *doe_read_json(const char *path, aems_error *err)
{
    char *buf;
    size_t len;
    aems_read_info info;
    aems_read_status st = aems_file_read(path, DOE_JSON_MAX, &buf, &len, &info);
    if (st == AEMS_READ_CANNOT_OPEN)
        return aems_error_set(err, info.errnum == ENOENT ? AEMS_ENOTFOUND : AEMS_EIO,
                              "%s: error: cannot open: %s", path, strerror(info.errnum)),
               NULL;
    if (st == AEMS_READ_NOT_REGULAR || st == AEMS_READ_TOO_LARGE)
        return aems_error_set(err, AEMS_EIO, "%s: error: not a regular file of at most %u "
                              "bytes", path, DOE_JSON_MAX),
               NULL;
    if (st != AEMS_READ_OK)
        return aems_error_set(err, AEMS_EIO, "%s: error: read failed", path), NULL;
    cJSON *root = cJSON_ParseWithLength(buf, len);
    free(buf);
    if (!root)
        aems_error_set(err, AEMS_EPARSE, "%s: error: not valid JSON", path);
    return root;
}

int doe_write_json(const char *path, const cJSON *root, aems_error *err)
{
    char *text = cJSON_Print(root);
    if (!text)
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory printing JSON", path);
    size_t n = strlen(text);
    char *line = realloc(text, n + 2);
    if (!line) {
        free(text);
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory printing JSON", path);
    }
    line[n] = '\n';
    line[n + 1] = 0;
    int rc = aems_atomic_write_owned(path, line, n + 1, err);
    free(line);
    return rc;
}

cJSON *doe_json_number(double v)
{
    return isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
}

double doe_json_get(const cJSON *obj, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);
    return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

int doe_path_is_plain(const char *path)
{
    for (const char *p = path; *p; p++)
        if (strchr("\"'$`\\%\n\r", *p) || (unsigned char)*p < 0x20)
            return 0;
    return 1;
}

cJSON *doe_lms_json(const aems_doe_row *r)
{
    cJSON *lms = cJSON_CreateObject();
    cJSON_AddItemToObject(lms, "x1_max_m", doe_json_number(r->x1_max_m));
    cJSON_AddItemToObject(lms, "crush_k1_max_m", doe_json_number(r->crush_m[0]));
    cJSON_AddItemToObject(lms, "crush_k2_max_m", doe_json_number(r->crush_m[1]));
    cJSON_AddItemToObject(lms, "peak_decel_g", doe_json_number(r->peak_decel_g));
    cJSON_AddItemToObject(lms, "cfc60_peak_g", doe_json_number(r->cfc60_peak_g));
    cJSON_AddItemToObject(lms, "absorbed_k1_J", doe_json_number(r->absorbed_J[0]));
    cJSON_AddItemToObject(lms, "absorbed_k2_J", doe_json_number(r->absorbed_J[1]));
    cJSON_AddNumberToObject(lms, "crash_mode", r->crash_mode);
    return lms;
}
