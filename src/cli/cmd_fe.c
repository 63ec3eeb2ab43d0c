/* cmd_fe.c — `aems fe DIR [--run]`: read what OpenRadioss wrote for the decks in DIR and
 * lay it over the LMS of `aems run -o DIR` (include/aems/feresults.h, docs/fe-results.md):
 * DIR/fe.json, DIR/fe_history.csv, DIR/fe_report.html. With --run, OpenRadioss is run on
 * DIR/aems_crash.k first. Options come from one static cli_option table (cli_parse reads
 * argv from it, cli_usage prints --help from it). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aems/design.h"
#include "aems/feresults.h"
#include "aems/pipeline.h"
#include "cli.h"

/* Exit status when --run finds no solver (documented in --help and docs/fe-results.md). */
#define FE_EXIT_NO_SOLVER AEMS_EXIT_INTERNAL

enum { OPT_RUN = 1, OPT_OPENRADIOSS, OPT_THREADS, OPT_JSON, OPT_MEMBERS, OPT_MESH_STUDY };

/* The option table: cli_parse reads argv from it and cli_usage prints --help from it. */
static const cli_option options[] = {
    {"run", OPT_RUN, 0, NULL, "run OpenRadioss (Starter, then Engine) on DIR/aems_crash.k first"},
    {"openradioss", OPT_OPENRADIOSS, 0, "DIR",
     "OpenRadioss install (exec/ and hm_cfg_files/); else $AEMS_OPENRADIOSS, else PATH"},
    {"threads", OPT_THREADS, 0, "N", "OpenMP threads of the run (default 2)"},
    {"json", OPT_JSON, 0, NULL, "print fe.json to stdout as well"},
    {"members", OPT_MEMBERS, 0, "OUT",
     "write the member crush decks of DESIGN (built-in case without) into\n"
     "OUT/members/NAME/ with OUT/members.json; aems fe OUT reads their results"},
    {"mesh-study", OPT_MESH_STUDY, 0, "OUT",
     "write the full deck at element sizes H/5, 2H/5, 4H/5 into OUT/size-1..3/\n"
     "and the member crush decks, with OUT/mesh_study.json"},
    {0},
};

static const cli_command command = {
    "fe", "DIR [OPTIONS] | --members OUT [DESIGN.xml] | --mesh-study OUT [DESIGN.xml]",
    "  Reads OpenRadioss' time history (aems_crashT01 + _TITLES, or\n"
    "  aems_crashT01.csv), its listings (aems_crash_0000.out, _0001.out), the deck\n"
    "  aems_crash.k and the LMS results (summary.json, lms_history.csv) in DIR and\n"
    "  writes DIR/fe.json, DIR/fe_history.csv and DIR/fe_report.html. On a folder of\n"
    "  --members or --mesh-study (members.json, mesh_study.json) it reads each\n"
    "  member / size folder and writes DIR/fe.json and DIR/fe_report.html with the\n"
    "  member crush and mesh-study tables (docs/fe-study.md).\n",
    options,
    "exit status: 0 ok, 2 unusable input (no deck or time history), 3 no\n"
    "             OpenRadioss found for --run, a failed run or an internal error\n",
};

/* The FE-against-LMS table of `aems fe` (what fe.json holds, for a reader). */
static void print_summary(const aems_fe_results *r)
{
    const aems_fe_listing *l = &r->listing;
    printf("aems fe: %s (%s)\n", r->solver_name, r->th_file);
    if (l->starter_found)
        printf("  Starter: %d error(s), %d warning(s), %.2f s\n", l->starter_errors,
               l->starter_warnings, l->starter_wall_s);
    else
        printf("  Starter: no listing aems_crash_0000.out\n");
    if (l->engine_found)
        printf("  Engine: %s, %ld cycles, %.2f s\n",
               l->completed ? "NORMAL TERMINATION" : "not completed", l->cycles, l->engine_wall_s);
    else
        printf("  Engine: no listing aems_crash_0001.out (completion unknown)\n");
    if (isfinite(r->wall_s_per_ms))
        printf("  Engine wall time: %.3g s per simulated ms (%.2f s for %.4g ms)\n",
               r->wall_s_per_ms, l->engine_wall_s,
               l->engine_wall_s / r->wall_s_per_ms);
    printf("%-40s %10s %10s %10s %10s\n", "quantity", "unit", "FE", "LMS", "FE - LMS");
    for (size_t i = 0; i < r->n_diffs; i++) {
        const aems_fe_diff *d = &r->diff[i];
        printf("%-40s %10s %10.4g %10.4g %10.4g\n", d->quantity, d->unit, d->fe * d->scale,
               d->lms * d->scale, (d->fe - d->lms) * d->scale);
    }
    printf("%-40s %10s %10s %10s\n", "crash mode", "", r->crash_mode_fe,
           r->crash_mode_lms[0] ? r->crash_mode_lms : "-");
    printf("%-40s %10s %10s %10s\n", "body reached the wall", "",
           r->body_reached_wall_fe ? "yes" : "no", "no");
    if (r->note[0])
        printf("note: %s\n", r->note);
    printf("wrote %s/fe.json, %s/fe_history.csv, %s/fe_report.html\n", r->dir, r->dir, r->dir);
}

