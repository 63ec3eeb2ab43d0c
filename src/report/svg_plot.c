/* svg_plot.c — inline SVG line plots and grid maps through libxml2's tree API (xmlNewNode,
 * xmlNewProp, xmlAddChild): no string-built markup, so every label is escaped by libxml2.
 * Numbers in attributes use fixed formats ("%.2f" for coordinates, "%g" for tick labels). */
#include "svg_plot.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define W 640.0
#define H 360.0
#define ML 72.0  /* margins: left, right, top, bottom */
#define MR 16.0
#define MT 32.0
#define MB 52.0

static const char *const palette[AEMS_PLOT_MAX_SERIES] = {
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};

xmlNodePtr svg_el(xmlNodePtr parent, const char *name)
{
    xmlNodePtr n = xmlNewNode(NULL, (const xmlChar *)name);
    if (n && parent)
        xmlAddChild(parent, n);
    return n;
}

void svg_attr(xmlNodePtr n, const char *name, const char *value)
{
    if (n)
        xmlNewProp(n, (const xmlChar *)name, (const xmlChar *)value);
}

void svg_attrf(xmlNodePtr n, const char *name, const char *fmt, double v)
{
    char buf[64];
    snprintf(buf, sizeof buf, fmt, v);
    svg_attr(n, name, buf);
}

xmlNodePtr svg_line(xmlNodePtr parent, double x1, double y1, double x2, double y2,
                    const char *stroke)
{
    xmlNodePtr l = svg_el(parent, "line");
    svg_attrf(l, "x1", "%.2f", x1);
    svg_attrf(l, "x2", "%.2f", x2);
    svg_attrf(l, "y1", "%.2f", y1);
    svg_attrf(l, "y2", "%.2f", y2);
    svg_attr(l, "stroke", stroke);
    return l;
}

xmlNodePtr svg_rect(xmlNodePtr parent, double x, double y, double w, double h)
{
    xmlNodePtr r = svg_el(parent, "rect");
    svg_attrf(r, "x", "%.2f", x);
    svg_attrf(r, "y", "%.2f", y);
    svg_attrf(r, "width", "%.2f", w);
    svg_attrf(r, "height", "%.2f", h);
    return r;
}

xmlNodePtr svg_text(xmlNodePtr parent, double x, double y, const char *anchor,
                    const char *cls, const char *s)
{
    xmlNodePtr t = svg_el(parent, "text");
    svg_attrf(t, "x", "%.2f", x);
    svg_attrf(t, "y", "%.2f", y);
    if (anchor)
        svg_attr(t, "text-anchor", anchor);
    if (cls)
        svg_attr(t, "class", cls);
    if (t)
        xmlNodeAddContent(t, (const xmlChar *)s);
    return t;
}

xmlNodePtr svg_root_sized(const char *id, const char *cls, const char *title, double w,
                          double h)
{
    xmlNodePtr svg = xmlNewNode(NULL, (const xmlChar *)"svg");
    if (!svg)
        return NULL;
    xmlNsPtr ns = xmlNewNs(svg, (const xmlChar *)"http://www.w3.org/2000/svg", NULL);
    xmlSetNs(svg, ns);
    svg_attr(svg, "id", id);
    svg_attr(svg, "class", cls);
    svg_attrf(svg, "width", "%.0f", w);
    svg_attrf(svg, "height", "%.0f", h);
    char vb[64];
    snprintf(vb, sizeof vb, "0 0 %.0f %.0f", w, h);
    svg_attr(svg, "viewBox", vb);
    svg_attr(svg, "role", "img");
    xmlNodePtr t = svg_el(svg, "title");
    if (t)
        xmlNodeAddContent(t, (const xmlChar *)title);
    svg_text(svg, w / 2, 20, "middle", "plot-title", title);
    return svg;
}

static xmlNodePtr svg_root(const char *id, const char *cls, const char *title)
{
    return svg_root_sized(id, cls, title, W, H);
}

