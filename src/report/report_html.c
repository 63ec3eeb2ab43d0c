/* report_html.c — report.html: one self-contained page (no scripts, no network), built as a
 * libxml2 tree: the tables of report_tables.c, the verdict, and inline SVG plots
 * (svg_plot.c) of the LMS histories and the sweep maps. The style sheet is the embedded
 * templates/report/style.css, inlined. Serialised as XHTML so that it parses as XML too. */
#include "aems/feresults.h"
#include "aems/version.h"
#include "aems/report.h"
#include "aems/template.h"
#include "embedded.h"
#include "report_internal.h"
#include "svg_plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/xmlsave.h>

#define XHTML_NS "http://www.w3.org/1999/xhtml"

static xmlNodePtr add(xmlNodePtr parent, const char *name, const char *text)
{
    xmlNodePtr n = xmlNewChild(parent, NULL, (const xmlChar *)name, NULL);
    if (n && text)
        xmlNodeAddContent(n, (const xmlChar *)text);
    return n;
}

static void set(xmlNodePtr n, const char *name, const char *value)
{
    if (n)
        xmlSetProp(n, (const xmlChar *)name, (const xmlChar *)value);
}

/* is the cell a number (right-aligned)? */
static int numeric(const char *s)
{
    if (!*s)
        return 0;
    char *end;
    strtod(s, &end);
    return *end == '\0';
}

static void table(xmlNodePtr body, const rpt_table *t)
{
    if (!t->n_cols)
        return;
    add(body, "h2", t->title);
    xmlNodePtr tab = add(body, "table", NULL);
    set(tab, "id", t->id);
    xmlNodePtr tr = add(add(tab, "thead", NULL), "tr", NULL);
    for (size_t c = 0; c < t->n_cols; c++)
        add(tr, "th", t->head[c]);
    xmlNodePtr tb = add(tab, "tbody", NULL);
    for (size_t r = 0; r < t->n_rows; r++) {
        xmlNodePtr row = add(tb, "tr", NULL);
        if (t->row_class[r] == 1)
            set(row, "class", "ok");
        else if (t->row_class[r] == 2)
            set(row, "class", "bad");
        for (size_t c = 0; c < t->n_cols; c++) {
            xmlNodePtr td = add(row, "td", t->cell[r][c]);
            if (c > 0 && numeric(t->cell[r][c]))
                set(td, "class", "num");
        }
    }
}

int rpt_tables_page(const char *title, const char *intro, const char *source,
                    const rpt_table *t, size_t n, char **out, size_t *len, aems_error *err)
{
    xmlDocPtr doc = xmlNewDoc((const xmlChar *)"1.0");
    if (!doc)
        return aems_error_set(err, AEMS_ENOMEM, "out of memory");
    xmlNodePtr html = xmlNewNode(NULL, (const xmlChar *)"html");
    xmlDocSetRootElement(doc, html);
    xmlSetNs(html, xmlNewNs(html, (const xmlChar *)XHTML_NS, NULL));
    xmlNodePtr body = add(html, "body", NULL);
    add(body, "h1", title);
    add(body, "p", intro);
    for (size_t i = 0; i < n; i++)
        table(body, &t[i]);
    int rc = rpt_render_page(body, title, source, out, len, err);
    xmlFreeDoc(doc);
    return rc;
}

static void missing(xmlNodePtr body, const aems_pipeline_result *r, int stage)
{
    char buf[AEMS_ERROR_MSG_MAX + 64];
    snprintf(buf, sizeof buf, "Stage '%s' %s: %s", aems_stage_name(stage),
             aems_stage_state_name(r->stage[stage].state), r->stage[stage].note);
    xmlNodePtr p = add(body, "p", buf);
    set(p, "class", "missing");
}

/* Series arrays of the LMS history, in display units. */
typedef struct hist {
    size_t n;
    double *t_ms, *x1, *x2, *v1, *v2, *decel, *d1, *d2, *ke, *abs1, *abs2, *stored;
    double *f1, *f2, *loss, *total; /* spring forces (kN), impact losses so far, the sum (kJ) */
} hist;

