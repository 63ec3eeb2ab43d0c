/* cli_export.c — `aems export`: write the shell FE decks of a design (issue #3). Parses the
 * options into an aems_fe_input (the paper's Table 5 model unless told otherwise), builds the
 * mesh on a layout and calls one writer per format. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aems/export.h"
#include "aems/io.h"
#include "aems/layout.h"
#include "aems/mesh.h"
#include "aems/design.h"
#include "aems/pipeline.h"
#include "cli.h"

enum {
    OPT_FORMAT = 1, OPT_OUTPUT = 'o', OPT_ELEMENT_SIZE = 2, OPT_UNITS, OPT_THICKNESS,
    OPT_LAYOUT, OPT_TEMPLATES, OPT_GAP, OPT_T_END
};

static const cli_option options[] = {
    {"format", OPT_FORMAT, 0, "FMT", "lsdyna, abaqus, calculix, vtu or all (required)"},
    {"output", OPT_OUTPUT, 'o', "DIR", "output folder (required; created if missing)"},
    {"element-size", OPT_ELEMENT_SIZE, 0, "M", "target shell edge length (m)"},
    {"units", OPT_UNITS, 0, "U", "deck units: si, mm-ms-kg or mm-s-tonne"},
    {"thickness", OPT_THICKNESS, 0, "NAME=T_M,...", "member walls (m)"},
    {"layout", OPT_LAYOUT, 0, "NAME|FILE.xml",
     "front-half (default), front-half-mirrored, single-column,\nor a layout file"},
    {"templates", OPT_TEMPLATES, 0, "DIR", "deck templates instead of the embedded ones"},
    {"gap", OPT_GAP, 0, "M", "distance of the front from the wall (m)"},
    {"t-end", OPT_T_END, 0, "S", "termination time of the crash run (s)"},
    {0},
};

static const cli_command command = {
    "export", "[DESIGN] --format lsdyna|abaqus|calculix|vtu|all -o DIR\n"
    "                   [--element-size M] [--units si|mm-ms-kg|mm-s-tonne]\n"
    "                   [--thickness NAME=T_M,...] [--layout NAME|FILE.xml]\n"
    "                   [--templates DIR] [--gap M] [--t-end S]",
    "Without DESIGN the built-in case of `aems run` is written (the paper's Table 5 model,\n"
    "t 1.5/1.2/1.0/1.0 mm): the same decks as `aems run` without a design.\n"
    "Layouts: front-half (default), front-half-mirrored, single-column, or a file.\n"
    "Files: DIR/" AEMS_EXPORT_LSDYNA ", DIR/" AEMS_EXPORT_ABAQUS " (+ "
    AEMS_EXPORT_ABAQUS_MESH "), DIR/" AEMS_EXPORT_VTU ".\n",
    options,
    "exit status: 0 ok, 2 unusable input (bad option or design, unwritable folder),\n"
    "             3 internal error\n",
};

/* Apply "--thickness k1p=1.5e-3,k2p=1e-3" (metres) to the members. */
static int parse_thickness(const char *arg, aems_fe_input *in)
{
    char *copy = strdup(arg);
    if (!copy)
        return -1;
    int rc = 0;
    for (char *save = NULL, *tok = strtok_r(copy, ",", &save); tok;
         tok = strtok_r(NULL, ",", &save)) {
        char *eq = strchr(tok, '=');
        if (!eq) {
            fprintf(stderr, "aems export: --thickness: '%s' is not NAME=T_M\n", tok);
            rc = -1;
            break;
        }
        *eq = '\0';
        int i = aems_fe_input_find(in, tok);
        if (i < 0) {
            fprintf(stderr, "aems export: --thickness: no member '%s' (", tok);
            for (size_t k = 0; k < in->n_members; k++)
                fprintf(stderr, "%s%s", k ? ", " : "", in->member[k].name);
            fprintf(stderr, ")\n");
            rc = -1;
            break;
        }
        double t;
        if (cli_parse_double("--thickness", eq + 1, &t)) {
            rc = -1;
            break;
        }
        if (t <= 0 || t > 0.05) {
            fprintf(stderr, "aems export: --thickness: %s = %g m; give metres (1.5 mm = 1.5e-3)\n",
                    tok, t);
            rc = -1;
            break;
        }
        in->member[i].t_m = t;
    }
    free(copy);
    return rc;
}