/* A "nice" tick step for a range: 1, 2 or 5 times a power of ten, about 5 ticks. */
static double tick_step(double lo, double hi)
{
    double half = hi / 2 - lo / 2; /* halves: hi - lo overflows for -1e308 .. 1e308 */
    if (!(half > 0) || !isfinite(half))
        return 1.0;
    double raw = half / 2.5; /* (hi - lo) / 5, the same double when hi - lo is finite */
    double p = pow(10.0, floor(log10(raw)));
    double f = raw / p;
    return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * p;
}

/* Widen [*lo, *hi] around its middle by d each side, staying finite (near DBL_MAX the side
 * that would overflow is kept and the other moves twice as far). */
static void widen(double *lo, double *hi, double d)
{
    double l = *lo - d, h = *hi + d;
    if (!isfinite(h)) {
        h = *hi;
        l = *lo - 2 * d;
    } else if (!isfinite(l)) {
        l = *lo;
        h = *hi + 2 * d;
    }
    *lo = l;
    *hi = h;
}

/* A usable axis range: finite, lo < hi and the difference resolvable by doubles (a range of
 * one value, 1e17 ± 0.5 or NaN is widened by 10 % of the value, or set to 0..1). */
static void usable_range(double *lo, double *hi)
{
    if (!isfinite(*lo) || !isfinite(*hi) || *hi < *lo) {
        *lo = 0;
        *hi = 1;
    }
    if (*hi - *lo < 1e-12 * (fabs(*hi) + fabs(*lo)) || *hi == *lo ||
        !(*hi / 2 - *lo / 2 >= DBL_MIN)) { /* (a subnormal range halves to 0) */
        double d = 0.1 * fmax(fabs(*hi), fabs(*lo));
        widen(lo, hi, d >= DBL_MIN ? d : 1.0);
    }
}

static void nice_range(double *lo, double *hi)
{
    usable_range(lo, hi);
    double s = tick_step(*lo, *hi);
    double l = floor(*lo / s + 1e-9) * s, h = ceil(*hi / s - 1e-9) * s;
    if (isfinite(l) && isfinite(h) && l < h) {
        *lo = l;
        *hi = h;
    }
}

#define TICKS_MAX 24
/* The tick values of [lo, hi] (multiples of the step, each a distinct double), at most
 * TICKS_MAX of them: a counted loop, never `v += step` (a step below the spacing of doubles
 * at v would never end). A range the step cannot divide gets its two ends. */
static size_t ticks(double lo, double hi, double step, double *v)
{
    double k0 = ceil(lo / step - 1e-9), k1 = floor(hi / step + 1e-9);
    size_t n = 0;
    if (step > 0 && isfinite(k0) && isfinite(k1) && k1 >= k0 && k1 - k0 < TICKS_MAX)
        for (int i = 0; i <= (int)(k1 - k0); i++) {
            double t = (k0 + i) * step;
            if (n == 0 || t > v[n - 1])
                v[n++] = t;
        }
    if (n < 2) {
        v[0] = lo;
        v[1] = hi;
        n = hi > lo ? 2 : 1;
    }
    return n;
}

/* tick label: %g of the value rounded to the step, no "-0" */
static void tick_label(double v, double step, char *buf, size_t n)
{
    double r = round(v / step) * step;
    if (fabs(r) < 1e-12 * step)
        r = 0.0;
    snprintf(buf, n, "%.6g", r);
}

typedef struct frame {
    double x0, x1, y0, y1; /* data range */
    double px0, px1, py0, py1; /* pixel box */
} frame;

static double fx(const frame *f, double x)
{
    /* in halves, so that no difference of finite doubles overflows (same ratio) */
    return f->px0 + (x / 2 - f->x0 / 2) / (f->x1 / 2 - f->x0 / 2) * (f->px1 - f->px0);
}