/* `aems fe --members OUT` / `--mesh-study OUT [DESIGN]`: compute the design through the
 * pipeline, then write the decks through its steps. */
static int write_study(const char *out, int mesh_study, const char *design_path)
{
    static aems_design design;
    if (cli_load_design(design_path, &design) != 0)
        return AEMS_EXIT_INPUT;
    static aems_pipeline_result res;
    aems_error err;
    int rc = cli_compute(&design, &res, &err);
    aems_export_options o = {0};
    o.templates_dir = design.export_.templates_dir[0] ? design.export_.templates_dir : NULL;
    o.design_source = design.source;
    static aems_mesh_study st;
    if (rc == AEMS_OK)
        rc = mesh_study ? aems_pipeline_mesh_study(&res, out, &o, &st, &err)
                        : aems_pipeline_member_decks(&res, out, 0.0, &o, &st.members, &err);
    aems_pipeline_result_free(&res);
    if (rc != AEMS_OK) {
        fprintf(stderr, "aems fe: %s: %s\n", design.source, cli_error_text(&err));
        return rc == AEMS_ENOMEM ? AEMS_EXIT_INTERNAL : AEMS_EXIT_INPUT;
    }
    for (int k = 0; mesh_study && k < AEMS_MESH_STUDY_SIZES; k++)
        printf("  %s/%s/aems_crash.k: element size %.4g mm (%.3g per H = %.4g mm of %s), %ld "
               "shells\n", out, st.size[k].folder, st.size[k].element_size_m * 1e3,
               st.h_min_m / st.size[k].element_size_m, st.h_min_m * 1e3, st.h_member,
               st.size[k].elements);
    for (size_t i = 0; i < st.members.n; i++) {
        const aems_member_deck *d = &st.members.deck[i];
        printf("  %s/%s/aems_crash.k: V %.4g m/s, mass %.5g kg, stroke %.4g mm, t_end %.4g "
               "ms, %ld shells\n", out, d->folder, d->closing_speed_m_per_s, d->mass_kg,
               d->stroke_m * 1e3, d->t_end_s * 1e3, d->elements);
    }
    printf("wrote %s/%s%s (not run in a solver: run each aems_crash.k, then aems fe %s)\n", out,
           mesh_study ? AEMS_MESH_STUDY_MANIFEST " and " : "", AEMS_MEMBERS_MANIFEST, out);
    return AEMS_EXIT_OK;
}

/* `aems fe DIR` on a --members / --mesh-study folder: each folder's results, the tables. */
static int read_study(const char *dir)
{
    static aems_member_crush_set mc;
    static aems_mesh_study_set ms;
    aems_error err;
    int rc = aems_pipeline_fe_study(dir, &mc, &ms, &err);
    if (rc != AEMS_OK) {
        fprintf(stderr, "aems fe: %s\n", cli_error_text(&err));
        return rc == AEMS_ENOMEM ? AEMS_EXIT_INTERNAL : AEMS_EXIT_INPUT;
    }
    printf("aems fe: member crush tests in %s (%zu of %zu with results)\n", dir, mc.n_results,
           mc.n);
    printf("%-8s %8s %10s %10s %8s %10s %10s %8s %10s %8s\n", "member", "V m/s", "peak kN",
           "Pcr kN", "pk/Pcr", "mean kN", "Pmdyn kN", "mn/Pm", "Fs shr kN", "mn/Fs");
    for (size_t i = 0; i < mc.n; i++) {
        const aems_member_crush_fe *m = &mc.m[i];
        printf("%-8s %8.3f %10.2f %10.2f %8.3f %10.2f %10.2f %8.3f %10.2f %8.3f\n",
               m->deck.name, m->deck.closing_speed_m_per_s, m->peak_N * 1e-3,
               m->deck.pcr_N * 1e-3, m->peak_over_pcr, m->mean_N * 1e-3,
               m->deck.pm_dynamic_N * 1e-3, m->mean_over_pm, m->deck.fs_share_N * 1e-3,
               m->mean_over_fs_share);
    }
    if (ms.present) {
        printf("mesh study (%.0f %% wanted):\n%-8s %9s %10s %10s %9s %9s\n",
               100 * AEMS_MESH_STUDY_TOL, "folder", "size mm", "F1 kN", "F2 kN", "E2 %",
               "change %");
        for (size_t k = 0; k < ms.n; k++) {
            const aems_mesh_study_fe *z = &ms.s[k];
            printf("%-8s %9.3f %10.2f %10.2f %9.2f %9.2f\n", z->size.folder,
                   z->size.element_size_m * 1e3, z->mean_force_N[0] * 1e-3,
                   z->mean_force_N[1] * 1e-3, z->energy_share2 * 100, z->change_to_finer * 100);
        }
        if (isfinite(ms.converged_size_m))
            printf("converged from %.3f mm on (every refinement changes them < %.0f %%)\n",
                   ms.converged_size_m * 1e3, 100 * AEMS_MESH_STUDY_TOL);
        else
            printf("not converged: no size whose refinements change them < %.0f %%\n",
                   100 * AEMS_MESH_STUDY_TOL);
    }
    printf("wrote %s/fe.json, %s/fe_report.html\n", dir, dir);
    return AEMS_EXIT_OK;
}

