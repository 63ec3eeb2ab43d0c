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
    long mark_ix, mark_iy;    /* the chosen point, -1: none */
    const char *mark_label;
} aems_plot_map;

/* The <svg> element of a map (class "map"; cells <rect class="cell">, the mark
 * <circle class="chosen">). NULL on failure. */
xmlNodePtr aems_svg_map(const aems_plot_map *m);

#endif