static double fy(const frame *f, double y)
{
    return f->py1 - (y / 2 - f->y0 / 2) / (f->y1 / 2 - f->y0 / 2) * (f->py1 - f->py0);
}

/* Axes box, ticks, grid lines and the two axis labels. */
static void axes(xmlNodePtr svg, const frame *f, const char *xlabel, const char *ylabel,
                 int grid)
{
    xmlNodePtr g = svg_el(svg, "g");
    svg_attr(g, "class", "axes");
    xmlNodePtr box = svg_rect(g, f->px0, f->py0, f->px1 - f->px0, f->py1 - f->py0);
    svg_attr(box, "fill", "none");
    svg_attr(box, "stroke", "#444");
    char lab[64];
    double sx = tick_step(f->x0, f->x1), tv[TICKS_MAX];
    size_t nt = ticks(f->x0, f->x1, sx, tv);
    for (size_t k = 0; k < nt; k++) {
        double v = tv[k];
        double px = fx(f, v);
        if (grid)
            svg_line(g, px, f->py0, px, f->py1, "#ddd");
        tick_label(v, sx, lab, sizeof lab);
        svg_text(g, px, f->py1 + 16, "middle", "tick", lab);
    }
    double sy = tick_step(f->y0, f->y1);
    nt = ticks(f->y0, f->y1, sy, tv);
    for (size_t k = 0; k < nt; k++) {
        double v = tv[k];
        double py = fy(f, v);
        if (grid)
            svg_line(g, f->px0, py, f->px1, py, "#ddd");
        tick_label(v, sy, lab, sizeof lab);
        svg_text(g, f->px0 - 6, py + 4, "end", "tick", lab);
    }
    svg_text(g, (f->px0 + f->px1) / 2, H - 12, "middle", "axis-label", xlabel);
    xmlNodePtr yl = svg_text(g, 16, (f->py0 + f->py1) / 2, "middle", "axis-label", ylabel);
    char tr[64];
    snprintf(tr, sizeof tr, "rotate(-90 16 %.2f)", (f->py0 + f->py1) / 2);
    svg_attr(yl, "transform", tr);
}

/* Width in px of a legend label at 11 px DejaVu Sans: 7 px a character (its widest common
 * glyphs; a UTF-8 continuation byte is not a character). */
static double label_width(const char *s)
{
    double n = 0;
    for (const unsigned char *c = (const unsigned char *)s; c && *c; c++)
        n += (*c & 0xC0) != 0x80;
    return 7.0 * n;
}

/* Where the legend box goes: the corner of the plot area (top right, top left, bottom
 * right, bottom left, in that order of preference) that covers the fewest points of the
 * curves and limit lines, so that the legend hides no data where it can avoid it
 * (issue 14 item 4). The box is as wide as the longest label. */
static size_t legend_place(const aems_plot *p, const frame *f, double *bx, double *by,
                           double *bw, double *bh)
{
    double wmax = 0;
    for (size_t s = 0; s < p->n_series; s++)
        wmax = fmax(wmax, label_width(p->series[s].label));
    *bw = 36 + wmax;
    *bh = 16.0 * (double)p->n_series + 6;
    const double pad = 4;
    double cx[4] = {f->px1 - pad - *bw, f->px0 + pad, f->px1 - pad - *bw, f->px0 + pad};
    double cy[4] = {f->py0 + 2, f->py0 + 2, f->py1 - pad - *bh, f->py1 - pad - *bh};
    size_t best = 0, best_hits = SIZE_MAX;
    for (size_t c = 0; c < 4; c++) {
        size_t hits = 0;
        for (size_t s = 0; s < p->n_series; s++)
            for (size_t i = 0; i < p->series[s].n; i++) {
                double x = p->series[s].x[i], y = p->series[s].y[i];
                if (!isfinite(x) || !isfinite(y))
                    continue;
                double px = fx(f, x), py = fy(f, y);
                hits += px >= cx[c] && px <= cx[c] + *bw && py >= cy[c] && py <= cy[c] + *bh;
            }
        for (size_t h = 0; h < p->n_hlines; h++) {
            double py = fy(f, p->hline[h].y);
            hits += 1000 * (py >= cy[c] && py <= cy[c] + *bh); /* a limit line is a curve too */
        }
        if (hits < best_hits) {
            best_hits = hits;
            best = c;
        }
    }
    *bx = cx[best];
    *by = cy[best];
    return best_hits;
}