/* Is DIR a folder of --members or --mesh-study (a manifest, no deck of its own)? */
static int is_study_dir(const char *dir)
{
    char p[1100];
    FILE *f;
    snprintf(p, sizeof p, "%s/%s", dir, AEMS_EXPORT_LSDYNA);
    if ((f = fopen(p, "r")) != NULL) {
        fclose(f);
        return 0;
    }
    snprintf(p, sizeof p, "%s/%s", dir, AEMS_MEMBERS_MANIFEST);
    if ((f = fopen(p, "r")) != NULL) {
        fclose(f);
        return 1;
    }
    return 0;
}

/* `aems fe DIR`: parse, optionally run OpenRadioss, read its results against the LMS run
 * through the pipeline's steps, write fe.json/fe_history.csv/fe_report.html and print. */
int aems_cli_fe(int argc, char **argv)
{
    int run = 0, json = 0;
    long threads = 2;
    const char *install = NULL, *dir = NULL, *study_out = NULL;
    int mesh_study = 0;
    cli_args a;
    int early = cli_begin(&command, argc, argv, &a);
    if (early >= 0)
        return early;
    for (int i = 0; i < a.n_opts; i++) {
        switch (a.opt[i].key) {
        case OPT_RUN: run = 1; break;
        case OPT_JSON: json = 1; break;
        case OPT_OPENRADIOSS: install = a.opt[i].value; break;
        case OPT_MEMBERS: study_out = a.opt[i].value, mesh_study = 0; break;
        case OPT_MESH_STUDY: study_out = a.opt[i].value, mesh_study = 1; break;
        case OPT_THREADS:
            if (cli_parse_long("--threads", a.opt[i].value, 1, 256, &threads))
                return AEMS_EXIT_INPUT;
            break;
        default: break;
        }
    }
    if (study_out) {
        const char *design_path = NULL;
        if (cli_one_positional(&command, &a, "DESIGN.xml", &design_path) != 0)
            return AEMS_EXIT_INPUT;
        return write_study(study_out, mesh_study, design_path);
    }
    if (cli_required_positional(&command, &a, "DIR", &dir) != 0)
        return AEMS_EXIT_INPUT;
    if (!run && is_study_dir(dir))
        return read_study(dir);
    aems_error err;
    aems_error_clear(&err);
    if (run) {
        aems_openradioss o;
        if (aems_openradioss_find(install, &o, &err) != AEMS_OK) {
            fprintf(stderr, "aems fe: %s\n", err.message);
            return FE_EXIT_NO_SOLVER;
        }
        fprintf(stderr, "aems fe: OpenRadioss from %s: %s, %s\n", o.how, o.starter, o.engine);
        if (aems_pipeline_openradioss(&o, dir, (int)threads, stderr, &err) != AEMS_OK) {
            fprintf(stderr, "aems fe: %s\n", err.message);
            return err.code == AEMS_ENOTFOUND ? AEMS_EXIT_INPUT : AEMS_EXIT_INTERNAL;
        }
    } else if (install) {
        fprintf(stderr, "aems fe: note: --openradioss is used with --run only\n");
    }
    aems_fe_results *r = malloc(sizeof *r);
    if (!r) {
        fprintf(stderr, "aems fe: out of memory\n");
        return AEMS_EXIT_INTERNAL;
    }
    int rc = aems_pipeline_fe_read(dir, r, &err);
    if (rc != AEMS_OK) {
        fprintf(stderr, "aems fe: %s\n", err.message);
        free(r);
        return rc == AEMS_ENOTFOUND || rc == AEMS_EPARSE || rc == AEMS_EINVAL ? AEMS_EXIT_INPUT
                                                                              : AEMS_EXIT_INTERNAL;
    }
    if (!r->has_lms)
        fprintf(stderr, "aems fe: note: no %s/summary.json: FE side only (aems run -o %s "
                "writes the LMS results)\n", dir, dir);
    int code = AEMS_EXIT_OK;
    if (aems_pipeline_fe_write(r, &err) != AEMS_OK) {
        fprintf(stderr, "aems fe: %s\n", err.message);
        /* a file of DIR that cannot be written (a folder in the way, a full disk) is the
         * user's to fix */
        code = err.code == AEMS_ENOMEM ? AEMS_EXIT_INTERNAL : AEMS_EXIT_INPUT;
    } else if (json) {
        char path[1100];
        snprintf(path, sizeof path, "%s/fe.json", dir);
        FILE *fp = fopen(path, "r");
        int ch;
        while (fp && (ch = fgetc(fp)) != EOF)
            putchar(ch);
        if (fp)
            fclose(fp);
    } else {
        print_summary(r);
    }
    aems_fe_results_free(r);
    free(r);
    return code;
}
