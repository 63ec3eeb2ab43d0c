/* cmd_pulse.c — `aems pulse [DESIGN.xml]`: the payload pulse of the design's LMS run for an
 * occupant (sled) model, as an LS-DYNA *DEFINE_CURVE include with a prescribed-motion stub
 * and as CSV, and its occupant load criterion (issue 14 items 1–2, docs/pulse.md). Parses,
 * calls the pipeline and src/pulse/, prints. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aems/design.h"
#include "aems/io.h"
#include "aems/pipeline.h"
#include "aems/pulse.h"
#include "cli.h"

enum { OPT_HELP = 'h', OPT_OUT = 'o', OPT_CSV = 1000, OPT_FILTER, OPT_DT, OPT_KIND, OPT_UNITS,
       OPT_PID };

/* The option table: getopt_long's entries and the help lines, one row each. */
static const struct pulse_option {
    struct option lo;
    const char *arg, *help;
} options[] = {
    {{"output", required_argument, NULL, OPT_OUT}, "FILE", "the LS-DYNA include (default pulse.k; - for stdout)"},
    {{"csv", required_argument, NULL, OPT_CSV}, "FILE", "also the pulse as CSV (t_s, v_m_per_s, decel_g)"},
    {{"filter", required_argument, NULL, OPT_FILTER}, "F", "raw (default), cfc60 or cfc180: the deceleration's filter"},
    {{"dt", required_argument, NULL, OPT_DT}, "S", "output interval in s (default 1e-4: the LMS's 10 kHz)"},
    {{"kind", required_argument, NULL, OPT_KIND}, "K", "velocity (default) or deceleration (adds the acceleration curve)"},
    {{"units", required_argument, NULL, OPT_UNITS}, "U", "mm-ms-kg (default), si or mm-s-tonne"},
    {{"sled-pid", required_argument, NULL, OPT_PID}, "N", "the sled's rigid part in the stub (default 1)"},
    {{"help", no_argument, NULL, OPT_HELP}, NULL, "this help"},
};
#define N_OPTIONS (sizeof options / sizeof options[0])

static void usage(FILE *out)
{
    fprintf(out, "usage: aems pulse [DESIGN.xml] [OPTIONS]\n"
                 "the payload (m1) pulse of the LMS run for a sled model, and its occupant load\n"
                 "criterion (OLC, Euro NCAP TB 027, on the CFC 180 pulse); without DESIGN.xml the\n"
                 "built-in paper validation case\n");
    for (size_t i = 0; i < N_OPTIONS; i++) {
        char left[40];
        snprintf(left, sizeof left, "--%s%s%s", options[i].lo.name, options[i].arg ? " " : "",
                 options[i].arg ? options[i].arg : "");
        fprintf(out, "  %-18s %s\n", left, options[i].help);
    }
    fprintf(out, "exit status: 0 ok, 2 unusable input, 3 internal error\n");
}

/* Write the include (or the CSV) to path atomically, or to stdout for "-". */
static int write_to(const char *path, const aems_pulse *p, const aems_pulse_write_options *o,
                    int csv)
{
    aems_error err;
    aems_error_clear(&err);
    FILE *fp = stdout;
    aems_atomic_file *af = NULL;
    if (strcmp(path, "-") && aems_atomic_open(path, &af, &fp, &err) != AEMS_OK) {
        fprintf(stderr, "aems pulse: %s\n", err.message);
        return -1;
    }
    int rc = csv ? aems_pulse_write_csv(p, fp, &err) : aems_pulse_write_lsdyna(p, o, fp, &err);
    if (af) {
        if (rc == AEMS_OK)
            rc = aems_atomic_commit(af, &err);
        else
            aems_atomic_abort(af);
    }
    if (rc != AEMS_OK) {
        fprintf(stderr, "aems pulse: %s: %s\n", path, err.message);
        return -1;
    }
    return 0;
}