xmlNodePtr aems_svg_line_plot(const aems_plot *p)
{
    xmlNodePtr svg = svg_root(p->id, "plot", p->title);
    if (!svg)
        return NULL;
    frame f = {INFINITY, -INFINITY, INFINITY, -INFINITY, ML, W - MR, MT, H - MB};
    for (size_t s = 0; s < p->n_series; s++)
        for (size_t i = 0; i < p->series[s].n; i++) {
            double x = p->series[s].x[i], y = p->series[s].y[i];
            if (!isfinite(x) || !isfinite(y))
                continue;
            f.x0 = fmin(f.x0, x);
            f.x1 = fmax(f.x1, x);
            f.y0 = fmin(f.y0, y);
            f.y1 = fmax(f.y1, y);
        }
    for (size_t h = 0; h < p->n_hlines; h++) {
        f.y0 = fmin(f.y0, p->hline[h].y);
        f.y1 = fmax(f.y1, p->hline[h].y);
    }
    if (!isfinite(f.x0)) {
        f.x0 = 0;
        f.x1 = 1;
    }
    if (f.x1 <= f.x0)
        f.x1 = f.x0 + 1;
    usable_range(&f.x0, &f.x1); /* 1e17 + 1 is 1e17 */
    nice_range(&f.y0, &f.y1);
    double bx, by, bw, bh;
    if (legend_place(p, &f, &bx, &by, &bw, &bh) > 0) {
        /* every corner covers data: raise the top of the axis by the legend's height, so
         * that the band above the curves holds it */
        double span = f.y1 - f.y0, room = (f.py1 - f.py0) - bh - 8;
        if (room > 0.25 * (f.py1 - f.py0))
            f.y1 = f.y0 + span * (f.py1 - f.py0) / room;
        nice_range(&f.y0, &f.y1);
        legend_place(p, &f, &bx, &by, &bw, &bh);
    }
    axes(svg, &f, p->xlabel, p->ylabel, 1);
    xmlNodePtr legend_box = NULL;
    for (size_t s = 0; s < p->n_series; s++) {
        const aems_plot_series *se = &p->series[s];
        /* the path text: "M x y L x y ...", points closer than 0.25 px merged */
        size_t cap = 32 + se->n * 32, len = 0;
        char *d = xmlMalloc(cap);
        if (!d)
            break;
        d[0] = '\0';
        double lastx = -1e9, lasty = -1e9;
        int pen = 0;
        for (size_t i = 0; i < se->n; i++) {
            double x = se->x[i], y = se->y[i];
            if (!isfinite(x) || !isfinite(y)) {
                pen = 0;
                continue;
            }
            double px = fx(&f, x), py = fy(&f, y);
            if (pen && fabs(px - lastx) < 0.25 && fabs(py - lasty) < 0.25 && i + 1 < se->n)
                continue;
            if (len + 40 >= cap)
                break;
            len += (size_t)snprintf(d + len, cap - len, "%s%.2f %.2f", pen ? " L" : (len ? " M" : "M"),
                                    px, py);
            pen = 1;
            lastx = px;
            lasty = py;
        }
        xmlNodePtr path = svg_el(svg, "path");
        svg_attr(path, "class", "series");
        svg_attr(path, "data-series", se->label);
        svg_attr(path, "d", d);
        svg_attr(path, "fill", "none");
        svg_attr(path, "stroke", palette[s % AEMS_PLOT_MAX_SERIES]);
        svg_attr(path, "stroke-width", "1.5");
        if (se->dashed)
            svg_attr(path, "stroke-dasharray", "6 3");
        xmlFree(d);
        /* legend entry, on a white box drawn once (after the first series' path, so that
         * every later series and the box stay above the curves drawn before) */
        if (!legend_box) {
            legend_box = svg_el(svg, "rect");
            svg_attr(legend_box, "class", "legend-box");
            svg_attrf(legend_box, "x", "%.2f", bx);
            svg_attrf(legend_box, "y", "%.2f", by);
            svg_attrf(legend_box, "width", "%.2f", bw);
            svg_attrf(legend_box, "height", "%.2f", bh);
            svg_attr(legend_box, "fill", "#ffffff");
            svg_attr(legend_box, "fill-opacity", "0.85");
        }
        double ly = by + 12 + 16.0 * (double)s;
        xmlNodePtr l = svg_el(svg, "line");
        svg_attr(l, "class", "legend");
        svg_attrf(l, "x1", "%.2f", bx + 6);
        svg_attrf(l, "x2", "%.2f", bx + 26);
        svg_attrf(l, "y1", "%.2f", ly - 4);
        svg_attrf(l, "y2", "%.2f", ly - 4);
        svg_attr(l, "stroke", palette[s % AEMS_PLOT_MAX_SERIES]);
        svg_attr(l, "stroke-width", "2");
        if (se->dashed)
            svg_attr(l, "stroke-dasharray", "6 3");
        svg_text(svg, bx + 31, ly, NULL, "legend", se->label);
    }
    for (size_t h = 0; h < p->n_hlines; h++) {
        double py = fy(&f, p->hline[h].y);
        xmlNodePtr l = svg_el(svg, "line");
        svg_attr(l, "class", "limit");
        svg_attrf(l, "x1", "%.2f", f.px0);
        svg_attrf(l, "x2", "%.2f", f.px1);
        svg_attrf(l, "y1", "%.2f", py);
        svg_attrf(l, "y2", "%.2f", py);
        svg_attr(l, "stroke", "#000");
        svg_attr(l, "stroke-dasharray", "4 4");
        svg_text(svg, f.px0 + 6, py - 4, NULL, "limit-label", p->hline[h].label);
    }
    return svg;
}