static int hist_build(const aems_lms_result *l, hist *h)
{
    memset(h, 0, sizeof *h);
    size_t n = l->n_history;
    double **cols[] = {&h->t_ms, &h->x1, &h->x2, &h->v1, &h->v2, &h->decel, &h->d1, &h->d2,
                       &h->ke, &h->abs1, &h->abs2, &h->stored, &h->f1, &h->f2, &h->loss,
                       &h->total};
    for (size_t k = 0; k < sizeof cols / sizeof cols[0]; k++)
        if (!(*cols[k] = malloc((n ? n : 1) * sizeof(double))))
            return -1;
    h->n = n;
    size_t ev = 0;
    double loss_J = 0;
    for (size_t i = 0; i < n; i++) {
        const aems_lms_sample *s = &l->history[i];
        /* the kinetic energy the rigid-stop impacts took up to this sample (events in order) */
        while (ev < l->n_events && l->events[ev].t_s <= s->t_s)
            loss_J += l->events[ev++].impact_loss_J;
        h->f1[i] = s->f_N[0] / 1e3;
        h->f2[i] = s->f_N[1] / 1e3;
        h->loss[i] = loss_J / 1e3;
        h->total[i] = (s->ke_J + s->work_J[0] + s->work_J[1] + loss_J) / 1e3;
        h->t_ms[i] = s->t_s * 1e3;
        h->x1[i] = s->x1_m;
        h->x2[i] = s->x2_m;
        h->v1[i] = s->v1_m_per_s;
        h->v2[i] = s->v2_m_per_s;
        h->decel[i] = -s->a1_m_per_s2 / AEMS_G_M_PER_S2;
        h->d1[i] = s->x1_m - s->x2_m;
        h->d2[i] = s->x2_m;
        h->ke[i] = s->ke_J / 1e3;
        h->abs1[i] = (s->work_J[0] - s->stored_J[0]) / 1e3;
        h->abs2[i] = (s->work_J[1] - s->stored_J[1]) / 1e3;
        h->stored[i] = (s->stored_J[0] + s->stored_J[1]) / 1e3;
    }
    return 0;
}

static void hist_free(hist *h)
{
    double *cols[] = {h->t_ms, h->x1, h->x2, h->v1, h->v2, h->decel, h->d1, h->d2,
                      h->ke, h->abs1, h->abs2, h->stored, h->f1, h->f2, h->loss, h->total};
    for (size_t k = 0; k < sizeof cols / sizeof cols[0]; k++)
        free(cols[k]);
}

static void series(aems_plot *p, const char *label, const double *x, const double *y,
                   size_t n, int dashed)
{
    aems_plot_series *s = &p->series[p->n_series++];
    s->label = label;
    s->x = x;
    s->y = y;
    s->n = n;
    s->dashed = dashed;
}

static void plot(xmlNodePtr parent, const aems_plot *p)
{
    xmlNodePtr svg = aems_svg_line_plot(p);
    if (svg)
        xmlAddChild(parent, svg);
}

/* The F–δ plane of each spring: its envelope (eq. 3: 0 → (δp, F̄p) → (δs, F̄s) → (Lc, F̄s)),
 * the loading and unloading path the run took, and, when the crush check ran, the envelope
 * of the region's tubes (Σ n P̄cr peak, Σ n Pm,dyn mean, to their usable stroke; issue 13
 * item 3, issue 14 item 5). */
static void force_crush_plots(xmlNodePtr div, const aems_pipeline_result *r, const hist *h)
{
    static const char *ids[2] = {"plot-fd-k1", "plot-fd-k2"};
    static const char *titles[2] = {"Force against crush, k1 (interior)",
                                    "Force against crush, k2 (foremost)"};
    for (int j = 0; j < 2; j++) {
        const aems_spring_tuning *sp = &r->tuning.spring[j];
        double ex[4] = {0, sp->dp_m * 1e3, sp->ds_m * 1e3, sp->lc_m * 1e3};
        double ey[4] = {0, sp->fp_N / 1e3, sp->fs_N / 1e3, sp->fs_N / 1e3};
        double *dmm = malloc((h->n ? h->n : 1) * sizeof *dmm);
        if (!dmm)
            return;
        for (size_t i = 0; i < h->n; i++)
            dmm[i] = (j == 0 ? h->d1[i] : h->d2[i]) * 1e3;
        aems_plot p = {.id = ids[j], .title = titles[j], .xlabel = "crush δ (mm)",
                       .ylabel = "force F (kN)"};
        series(&p, "spring envelope (eqs. 3, 9)", ex, ey, 4, 1);
        series(&p, "path of the run", dmm, j == 0 ? h->f1 : h->f2, h->n, 0);
        double tx[4], ty[4];
        if (r->crush_checked) {
            const aems_crush_region_check *c = &r->crush.region[j];
            double end = fmin(sp->lc_m, c->usable_stroke_m > 0 ? c->usable_stroke_m : sp->lc_m);
            tx[0] = 0, tx[1] = sp->dp_m * 1e3, tx[2] = sp->ds_m * 1e3, tx[3] = end * 1e3;
            ty[0] = 0, ty[1] = c->sum_pcr_N / 1e3;
            ty[2] = ty[3] = c->sum_pm_dynamic_N / 1e3;
            series(&p, "tubes' envelope (Σ n P̄cr, Σ n Pm,dyn)", tx, ty, 4, 1);
        }
        plot(div, &p);
        free(dmm);
    }
}

