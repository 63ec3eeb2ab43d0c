/* cli.c — `aems` entry point: dispatch to the subcommand. */
#include <stdio.h>
#include <string.h>

#include "aems/version.h"
#include "cli.h"

static const struct {
    const char *name;
    int (*fn)(int, char **);
    const char *help;
} commands[] = {
    {"run", aems_cli_run, "the whole pipeline on a design file (or the built-in case)"},
    {"lms", aems_cli_lms, "simulate one LMS crash case (2DOF model, CVODE)"},
    {"sweep", aems_cli_sweep, "sweep r, gamma (rho, V0) and choose r and gamma"},
    {"design", aems_cli_design, "size the columns (eqs. 16-23) and check matching (eq. 24)"},
    {"export", aems_cli_export, "write the shell FE decks (LS-DYNA, Abaqus, CalculiX, VTU)"},
    {"verify", aems_cli_verify, "run CalculiX on exported verification decks"},
    {"crush", aems_cli_crush, "mean crushing force of one thin-walled tube (A&J 1984/1986)"},
    {"pulse", aems_cli_pulse, "the payload pulse for a sled model (LS-DYNA curve) and its OLC"},
    {"doe", aems_cli_doe, "a design of experiments: generate, run (Slurm or local), collect"},
    {"fe", aems_cli_fe, "read OpenRadioss results of the decks against the LMS (--run: run it)"},
};

static void usage(FILE *out)
{
    fprintf(out, "usage: aems COMMAND [OPTIONS]   (aems COMMAND --help for its options)\n\n");
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(out, "  %-8s %s\n", commands[i].name, commands[i].help);
    fprintf(out, "\n  --version  the version (also `aems version`)\n"
                 "  --help     this text (`aems COMMAND --help`: a command's options; "
                 "`man aems`)\n"
                 "exit status: 0 ok, 1 a design verdict or check failed, 2 unusable input, "
                 "3 internal error\n"
                 "             (each command's --help says what 1 means for it)\n");
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return AEMS_EXIT_INPUT;
    }
    if (!strcmp(argv[1], "--version") || !strcmp(argv[1], "version")) {
        printf("aems %s\n", aems_version());
        return AEMS_EXIT_OK;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
        usage(stdout);
        return AEMS_EXIT_OK;
    }
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (!strcmp(argv[1], commands[i].name))
            return commands[i].fn(argc - 1, argv + 1);
    fprintf(stderr, "aems: unknown command '%s'\n", argv[1]);
    usage(stderr);
    return AEMS_EXIT_INPUT;
}
