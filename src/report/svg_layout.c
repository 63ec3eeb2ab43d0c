/* svg_layout.c — the FE layout picture of the report (issue 14 item 5): three orthographic
 * views of the shell mesh the decks carry — top (x–y), side (x–z), front (y–z), one scale
 * for all so that lengths compare, the side and front views on one z row (third-angle) —
 * each part in its own colour with a legend of part ids. Everything comes from the mesh
 * stage's public API (aems/mesh.h): each part's extent is the range of its nodes'
 * coordinates, the grid lines are its element rows and the node positions of its section. */
#include "aems/mesh.h"
#include "svg_plot.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define LW 1040.0   /* picture width (px) */
#define L_ML 64.0   /* left margin: tick labels */
#define L_GAP 72.0  /* between the two columns of views */
#define L_LEG 190.0 /* the legend column */
#define L_MT 54.0   /* top: title and the view's title */
#define L_ROW 62.0  /* between the rows: tick labels, axis label, the next view's title */
#define L_MB 46.0
#define L_HMAX 640.0

static const char *const part_palette[12] = {
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
    "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#393b79", "#637939"};

const char *aems_svg_part_colour(int pid)
{
    return part_palette[(size_t)((pid > 0 ? pid : 1) - 1) % 12];
}

void aems_svg_part_extent(const struct aems_mesh *m, const aems_mesh_part *p, double lo[3],
                          double hi[3])
{
    for (int a = 0; a < 3; a++) {
        lo[a] = INFINITY;
        hi[a] = -INFINITY;
    }
    for (long k = 0; k < p->node_count; k++) {
        long id;
        double xyz[3];
        aems_mesh_part_node(m, p, k, &id, xyz);
        for (int a = 0; a < 3; a++) {
            lo[a] = fmin(lo[a], xyz[a]);
            hi[a] = fmax(hi[a], xyz[a]);
        }
    }
}

void aems_svg_mesh_extent(const struct aems_mesh *m, double lo[3], double hi[3])
{
    for (int a = 0; a < 3; a++) {
        lo[a] = INFINITY;
        hi[a] = -INFINITY;
    }
    for (size_t i = 0; i < aems_mesh_part_count(m); i++) {
        double plo[3], phi[3];
        aems_svg_part_extent(m, aems_mesh_part_get(m, i), plo, phi);
        for (int a = 0; a < 3; a++) {
            lo[a] = fmin(lo[a], plo[a]);
            hi[a] = fmax(hi[a], phi[a]);
        }
    }
}

const struct aems_mesh_part *aems_svg_part_in_order(const struct aems_mesh *m, size_t k)
{
    size_t np = aems_mesh_part_count(m), seen = 0;
    for (int pass = 0; pass < 2; pass++)
        for (size_t i = 0; i < np; i++) {
            const aems_mesh_part *p = aems_mesh_part_get(m, i);
            if ((p->kind == AEMS_PART_BUMPER) == (pass == 0) && seen++ == k)
                return p;
        }
    return NULL;
}

/* One view: the pixel box of the data range [u0, u1] x [v0, v1] (axes a_u, a_v of x, y, z),
 * v drawn upwards. */
typedef struct view {
    int au, av;
    double u0, u1, v0, v1;
    double px0, py0, s; /* top-left pixel of the box, px per m */
} view;

static double vx(const view *w, double u) { return w->px0 + (u - w->u0) * w->s; }
static double vy(const view *w, double v) { return w->py0 + (w->v1 - v) * w->s; }

/* a line of the given width */
static void line(xmlNodePtr g, double x1, double y1, double x2, double y2, const char *stroke,
                 const char *width)
{
    svg_attr(svg_line(g, x1, y1, x2, y2, stroke), "stroke-width", width);
}

/* Every how many ticks (n values tv, in mm, at px_per_mm) one is labelled, so that labels
 * stand at least min_px apart: 1, 2, 5 or 10. */
static size_t tick_thinning(const double *tv, size_t n, double px_per_mm, double min_px)
{
    if (n < 2)
        return 1;
    double gap = (tv[1] - tv[0]) * px_per_mm;
    static const size_t k[] = {1, 2, 5, 10, 20, 50};
    for (size_t i = 0; i < sizeof k / sizeof k[0]; i++)
        if (gap * (double)k[i] >= min_px)
            return k[i];
    return 100;
}

/* Tick k is kept when it is a multiple of `every` steps (so that 0 stays labelled). */
static int keep_tick(const double *tv, size_t n, size_t k, size_t every)
{
    if (every <= 1 || n < 2)
        return 1;
    double step = tv[1] - tv[0];
    long q = lround(tv[k] / step);
    return q % (long)every == 0;
}

