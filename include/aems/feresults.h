/* aems — reading back what a crash solver wrote for aems's decks (issue 16, item 3) and
 * laying it over the LMS prediction of the same design.
 *
 * What is read (docs/fe-results.md):
 *   - the OpenRadioss time history: the binary T01 file (a sequence of Fortran unformatted
 *     records, either byte order) with its _TITLES file, or the CSV that OpenRadioss'
 *     th_to_csv writes from them (one column per variable, forces of contacts and rigid walls
 *     as the central difference of the impulses the T01 file stores);
 *   - the Starter and Engine listings (RUN_0000.out, RUN_0001.out): errors, warnings,
 *     termination, cycles, elapsed time;
 *   - the deck aems wrote (aems_crash.k): units (*CONTROL_UNITS), the history nodes
 *     (*DATABASE_HISTORY_NODE: engine, body[, bumper]), their initial coordinates, the gap
 *     to the wall, each *PART's region (its title says "region N");
 *   - the LMS results of `aems run -o DIR` (summary.json, lms_history.csv), optional.
 * Everything is converted to SI units. */
#ifndef AEMS_FERESULTS_H
#define AEMS_FERESULTS_H

#include <stddef.h>

#include "aems/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- time-history tables (T01 or th_to_csv CSV) --------------------------------------- */

typedef enum aems_th_kind {
    AEMS_TH_TIME = 0,  /* the time column */
    AEMS_TH_GLOBAL,    /* global energies, momenta, mass, time step */
    AEMS_TH_PART,      /* one variable of one part (IE, KE, XMOM, ...) */
    AEMS_TH_GROUP      /* one variable of one item of a TH group (node, rigid wall, ...) */
} aems_th_kind;

#define AEMS_TH_NAME_MAX 104

typedef struct aems_th_column {
    aems_th_kind kind;
    char group[AEMS_TH_NAME_MAX];  /* TH group title ("TH-RWALL", "DATABASE_HISTORY_NODE") */
    long id;                       /* item id of a group (node id, wall id); part id or -1 */
    char title[AEMS_TH_NAME_MAX];  /* part or item title, trimmed; global: its name */
    char var[16];                  /* "IE", "FNX", "DX", ...; global: "" */
} aems_th_column;

/* A table of n_rows samples of n_cols variables (column 0 is time), values as the solver
 * wrote them (deck units); forces of contacts and walls as forces (not impulses). */
typedef struct aems_th {
    size_t n_rows, n_cols;
    aems_th_column *col;
    double *v;                     /* row-major: v[row * n_cols + col] */
    char source[32];               /* "T01" or "CSV" */
    char banner[AEMS_TH_NAME_MAX]; /* T01: its date and version record ("... OpenRadioss") */
} aems_th;

/* Read a T01 file; titles_path (nullable, or a missing file) gives the variable names of
 * the TH groups, else aems's table for node, interface and rigid-wall groups is used.
 * AEMS_EIO if unreadable, AEMS_EPARSE with the byte offset when a record is malformed. */
int aems_th_read_t01(const char *path, const char *titles_path, aems_th *out,
                     aems_error *err);

/* Read a th_to_csv CSV file. AEMS_EPARSE names FILE:LINE. */
int aems_th_read_csv(const char *path, aems_th *out, aems_error *err);

void aems_th_free(aems_th *th);

/* The column of a group item's variable (group title matched case-insensitively, id, var),
 * or -1. */
long aems_th_find_group(const aems_th *th, const char *group, long id, const char *var);

/* ---- LS-DYNA ASCII output files -------------------------------------------------------- */

/* The six files aems's LS-DYNA deck asks for (*DATABASE_GLSTAT, _MATSUM, _RWFORC, _NODOUT,
 * _SECFORC, _RBDOUT), named as LS-DYNA names them. */
typedef enum aems_lsascii_kind {
    AEMS_LSASCII_GLSTAT = 0,   /* global columns named by their label ("kinetic energy") */
    AEMS_LSASCII_MATSUM,       /* part columns IE, KE, XMOM.., XRBV.., HE, MASS */
    AEMS_LSASCII_RWFORC,       /* group RWFORC, id = wall: FN FX FY FZ */
    AEMS_LSASCII_NODOUT,       /* group NODOUT, id = node: DX..AZ, X Y Z (RX..ARZ) */
    AEMS_LSASCII_SECFORC,      /* group SECFORC, id = section: FX FY FZ FMAG MX.. CX.. AREA */
    AEMS_LSASCII_RBDOUT,       /* group RBDOUT, id = rigid body: X.., DX..RDZ, VX.., AX.., L* */
    AEMS_LSASCII_N
} aems_lsascii_kind;

