/* doe_internal.h — what the files of the DOE stage share (src/doe/). */
#ifndef AEMS_DOE_INTERNAL_H
#define AEMS_DOE_INTERNAL_H

#include <stddef.h>

#include <cjson/cJSON.h>
#include <libxml/tree.h>

#include "aems/error.h"

/* The manifest, its table and a point's status, inside the study folder. */
#define DOE_MANIFEST "doe.json"
#define DOE_TABLE "doe.csv"
#define DOE_STATUS "status.json"
#define DOE_POINT_DESIGN "design.xml"
/* A manifest or status file larger than this is not one aems wrote. */
#define DOE_JSON_MAX (64u << 20)

/* Parse a design file already accepted by the design loader (no network, no entities). */
xmlDocPtr doe_read_doc(const char *path, aems_error *err);

/* The first child element of n called name, or NULL. */
xmlNodePtr doe_child(xmlNodePtr n, const char *name);

/* "points/0007" for point 7. */
void doe_point_folder(long id, char *buf, size_t size);

/* Read and parse a JSON file of at most DOE_JSON_MAX bytes (regular files only). NULL with
 * err filled (AEMS_ENOTFOUND when the file does not exist). */
cJSON *doe_read_json(const char *path, aems_error *err);

/* Write a cJSON tree to path atomically (formatted, newline-terminated). */
int doe_write_json(const char *path, const cJSON *root, aems_error *err);

/* A number, or JSON null when it is not finite. */
cJSON *doe_json_number(double v);

/* A number member of obj, or NAN when absent or null. */
double doe_json_get(const cJSON *obj, const char *key);

/* The LMS predictions of a row as the "lms" object of doe.json and collect.json. */
struct aems_doe_row;
cJSON *doe_lms_json(const struct aems_doe_row *r);

/* Whether a path can stand inside submit.sbatch (no quote, $, `, \, %, newline). */
int doe_path_is_plain(const char *path);

#endif