/* The frame, the ticks in mm and the axis names of a view. */
static void view_axes(xmlNodePtr svg, const view *w, const char *title, const char *ulabel,
                      const char *vlabel)
{
    static const char *const axis_name[3] = {"x", "y", "z"};
    xmlNodePtr g = svg_el(svg, "g");
    svg_attr(g, "class", "axes");
    double pw = (w->u1 - w->u0) * w->s, ph = (w->v1 - w->v0) * w->s;
    xmlNodePtr box = svg_rect(g, w->px0, w->py0, pw, ph);
    svg_attr(box, "fill", "none");
    svg_attr(box, "stroke", "#444");
    svg_text(g, w->px0, w->py0 - 8, NULL, "view-title", title);
    double tv[24];
    char lab[24][32];
    size_t n = svg_axis_ticks(w->u0 * 1e3, w->u1 * 1e3, tv, lab, 24);
    size_t every = tick_thinning(tv, n, w->s / 1e3, 40.0);
    for (size_t k = 0; k < n; k++) {
        if (!keep_tick(tv, n, k, every))
            continue;
        double px = vx(w, tv[k] / 1e3);
        line(g, px, w->py0 + ph, px, w->py0 + ph + 4, "#444", "1");
        svg_text(g, px, w->py0 + ph + 16, "middle", "tick", lab[k]);
    }
    n = svg_axis_ticks(w->v0 * 1e3, w->v1 * 1e3, tv, lab, 24);
    every = tick_thinning(tv, n, w->s / 1e3, 16.0);
    for (size_t k = 0; k < n; k++) {
        if (!keep_tick(tv, n, k, every))
            continue;
        double py = vy(w, tv[k] / 1e3);
        line(g, w->px0 - 4, py, w->px0, py, "#444", "1");
        svg_text(g, w->px0 - 6, py + 4, "end", "tick", lab[k]);
    }
    char name[64];
    snprintf(name, sizeof name, "%s (mm)", ulabel ? ulabel : axis_name[w->au]);
    svg_text(g, w->px0 + pw / 2, w->py0 + ph + 32, "middle", "axis-label", name);
    snprintf(name, sizeof name, "%s (mm)", vlabel ? vlabel : axis_name[w->av]);
    xmlNodePtr yl = svg_text(g, w->px0 - 44, w->py0 + ph / 2, "middle", "axis-label", name);
    char tr[64];
    snprintf(tr, sizeof tr, "rotate(-90 %.2f %.2f)", w->px0 - 44, w->py0 + ph / 2);
    svg_attr(yl, "transform", tr);
}

/* Part p in view w: its extent filled in its colour, and its mesh: for a member the element
 * rows (rings across x) and the section's node lines along x in the top and side views, the
 * section outline with its nodes in the front view; the bumper plate as drawn. */
static void view_part(xmlNodePtr svg, const aems_mesh *m, const aems_mesh_part *p,
                      const view *w, const char *view_name, const double lo[3],
                      const double hi[3])
{
    const char *col = aems_svg_part_colour(p->id);
    xmlNodePtr g = svg_el(svg, "g");
    svg_attr(g, "class", "part");
    svg_attrf(g, "data-pid", "%.0f", (double)p->id);
    svg_attr(g, "data-view", view_name);
    double x0 = vx(w, lo[w->au]), x1 = vx(w, hi[w->au]);
    double y0 = vy(w, hi[w->av]), y1 = vy(w, lo[w->av]);
    /* a plate seen edge-on is a line: at least 2.5 px wide */
    if (x1 - x0 < 2.5) {
        double c = (x0 + x1) / 2;
        x0 = c - 1.25;
        x1 = c + 1.25;
    }
    if (y1 - y0 < 2.5) {
        double c = (y0 + y1) / 2;
        y0 = c - 1.25;
        y1 = c + 1.25;
    }
    xmlNodePtr r = svg_rect(g, x0, y0, x1 - x0, y1 - y0);
    svg_attr(r, "class", "part-extent");
    svg_attr(r, "fill", col);
    svg_attr(r, "fill-opacity", p->kind == AEMS_PART_BUMPER ? "0.5" : "0.3");
    svg_attr(r, "stroke", col);
    svg_attr(r, "stroke-width", "1.5");
    xmlNodePtr t = svg_el(r, "title");
    if (t) {
        char tip[3 * AEMS_NAME_MAX];
        snprintf(tip, sizeof tip, "part %d: %s, t %.2f mm", p->id, p->label,
                 p->thickness_m * 1e3);
        xmlNodeAddContent(t, (const xmlChar *)tip);
    }
    if (p->kind != AEMS_PART_MEMBER || p->n_rows < 1)
        return;
    int along_x = w->au == 0; /* top and side views */
    if (along_x) {
        /* the rings: one line across the tube at each element row's end, if they stay apart */
        double step_px = (x1 - x0) / p->n_rows;
        if (step_px >= 2.0)
            for (int k = 1; k < p->n_rows; k++) {
                double px = x0 + step_px * k;
                line(g, px, y0, px, y1, col, "0.6");
            }
        /* the node lines along x: the nodes of ring 0 seen in this view */
        double prev = -1e9;
        double v[2 * 64];
        int nv = 0;
        for (int j = 0; j < p->n_circ && nv < (int)(sizeof v / sizeof v[0]); j++) {
            double xyz[3];
            aems_mesh_node_xyz(m, aems_mesh_ring_node(m, p, 0, j), xyz);
            v[nv++] = vy(w, xyz[w->av]);
        }
        /* sort the few values, draw each distinct one */
        for (int a = 1; a < nv; a++)
            for (int b = a; b > 0 && v[b - 1] > v[b]; b--) {
                double tmp = v[b];
                v[b] = v[b - 1];
                v[b - 1] = tmp;
            }
        for (int a = 0; a < nv; a++) {
            if (v[a] - prev < 2.0)
                continue;
            line(g, x0, v[a], x1, v[a], col, "0.6");
            prev = v[a];
        }
    } else {
        /* front view: the nodes of the section (ring 0) */
        for (int j = 0; j < p->n_circ; j++) {
            double xyz[3];
            aems_mesh_node_xyz(m, aems_mesh_ring_node(m, p, 0, j), xyz);
            xmlNodePtr c = svg_el(g, "circle");
            svg_attr(c, "class", "node");
            svg_attrf(c, "cx", "%.2f", vx(w, xyz[w->au]));
            svg_attrf(c, "cy", "%.2f", vy(w, xyz[w->av]));
            svg_attr(c, "r", "1.2");
            svg_attr(c, "fill", col);
        }
    }
}

