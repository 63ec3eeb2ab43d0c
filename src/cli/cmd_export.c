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
#include "cli.h"

static void usage(FILE *out)
{
    fprintf(out,
            "usage: aems export [DESIGN] --format lsdyna|abaqus|calculix|vtu|all -o DIR\n"
            "                   [--element-size M] [--units si|mm-ms-kg|mm-s-tonne]\n"
            "                   [--thickness NAME=T_M,...] [--layout NAME|FILE.xml]\n"
            "                   [--templates DIR] [--gap M] [--t-end S]\n"
            "Without DESIGN the paper's Table 5 model is written (t 1.5/1.2/1.0/1.0 mm).\n"
            "Layouts: front-half (default), front-half-mirrored, single-column, or a file.\n"
            "Files: DIR/" AEMS_EXPORT_LSDYNA ", DIR/" AEMS_EXPORT_ABAQUS " (+ "
            AEMS_EXPORT_ABAQUS_MESH "), DIR/" AEMS_EXPORT_VTU ".\n");
}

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

/* The layout by built-in name or XML file (a name ending in .xml or holding a '/'). */
static int load_layout(const char *arg, aems_layout *l, aems_error *err)
{
    size_t n = strlen(arg);
    if (strchr(arg, '/') || (n > 4 && !strcmp(arg + n - 4, ".xml")))
        return aems_layout_read_file(arg, l, err);
    return aems_layout_builtin(arg, l, err);
}