/* The file name of a kind ("glstat"), "" for none. */
const char *aems_lsascii_name(int kind);

/* Read one LS-DYNA ASCII output file into a table (column 0 time, one row per output
 * time, values in the deck's units; source = the file kind). AEMS_EPARSE names FILE:LINE
 * (a state listing other items than the first, a malformed number line); a last state cut
 * short is dropped. */
int aems_lsascii_read(const char *path, int kind, aems_th *out, aems_error *err);

/* ---- solver listings ------------------------------------------------------------------ */

#define AEMS_FE_MSG_MAX 16

typedef struct aems_fe_message {
    int id;                        /* the listing's WARNING ID / ERROR ID */
    int count;                     /* how many times the listing gives it */
    char text[96];                 /* the line after the id ("** WARNING IN RIGID WALL") */
} aems_fe_message;

typedef struct aems_fe_listing {
    int starter_found, engine_found;
    int starter_errors, starter_warnings;   /* "N ERROR(S)", "N WARNING(S)"; -1 unknown */
    size_t n_warnings, n_errors;
    aems_fe_message warnings[AEMS_FE_MSG_MAX], errors[AEMS_FE_MSG_MAX];
    double starter_wall_s, engine_wall_s;   /* ELAPSED TIME; NAN unknown */
    int completed;                          /* Engine: NORMAL TERMINATION */
    long cycles;                            /* TOTAL NUMBER OF CYCLES; -1 unknown */
    double t_last;                          /* time of the last cycle line (deck units) */
    double energy_error_last;               /* its ERROR column, a fraction (-0.005) */
    char version[96];                       /* the T01/Starter banner ("OpenRadioss") */
} aems_fe_listing;

/* Parse a Starter listing (text of len bytes) into l (fields not in it left unchanged). */
void aems_fe_listing_parse_starter(const char *text, size_t len, aems_fe_listing *l);
/* Parse an Engine listing. */
void aems_fe_listing_parse_engine(const char *text, size_t len, aems_fe_listing *l);
void aems_fe_listing_init(aems_fe_listing *l);

/* ---- the comparison ------------------------------------------------------------------- */

typedef struct aems_fe_region {
    int region;                              /* 1 or 2 */
    double crush_max_m_fe, crush_max_m_lms;
    double t_crush_max_s_fe;
    double energy_J_fe, energy_J_lms;        /* FE: parts' IE at the end; LMS: absorbed */
    double mean_force_N_fe, mean_force_N_lms;/* energy / max crush */
    double mean_force_steady_N_fe;           /* dE/dcrush between 25 % and 75 % of the max */
    double fs_N_lms;                         /* the LMS spring's F̄s (summary tuning) */
} aems_fe_region;

typedef struct aems_fe_result_member {
    char name[64];
    long part_id;
    int region;
    double energy_J_fe;
    double mean_force_N_fe;                  /* energy / its region's max crush */
    /* LS-DYNA secforc (section id = part id): the mean axial section force over the
     * region's crush, (1/δmax) ∫ −FX dδ (loading steps only); NAN without secforc */
    double section_force_mean_N_fe;
    double pm_dynamic_N_crush;               /* the crush model's Pm,dyn (design.json) */
} aems_fe_result_member;

/* One row of the difference table. */
typedef struct aems_fe_diff {
    const char *quantity;                    /* "region 1 crush max" */
    const char *unit;                        /* display unit ("mm", "kJ", "g", ...) */
    double scale;                            /* SI value * scale = display value */
    double fe, lms;                          /* SI; NAN unknown */
} aems_fe_diff;

#define AEMS_FE_MEMBERS_MAX 32
#define AEMS_FE_DIFFS_MAX 24

/* The FE and LMS histories on their own time bases (SI). */
typedef struct aems_fe_hist {
    size_t n;
    double *t, *crush1, *crush2, *x_engine, *x_body, *v_engine, *v_body, *e1, *e2,
        *wall_force, *decel_raw, *decel_cfc, *decel_node;
} aems_fe_hist;