xmlNodePtr aems_svg_fe_layout(const struct aems_mesh *m, const char *id)
{
    size_t np = aems_mesh_part_count(m);
    double lo[3], hi[3];
    aems_svg_mesh_extent(m, lo, hi);
    double span[3];
    for (int a = 0; a < 3; a++) {
        if (!isfinite(lo[a]) || !isfinite(hi[a])) {
            lo[a] = 0;
            hi[a] = 1;
        }
        double d = hi[a] - lo[a], pad = 0.05 * fmax(d, 0.02);
        lo[a] -= pad;
        hi[a] += pad;
        span[a] = hi[a] - lo[a];
    }
    /* one scale: the x and y widths side by side, the y and z heights stacked */
    double s = fmin((LW - L_ML - L_GAP - L_LEG) / (span[0] + span[1]),
                    (L_HMAX - L_MT - L_ROW - L_MB) / (span[1] + span[2]));
    double h = L_MT + s * (span[1] + span[2]) + L_ROW + L_MB;
    xmlNodePtr svg = svg_root_sized(id, "layout", "FE layout: the shell mesh of the decks",
                                    LW, ceil(h));
    if (!svg)
        return NULL;
    view top = {0, 1, lo[0], hi[0], lo[1], hi[1], L_ML, L_MT, s};
    view side = {0, 2, lo[0], hi[0], lo[2], hi[2], L_ML, L_MT + s * span[1] + L_ROW, s};
    view front = {1, 2, lo[1], hi[1], lo[2], hi[2], L_ML + s * span[0] + L_GAP, side.py0, s};
    view_axes(svg, &top, "top view (x–y, from above)", NULL, NULL);
    view_axes(svg, &side, "side view (x–z, from −y)", NULL, NULL);
    view_axes(svg, &front, "end view (y–z, to the wall)", NULL, NULL);
    for (size_t i = 0; i < np; i++) {
        const aems_mesh_part *p = aems_svg_part_in_order(m, i);
        double plo[3], phi[3];
        aems_svg_part_extent(m, p, plo, phi);
        view_part(svg, m, p, &top, "top", plo, phi);
        view_part(svg, m, p, &side, "side", plo, phi);
        view_part(svg, m, p, &front, "front", plo, phi);
    }
    /* the wall plane x = 0 when it is in the picture */
    if (lo[0] <= 0.0 && hi[0] >= 0.0) {
        const view *vs[2] = {&top, &side};
        for (int k = 0; k < 2; k++) {
            xmlNodePtr l = svg_line(svg, vx(vs[k], 0.0), vy(vs[k], vs[k]->v1), vx(vs[k], 0.0),
                                    vy(vs[k], vs[k]->v0), "#000");
            svg_attr(l, "class", "wall");
            svg_attr(l, "stroke-width", "3");
        }
        svg_text(svg, vx(&top, 0.0) + 4, top.py0 + 12, NULL, "legend", "wall");
    }
    /* the legend: part id, label, thickness */
    double lx = LW - L_LEG + 12, ly = L_MT;
    svg_text(svg, lx, ly, NULL, "legend", "part (PID, label)");
    size_t fit = (size_t)fmax(1.0, floor((h - ly - 40) / 18.0));
    for (size_t i = 0; i < np; i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        double y = ly + 14 + 18.0 * (double)i;
        if (i + 1 == fit && np > fit) {
            char more[64];
            snprintf(more, sizeof more, "... %zu more (the table below)", np - i);
            svg_text(svg, lx, y, NULL, "legend", more);
            break;
        }
        xmlNodePtr r = svg_rect(svg, lx, y - 10, 12, 12);
        svg_attr(r, "class", "legend");
        svg_attrf(r, "data-pid", "%.0f", (double)p->id);
        svg_attr(r, "fill", aems_svg_part_colour(p->id));
        char lab[2 * AEMS_NAME_MAX + 16];
        snprintf(lab, sizeof lab, "%d %.40s", p->id, p->label);
        svg_text(svg, lx + 18, y, NULL, "legend", lab);
    }
    return svg;
}