static void lms_plots(xmlNodePtr body, const aems_pipeline_result *r)
{
    add(body, "h2", "LMS time histories");
    if (r->stage[AEMS_STAGE_SIMULATE].state != AEMS_STAGE_DONE) {
        missing(body, r, AEMS_STAGE_SIMULATE);
        return;
    }
    hist h;
    if (hist_build(&r->lms, &h) != 0) {
        hist_free(&h);
        return;
    }
    xmlNodePtr div = add(body, "div", NULL);
    set(div, "class", "plots");
    aems_plot p;
    memset(&p, 0, sizeof p);
    p = (aems_plot){.id = "plot-displacement", .title = "Displacement of m1 and m2",
                    .xlabel = "time t (ms)", .ylabel = "displacement x (m)"};
    series(&p, "x1 (payload m1)", h.t_ms, h.x1, h.n, 0);
    series(&p, "x2 (engine m2)", h.t_ms, h.x2, h.n, 1);
    plot(div, &p);
    p = (aems_plot){.id = "plot-velocity", .title = "Velocity of m1 and m2",
                    .xlabel = "time t (ms)", .ylabel = "velocity v (m/s)"};
    series(&p, "v1 (payload m1)", h.t_ms, h.v1, h.n, 0);
    series(&p, "v2 (engine m2)", h.t_ms, h.v2, h.n, 1);
    plot(div, &p);
    p = (aems_plot){.id = "plot-decel", .title = "Payload deceleration",
                    .xlabel = "time t (ms)", .ylabel = "deceleration -a1 (g)"};
    series(&p, "payload m1 (raw)", h.t_ms, h.decel, h.n, 0);
    double *tc = NULL;
    static char cfc_label[48];
    if (r->n_decel_cfc && (tc = malloc(r->n_decel_cfc * sizeof *tc))) {
        for (size_t k = 0; k < r->n_decel_cfc; k++)
            tc[k] = (double)k * r->decel_dt_s * 1e3;
        snprintf(cfc_label, sizeof cfc_label, "CFC %g filtered", r->design.sweep.criteria.cfc_hz);
        series(&p, cfc_label, tc, r->decel_cfc_g, r->n_decel_cfc, 1);
    }
    static char limit[32];
    snprintf(limit, sizeof limit, "%g g", r->design.sweep.criteria.max_decel_filtered_g);
    p.hline[p.n_hlines++] = (aems_plot_hline){r->design.sweep.criteria.max_decel_filtered_g, limit};
    plot(div, &p);
    free(tc);
    p = (aems_plot){.id = "plot-crush", .title = "Crush of k1 and k2", .xlabel = "time t (ms)",
                    .ylabel = "crush δ (m)"};
    series(&p, "δ1 = x1 - x2 (k1, interior)", h.t_ms, h.d1, h.n, 0);
    series(&p, "δ2 = x2 (k2, foremost)", h.t_ms, h.d2, h.n, 1);
    plot(div, &p);
    p = (aems_plot){.id = "plot-energy", .title = "Energy histories", .xlabel = "time t (ms)",
                    .ylabel = "energy (kJ)"};
    series(&p, "kinetic", h.t_ms, h.ke, h.n, 0);
    series(&p, "absorbed by k1", h.t_ms, h.abs1, h.n, 0);
    series(&p, "absorbed by k2", h.t_ms, h.abs2, h.n, 0);
    series(&p, "stored elastic", h.t_ms, h.stored, h.n, 1);
    series(&p, "lost in impacts", h.t_ms, h.loss, h.n, 1);
    series(&p, "total (kinetic + work + losses)", h.t_ms, h.total, h.n, 0);
    static char ke0[48];
    snprintf(ke0, sizeof ke0, "½ m V0² = %.2f kJ", r->tuning.ke0_J / 1e3);
    p.hline[p.n_hlines++] = (aems_plot_hline){r->tuning.ke0_J / 1e3, ke0};
    plot(div, &p);
    p = (aems_plot){.id = "plot-forces", .title = "Spring forces", .xlabel = "time t (ms)",
                    .ylabel = "force F (kN)"};
    series(&p, "F1 (k1, interior)", h.t_ms, h.f1, h.n, 0);
    series(&p, "F2 (k2, foremost) = wall force", h.t_ms, h.f2, h.n, 1);
    plot(div, &p);
    force_crush_plots(div, r, &h);
    hist_free(&h);
}

/* A map's <svg> in div; the two peak maps are drawn at 540 px so that they stand side by
 * side in the page's 1100 px (the viewBox keeps the 640 x 360 drawing). */
static void map(xmlNodePtr div, const aems_plot_map *m)
{
    xmlNodePtr svg = aems_svg_map(m);
    if (!svg)
        return;
    if (!m->n_categories) {
        xmlSetProp(svg, (const xmlChar *)"width", (const xmlChar *)"540");
        xmlSetProp(svg, (const xmlChar *)"height", (const xmlChar *)"304");
    }
    xmlAddChild(div, svg);
}