/* The map's colour scale: viridis (matplotlib's perceptually uniform map, van der Walt and
 * Smith 2015) through its values at t = 0, 1/8, .. 1, linearly between them. Its lightness
 * rises monotonically from dark violet to yellow, so equal steps of value look like equal
 * steps and no band of the map looks like a ridge (the old blue-yellow-red ramp peaked in
 * lightness at its middle: a false ridge at mid values). test_report_svg checks the
 * monotone lightness. */
void aems_svg_colour(double t, char *buf, size_t n)
{
    static const unsigned char v[9][3] = {
        {0x44, 0x01, 0x54}, {0x47, 0x2d, 0x7b}, {0x3b, 0x52, 0x8b}, {0x2c, 0x72, 0x8e},
        {0x21, 0x91, 0x8c}, {0x28, 0xae, 0x80}, {0x5e, 0xc9, 0x62}, {0xad, 0xdc, 0x30},
        {0xfd, 0xe7, 0x25}};
    t = isfinite(t) ? fmin(1.0, fmax(0.0, t)) : 0.0;
    double u = t * 8.0;
    int k = (int)floor(u);
    if (k > 7)
        k = 7;
    double w = u - k;
    int c[3];
    for (int i = 0; i < 3; i++)
        c[i] = (int)lround(v[k][i] + w * (v[k + 1][i] - v[k][i]));
    snprintf(buf, n, "#%02x%02x%02x", c[0], c[1], c[2]);
}

