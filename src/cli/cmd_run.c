/* cmd_run.c — `aems run [DESIGN.xml] [-o OUTDIR]`: the whole pipeline (issue 4). Loads the
 * design (or the built-in validation case), computes every stage, then writes every output
 * into OUTDIR (default aems-out/) and prints where the report is. */
#include <stdio.h>
#include <string.h>

#include "aems/design.h"
#include "aems/export.h"
#include "aems/io.h"
#include "aems/pipeline.h"
#include "cli.h"

enum { OPT_OUTPUT = 'o', OPT_TUNING = 1, OPT_MAX_MEMORY, OPT_MAX_TIME, OPT_FORMAT,
       OPT_ELEMENT_SIZE, OPT_UNITS, OPT_LAYOUT, OPT_TEMPLATES, OPT_GAP };

static const cli_option options[] = {
    {"output", OPT_OUTPUT, 'o', "OUTDIR", "output folder (default aems-out)"},
    {"tuning", OPT_TUNING, 0, "T",
     "LMS springs: paper (F̄s = F̄p/s) or crush (the tubes' envelopes);\n"
     "default: <springs tuning=\"...\"> of the design, else paper"},
    CLI_BUDGET_OPTIONS(OPT_MAX_MEMORY, OPT_MAX_TIME),
    {NULL, 0, 0, NULL, "The FE export, as aems export takes it (each overrides the design's <export>):"},
    {"format", OPT_FORMAT, 0, "FMT", "lsdyna, abaqus, calculix, vtu or all (default: <formats>)"},
    {"element-size", OPT_ELEMENT_SIZE, 0, "M", "target shell edge length (m)"},
    {"units", OPT_UNITS, 0, "U", "deck units: si, mm-ms-kg, mm-s-tonne or default"},
    {"layout", OPT_LAYOUT, 0, "NAME|FILE.xml",
     "front-half, front-half-mirrored, single-column, or a layout file;\n"
     "the members' counts must match it (a mirrored layout: count 2)"},
    {"templates", OPT_TEMPLATES, 0, "DIR", "deck templates instead of the embedded ones"},
    {"gap", OPT_GAP, 0, "M", "distance of the front from the wall (m)"},
    {0},
};

static const cli_command command = {
    "run", "[DESIGN.xml] [-o OUTDIR] [--tuning paper|crush] [--format FMT]\n"
    "                [--element-size M] [--units U] [--layout NAME|FILE.xml] [--templates DIR]\n"
    "                [--gap M]",
    "  DESIGN.xml  design file (docs/design-file.md); without it the built-in\n"
    "              paper validation case (examples/paper-validation.xml)\n",
    options,
    "writes summary.json, design.json, lms_history.csv, sweep.csv (when swept), the\n"
    "FE decks, report.html and report.md.\n"
    "exit status: 0 ok, 1 design verdict failed, 2 unusable input, 3 internal error\n",
};