/* index of a grid point (aems/sweep.h order: r fastest, then gamma, rho, V0) */
static size_t grid_index(const aems_sweep_result *s, size_t ir, size_t ig, size_t irho,
                         size_t iv0)
{
    return ((iv0 * s->n_rho + irho) * s->n_gamma + ig) * s->n_r + ir;
}

static void sweep_maps(xmlNodePtr body, const aems_pipeline_result *r)
{
    if (!r->design.swept)
        return;
    add(body, "h2", "Sweep maps over r and γ");
    if (r->stage[AEMS_STAGE_SWEEP].state != AEMS_STAGE_DONE) {
        missing(body, r, AEMS_STAGE_SWEEP);
        return;
    }
    const aems_sweep_result *s = &r->sweep;
    size_t nx = s->n_r, ny = s->n_gamma, n = nx * ny;
    if (n > 40000) {
        /* one SVG cell per point would make a page of tens of megabytes */
        char note[160];
        snprintf(note, sizeof note, "The r × γ grid has %zu points, too many to draw as maps; "
                 "sweep.csv holds every point.", n);
        set(add(body, "p", note), "class", "missing");
        return;
    }
    double *peak = malloc(n * sizeof *peak), *cfc = malloc(n * sizeof *cfc),
           *mode = malloc(n * sizeof *mode);
    if (!peak || !cfc || !mode) {
        free(peak);
        free(cfc);
        free(mode);
        return;
    }
    /* the (rho, V0) block of the chosen point (the first one when nothing is feasible) */
    size_t irho = 0, iv0 = 0;
    long mix = -1, miy = -1;
    if (s->chosen >= 0) {
        size_t c = (size_t)s->chosen;
        mix = (long)(c % nx);
        miy = (long)((c / nx) % ny);
        irho = (c / (nx * ny)) % s->n_rho;
        iv0 = c / (nx * ny * s->n_rho);
    }
    /* the runner-up, marked when it lies in the block the maps show */
    int has2 = 0;
    long rix = -1, riy = -1;
    if (s->runner_up >= 0) {
        size_t c = (size_t)s->runner_up;
        has2 = (c / (nx * ny)) % s->n_rho == irho && c / (nx * ny * s->n_rho) == iv0;
        rix = (long)(c % nx);
        riy = (long)((c / nx) % ny);
    }
    for (size_t iy = 0; iy < ny; iy++)
        for (size_t ix = 0; ix < nx; ix++) {
            const aems_sweep_point *p = &s->points[grid_index(s, ix, iy, irho, iv0)];
            int ok = p->status == AEMS_OK;
            size_t k = iy * nx + ix;
            peak[k] = ok ? p->metrics.peak_decel_g : NAN;
            cfc[k] = ok ? p->cfc_peak_g : NAN;
            mode[k] = !ok ? 0 : p->metrics.crash_mode == 2 ? 2 : (p->failed_rule == 0 ? 3 : 1);
        }
    double *xs = malloc(nx * sizeof *xs), *ys = malloc(ny * sizeof *ys);
    if (xs && ys) {
        for (size_t i = 0; i < nx; i++)
            xs[i] = s->points[grid_index(s, i, 0, irho, iv0)].r;
        for (size_t i = 0; i < ny; i++)
            ys[i] = s->points[grid_index(s, 0, i, irho, iv0)].gamma;
        static const char *const cats[] = {"run failed", "CM1, infeasible", "CM2", "CM1, feasible"};
        xmlNodePtr div = add(body, "div", NULL);
        set(div, "class", "plots maps");
        char cfc_title[96], cfc_label[48];
        snprintf(cfc_title, sizeof cfc_title, "Peak payload deceleration, CFC %g (rule 5)",
                 r->design.sweep.criteria.cfc_hz);
        snprintf(cfc_label, sizeof cfc_label, "CFC %g peak (g)", r->design.sweep.criteria.cfc_hz);
        aems_plot_map m = {.id = "map-peak-decel", .title = "Peak payload deceleration (raw)",
                           .xlabel = "absorbable-energy ratio r (—)",
                           .ylabel = "adjustment factor γ (—)", .nx = nx, .ny = ny, .x = xs,
                           .y = ys, .value = peak, .value_label = "peak decel (g)",
                           .mark_ix = mix, .mark_iy = miy, .mark_label = "chosen",
                           .has_mark2 = has2, .mark2_ix = rix, .mark2_iy = riy,
                           .mark2_label = "runner-up"};
        map(div, &m);
        /* rule 5's quantity, with its limit on the colour bar */
        char limit[48];
        snprintf(limit, sizeof limit, "rule 5: %g g", r->sweep_rules.cfc_peak_max_g);
        m.id = "map-peak-decel-cfc";
        m.title = cfc_title;
        m.value = cfc;
        m.value_label = cfc_label;
        m.has_limit = 1;
        m.limit = r->sweep_rules.cfc_peak_max_g;
        m.limit_label = limit;
        map(div, &m);
        m.has_limit = 0;
        m.id = "map-crash-mode";
        m.title = "Crash mode and feasibility";
        m.value = mode;
        m.value_label = "crash mode";
        m.n_categories = 4;
        m.category_label = cats;
        map(div, &m);
    }
    free(xs);
    free(ys);
    free(peak);
    free(cfc);
    free(mode);
}