int aems_cli_pulse(int argc, char **argv)
{
    struct option lo[N_OPTIONS + 1];
    for (size_t i = 0; i < N_OPTIONS; i++)
        lo[i] = options[i].lo;
    memset(&lo[N_OPTIONS], 0, sizeof lo[0]);
    const char *out = "pulse.k", *csv = NULL;
    double cfc = 0, dt = 1e-4;
    long pid = 1;
    aems_pulse_write_options wo = {AEMS_PULSE_VELOCITY, "mm-ms-kg", 1, 9001, NULL};
    int key;
    optind = 1;
    while ((key = getopt_long(argc, argv, "ho:", lo, NULL)) != -1) {
        switch (key) {
        case OPT_HELP: usage(stdout); return AEMS_EXIT_OK;
        case OPT_OUT: out = optarg; break;
        case OPT_CSV: csv = optarg; break;
        case OPT_FILTER:
            if (!strcmp(optarg, "raw")) cfc = 0;
            else if (!strcmp(optarg, "cfc60")) cfc = 60;
            else if (!strcmp(optarg, "cfc180")) cfc = 180;
            else {
                fprintf(stderr, "aems pulse: --filter: '%s' is not raw, cfc60 or cfc180\n", optarg);
                return AEMS_EXIT_INPUT;
            }
            break;
        case OPT_DT:
            if (cli_parse_double("--dt", optarg, &dt) != 0)
                return AEMS_EXIT_INPUT;
            if (!(dt >= 1e-6 && dt <= 1e-2)) {
                fprintf(stderr, "aems pulse: --dt: %g s is outside 1e-6 .. 1e-2 s\n", dt);
                return AEMS_EXIT_INPUT;
            }
            break;
        case OPT_KIND:
            if (!strcmp(optarg, "velocity")) wo.kind = AEMS_PULSE_VELOCITY;
            else if (!strcmp(optarg, "deceleration")) wo.kind = AEMS_PULSE_DECELERATION;
            else {
                fprintf(stderr, "aems pulse: --kind: '%s' is not velocity or deceleration\n", optarg);
                return AEMS_EXIT_INPUT;
            }
            break;
        case OPT_UNITS:
            if (strcmp(optarg, "si") && strcmp(optarg, "mm-ms-kg") && strcmp(optarg, "mm-s-tonne")) {
                fprintf(stderr, "aems pulse: --units: '%s' is not si, mm-ms-kg or mm-s-tonne\n", optarg);
                return AEMS_EXIT_INPUT;
            }
            wo.units = optarg;
            break;
        case OPT_PID:
            if (cli_parse_long("--sled-pid", optarg, 1, 99999999, &pid) != 0)
                return AEMS_EXIT_INPUT;
            wo.sled_pid = pid;
            break;
        default: usage(stderr); return AEMS_EXIT_INPUT;
        }
    }
    if (optind < argc - 1) {
        fprintf(stderr, "aems pulse: one design file only\n");
        return AEMS_EXIT_INPUT;
    }
    static aems_design design;
    if (cli_load_design(optind < argc ? argv[optind] : NULL, &design) != 0)
        return AEMS_EXIT_INPUT;
    static aems_pipeline_result res;
    aems_pipeline_result_init(&res);
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_pipeline_compute(&design, &res, &err);
    if (rc != AEMS_OK || res.lms.n_a1 < 2) {
        fprintf(stderr, "aems pulse: %s\n", rc != AEMS_OK ? err.message : "the LMS run has no pulse");
        aems_pipeline_result_free(&res);
        return rc == AEMS_EINVAL || rc == AEMS_EPARSE || rc == AEMS_EDESIGN ? AEMS_EXIT_INPUT
                                                                            : AEMS_EXIT_INTERNAL;
    }
    size_t n = res.lms.n_a1;
    double *decel = malloc(n * sizeof *decel);
    if (!decel) {
        aems_pipeline_result_free(&res);
        return AEMS_EXIT_INTERNAL;
    }
    for (size_t k = 0; k < n; k++)
        decel[k] = -res.lms.a1_m_per_s2[k] / AEMS_G_M_PER_S2;
    double v0 = res.design.lms.v0_m_per_s;
    aems_olc_result olc;
    aems_pulse pulse;
    rc = aems_pipeline_pulse(decel, n, res.lms.a1_dt_s, v0, cfc, dt, &olc, &pulse, &err);
    free(decel);
    if (rc != AEMS_OK) {
        fprintf(stderr, "aems pulse: %s\n", err.message);
        aems_pipeline_result_free(&res);
        return AEMS_EXIT_INPUT;
    }
    wo.title = res.design.title;
    int bad = write_to(out, &pulse, &wo, 0) != 0 || (csv && write_to(csv, &pulse, &wo, 1) != 0);
    if (!bad) {
        FILE *info = strcmp(out, "-") ? stdout : stderr;
        if (olc.found)
            fprintf(info, "OLC %.2f g (CFC 180; free flight to t1 = %.2f ms, restrained to t2 = "
                          "%.2f ms, vehicle at %.3f m/s)\n", olc.olc_g, 1e3 * olc.t1_s,
                    1e3 * olc.t2_s, olc.v_t2_m_per_s);
        else
            fprintf(info, "OLC: not reached (the occupant travels less than 300 mm relative to "
                          "the vehicle within t_end)\n");
        fprintf(info, "pulse: %zu samples every %g s (%s) -> %s%s%s\n", pulse.n, pulse.dt_s,
                cfc > 0 ? (cfc == 60 ? "CFC 60" : "CFC 180") : "raw", out, csv ? ", " : "",
                csv ? csv : "");
    }
    aems_pulse_free(&pulse);
    aems_pipeline_result_free(&res);
    return bad ? AEMS_EXIT_INPUT : AEMS_EXIT_OK;
}