typedef struct aems_lms_hist {
    size_t n;
    double *t, *d1, *d2, *x1, *x2, *work1, *work2, *f2, *decel;
} aems_lms_hist;

typedef struct aems_fe_results {
    char dir[1024];
    char th_file[1024];                      /* the history read (path) */
    aems_fe_listing listing;
    char solver_name[32];                    /* "OpenRadioss" */
    /* deck */
    char units[32];                          /* "mm ms kg" */
    long node_engine, node_body, node_bumper;/* history node ids (bumper -1: none) */
    double gap_m, x0_engine_m, x0_body_m;    /* initial positions along x (SI) */
    /* results */
    int has_lms;
    aems_fe_region region[2];
    size_t n_members;
    aems_fe_result_member member[AEMS_FE_MEMBERS_MAX];
    double energy_share2_fe, energy_share2_lms;
    char crash_mode_fe[8], crash_mode_lms[8];
    double t_yield1_fe, t_full2_fe, t_yield1_lms, t_full2_lms, dp1_m_lms;
    double body_x_max_fe, body_x_max_lms;    /* payload travel towards the wall (m) */
    int body_reached_wall_fe;                /* the body node came within 1 mm of x = 0 */
    double t_body_wall_s_fe;
    double wall_force_peak_N_fe, t_wall_force_peak_s_fe, wall_force_peak_N_lms;
    double decel_peak_g_fe, decel_peak_cfc_g_fe, decel_peak_g_lms, decel_peak_cfc_g_lms;
    double energy_ratio_end_fe;              /* (IE + KE) / KE0 at the end */
    double hourglass_J_fe, contact_J_fe;
    size_t n_diffs;
    aems_fe_diff diff[AEMS_FE_DIFFS_MAX];
    aems_fe_hist fe;
    aems_lms_hist lms;
    char note[512];                          /* what was assumed (crush-2 without bumper) */
    /* LS-DYNA ASCII files found in DIR (aems_lsascii_kind order): output times read, 0 absent */
    size_t lsascii_rows[AEMS_LSASCII_N];
    /* --- additive (issue 16 item 5): the Engine's simulated time, its listing's last cycle
     * line in SI (NAN without it); wall_s_per_ms = engine_wall_s / (this in ms) */
    double engine_t_end_s;
    double wall_s_per_ms;                    /* NAN unknown */
} aems_fe_results;

/* Read DIR (files above) and compute the comparison. AEMS_ENOTFOUND when DIR holds no time
 * history or no deck; AEMS_EPARSE / AEMS_EIO name the file. The LMS files are optional
 * (has_lms = 0 and the LMS fields NAN when summary.json is absent). */
int aems_fe_read_dir(const char *dir, aems_fe_results *r, aems_error *err);
void aems_fe_results_free(aems_fe_results *r);

/* Write DIR/fe.json, DIR/fe_history.csv and DIR/fe_report.html, each atomically. */
int aems_fe_write(const aems_fe_results *r, aems_error *err);

/* The fe_report.html page (self-contained: inline SVG, no scripts). *out malloc'ed. */
int aems_report_fe_html(const aems_fe_results *r, char **out, size_t *len, aems_error *err);

/* ---- running OpenRadioss -------------------------------------------------------------- */

typedef struct aems_openradioss {
    char starter[1024], engine[1024];        /* executables */
    char root[1024];                         /* install root ("" when found on PATH) */
    char how[64];                            /* "--openradioss", "AEMS_OPENRADIOSS", "PATH" */
} aems_openradioss;

/* Find OpenRadioss: `install` (an install with exec/ and hm_cfg_files/; nullable), else the
 * environment variable AEMS_OPENRADIOSS (same), else starter_linux64_gf and
 * engine_linux64_gf on PATH. AEMS_ENOTFOUND with what was tried in the message. */
int aems_openradioss_find(const char *install, aems_openradioss *o, aems_error *err);

/* Run the Starter then the Engine on DIR/aems_crash.k in DIR (threads OpenMP threads),
 * printing a progress line to `progress` (nullable); the solver's own listings and its
 * stdout/stderr (DIR/starter.log, DIR/engine.log) are kept. AEMS_ESOLVER when a solver
 * exits non-zero or the Starter reports errors. */
int aems_openradioss_run(const aems_openradioss *o, const char *dir, int threads,
                         void *progress /* FILE * */, aems_error *err);

#ifdef __cplusplus
}
#endif
#endif