/* The FE layout (issue 14 item 5): three views of the mesh the decks carry, members
 * coloured by part, then the PID -> member -> t -> mass table. */
static void fe_layout(xmlNodePtr body, const aems_pipeline_result *r, const rpt_table *t)
{
    add(body, "h2", "FE layout (the shell mesh of the decks)");
    if (!r->mesh) {
        missing(body, r, AEMS_STAGE_MESH);
        return;
    }
    xmlNodePtr svg = aems_svg_fe_layout(r->mesh, "fe-layout");
    if (svg)
        xmlAddChild(body, svg);
    table(body, t);
}

/* Escape text for HTML (the template inserts values verbatim). */
static char *escape(const char *in)
{
    xmlChar *e = xmlEncodeSpecialChars(NULL, (const xmlChar *)in);
    return (char *)e;
}

typedef struct body_ctx {
    xmlNodePtr body;
} body_ctx;

/* Template block {{body}}: every child of the libxml2-built <body>, serialised as XHTML. */
static int write_body(FILE *out, void *user, aems_error *err)
{
    body_ctx *b = user;
    for (xmlNodePtr n = b->body->children; n; n = n->next) {
        xmlBufferPtr buf = xmlBufferCreate();
        xmlSaveCtxtPtr sc = buf ? xmlSaveToBuffer(buf, "UTF-8",
                                                  XML_SAVE_NO_DECL | XML_SAVE_XHTML |
                                                      XML_SAVE_FORMAT)
                                : NULL;
        if (!sc) {
            xmlBufferFree(buf);
            return aems_error_set(err, AEMS_ENOMEM, "report.html: out of memory");
        }
        long rc = xmlSaveTree(sc, n);
        xmlSaveClose(sc);
        if (rc < 0 || fwrite(xmlBufferContent(buf), 1, (size_t)xmlBufferLength(buf), out) !=
                          (size_t)xmlBufferLength(buf)) {
            xmlBufferFree(buf);
            return aems_error_set(err, AEMS_EIO, "report.html: cannot serialise the body");
        }
        xmlBufferFree(buf);
        fputc('\n', out);
    }
    return AEMS_OK;
}

/* Template block {{style}}: the embedded templates/report/style.css. */
static int write_style(FILE *out, void *user, aems_error *err)
{
    (void)user;
    const aems_embedded_file *css = aems_embedded_find("templates/report/style.css");
    if (!css)
        return aems_error_set(err, AEMS_ENOTFOUND, "templates/report/style.css is not built in");
    return fwrite(css->data, 1, css->size, out) == css->size
               ? AEMS_OK
               : aems_error_set(err, AEMS_EIO, "report.html: write failed");
}

int aems_report_html(const aems_pipeline_result *r, char **out, size_t *len, aems_error *err)
{
    rpt_table *t = calloc(RPT_COUNT, sizeof *t);
    xmlDocPtr doc = xmlNewDoc((const xmlChar *)"1.0");
    if (!t || !doc) {
        free(t);
        xmlFreeDoc(doc);
        return aems_error_set(err, AEMS_ENOMEM, "report.html: out of memory");
    }
    aems_report_tables(r, t);
    xmlNodePtr html = xmlNewNode(NULL, (const xmlChar *)"html");
    xmlDocSetRootElement(doc, html);
    xmlSetNs(html, xmlNewNs(html, (const xmlChar *)XHTML_NS, NULL));
    xmlNodePtr body = add(html, "body", NULL);
    char title[AEMS_DESIGN_TEXT_MAX + 32];
    snprintf(title, sizeof title, "aems report: %s", r->design.title);
    add(body, "h1", title);
    char src[AEMS_DESIGN_TEXT_MAX + 32];
    snprintf(src, sizeof src, "Design: %s", r->design.source);
    set(add(body, "p", src), "class", "source");
    char verdict[AEMS_ERROR_MSG_MAX + 32];
    snprintf(verdict, sizeof verdict, "Verdict: %s", r->verdict[0] ? r->verdict : "none");
    set(add(body, "div", verdict), "class", r->verdict_pass ? "verdict pass" : "verdict fail");
    for (int k = RPT_STAGES; k <= RPT_SWEEP; k++)
        table(body, &t[k]);
    sweep_maps(body, r);
    table(body, &t[RPT_TUNING]);
    table(body, &t[RPT_METRICS]);
    lms_plots(body, r);
    table(body, &t[RPT_MEMBERS]);
    if (r->stage[AEMS_STAGE_COLUMNS].state != AEMS_STAGE_DONE)
        missing(body, r, AEMS_STAGE_COLUMNS);
    for (int k = RPT_MATCHING; k <= RPT_MASS; k++) /* the tables after the members' */
        table(body, &t[k]);
    fe_layout(body, r, &t[RPT_LAYOUT]);
    table(body, &t[RPT_DECKS]);
    if (r->stage[AEMS_STAGE_DECKS].state != AEMS_STAGE_DONE) {
        add(body, "h2", "FE decks");
        missing(body, r, AEMS_STAGE_DECKS);
    }
    free(t);
    int rc = rpt_render_page(body, title, r->design.source, out, len, err);
    xmlFreeDoc(doc);
    return rc;
}