size_t aems_svg_colorbar_ticks(double vmin, double vmax, double *v, size_t max)
{
    if (!max || !isfinite(vmin) || !isfinite(vmax))
        return 0;
    if (!(vmax > vmin)) {
        v[0] = vmin;
        return 1;
    }
    double tv[TICKS_MAX], step = tick_step(vmin, vmax);
    size_t nt = ticks(vmin, vmax, step, tv), n = 0;
    for (size_t k = 0; k < nt && n < max; k++)
        if (tv[k] >= vmin - 1e-9 * step && tv[k] <= vmax + 1e-9 * step)
            v[n++] = fabs(tv[k]) < 1e-12 * step ? 0.0 : tv[k];
    return n;
}

size_t svg_axis_ticks(double lo, double hi, double *v, char (*label)[32], size_t max)
{
    double tv[TICKS_MAX], step = tick_step(lo, hi);
    size_t nt = ticks(lo, hi, step, tv), n = 0;
    for (size_t k = 0; k < nt && n < max; k++) {
        v[n] = tv[k];
        tick_label(tv[k], step, label[n], 32);
        n++;
    }
    return n;
}

static const char *const cat_colors[] = {"#cccccc", "#9ecae1", "#e41a1c", "#4daf4a",
                                         "#984ea3", "#ff7f00"};

/* the colour of a cell without a value (a run that failed, a quantity not reached): a grey
 * that viridis never takes */
#define NO_VALUE_COLOUR "#bdbdbd"

/* A mark on the map at grid point (ix, iy): a circle ("chosen") or a square ("runner-up"),
 * black on a white halo so that it shows on dark and light cells alike, with its label. */
static void map_mark(xmlNodePtr svg, const frame *f, const aems_plot_map *m, long ix, long iy,
                     int square, const char *cls, const char *label)
{
    if (ix < 0 || iy < 0 || (size_t)ix >= m->nx || (size_t)iy >= m->ny || !isfinite(m->x[ix]) ||
        !isfinite(m->y[iy]))
        return;
    double px = fx(f, m->x[ix]), py = fy(f, m->y[iy]);
    for (int halo = 1; halo >= 0; halo--) {
        xmlNodePtr c = svg_el(svg, square ? "rect" : "circle");
        svg_attr(c, "class", halo ? "mark-halo" : cls);
        if (square) {
            svg_attrf(c, "x", "%.2f", px - 6);
            svg_attrf(c, "y", "%.2f", py - 6);
            svg_attr(c, "width", "12");
            svg_attr(c, "height", "12");
        } else {
            svg_attrf(c, "cx", "%.2f", px);
            svg_attrf(c, "cy", "%.2f", py);
            svg_attr(c, "r", "7");
        }
        svg_attr(c, "fill", "none");
        svg_attr(c, "stroke", halo ? "#ffffff" : "#000");
        svg_attr(c, "stroke-width", halo ? "5" : "2.5");
        if (!halo && square)
            svg_attr(c, "stroke-dasharray", "4 2");
    }
    xmlNodePtr t = square ? svg_text(svg, px - 9, py + 20, "end", "mark-label", label)
                          : svg_text(svg, px + 9, py - 9, NULL, "mark-label", label);
    svg_attr(t, "stroke", "#ffffff");
    svg_attr(t, "stroke-width", "3");
    svg_attr(t, "paint-order", "stroke");
}

/* The colour bar of a continuous map: the scale from vmax (top) to vmin, tick marks and
 * labels at the 1-2-5 values inside the range (aems_svg_colorbar_ticks), and a swatch for
 * the cells without a value when the map has any. */
