/* cli.h — the aems command-line front end: one file per subcommand (src/cli_<name>.c). The
 * CLI only parses options, calls the library stages and prints; no physics lives here.
 * Exit status: 0 ok, 1 a design verdict failed, 2 unusable input, 3 internal/solver error. */
#ifndef AEMS_CLI_H
#define AEMS_CLI_H

#include <cjson/cJSON.h>

#include "aems/error.h"

enum { AEMS_EXIT_OK = 0, AEMS_EXIT_VERDICT = 1, AEMS_EXIT_INPUT = 2, AEMS_EXIT_INTERNAL = 3 };

int aems_cli_lms(int argc, char **argv);
int aems_cli_sweep(int argc, char **argv);
int aems_cli_design(int argc, char **argv);
int aems_cli_export(int argc, char **argv);
int aems_cli_verify(int argc, char **argv);
int aems_cli_run(int argc, char **argv);
int aems_cli_crush(int argc, char **argv);
int aems_cli_doe(int argc, char **argv);
int aems_cli_pulse(int argc, char **argv);
int aems_cli_fe(int argc, char **argv);

/* Parse a finite double for option `opt`; on failure print "aems: OPT: 'VAL' is not a
 * number" to stderr and return -1. */
int cli_parse_double(const char *opt, const char *val, double *out);

/* Parse an integer in [lo, hi] for option `opt`, printing a message on failure. */
int cli_parse_long(const char *opt, const char *val, long lo, long hi, long *out);

/* Parse an integration method, "adams", "bdf" or "taylor" (aems_lms_method_name), for
 * option `opt`, printing a message on failure. */
int cli_parse_method(const char *opt, const char *val, int *method);

/* err as one line (aems_error_format: "FILE:LINE: error: MESSAGE" when it names a file, the
 * message alone otherwise), in a buffer reused by the next call. */
const char *cli_error_text(const aems_error *err);

/* Print a cJSON tree to stdout (formatted, newline-terminated) and delete it. Returns 0, or
 * -1 if the tree is NULL or printing failed. */
int cli_print_json(cJSON *root);

/* cJSON number, or JSON null when v is NAN/inf (times that never happen). */
cJSON *cli_json_number(double v);

/* Load the design file at `path` (all its errors printed to stderr as FILE:LINE: error:
 * MESSAGE), or the built-in paper validation case when path is NULL. Returns 0, or -1 after
 * printing (the caller exits with AEMS_EXIT_INPUT). */
struct aems_design;
int cli_load_design(const char *path, struct aems_design *design);

/* The positional DESIGN argument of a subcommand: the first argument that is neither an
 * option nor the value of one. `flags` lists the options that take no value (NULL-ended);
 * every other "-..." argument is taken to consume the next one. NULL if there is none. */
const char *cli_find_design_arg(int argc, char **argv, const char *const *flags);

/* The FE model input of a design file (tuning, column design, FE mapping as `aems run`
 * does; aems/pipeline.h). Prints the error and returns -1 when the design cannot be sized. */
struct aems_fe_input;
int cli_design_fe_input(const struct aems_design *design, struct aems_fe_input *in);

/* Spring tuning of aems lms/sweep/design/run --tuning: paper (F̄s = F̄p/s, the default) or
 * crush (each spring the envelope of its tubes, docs/crush-model.md). */
enum { AEMS_TUNING_PAPER = 0, AEMS_TUNING_CRUSH = 1 };
int cli_parse_tuning(const char *opt, const char *val, int *tuning);

/* The crush tuning of case `c` with the columns `in` (the design `d` gives the LMS options):
 * prints "WHO: error: ..." and returns -1 when it cannot be done. */
struct aems_crush_tuned;
struct aems_column_input;
struct aems_lms_case;
int cli_crush_tune(const char *who, const struct aems_design *d, const struct aems_lms_case *c,
                   const struct aems_column_input *in, struct aems_crush_tuned *out);

#endif