int rpt_render_page(xmlNodePtr body, const char *title, const char *source, char **out,
                    size_t *len, aems_error *err)
{
    /* the page: templates/report/report.html with the body built by the caller */
    int rc = AEMS_ENOMEM;
    aems_template_vars *v = aems_template_vars_new();
    char *etitle = escape(title), *esrc = escape(source);
    body_ctx bc = {body};
    if (v && etitle && esrc && !aems_template_set(v, "title", etitle) &&
        !aems_template_set(v, "source", esrc) &&
        !aems_template_set(v, "version", aems_version()) &&
        !aems_template_set_block(v, "style", write_style, NULL) &&
        !aems_template_set_block(v, "body", write_body, &bc))
        rc = rpt_render_buffer("report/report.html", v, out, len, err);
    else
        aems_error_set(err, AEMS_ENOMEM, "report.html: out of memory");
    xmlFree(etitle);
    xmlFree(esrc);
    aems_template_vars_free(v);
    return rc;
}

int rpt_render_buffer(const char *rel, const aems_template_vars *v, char **out, size_t *len,
                      aems_error *err)
{
    const char *page = strrchr(rel, '/') ? strrchr(rel, '/') + 1 : rel;
    char *buf = NULL;
    size_t n = 0;
    FILE *fp = open_memstream(&buf, &n);
    if (!fp)
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", page);
    int rc = aems_template_render_file(NULL, rel, v, fp, err);
    if (fclose(fp) != 0 && rc == AEMS_OK)
        rc = aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", page);
    if (rc != AEMS_OK) {
        free(buf);
        return rc;
    }
    *out = buf;
    *len = n;
    return AEMS_OK;
}

/* ---- fe_report.html: the FE run laid over the LMS (aems fe DIR, aems/feresults.h) ------- */

typedef struct fe_arrays {
    double *a[24];
    size_t n;
} fe_arrays;

/* v * s as a new array kept in `keep` (NULL on failure or an empty v). */
static const double *fe_scaled(fe_arrays *keep, const double *v, size_t n, double s)
{
    if (!v || !n || keep->n == sizeof keep->a / sizeof keep->a[0])
        return NULL;
    double *o = malloc(n * sizeof *o);
    if (!o)
        return NULL;
    for (size_t j = 0; j < n; j++)
        o[j] = v[j] * s;
    keep->a[keep->n++] = o;
    return o;
}

static void fe_series(aems_plot *p, const char *label, const double *x, const double *y,
                      size_t n, int dashed)
{
    if (x && y && n)
        series(p, label, x, y, n, dashed);
}

void rpt_num_cell(char *c, double v, const char *fmt)
{
    if (isfinite(v))
        snprintf(c, RPT_CELL, fmt, v);
    else
        snprintf(c, RPT_CELL, "-");
}

