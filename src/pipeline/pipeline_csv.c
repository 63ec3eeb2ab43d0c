/* pipeline_csv.c — lms_history.csv in memory for the output set: the LMS stage's one history
 * writer (aems_lms_history_write_csv, the same columns as `aems lms --csv`) into a buffer. */
#include "pipeline_internal.h"

#include <stdio.h>
#include <stdlib.h>

/* The CSV text of r's LMS history in a new buffer (*out, *len; the caller frees it). */
int aems_pipeline_history_csv(const aems_pipeline_result *r, char **out, size_t *len)
{
    char *buf = NULL;
    size_t n = 0;
    FILE *fp = open_memstream(&buf, &n);
    if (!fp)
        return -1;
    int rc = aems_lms_history_write_csv(&r->lms, fp, NULL);
    if (fclose(fp) != 0 || rc != AEMS_OK) {
        free(buf);
        return -1;
    }
    *out = buf;
    *len = n;
    return 0;
}