int aems_cli_export(int argc, char **argv)
{
    const char *format = NULL, *dir = NULL, *design = NULL, *layout_arg = "front-half";
    const char *thickness = NULL;
    aems_export_options opt = {0};
    aems_fe_input in;
    aems_fe_input_default(&in);
    /* DESIGN (issue 4): the design's sized members, masses, material, layout and mesh
     * settings first (as `aems run` maps them), the options on top */
    static const char *const export_flags[] = {"--help", "-h", NULL};
    const char *design_file = cli_find_design_arg(argc, argv, export_flags);
    static aems_design design_in;
    if (design_file) {
        if (cli_load_design(design_file, &design_in) != 0 ||
            cli_design_fe_input(&design_in, &in) != 0)
            return AEMS_EXIT_INPUT;
        layout_arg = design_in.export_.layout;
    }
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *val = i + 1 < argc ? argv[i + 1] : NULL;
        if (a == design_file) {
            design = a;
            continue;
        }
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            return AEMS_EXIT_OK;
        } else if (!strcmp(a, "--format")) {
            format = val, i++;
        } else if (!strcmp(a, "-o") || !strcmp(a, "--output")) {
            dir = val, i++;
        } else if (!strcmp(a, "--element-size")) {
            if (cli_parse_double(a, val, &in.element_size_m))
                return AEMS_EXIT_INPUT;
            i++;
        } else if (!strcmp(a, "--gap")) {
            if (cli_parse_double(a, val, &in.gap_m))
                return AEMS_EXIT_INPUT;
            i++;
        } else if (!strcmp(a, "--t-end")) {
            if (cli_parse_double(a, val, &in.t_end_s))
                return AEMS_EXIT_INPUT;
            i++;
        } else if (!strcmp(a, "--units")) {
            aems_error e;
            if (!val || aems_units_parse(val, &in.units, &e)) {
                fprintf(stderr, "aems export: --units: %s\n", val ? e.message : "missing value");
                return AEMS_EXIT_INPUT;
            }
            i++;
        } else if (!strcmp(a, "--thickness")) {
            thickness = val, i++;
        } else if (!strcmp(a, "--layout")) {
            layout_arg = val, i++;
        } else if (!strcmp(a, "--templates")) {
            opt.templates_dir = val, i++;
        } else if (a[0] == '-') {
            fprintf(stderr, "aems export: unknown option '%s'\n", a);
            usage(stderr);
            return AEMS_EXIT_INPUT;
        } else if (!design) {
            design = a;
        } else {
            fprintf(stderr, "aems export: more than one DESIGN ('%s', '%s')\n", design, a);
            return AEMS_EXIT_INPUT;
        }
        if (i >= argc) {
            fprintf(stderr, "aems export: %s: missing value\n", a);
            return AEMS_EXIT_INPUT;
        }
    }
    if (!format || !dir || !layout_arg) {
        fprintf(stderr, "aems export: --format and -o DIR are required\n");
        usage(stderr);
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
    aems_error err;
    aems_error_clear(&err);
    aems_layout layout;
    if (load_layout(layout_arg, &layout, &err)) {
        if (err.file[0]) /* FILE:LINE: error: (the layout file) */
            aems_error_print(stderr, &err);
        else
            fprintf(stderr, "aems export: --layout: %s\n", err.message);
        return AEMS_EXIT_INPUT;
    }
    /* The default members follow the layout's instance count (mirrored: n = 2). */
    for (size_t i = 0; i < in.n_members; i++) {
        int n = 0;
        for (size_t t = 0; t < layout.n_tubes; t++)
            for (size_t s = 0; s < layout.tube[t].n_segments; s++)
                if (!strcmp(layout.tube[t].segment[s].member, in.member[i].name))
                    n += layout.tube[t].mirror ? 2 : 1;
        in.member[i].count = n;
    }
    /* Members the layout does not place are dropped (single-column keeps k1p only). */
    size_t kept = 0;
    for (size_t i = 0; i < in.n_members; i++)
        if (in.member[i].count > 0)
            in.member[kept++] = in.member[i];
    in.n_members = kept;
    if (thickness && parse_thickness(thickness, &in))
        return AEMS_EXIT_INPUT;
    aems_mesh *mesh = NULL;
    if (aems_mesh_build(&in, &layout, &mesh, &err)) {
        fprintf(stderr, "aems export: %s\n", err.message);
        return AEMS_EXIT_INPUT;
    }
    aems_fe_mass_balance mb;
    if (aems_fe_mass_balance_compute(mesh, &mb, &err)) {
        fprintf(stderr, "aems export: %s\n", err.message);
        aems_mesh_free(mesh);
        return AEMS_EXIT_INPUT;
    }
    /* every deck into a staging folder, then committed as a set (aems/io.h): a failed
     * export changes none of the previous files and creates no folder */
    aems_outset *set = NULL;
    int rc = aems_outset_begin(dir, &set, &err);
    const char *stage = rc ? NULL : aems_outset_dir(set);
    size_t dl = strlen(stage ? stage : dir) + 64;
    char *path = rc ? NULL : malloc(dl);
    if (!rc && !path)
        rc = aems_error_set(&err, AEMS_ENOMEM, "out of memory");
    if (!rc && want_lsdyna) {
        snprintf(path, dl, "%s/%s", stage, AEMS_EXPORT_LSDYNA);
        rc = aems_export_lsdyna(mesh, path, &opt, &err);
    }
    if (!rc && want_abaqus) {
        snprintf(path, dl, "%s/%s", stage, AEMS_EXPORT_ABAQUS);
        rc = aems_export_abaqus(mesh, path, AEMS_EXPORT_ABAQUS_MESH, &opt, &err);
    }
    if (!rc && want_vtu) {
        snprintf(path, dl, "%s/%s", stage, AEMS_EXPORT_VTU);
        rc = aems_export_vtu(mesh, path, &opt, &err);
    }
    if (!rc && want_calculix) /* CalculiX verification decks (aems verify DIR) */
        rc = aems_export_calculix(mesh, stage, &opt, &err);
    if (!rc) {
        rc = aems_outset_commit(set, NULL, &err);
    } else {
        aems_outset_abort_named(set, &err);
    }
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
    free(path);
    aems_mesh_free(mesh);
    if (rc == AEMS_OK)
        return AEMS_EXIT_OK;
    if (rc == AEMS_EIO || rc == AEMS_ENOMEM)
        return AEMS_EXIT_INTERNAL;
    return AEMS_EXIT_INPUT;
}