static void fe_tables(const aems_fe_results *r, rpt_table *t)
{
    const aems_fe_listing *l = &r->listing;
    rpt_table *s = &t[0];
    snprintf(s->id, sizeof s->id, "table-fe-solver");
    snprintf(s->title, sizeof s->title, "Solver run");
    s->n_cols = 2;
    snprintf(s->head[0], RPT_CELL, "item");
    snprintf(s->head[1], RPT_CELL, "value");
    char (*row)[RPT_CELL];
#define FE_ROW(name, ...)                                   \
    do {                                                    \
        row = s->cell[s->n_rows++];                         \
        snprintf(row[0], RPT_CELL, "%s", name);             \
        snprintf(row[1], RPT_CELL, __VA_ARGS__);            \
    } while (0)
    FE_ROW("solver", "%s", r->solver_name);
    FE_ROW("time history", "%.90s", r->th_file);
    FE_ROW("completed (Engine: NORMAL TERMINATION)", "%s", l->completed ? "yes" : "no");
    s->row_class[s->n_rows - 1] = l->completed ? 1 : 2;
    FE_ROW("Starter errors", "%d", l->starter_errors);
    s->row_class[s->n_rows - 1] = l->starter_errors == 0 ? 1 : 2;
    FE_ROW("Starter warnings", "%d", l->starter_warnings);
    for (size_t i = 0; i < l->n_warnings && s->n_rows + 6 < RPT_MAX_ROWS; i++)
        FE_ROW("  warning", "ID %d (x%d): %s", l->warnings[i].id, l->warnings[i].count,
               l->warnings[i].text);
    for (size_t i = 0; i < l->n_errors && s->n_rows + 6 < RPT_MAX_ROWS; i++)
        FE_ROW("  error", "ID %d (x%d): %s", l->errors[i].id, l->errors[i].count,
               l->errors[i].text);
    FE_ROW("wall time Starter + Engine (s)", "%.2f",
           (isfinite(l->starter_wall_s) ? l->starter_wall_s : 0) +
               (isfinite(l->engine_wall_s) ? l->engine_wall_s : 0));
    FE_ROW("Engine wall time per simulated ms (s)", "%.3g", r->wall_s_per_ms);
    FE_ROW("cycles", "%ld", l->cycles);
    FE_ROW("energy error at the last cycle (%)", "%.2f", 100.0 * l->energy_error_last);
    FE_ROW("(IE + KE) / KE0 at the end", "%.4f", r->energy_ratio_end_fe);
    FE_ROW("deck units", "%s", r->units);
#undef FE_ROW

    rpt_table *d = &t[1];
    snprintf(d->id, sizeof d->id, "table-fe-diff");
    snprintf(d->title, sizeof d->title, "FE against LMS (differences as measured)");
    d->n_cols = 6;
    const char *h[] = {"quantity", "unit", "FE", "LMS", "FE - LMS", "FE / LMS - 1 (%)"};
    for (size_t c = 0; c < 6; c++)
        snprintf(d->head[c], RPT_CELL, "%s", h[c]);
    for (size_t i = 0; i < r->n_diffs && d->n_rows < RPT_MAX_ROWS - 2; i++) {
        const aems_fe_diff *q = &r->diff[i];
        char (*c)[RPT_CELL] = d->cell[d->n_rows++];
        snprintf(c[0], RPT_CELL, "%s", q->quantity);
        snprintf(c[1], RPT_CELL, "%s", q->unit);
        rpt_num_cell(c[2], q->fe * q->scale, "%.4g");
        rpt_num_cell(c[3], q->lms * q->scale, "%.4g");
        rpt_num_cell(c[4], (q->fe - q->lms) * q->scale, "%.4g");
        rpt_num_cell(c[5], q->lms != 0 ? 100.0 * (q->fe - q->lms) / fabs(q->lms) : NAN, "%.1f");
    }
    char (*c)[RPT_CELL] = d->cell[d->n_rows++];
    snprintf(c[0], RPT_CELL, "crash mode");
    snprintf(c[2], RPT_CELL, "%s", r->crash_mode_fe);
    snprintf(c[3], RPT_CELL, "%s", r->crash_mode_lms[0] ? r->crash_mode_lms : "-");
    d->row_class[d->n_rows - 1] = strcmp(r->crash_mode_fe, r->crash_mode_lms) ? 2 : 1;
    c = d->cell[d->n_rows++];
    snprintf(c[0], RPT_CELL, "body reached the wall");
    snprintf(c[2], RPT_CELL, r->body_reached_wall_fe ? "yes, at %.1f ms" : "no",
             r->t_body_wall_s_fe * 1e3);
    snprintf(c[3], RPT_CELL, "no");
    d->row_class[d->n_rows - 1] = r->body_reached_wall_fe ? 2 : 1;

    rpt_table *m = &t[2];
    snprintf(m->id, sizeof m->id, "table-fe-members");
    snprintf(m->title, sizeof m->title, "Members in the FE run");
    m->n_cols = 6;
    const char *mh[] = {"member", "region", "energy (kJ)", "energy / region crush (kN)",
                        "mean section force (kN, secforc)", "Pm,dyn crush model (kN)"};
    for (size_t k = 0; k < 6; k++)
        snprintf(m->head[k], RPT_CELL, "%s", mh[k]);
    for (size_t i = 0; i < r->n_members && m->n_rows < RPT_MAX_ROWS; i++) {
        char (*mc)[RPT_CELL] = m->cell[m->n_rows++];
        snprintf(mc[0], RPT_CELL, "%s", r->member[i].name);
        snprintf(mc[1], RPT_CELL, "%d", r->member[i].region);
        rpt_num_cell(mc[2], r->member[i].energy_J_fe * 1e-3, "%.3f");
        rpt_num_cell(mc[3], r->member[i].mean_force_N_fe * 1e-3, "%.2f");
        rpt_num_cell(mc[4], r->member[i].section_force_mean_N_fe * 1e-3, "%.2f");
        rpt_num_cell(mc[5], r->member[i].pm_dynamic_N_crush * 1e-3, "%.2f");
    }
}

