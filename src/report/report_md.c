/* report_md.c — report.md: the report's tables in Markdown for a text reader (the same
 * tables as report.html, from report_tables.c), and the verdict. */
#include "aems/version.h"
#include "aems/report.h"
#include "aems/template.h"
#include "report_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A cell with '|' escaped, so a note cannot break the table. */
static void cell(FILE *fp, const char *s)
{
    for (; *s; s++) {
        if (*s == '|')
            fputc('\\', fp);
        fputc(*s, fp);
    }
}

static void table(FILE *fp, const rpt_table *t)
{
    if (!t->n_cols)
        return;
    fprintf(fp, "\n## %s\n\n|", t->title);
    for (size_t c = 0; c < t->n_cols; c++) {
        fputc(' ', fp);
        cell(fp, t->head[c]);
        fputs(" |", fp);
    }
    fputs("\n|", fp);
    for (size_t c = 0; c < t->n_cols; c++)
        fputs("---|", fp);
    fputc('\n', fp);
    for (size_t r = 0; r < t->n_rows; r++) {
        fputc('|', fp);
        for (size_t c = 0; c < t->n_cols; c++) {
            fputc(' ', fp);
            cell(fp, t->cell[r][c]);
            fputs(" |", fp);
        }
        fputc('\n', fp);
    }
}

typedef struct md_ctx {
    rpt_table *t;
    const aems_pipeline_result *r;
} md_ctx;

/* Template block {{tables}}: every table of the run. */
static int write_tables(FILE *out, void *user, aems_error *err)
{
    md_ctx *c = user;
    for (int i = 0; i < RPT_COUNT; i++) {
        table(out, &c->t[i]);
        if (i == RPT_LAYOUT && c->t[i].n_cols && c->r->mesh)
            rpt_layout_sketch(c->r->mesh, out);
    }
    return ferror(out) ? aems_error_set(err, AEMS_EIO, "report.md: write failed") : AEMS_OK;
}

/* report.md through templates/report/report.md. */
int aems_report_markdown(const aems_pipeline_result *r, char **out, size_t *len,
                         aems_error *err)
{
    rpt_table *t = calloc(RPT_COUNT, sizeof *t);
    aems_template_vars *v = aems_template_vars_new();
    if (!t || !v) {
        free(t);
        aems_template_vars_free(v);
        return aems_error_set(err, AEMS_ENOMEM, "report.md: out of memory");
    }
    aems_report_tables(r, t);
    int missing = 0;
    for (int s = 0; s < AEMS_STAGE_COUNT; s++)
        missing += r->stage[s].state == AEMS_STAGE_MISSING;
    char note[160] = "";
    if (missing)
        snprintf(note, sizeof note, "\n> %d stage(s) are not in this build and are marked "
                 "*missing* below; their results are absent, not estimated.\n", missing);
    /* the title is the user's text: '<', '>' and '&' as entities, so that a title such as
     * "<script>" is shown, not rendered as HTML by a Markdown viewer */
    char title[6 * AEMS_DESIGN_TEXT_MAX + 32];
    size_t o = (size_t)snprintf(title, sizeof title, "aems report: ");
    for (const char *c = r->design.title; *c && o + 6 < sizeof title; c++) {
        const char *ent = *c == '<' ? "&lt;" : *c == '>' ? "&gt;" : *c == '&' ? "&amp;" : NULL;
        if (ent)
            o += (size_t)snprintf(title + o, sizeof title - o, "%s", ent);
        else
            title[o++] = *c;
    }
    title[o] = '\0';
    md_ctx c = {t, r};
    int rc = AEMS_ENOMEM;
    if (!aems_template_set(v, "title", title) &&
        !aems_template_set(v, "source", r->design.source) &&
        !aems_template_set(v, "version", aems_version()) &&
        !aems_template_set(v, "verdict", r->verdict[0] ? r->verdict : "none") &&
        !aems_template_set(v, "missing", note) &&
        !aems_template_set_block(v, "tables", write_tables, &c))
        rc = rpt_render_buffer("report/report.md", v, out, len, err);
    else
        aems_error_set(err, AEMS_ENOMEM, "report.md: out of memory");
    aems_template_vars_free(v);
    free(t);
    return rc;
}