#define CBAR_Y0 (MT + 20)
#define CBAR_H 176.0
static void colour_bar(xmlNodePtr svg, double lx, double vmin, double vmax, int any_nan)
{
    char col[16], lab[32];
    const int nseg = 32;
    for (int k = 0; k < nseg; k++) {
        aems_svg_colour(1.0 - (k + 0.5) / nseg, col, sizeof col);
        /* (0.3 px taller than its share: no hairline gaps) */
        xmlNodePtr r = svg_rect(svg, lx, CBAR_Y0 + CBAR_H * k / nseg, 14, CBAR_H / nseg + 0.3);
        svg_attr(r, "class", "cbar");
        svg_attr(r, "fill", col);
    }
    xmlNodePtr frame_r = svg_rect(svg, lx, CBAR_Y0, 14, CBAR_H);
    svg_attr(frame_r, "class", "cbar-frame");
    svg_attr(frame_r, "fill", "none");
    svg_attr(frame_r, "stroke", "#444");
    double tv[TICKS_MAX];
    size_t nt = aems_svg_colorbar_ticks(vmin, vmax, tv, TICKS_MAX);
    for (size_t k = 0; k < nt; k++) {
        double py = vmax > vmin ? CBAR_Y0 + CBAR_H * (vmax - tv[k]) / (vmax - vmin)
                                : CBAR_Y0 + CBAR_H / 2;
        svg_attr(svg_line(svg, lx + 14, py, lx + 19, py, "#444"), "class", "cbar-tick");
        snprintf(lab, sizeof lab, "%g", tv[k]);
        xmlNodePtr t = svg_text(svg, lx + 22, py + 4, NULL, "cbar-label", lab);
        svg_attr(t, "data-value", lab);
    }
    if (any_nan) {
        double y = CBAR_Y0 + CBAR_H + 14;
        xmlNodePtr r = svg_rect(svg, lx, y, 14, 12);
        svg_attr(r, "class", "legend nodata");
        svg_attr(r, "fill", NO_VALUE_COLOUR);
        svg_text(svg, lx + 20, y + 10, NULL, "legend", "no value");
        svg_text(svg, lx + 20, y + 24, NULL, "legend", "(run failed)");
    }
}