int aems_report_fe_html(const aems_fe_results *r, char **out, size_t *len, aems_error *err)
{
    rpt_table *t = calloc(3, sizeof *t);
    xmlDocPtr doc = xmlNewDoc((const xmlChar *)"1.0");
    if (!t || !doc) {
        free(t);
        xmlFreeDoc(doc);
        return aems_error_set(err, AEMS_ENOMEM, "fe_report.html: out of memory");
    }
    xmlNodePtr html = xmlNewNode(NULL, (const xmlChar *)"html");
    xmlDocSetRootElement(doc, html);
    xmlSetNs(html, xmlNewNs(html, (const xmlChar *)XHTML_NS, NULL));
    xmlNodePtr body = add(html, "body", NULL);
    char title[1200];
    snprintf(title, sizeof title, "aems fe: %s against the LMS", r->solver_name);
    add(body, "h1", title);
    char src[1200];
    snprintf(src, sizeof src, "Folder: %s", r->dir);
    set(add(body, "p", src), "class", "source");
    if (!r->has_lms)
        add(body, "p", "No summary.json in the folder: the LMS side is empty (aems run -o DIR "
                       "writes it).");
    if (r->note[0])
        add(body, "p", r->note);
    fe_tables(r, t);
    table(body, &t[1]);
    table(body, &t[0]);

    add(body, "h2", "FE (solid) over LMS (dashed) histories");
    xmlNodePtr div = add(body, "div", NULL);
    set(div, "class", "plots");
    fe_arrays k = {0};
    const aems_fe_hist *h = &r->fe;
    const aems_lms_hist *l = &r->lms;
    const double *tf = fe_scaled(&k, h->t, h->n, 1e3), *tl = fe_scaled(&k, l->t, l->n, 1e3);
    aems_plot p;
    p = (aems_plot){.id = "plot-fe-crush", .title = "Crush of each region",
                    .xlabel = "time t (ms)", .ylabel = "crush δ (mm)"};
    fe_series(&p, "FE region 1", tf, fe_scaled(&k, h->crush1, h->n, 1e3), h->n, 0);
    fe_series(&p, "FE region 2", tf, fe_scaled(&k, h->crush2, h->n, 1e3), h->n, 0);
    fe_series(&p, "LMS δ1", tl, fe_scaled(&k, l->d1, l->n, 1e3), l->n, 1);
    fe_series(&p, "LMS δ2", tl, fe_scaled(&k, l->d2, l->n, 1e3), l->n, 1);
    plot(div, &p);
    p = (aems_plot){.id = "plot-fe-energy", .title = "Energy absorbed per region",
                    .xlabel = "time t (ms)", .ylabel = "energy (kJ)"};
    fe_series(&p, "FE region 1 (IE)", tf, fe_scaled(&k, h->e1, h->n, 1e-3), h->n, 0);
    fe_series(&p, "FE region 2 (IE)", tf, fe_scaled(&k, h->e2, h->n, 1e-3), h->n, 0);
    fe_series(&p, "LMS work k1", tl, fe_scaled(&k, l->work1, l->n, 1e-3), l->n, 1);
    fe_series(&p, "LMS work k2", tl, fe_scaled(&k, l->work2, l->n, 1e-3), l->n, 1);
    plot(div, &p);
    p = (aems_plot){.id = "plot-fe-wall", .title = "Wall force", .xlabel = "time t (ms)",
                    .ylabel = "force (kN)"};
    fe_series(&p, "FE rigid wall", tf, fe_scaled(&k, h->wall_force, h->n, 1e-3), h->n, 0);
    fe_series(&p, "LMS k2 force", tl, fe_scaled(&k, l->f2, l->n, 1e-3), l->n, 1);
    plot(div, &p);
    p = (aems_plot){.id = "plot-fe-decel", .title = "Payload deceleration",
                    .xlabel = "time t (ms)", .ylabel = "deceleration (g)"};
    fe_series(&p, "FE body (raw, dv/dt)", tf, h->decel_raw, h->n, 0);
    fe_series(&p, "FE body (CFC 60)", tf, h->decel_cfc, h->n, 0);
    fe_series(&p, "LMS payload (raw)", tl, l->decel, l->n, 1);
    plot(div, &p);
    table(body, &t[2]);
    free(t);
    int rc = rpt_render_page(body, title, r->dir, out, len, err);
    for (size_t i = 0; i < k.n; i++)
        free(k.a[i]);
    xmlFreeDoc(doc);
    return rc;
}
