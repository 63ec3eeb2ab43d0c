/* cli_verify.c — `aems verify DIR`: run CalculiX ccx on the verification decks that
 * `aems export --format calculix` wrote and print, per member, the FE axial stiffness against
 * E·A/l and the FE mass against the design mass, then the whole model's mass balance and a
 * verdict (include/aems/verify.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aems/pipeline.h"
#include "aems/verify.h"
#include "cli.h"

enum { OPT_TOLERANCE = 1, OPT_JSON, OPT_KEEP, OPT_QUIET };

#define STR_(x) #x
#define STR(x) STR_(x)

static const cli_option options[] = {
    {"tolerance", OPT_TOLERANCE, 0, "REL",
     "relative tolerance of every check (default " STR(AEMS_VERIFY_TOL_DEFAULT) " = 1 %)"},
    {"json", OPT_JSON, 0, NULL, "print the report as JSON instead of a table"},
    {"keep", OPT_KEEP, 0, NULL,
     "keep ccx's scratch files (JOB.frd for cgx, .sta, .cvg, .12d, spooles.out);\n"
     "by default only the decks, JOB.dat and JOB.log stay"},
    {"quiet", OPT_QUIET, 0, NULL, "no progress line per ccx job on stderr"},
    {0},
};

static const cli_command command = {
    "verify", "DIR [--tolerance REL] [--json] [--keep] [--quiet]",
    "  Runs CalculiX (ccx on PATH) on the decks named by DIR/" AEMS_VERIFY_MANIFEST " (written by\n"
    "  'aems export --format calculix -o DIR') and compares, per member, the FE axial\n"
    "  stiffness with n E A / l and the FE shell mass with n rho A l, and the FE total\n"
    "  mass with the LMS mass m1 + m2.\n",
    options,
    "exit status: 0 all checks pass, 1 a check failed, 2 unusable input (no decks),\n"
    "             3 ccx missing or an internal error\n",
};

/* A relative deviation in percent, with -0.000 shown as 0.000 (ccx prints 7 digits). */
static double pct(double dev)
{
    double p = 100.0 * dev;
    return fabs(p) < 5e-4 ? 0.0 : p;
}

/* A table cell: v with printf format fmt (field width `width`, then a '%' sign if fmt ends
 * with one), or "-" right-aligned in as many columns when ccx gave no value (a rejected run). */
static const char *cell(char *buf, size_t size, int width, const char *fmt, double v)
{
    size_t n = strlen(fmt);
    int pct_sign = n >= 2 && !strcmp(fmt + n - 2, "%%");
    if (isfinite(v))
        snprintf(buf, size, fmt, width, v);
    else
        snprintf(buf, size, "%*s", width + pct_sign, "-");
    return buf;
}

static const char *verdict(int pass)
{
    return pass ? "PASS" : "FAIL";
}

