/* cli.h — the aems command-line front end: one file per subcommand (src/cli/cmd_<name>.c).
 * The CLI only parses options, calls the pipeline's steps (include/aems/pipeline.h) and
 * prints; no physics and no stage call lives here (tests/t_cli_calls.sh checks it).
 * Exit status: 0 ok, 1 a design verdict failed, 2 unusable input, 3 internal/solver error.
 *
 * Options: each command has one static table of cli_option; cli_parse reads argv with
 * getopt_long built from that table, and cli_usage prints the --help text from the same
 * table, so that an option cannot be parsed without being documented or the reverse. */
#ifndef AEMS_CLI_H
#define AEMS_CLI_H

#include <stdio.h>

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

/* One option of a command. An entry with name NULL and a help text is a heading line of
 * the --help text; the table ends with an all-zero entry. */
typedef struct cli_option {
    const char *name;   /* long name without "--" ("t-end"), NULL for a heading */
    int key;            /* the command's identifier of the option (>= 1; also the short
                         * option letter when short_name is set) */
    int short_name;     /* 'o' for -o, or 0 */
    const char *arg;    /* its value's placeholder ("FILE"), NULL when it takes none */
    const char *help;   /* the --help line; '\n' starts an indented continuation line */
} cli_option;

/* A command: its synopsis, the text before and after the option list, the option table. */
typedef struct cli_command {
    const char *name;      /* "lms" */
    const char *synopsis;  /* after "usage: aems NAME " */
    const char *intro;     /* printed after the usage line (may be NULL) */
    const cli_option *options;
    const char *outro;     /* printed after the option list (may be NULL) */
} cli_command;

#define CLI_MAX_ARGS 128

/* The command line parsed against a table: the options in the order given (key and value)
 * and the positional arguments. */
typedef struct cli_args {
    int n_opts;
    struct {
        int key;
        char name[40];     /* "--t-end" (as documented, for messages) */
        const char *value; /* NULL for an option without value */
    } opt[CLI_MAX_ARGS];
    int n_pos;
    const char *pos[CLI_MAX_ARGS];
    int help; /* -h/--help was given (every command has it) */
} cli_args;

/* Parse argv (argv[0] the command name) with getopt_long against cmd->options (plus
 * -h/--help). On a bad command line (unknown option, a value missing or empty, too many
 * arguments) prints "aems NAME: ..." to stderr and returns -1; otherwise 0. */
int cli_parse(const cli_command *cmd, int argc, char **argv, cli_args *out);

/* The --help text of a command, made from its option table. */
void cli_usage(const cli_command *cmd, FILE *out);

struct aems_design;

/* The start of every command: parse argv against the table (cli_parse). Returns -1 to go
 * on, or the exit status to return at once: 0 after printing --help to stdout, 2 after a
 * bad command line (the message on stderr). */
int cli_begin(const cli_command *cmd, int argc, char **argv, cli_args *a);

/* cli_begin, then the DESIGN argument (at most one positional) loaded into d
 * (cli_load_design): the built-in case when there is none. *file receives the path or NULL.
 * Returns -1 to go on, or the exit status to return (0 after --help, 2 bad input, 3 out of
 * memory) after printing. */
int cli_begin_design(const cli_command *cmd, int argc, char **argv, cli_args *a,
                     struct aems_design *d, const char **file);

/* At most one positional argument (DESIGN, DIR): *out = it or NULL; -1 after a message
 * naming `what` when there are more. */
int cli_one_positional(const cli_command *cmd, const cli_args *a, const char *what,
                       const char **out);

/* Exactly one positional argument (DIR): cli_one_positional, and when it is missing
 * "aems CMD: missing WHAT" and the usage on stderr; -1 after a message. */
int cli_required_positional(const cli_command *cmd, const cli_args *a, const char *what,
                            const char **out);

/* Parse a finite double for option `opt`; on failure print "aems: OPT: 'VAL' is not a
 * finite number" to stderr and return -1. */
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

/* Load the design file at `path` (all its errors printed to stderr as FILE:LINE: error:
 * MESSAGE), or the built-in paper validation case when path is NULL, through
 * aems_pipeline_load. Returns 0, or -1 after printing (AEMS_EXIT_INPUT), or -2 when out of
 * memory (AEMS_EXIT_INTERNAL). */
int cli_load_design(const char *path, struct aems_design *design);

/* The note printed when a command other than `aems run` uses a swept design's single
 * r and gamma. */
void cli_note_swept(const char *cmd, const struct aems_design *d);

/* Spring tuning of aems lms/sweep/design/run --tuning: paper (F̄s = F̄p/s, the default) or
 * crush (each spring the envelope of its tubes, docs/crush-model.md). */
enum { AEMS_TUNING_PAPER = 0, AEMS_TUNING_CRUSH = 1 };
int cli_parse_tuning(const char *opt, const char *val, int *tuning);

/* 1 when paths a and b name one file: the same text, or both existing with the same
 * device and inode (a hard link, "./x" and "x", a symlink and its target); "-" is stdout. */
int cli_same_file(const char *a, const char *b);

struct aems_budget;
struct aems_budget_estimate;

/* --max-memory SIZE and --max-time TIME of run, lms and sweep (aems/budget.h): the option
 * table entries (keys key_memory, key_time) and their parser into *b, printing a message
 * naming the option on failure (returns -1). */
#define CLI_BUDGET_OPTIONS(key_memory, key_time)                                           \
    {"max-memory", key_memory, 0, "SIZE",                                                  \
     "refuse a run estimated to need more memory: 512M, 2G (default), none"},              \
    {"max-time", key_time, 0, "TIME",                                                      \
     "refuse a run estimated to take longer: 90s, 30min, 1h (default), none"}
int cli_parse_budget(const char *opt, const char *val, int is_time, struct aems_budget *b);

/* Check estimate e against b before a run: 0, or -1 after printing "aems CMD: WHAT: the
 * message" (the estimate, what drives it, the option that raises the limit). */
int cli_check_budget(const char *cmd, const char *what, const struct aems_budget_estimate *e,
                     const struct aems_budget *b);

/* The crush tuning of case `c` with the columns `in` (the design `d` gives the LMS options):
 * prints "WHO: error: ..." and returns -1 when it cannot be done. */
struct aems_crush_tuned;
struct aems_column_input;
struct aems_lms_case;
int cli_crush_tune(const char *who, const struct aems_design *d, const struct aems_lms_case *c,
                   const struct aems_column_input *in, struct aems_crush_tuned *out);

/* aems_pipeline_compute of design d into res (initialised here) with err cleared first: the
 * whole pipeline for the commands that print from its result (run, pulse). */
struct aems_pipeline_result;
int cli_compute(const struct aems_design *d, struct aems_pipeline_result *res, aems_error *err);

#endif
