/* svg_plot.h — line plots and grid maps as inline SVG, built with libxml2's tree API
 * (internal to aems; used by the HTML report). Coordinates are printed with a fixed format,
 * so the same data gives the same bytes. */
#ifndef AEMS_SVG_PLOT_H
#define AEMS_SVG_PLOT_H

#include <stddef.h>

#include <libxml/tree.h>

#define AEMS_PLOT_MAX_SERIES 8
#define AEMS_PLOT_MAX_LINES 4

typedef struct aems_plot_series {
    const char *label;       /* legend text */
    const double *x, *y;     /* n points, in display units */
    size_t n;
    int dashed;
} aems_plot_series;

typedef struct aems_plot_hline {
    double y;                /* display units */
    const char *label;       /* "30 g" */
} aems_plot_hline;

/* A line plot: the axes are labelled with quantity and unit ("t (ms)"). */
typedef struct aems_plot {
    const char *id;          /* the svg element's id ("plot-decel") */
    const char *title;
    const char *xlabel, *ylabel;
    size_t n_series;
    aems_plot_series series[AEMS_PLOT_MAX_SERIES];
    size_t n_hlines;
    aems_plot_hline hline[AEMS_PLOT_MAX_LINES];
} aems_plot;

/* The <svg> element of a line plot (class "plot"; each series a <path class="series"
 * data-series="label">, each horizontal line a <line class="limit">). NULL on failure. */
xmlNodePtr aems_svg_line_plot(const aems_plot *p);

/* A map over a regular grid (x fastest): value[iy * nx + ix]. Continuous values are
 * coloured on a scale with a legend; categorical maps (n_categories > 0) use one colour per
 * category value 0..n_categories-1 (NAN or negative: no data). One point may be marked. */
typedef struct aems_plot_map {
    const char *id, *title, *xlabel, *ylabel;
    size_t nx, ny;
    const double *x, *y;      /* axis values */
    const double *value;      /* nx * ny */
    const char *value_label;  /* colour legend title ("peak decel (g)") */
    size_t n_categories;      /* 0: continuous */
    const char *const *category_label;
    long mark_ix, mark_iy;    /* the chosen point, -1: none (a circle) */
    const char *mark_label;
    int has_mark2;            /* 1: a second point is marked (a dashed square) */
    long mark2_ix, mark2_iy;  /*   the runner-up */
    const char *mark2_label;
    int has_limit;            /* 1: a threshold drawn across the colour bar (a rule's limit) */
    double limit;
    const char *limit_label;
} aems_plot_map;

/* The <svg> element of a map (class "map"; cells <rect class="cell">, a cell without a value
 * (NAN: the run failed) <rect class="cell nodata"> in grey; the marks <circle class="chosen">
 * and <rect class="runner-up">; a continuous map's colour bar over the range of its finite
 * values: <rect class="cbar"> segments, <line class="cbar-tick"> and <text class="cbar-label"
 * data-value="V"> at each tick, <line class="cbar-limit"> at the limit when in range).
 * NULL on failure. */
xmlNodePtr aems_svg_map(const aems_plot_map *m);

/* The colour of t in [0, 1] on the maps' continuous scale (viridis, lightness rising with t),
 * as "#rrggbb" into buf (n >= 8). */
void aems_svg_colour(double t, char *buf, size_t n);

/* The tick values of a colour bar over [vmin, vmax]: the multiples of a 1, 2 or 5 step
 * (about 5 of them) inside the range, at most max; one tick (vmin) when vmax <= vmin; 0 for
 * a non-finite range. */
size_t aems_svg_colorbar_ticks(double vmin, double vmax, double *v, size_t max);

/* The FE layout picture (svg_layout.c): three views of the shell mesh m — top (x–y), side
 * (x–z) and front (y–z), one scale for all — each part its mesh grid drawn in its colour,
 * a legend of part id and label (class "layout", <g class="part" data-pid="N"> per part
 * and view). NULL on failure. */
struct aems_mesh;
xmlNodePtr aems_svg_fe_layout(const struct aems_mesh *m, const char *id);
/* The extent of part p of m: the min and max of its nodes' x, y, z (m); of all parts. */
struct aems_mesh_part;
void aems_svg_part_extent(const struct aems_mesh *m, const struct aems_mesh_part *p,
                          double lo[3], double hi[3]);
void aems_svg_mesh_extent(const struct aems_mesh *m, double lo[3], double hi[3]);
/* The k-th part (0 <= k < part count) in drawing order: the bumper plate first, so that the
 * members stay in front of it, then the members in part order. */
const struct aems_mesh_part *aems_svg_part_in_order(const struct aems_mesh *m, size_t k);
/* The colour of part id pid in the layout picture ("#rrggbb", a fixed palette). */
const char *aems_svg_part_colour(int pid);

/* ---- building blocks shared by the SVG files of the report ---- */
xmlNodePtr svg_root_sized(const char *id, const char *cls, const char *title, double w,
                          double h);
xmlNodePtr svg_el(xmlNodePtr parent, const char *name);
void svg_attr(xmlNodePtr n, const char *name, const char *value);
void svg_attrf(xmlNodePtr n, const char *name, const char *fmt, double v);
xmlNodePtr svg_text(xmlNodePtr parent, double x, double y, const char *anchor,
                    const char *cls, const char *s);
/* a <line> from (x1, y1) to (x2, y2) in stroke, a <rect> at (x, y) of w x h (px) */
xmlNodePtr svg_line(xmlNodePtr parent, double x1, double y1, double x2, double y2,
                    const char *stroke);
xmlNodePtr svg_rect(xmlNodePtr parent, double x, double y, double w, double h);
/* tick values and labels of an axis over [lo, hi] (1-2-5 step), at most max */
size_t svg_axis_ticks(double lo, double hi, double *v, char (*label)[32], size_t max);

#endif