static void print_table(const char *dir, const aems_verify_report *r)
{
    printf("aems verify: CalculiX ccx on %s (tolerance %.3g %%)\n\n", dir, 100.0 * r->tol);
    printf("%-10s %2s %14s %14s %9s %12s %12s %9s  %s\n", "member", "n", "k FE (MN/m)",
           "nEA/l (MN/m)", "dev", "m FE (kg)", "m design", "dev", "verdict");
    for (size_t i = 0; i < r->n_members; i++) {
        const aems_verify_member *m = &r->members[i];
        char c1[32], c2[32], c3[32], c4[32];
        printf("%-10s %2d %s %14.6f %s %s %12.6f %s  %s\n", m->name, m->count,
               cell(c1, sizeof c1, 14, "%*.6f", m->k_fe_N_per_m * 1e-6),
               m->k_design_N_per_m * 1e-6, cell(c2, sizeof c2, 8, "%+*.3f%%", pct(m->k_dev)),
               cell(c3, sizeof c3, 12, "%*.6f", m->m_fe_kg), m->m_design_kg,
               cell(c4, sizeof c4, 8, "%+*.3f%%", pct(m->m_dev)), verdict(m->pass));
        if (!m->pass && m->note[0])
            printf("           %s\n", m->note);
    }
    if (r->mass.present) {
        const aems_verify_mass *b = &r->mass;
        printf("\nmass balance (ccx_mass.inp):\n");
        char c1[32], c2[32], c3[32], c4[32];
        printf("  shells   FE %s kg   exporter %12.6f kg\n",
               cell(c1, sizeof c1, 12, "%*.6f", b->shells_fe_kg), b->shells_design_kg);
        printf("  lumped   FE %s kg   deck     %12.6f kg  (ground reactions / g)\n",
               cell(c2, sizeof c2, 12, "%*.6f", b->lumped_fe_kg), b->lumped_design_kg);
        printf("  total    FE %s kg   LMS m1+m2 %11.6f kg  %s  %s\n",
               cell(c3, sizeof c3, 12, "%*.6f", b->total_fe_kg), b->total_design_kg,
               cell(c4, sizeof c4, 8, "%+*.3f%%", pct(b->dev)), verdict(b->pass));
        if (!b->pass && b->note[0])
            printf("           %s\n", b->note);
    }
    printf("\nverdict: %s\n", r->pass ? "PASS (mesh, sections and masses are what the design "
                                        "says)" : "FAIL");
}

/* One line per ccx job on stderr: "[2/5] ccx ccx_axial_k1ppp ... 1.2 s". */
static void progress(const char *job, size_t i, size_t n, double seconds, int accepted,
                     void *user)
{
    (void)user;
    if (seconds < 0)
        fprintf(stderr, "aems verify: [%zu/%zu] ccx %s ...", i, n, job);
    else
        fprintf(stderr, " %.1f s%s\n", seconds, accepted ? "" : " (run not accepted)");
    fflush(stderr);
}

int aems_cli_verify(int argc, char **argv)
{
    const char *dir = NULL;
    int json = 0, quiet = 0;
    aems_verify_options opt = {.ccx = NULL, .tol = 0.0};
    cli_args a;
    int early = cli_begin(&command, argc, argv, &a);
    if (early >= 0)
        return early;
    for (int i = 0; i < a.n_opts; i++) {
        if (a.opt[i].key == OPT_JSON) {
            json = 1;
        } else if (a.opt[i].key == OPT_KEEP) {
            opt.keep = 1;
        } else if (a.opt[i].key == OPT_QUIET) {
            quiet = 1;
        } else if (a.opt[i].key == OPT_TOLERANCE) {
            if (cli_parse_double("--tolerance", a.opt[i].value, &opt.tol))
                return AEMS_EXIT_INPUT;
            if (!(opt.tol > 0.0 && opt.tol < 1.0)) {
                fprintf(stderr, "aems verify: --tolerance: %g is not in (0, 1)\n", opt.tol);
                return AEMS_EXIT_INPUT;
            }
        }
    }
    if (cli_required_positional(&command, &a, "DIR", &dir) != 0)
        return AEMS_EXIT_INPUT;
    if (!quiet)
        opt.progress = progress;
    aems_verify_report r;
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_pipeline_verify(dir, &opt, &r, &err);
    if (rc != AEMS_OK) {
        fprintf(stderr, "aems verify: %s\n", err.message);
        return (rc == AEMS_ENOTFOUND || rc == AEMS_EPARSE || rc == AEMS_EINVAL)
                   ? AEMS_EXIT_INPUT
                   : AEMS_EXIT_INTERNAL;
    }
    int exit_code = r.pass ? AEMS_EXIT_OK : AEMS_EXIT_VERDICT;
    if (json) {
        if (cli_print_json(aems_verify_report_json(dir, &r)) != 0)
            exit_code = AEMS_EXIT_INTERNAL;
    } else {
        print_table(dir, &r);
    }
    aems_verify_report_free(&r);
    return exit_code;
}
