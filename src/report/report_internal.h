/* report_internal.h — the report's tables as plain text cells, shared by the HTML and the
 * Markdown renderers so that both hold the same tables (internal to aems). */
#ifndef AEMS_REPORT_INTERNAL_H
#define AEMS_REPORT_INTERNAL_H

#include <stddef.h>
#include <stdio.h>

#include "aems/pipeline.h"

#define RPT_MAX_COLS 15
#define RPT_MAX_ROWS 48
#define RPT_CELL AEMS_ERROR_MSG_MAX /* a stage note or verdict is never cut (issue 14 item 3) */

typedef struct rpt_table {
    char id[32];                 /* html id ("table-members") */
    char title[96];
    size_t n_cols, n_rows;
    char head[RPT_MAX_COLS][RPT_CELL];
    char cell[RPT_MAX_ROWS][RPT_MAX_COLS][RPT_CELL];
    int row_class[RPT_MAX_ROWS]; /* 0 normal, 1 pass/ok, 2 fail/missing */
} rpt_table;

/* The report's sections in order; each table may be absent (n_cols = 0). */
enum {
    RPT_STAGES = 0,
    RPT_INPUTS,
    RPT_SWEEP,
    RPT_TUNING,
    RPT_METRICS,
    RPT_MEMBERS,
    RPT_MATCHING,
    RPT_CRUSH,          /* members' mean crushing force (issue 13) */
    RPT_CRUSH_REGIONS,  /* each region's tubes against its spring, and the warnings */
    RPT_TUNINGS,        /* paper and crush tuning side by side */
    RPT_MASS,
    RPT_LAYOUT,         /* the FE parts: PID -> member -> t -> mass (issue 14 item 5) */
    RPT_DECKS,
    RPT_COUNT
};

/* Fill every table of a run. t must hold RPT_COUNT tables (heap: they are large). */
void aems_report_tables(const aems_pipeline_result *r, rpt_table *t);

/* The FE layout's three views in characters, as a Markdown code block on fp (report.md). */
struct aems_mesh;
void rpt_layout_sketch(const struct aems_mesh *m, FILE *fp);

/* The page templates/report/report.html around the children of `body` (a libxml2-built
 * <body>, serialised as XHTML), with `title` and `source` (escaped here). *out malloc'ed. */
#include <libxml/tree.h>
#include "aems/error.h"
int rpt_render_page(xmlNodePtr body, const char *title, const char *source, char **out,
                    size_t *len, aems_error *err);

/* The embedded template `rel` (e.g. "report/report.md") rendered with v into a malloc'ed
 * buffer (*out, *len; untouched on failure); out of memory names the page ("report.md"). */
struct aems_template_vars;
int rpt_render_buffer(const char *rel, const struct aems_template_vars *v, char **out,
                      size_t *len, aems_error *err);

/* A number cell with fmt, "-" when v is not finite. */
void rpt_num_cell(char *c, double v, const char *fmt);

/* A page of tables (fe_report.html of a member-crush / mesh-study folder): h1 `title`, a
 * paragraph `intro`, the n tables; rendered through rpt_render_page. */
int rpt_tables_page(const char *title, const char *intro, const char *source,
                    const rpt_table *t, size_t n, char **out, size_t *len, aems_error *err);

#endif