int aems_cli_export(int argc, char **argv)
{
    const char *format = NULL, *dir = NULL, *design_file = NULL, *layout_arg = NULL;
    const char *thickness = NULL;
    aems_export_options opt = {0};
    aems_fe_input in;
    cli_args a;
    static aems_design design_in;
    opt.design_source = design_in.source; /* the decks' "aems-design:" line (issue 16) */
    int early = cli_begin_design(&command, argc, argv, &a, &design_in, &design_file);
    if (early >= 0)
        return early;
    /* the design's (or the built-in case's) sized members, masses, material, layout and
     * mesh settings first, as `aems run` maps them; the options on top */
    cli_note_swept("export", &design_in);
    aems_error err;
    aems_error_clear(&err);
    if (aems_pipeline_fe_model(&design_in, &in, &err) != AEMS_OK) {
        fprintf(stderr, "%s: error: %s\n", design_in.source, err.message);
        return AEMS_EXIT_INPUT;
    }
    for (int i = 0; i < a.n_opts; i++) {
        const char *name = a.opt[i].name, *v = a.opt[i].value;
        switch (a.opt[i].key) {
        case OPT_FORMAT: format = v; break;
        case OPT_OUTPUT: dir = v; break;
        case OPT_THICKNESS: thickness = v; break;
        case OPT_LAYOUT: layout_arg = v; break;
        case OPT_TEMPLATES: opt.templates_dir = v; break;
        case OPT_ELEMENT_SIZE:
            if (cli_parse_double(name, v, &in.element_size_m))
                return AEMS_EXIT_INPUT;
            break;
        case OPT_GAP:
            if (cli_parse_double(name, v, &in.gap_m))
                return AEMS_EXIT_INPUT;
            break;
        case OPT_T_END:
            if (cli_parse_double(name, v, &in.t_end_s))
                return AEMS_EXIT_INPUT;
            break;
        case OPT_UNITS:
            if (aems_units_parse(v, &in.units, &err)) {
                fprintf(stderr, "aems export: --units: %s\n", err.message);
                return AEMS_EXIT_INPUT;
            }
            break;
        default: break;
        }
    }
    if (!format || !dir) {
        fprintf(stderr, "aems export: --format and -o DIR are required\n");
        cli_usage(&command, stderr);
        return AEMS_EXIT_INPUT;
    }
    int want_lsdyna = !strcmp(format, "lsdyna"), want_abaqus = !strcmp(format, "abaqus");
    int want_vtu = !strcmp(format, "vtu"), want_calculix = !strcmp(format, "calculix");
    if (!strcmp(format, "all"))
        want_lsdyna = want_abaqus = want_vtu = want_calculix = 1;
    if (!(want_lsdyna || want_abaqus || want_vtu || want_calculix)) {
        fprintf(stderr, "aems export: --format '%s': use lsdyna, abaqus, calculix, vtu or all\n",
                format);
        return AEMS_EXIT_INPUT;
    }
    aems_layout layout;
    if (aems_pipeline_layout(layout_arg ? layout_arg : design_in.export_.layout, &layout,
                             &err)) {
        if (err.file[0]) /* FILE:LINE: error: (the layout file) */
            aems_error_print(stderr, &err);
        else
            fprintf(stderr, "aems export: --layout: %s\n", err.message);
        return AEMS_EXIT_INPUT;
    }
    /* another layout than the design's: the members follow its instance count (mirrored:
     * n = 2) and those it does not place are dropped (single-column keeps k1p only) */
    if (layout_arg && strcmp(layout_arg, design_in.export_.layout) != 0)
        aems_pipeline_fit_layout(&in, &layout);
    if (thickness && parse_thickness(thickness, &in))
        return AEMS_EXIT_INPUT;
    aems_mesh *mesh = NULL;
    aems_fe_mass_balance mb;
    if (aems_pipeline_mesh(&in, &layout, &mesh, &mb, &err)) {
        if (aems_pipeline_locate(&design_in, &err) > 0)
            aems_error_print(stderr, &err); /* FILE:LINE: error: at the element or member */
        else
            fprintf(stderr, "aems export: %s\n", err.message);
        return AEMS_EXIT_INPUT;
    }
    /* every deck into a staging folder, then committed as a set (aems/io.h): a failed
     * export changes none of the previous files and creates no folder */
    unsigned formats = (want_lsdyna ? AEMS_FORMAT_LSDYNA : 0) |
                       (want_abaqus ? AEMS_FORMAT_ABAQUS : 0) | (want_vtu ? AEMS_FORMAT_VTU : 0) |
                       (want_calculix ? AEMS_FORMAT_CALCULIX : 0);
    aems_outset *set = NULL;
    int rc = aems_outset_begin(dir, &set, &err);
    if (!rc)
        rc = aems_pipeline_decks(mesh, aems_outset_dir(set), formats, &opt, &err);
    if (!rc)
        rc = aems_outset_commit(set, NULL, &err);
    else if (set)
        aems_outset_abort_named(set, &err);
    if (!rc) {
        if (want_lsdyna)
            printf("wrote %s/%s\n", dir, AEMS_EXPORT_LSDYNA);
        if (want_abaqus)
            printf("wrote %s/%s and %s/%s\n", dir, AEMS_EXPORT_ABAQUS, dir,
                   AEMS_EXPORT_ABAQUS_MESH);
        if (want_vtu)
            printf("wrote %s/%s\n", dir, AEMS_EXPORT_VTU);
        if (want_calculix)
            printf("wrote the CalculiX verification decks in %s (check them: aems verify %s)\n",
                   dir, dir);
    }
    if (!rc)
        printf("mesh: %ld nodes, %ld shells, %zu parts; mass %.6g kg = m1 %.6g + m2 %.6g "
               "(structure %.6g kg)\n", aems_mesh_node_count(mesh), aems_mesh_element_count(mesh),
               aems_mesh_part_count(mesh), mb.total_kg, mb.lms_m1_kg, mb.lms_m2_kg,
               mb.structure_kg);
    else if (err.file[0])
        aems_error_print(stderr, &err); /* FILE:LINE: error: (a template) */
    else
        fprintf(stderr, "aems export: %s\n", err.message);
    aems_mesh_free(mesh);
    if (rc == AEMS_OK)
        return AEMS_EXIT_OK;
    /* unusable input or an output folder that cannot be written: the user's to fix */
    return rc == AEMS_ENOMEM ? AEMS_EXIT_INTERNAL : AEMS_EXIT_INPUT;
}
