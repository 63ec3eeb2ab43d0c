/* cmd_pulse.c — `aems pulse [DESIGN.xml]`: the payload pulse of the design's LMS run for an
 * occupant (sled) model, as an LS-DYNA *DEFINE_CURVE include with a prescribed-motion stub
 * and as CSV, and its occupant load criterion (issue 14 items 1–2, docs/pulse.md). Parses,
 * calls the pipeline's steps, prints. Options come from one static cli_option table (cli_parse
 * reads argv from it, cli_usage prints --help from it). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aems/design.h"
#include "aems/io.h"
#include "aems/pipeline.h"
#include "aems/pulse.h"
#include "cli.h"

enum { OPT_OUT = 'o', OPT_CSV = 1000, OPT_FILTER, OPT_DT, OPT_KIND, OPT_UNITS, OPT_PID };

/* The option table: cli_parse reads argv from it and cli_usage prints --help from it. */
static const cli_option options[] = {
    {"output", OPT_OUT, 'o', "FILE", "the LS-DYNA include (default pulse.k; - for stdout)"},
    {"csv", OPT_CSV, 0, "FILE", "also the pulse as CSV (t_s, v_m_per_s, decel_g)"},
    {"filter", OPT_FILTER, 0, "F", "raw (default), cfc60 or cfc180: the deceleration's filter"},
    {"dt", OPT_DT, 0, "S", "output interval in s (default 1e-4: the LMS's 10 kHz)"},
    {"kind", OPT_KIND, 0, "K",
     "velocity (default) or deceleration (adds the acceleration curve)"},
    {"units", OPT_UNITS, 0, "U", "mm-ms-kg (default), si or mm-s-tonne"},
    {"sled-pid", OPT_PID, 0, "N", "the sled's rigid part in the stub (default 1)"},
    {0},
};

static const cli_command command = {
    "pulse", "[DESIGN.xml] [OPTIONS]",
    "the payload (m1) pulse of the LMS run for a sled model, and its occupant load\n"
    "criterion (OLC, Euro NCAP TB 027, on the CFC 180 pulse); without DESIGN.xml the\n"
    "built-in paper validation case\n",
    options,
    "exit status: 0 ok, 2 unusable input, 3 internal error\n",
};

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

/* `aems pulse`: parse, run the pipeline on the design, turn m1's deceleration into the sled
 * pulse and its OLC (the pipeline's pulse step), write the include (and CSV) and print. */
int aems_cli_pulse(int argc, char **argv)
{
    const char *out = "pulse.k", *csv = NULL, *file = NULL;
    double cfc = 0, dt = 1e-4;
    long pid = 1;
    aems_pulse_write_options wo = {AEMS_PULSE_VELOCITY, "mm-ms-kg", 1, 9001, NULL};
    static aems_design design;
    cli_args a;
    int early = cli_begin(&command, argc, argv, &a);
    if (early >= 0)
        return early;
    for (int i = 0; i < a.n_opts; i++) {
        const char *val = a.opt[i].value;
        switch (a.opt[i].key) {
        case OPT_OUT: out = val; break;
        case OPT_CSV: csv = val; break;
        case OPT_FILTER:
            if (!strcmp(val, "raw")) cfc = 0;
            else if (!strcmp(val, "cfc60")) cfc = 60;
            else if (!strcmp(val, "cfc180")) cfc = 180;
            else {
                fprintf(stderr, "aems pulse: --filter: '%s' is not raw, cfc60 or cfc180\n", val);
                return AEMS_EXIT_INPUT;
            }
            break;
        case OPT_DT:
            if (cli_parse_double("--dt", val, &dt) != 0)
                return AEMS_EXIT_INPUT;
            if (!(dt >= 1e-6 && dt <= 1e-2)) {
                fprintf(stderr, "aems pulse: --dt: %g s is outside 1e-6 .. 1e-2 s\n", dt);
                return AEMS_EXIT_INPUT;
            }
            break;
        case OPT_KIND:
            if (!strcmp(val, "velocity")) wo.kind = AEMS_PULSE_VELOCITY;
            else if (!strcmp(val, "deceleration")) wo.kind = AEMS_PULSE_DECELERATION;
            else {
                fprintf(stderr, "aems pulse: --kind: '%s' is not velocity or deceleration\n",
                        val);
                return AEMS_EXIT_INPUT;
            }
            break;
        case OPT_UNITS:
            if (strcmp(val, "si") && strcmp(val, "mm-ms-kg") && strcmp(val, "mm-s-tonne")) {
                fprintf(stderr, "aems pulse: --units: '%s' is not si, mm-ms-kg or mm-s-tonne\n",
                        val);
                return AEMS_EXIT_INPUT;
            }
            wo.units = val;
            break;
        case OPT_PID:
            if (cli_parse_long("--sled-pid", val, 1, 99999999, &pid) != 0)
                return AEMS_EXIT_INPUT;
            wo.sled_pid = pid;
            break;
        default: break;
        }
    }
    if (cli_one_positional(&command, &a, "design file", &file) != 0)
        return AEMS_EXIT_INPUT;
    if (csv && cli_same_file(out, csv)) {
        /* the second write would replace the first: refuse before anything runs */
        fprintf(stderr, "aems pulse: --csv: '%s' is also the --output file: give two names\n",
                csv);
        return AEMS_EXIT_INPUT;
    }
    if (cli_load_design(file, &design) != 0)
        return AEMS_EXIT_INPUT;
    static aems_pipeline_result res;
    aems_error err;
    int rc = cli_compute(&design, &res, &err);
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