xmlNodePtr aems_svg_map(const aems_plot_map *m)
{
    xmlNodePtr svg = svg_root(m->id, "map", m->title);
    if (!svg || m->nx == 0 || m->ny == 0)
        return svg;
    double legend_w = 130.0;
    /* cell edges halfway between axis values */
    double dx = m->nx > 1 ? (m->x[m->nx - 1] - m->x[0]) / (double)(m->nx - 1) : 1.0;
    double dy = m->ny > 1 ? (m->y[m->ny - 1] - m->y[0]) / (double)(m->ny - 1) : 1.0;
    /* (an axis from -1e308 to 1e308 overflows dx and the edges: they stop at DBL_MAX) */
    frame f = {fmax(-DBL_MAX, m->x[0] - dx / 2), fmin(DBL_MAX, m->x[m->nx - 1] + dx / 2),
               fmax(-DBL_MAX, m->y[0] - dy / 2), fmin(DBL_MAX, m->y[m->ny - 1] + dy / 2),
               ML, W - MR - legend_w, MT, H - MB};
    /* one cell at 1e17: 1e17 ± 0.5 is one double; widen to a drawable range */
    usable_range(&f.x0, &f.x1);
    usable_range(&f.y0, &f.y1);
    if (m->x[0] + dx / 2 == m->x[0])
        dx = f.x1 - f.x0;
    if (m->y[0] + dy / 2 == m->y[0])
        dy = f.y1 - f.y0;
    double vmin = INFINITY, vmax = -INFINITY;
    int any_nan = 0;
    for (size_t i = 0; i < m->nx * m->ny; i++)
        if (isfinite(m->value[i])) {
            vmin = fmin(vmin, m->value[i]);
            vmax = fmax(vmax, m->value[i]);
        } else {
            any_nan = 1;
        }
    xmlNodePtr cells = svg_el(svg, "g");
    svg_attr(cells, "class", "cells");
    char col[16], tip[160];
    for (size_t iy = 0; iy < m->ny; iy++)
        for (size_t ix = 0; ix < m->nx; ix++) {
            double v = m->value[iy * m->nx + ix];
            if (!isfinite(m->x[ix]) || !isfinite(m->y[iy]))
                continue; /* a cell at no place */
            /* the cell's edges, inside the frame (x + dx/2 overflows near DBL_MAX) */
            double x0 = fx(&f, fmax(f.x0, m->x[ix] - dx / 2));
            double x1 = fx(&f, fmin(f.x1, m->x[ix] + dx / 2));
            double y0 = fy(&f, fmin(f.y1, m->y[iy] + dy / 2));
            double y1 = fy(&f, fmax(f.y0, m->y[iy] - dy / 2));
            xmlNodePtr r = svg_el(cells, "rect");
            svg_attr(r, "class", m->n_categories || isfinite(v) ? "cell" : "cell nodata");
            svg_attrf(r, "x", "%.2f", x0);
            svg_attrf(r, "y", "%.2f", y0);
            svg_attrf(r, "width", "%.2f", x1 - x0);
            svg_attrf(r, "height", "%.2f", y1 - y0);
            if (m->n_categories) {
                int c = isfinite(v) && v >= 0 && v < (double)m->n_categories ? (int)v : -1;
                svg_attr(r, "fill", c >= 0 ? cat_colors[(size_t)c % 6] : "#ffffff");
                snprintf(tip, sizeof tip, "%g, %g: %s", m->x[ix], m->y[iy],
                         c >= 0 ? m->category_label[c] : "no data");
            } else {
                if (isfinite(v))
                    aems_svg_colour(vmax > vmin ? (v - vmin) / (vmax - vmin) : 0.5, col,
                                    sizeof col);
                svg_attr(r, "fill", isfinite(v) ? col : NO_VALUE_COLOUR);
                if (isfinite(v))
                    snprintf(tip, sizeof tip, "%g, %g: %.4g", m->x[ix], m->y[iy], v);
                else
                    snprintf(tip, sizeof tip, "%g, %g: no value (run failed)", m->x[ix],
                             m->y[iy]);
            }
            xmlNodePtr t = svg_el(r, "title");
            if (t)
                xmlNodeAddContent(t, (const xmlChar *)tip);
        }
    axes(svg, &f, m->xlabel, m->ylabel, 0);
    map_mark(svg, &f, m, m->mark_ix, m->mark_iy, 0, "chosen",
             m->mark_label ? m->mark_label : "chosen");
    if (m->has_mark2)
        map_mark(svg, &f, m, m->mark2_ix, m->mark2_iy, 1, "runner-up",
                 m->mark2_label ? m->mark2_label : "runner-up");
    /* legend */
    double lx = W - MR - legend_w + 16;
    svg_text(svg, lx, MT + 10, NULL, "legend", m->value_label);
    if (m->n_categories) {
        for (size_t c = 0; c < m->n_categories; c++) {
            xmlNodePtr r = svg_el(svg, "rect");
            svg_attr(r, "class", "legend");
            svg_attrf(r, "x", "%.2f", lx);
            svg_attrf(r, "y", "%.2f", MT + 20 + 18.0 * (double)c);
            svg_attr(r, "width", "12");
            svg_attr(r, "height", "12");
            svg_attr(r, "fill", cat_colors[c % 6]);
            svg_text(svg, lx + 18, MT + 30 + 18.0 * (double)c, NULL, "legend", m->category_label[c]);
        }
    } else if (isfinite(vmin)) {
        colour_bar(svg, lx, vmin, vmax, any_nan);
        if (m->has_limit && m->limit >= vmin && m->limit <= vmax && vmax > vmin) {
            double py = CBAR_Y0 + CBAR_H * (vmax - m->limit) / (vmax - vmin);
            xmlNodePtr l = svg_line(svg, lx - 4, py, lx + 18, py, "#d62728");
            svg_attr(l, "class", "cbar-limit");
            svg_attr(l, "stroke-width", "2.5");
            svg_text(svg, lx + 52, py + 4, NULL, "limit-label",
                     m->limit_label ? m->limit_label : "limit");
        }
    }
    return svg;
}