int aems_cli_run(int argc, char **argv)
{
    const char *design_path = NULL, *outdir = "aems-out";
    cli_args a;
    static aems_design design;
    int early = cli_begin_design(&command, argc, argv, &a, &design, &design_path);
    if (early >= 0)
        return early;
    int tuning = -1; /* -1: the design file's */
    aems_budget budget;
    aems_budget_default(&budget);
    for (int i = 0; i < a.n_opts; i++) {
        int key = a.opt[i].key;
        if (key == OPT_OUTPUT)
            outdir = a.opt[i].value;
        else if (key == OPT_TUNING &&
                 cli_parse_tuning(a.opt[i].name, a.opt[i].value, &tuning) != 0)
            return AEMS_EXIT_INPUT;
        else if ((key == OPT_MAX_MEMORY || key == OPT_MAX_TIME) &&
                 cli_parse_budget(a.opt[i].name, a.opt[i].value, key == OPT_MAX_TIME,
                                  &budget) != 0)
            return AEMS_EXIT_INPUT;
    }
    aems_design_export *ex = &design.export_;
    /* the export overrides of `aems export`, on top of the design's <export> */
    for (int i = 0; i < a.n_opts; i++) {
        const char *name = a.opt[i].name, *v = a.opt[i].value;
        switch (a.opt[i].key) {
        case OPT_FORMAT:
            ex->formats = !strcmp(v, "lsdyna")     ? AEMS_FORMAT_LSDYNA
                          : !strcmp(v, "abaqus")   ? AEMS_FORMAT_ABAQUS
                          : !strcmp(v, "calculix") ? AEMS_FORMAT_CALCULIX
                          : !strcmp(v, "vtu")      ? AEMS_FORMAT_VTU
                          : !strcmp(v, "all")      ? AEMS_FORMAT_ALL
                                                   : 0;
            if (!ex->formats) {
                fprintf(stderr, "aems run: --format: '%s': use lsdyna, abaqus, calculix, vtu "
                                "or all\n", v);
                return AEMS_EXIT_INPUT;
            }
            break;
        case OPT_ELEMENT_SIZE:
            if (cli_parse_double(name, v, &ex->element_size_m))
                return AEMS_EXIT_INPUT;
            break;
        case OPT_GAP:
            if (cli_parse_double(name, v, &ex->wall_gap_m))
                return AEMS_EXIT_INPUT;
            break;
        case OPT_UNITS: {
            aems_unit_system us = AEMS_UNITS_DEFAULT;
            aems_error ue;
            if (strcmp(v, "default") && aems_units_parse(v, &us, &ue) != AEMS_OK) {
                fprintf(stderr, "aems run: --units: %s (or default)\n", ue.message);
                return AEMS_EXIT_INPUT;
            }
            ex->units = us;
            break;
        }
        case OPT_LAYOUT:
        case OPT_TEMPLATES: {
            char *dst = a.opt[i].key == OPT_LAYOUT ? ex->layout : ex->templates_dir;
            size_t cap = a.opt[i].key == OPT_LAYOUT ? sizeof ex->layout : sizeof ex->templates_dir;
            if (strlen(v) >= cap) {
                fprintf(stderr, "aems run: %s: '%s' is longer than %zu characters\n", name, v,
                        cap - 1);
                return AEMS_EXIT_INPUT;
            }
            memcpy(dst, v, strlen(v) + 1);
            break;
        }
        default: break;
        }
    }
    if (tuning >= 0)
        design.spring_tuning = tuning;
    /* the run's memory and time estimated from its sizes, refused past the budget before
     * anything runs (docs/reliability.md, Budget) */
    aems_budget_estimate need;
    aems_error berr;
    aems_error_clear(&berr);
    if (aems_pipeline_estimate(&design, &need, &berr) == AEMS_OK &&
        aems_pipeline_budget_check_design(&design, &need, &budget, &berr) != AEMS_OK) {
        if (berr.line > 0)
            aems_error_print(stderr, &berr); /* FILE:LINE: error: at the element */
        else
            fprintf(stderr, "aems run: %s: %s\n", design.source, berr.message);
        fprintf(stderr, "aems run: nothing in %s was changed\n", outdir);
        return AEMS_EXIT_INPUT;
    }
    static aems_pipeline_result res;
    aems_error err;
    int rc = cli_compute(&design, &res, &err);
    if (rc == AEMS_EDESIGN) {
        /* the design cannot be realised: name the member's line; nothing is written */
        if (!err.file[0])
            aems_error_locate(&err, design.source, 0);
        aems_error_print(stderr, &err);
        fprintf(stderr, "aems run: the design cannot be realised; nothing in %s was changed\n",
                outdir);
        aems_pipeline_result_free(&res);
        return AEMS_EXIT_VERDICT;
    }
    if (rc == AEMS_EINVAL && err.line > 0) {
        /* unusable input at a member (a section that cannot carry its load): exit 2 */
        aems_error_print(stderr, &err);
        fprintf(stderr, "aems run: the design is unusable; nothing in %s was changed\n",
                outdir);
        aems_pipeline_result_free(&res);
        return AEMS_EXIT_INPUT;
    }
    if (rc != AEMS_OK) {
        fprintf(stderr, "aems run: %s: %s\n", design.source, err.message);
        aems_pipeline_result_free(&res);
        /* a solver failure is a property of the input (spec: numerical faults are input
         * errors), as are unusable values and unknown names */
        return rc == AEMS_EINVAL || rc == AEMS_EPARSE || rc == AEMS_EDESIGN ||
                       rc == AEMS_ESOLVER || rc == AEMS_ENOTFOUND
                   ? AEMS_EXIT_INPUT
                   : AEMS_EXIT_INTERNAL;
    }
    aems_pipeline_files files;
    rc = aems_pipeline_write(&res, outdir, &files, &err);
    if (rc != AEMS_OK) {
        if (err.flags & AEMS_ERROR_OUTPUT_MIXED)
            fprintf(stderr, "aems run: %s\n", cli_error_text(&err));
        else
            fprintf(stderr, "aems run: %s (nothing in %s was changed)\n", cli_error_text(&err),
                    outdir);
        aems_pipeline_result_free(&res);
        /* an output folder that cannot be written (or named) is the user's to fix */
        return rc == AEMS_ENOMEM ? AEMS_EXIT_INTERNAL : AEMS_EXIT_INPUT;
    }
    printf("aems run: %s (%s)\n", design.title, design.source);
    for (int s = 0; s < AEMS_STAGE_COUNT; s++)
        printf("  %-9s %-8s %s\n", aems_stage_name(s), aems_stage_state_name(res.stage[s].state),
               res.stage[s].note);
    printf("verdict: %s\n", res.verdict[0] ? res.verdict : "none");
    printf("wrote %zu files to %s/\n", files.n, outdir);
    printf("report: %s/report.html (and %s/report.md)\n", outdir, outdir);
    int verdict_ok = res.verdict_pass;
    aems_pipeline_result_free(&res);
    return verdict_ok ? AEMS_EXIT_OK : AEMS_EXIT_VERDICT;
}
