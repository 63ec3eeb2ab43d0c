/* report_sketch.c — the FE layout picture as far as Markdown can show it (issue 14 item 5):
 * the three views of report.html's picture (top x–y, side x–z, front y–z, one scale) drawn
 * in characters inside a code block, each part's extent filled with its part id (1-9, then
 * A-Z; the table above maps PID to member, t and mass). A character cell is twice as tall
 * as it is wide, so a row stands for twice a column's length. */
#include "aems/mesh.h"
#include "report_internal.h"
#include "svg_plot.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define SK_COLS 64 /* columns of the longer horizontal extent */
#define SK_MAX 96  /* no view wider or taller than this */

static char pid_char(int pid)
{
    static const char digits[] = "123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ";
    return pid >= 1 && pid <= 35 ? digits[pid - 1] : '#';
}

/* One view (axes au horizontal, av up) of every part into the code block on fp. */
static void sketch_view(FILE *fp, const aems_mesh *m, const char *title, int au, int av,
                        const double lo[3], const double hi[3], double mm_per_col)
{
    int nc = (int)ceil((hi[au] - lo[au]) * 1e3 / mm_per_col), nr;
    nr = (int)ceil((hi[av] - lo[av]) * 1e3 / (2 * mm_per_col));
    nc = nc < 1 ? 1 : nc > SK_MAX ? SK_MAX : nc;
    nr = nr < 1 ? 1 : nr > SK_MAX ? SK_MAX : nr;
    static char g[SK_MAX][SK_MAX + 1];
    for (int r = 0; r < nr; r++) {
        memset(g[r], '.', (size_t)nc);
        g[r][nc] = '\0';
    }
    size_t np = aems_mesh_part_count(m);
    for (size_t i = 0; i < np; i++) { /* the bumper first: the members stand in front */
        const aems_mesh_part *p = aems_svg_part_in_order(m, i);
        double plo[3], phi[3];
        aems_svg_part_extent(m, p, plo, phi);
        int c0 = (int)floor((plo[au] - lo[au]) * 1e3 / mm_per_col);
        int c1 = (int)floor((phi[au] - lo[au]) * 1e3 / mm_per_col);
        int r0 = (int)floor((hi[av] - phi[av]) * 1e3 / (2 * mm_per_col));
        int r1 = (int)floor((hi[av] - plo[av]) * 1e3 / (2 * mm_per_col));
        for (int r = r0 < 0 ? 0 : r0; r <= r1 && r < nr; r++)
            for (int c = c0 < 0 ? 0 : c0; c <= c1 && c < nc; c++)
                g[r][c] = pid_char(p->id);
    }
    fprintf(fp, "%s: %.0f .. %.0f mm across, %.0f .. %.0f mm up\n", title, lo[au] * 1e3,
            hi[au] * 1e3, lo[av] * 1e3, hi[av] * 1e3);
    for (int r = 0; r < nr; r++)
        fprintf(fp, "  %s\n", g[r]);
    fputc('\n', fp);
}

void rpt_layout_sketch(const aems_mesh *m, FILE *fp)
{
    size_t np = aems_mesh_part_count(m);
    if (!np)
        return;
    double lo[3], hi[3];
    aems_svg_mesh_extent(m, lo, hi);
    double wide = fmax(hi[0] - lo[0], hi[1] - lo[1]) * 1e3;
    double mm_per_col = fmax(wide / SK_COLS, 1e-3);
    fprintf(fp, "\nThe layout in characters (each part's extent filled with its PID; one "
                "column %.0f mm, one row %.0f mm; the drawing is in report.html):\n\n```text\n",
            mm_per_col, 2 * mm_per_col);
    sketch_view(fp, m, "top view from above (x across, y up)", 0, 1, lo, hi, mm_per_col);
    sketch_view(fp, m, "side view from -y (x across, z up)", 0, 2, lo, hi, mm_per_col);
    sketch_view(fp, m, "end view, looking towards the wall (y across, z up)", 1, 2, lo, hi, mm_per_col);
    fputs("```\n", fp);
}
