/* aems — verification of the exported FE model in a real solver (CalculiX ccx 2.20).
 *
 * The CalculiX exporter (aems_export_calculix, include/aems/export.h) writes into one folder:
 *   ccx_axial_<member>.inp  a linear *STATIC case per member: every shell of the member (all
 *                           n instances), the held ring fixed in x, the other ring moved by
 *                           u_m in x, three lateral point constraints per instance against
 *                           rigid-body motion only, RF of both rings and EVOL/EMAS of the
 *                           member printed (TOTALS=ONLY);
 *   ccx_mass.inp            every shell of the model (all nodes held) with EVOL/EMAS per part,
 *                           and every lumped mass on its own node hung from a grounded spring
 *                           under gravity, so that the ground reaction is m g as ccx reads it;
 *   ccx_verify.json         the design values to compare with (see docs/calculix-verification.md).
 * aems_verify_dir() runs ccx on each deck in that folder and compares: the FE axial stiffness
 * RF/u against n E A / l, the FE shell mass against n rho A l, and the FE total mass (shells +
 * lumped masses) against the LMS total mass m = m1 + m2 (paper eq. 6). SI units throughout.
 *
 * A ccx 2.20 run is accepted only if it exits 0, its standard output holds "Job finished",
 * holds no "*ERROR" and no "cannot be inter" (a failed interpolation warning), and its .dat
 * file is not empty: ccx exits 0 on a misspelled keyword or a missing file. */
#ifndef AEMS_VERIFY_H
#define AEMS_VERIFY_H

#include <stddef.h>

#include "aems/error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define AEMS_VERIFY_MANIFEST "ccx_verify.json"
#define AEMS_VERIFY_TOL_DEFAULT 0.01
#define AEMS_VERIFY_NAME_MAX 64

/* One "total ... for set NAME and time T" block of a ccx .dat file. */
typedef struct aems_ccx_total {
    char what[32];                   /* "force", "volume", "mass", ... (first word(s)) */
    char set[AEMS_VERIFY_NAME_MAX];  /* the set name as ccx prints it (upper case) */
    double time;                     /* step time of the block */
    double v[6];                     /* the values (force: fx, fy, fz) */
    int n;                           /* how many values the block holds */
} aems_ccx_total;

/* The totals of one .dat file, in file order. Free with aems_ccx_dat_free. */
typedef struct aems_ccx_dat {
    aems_ccx_total *totals;
    size_t n;
} aems_ccx_dat;

/* Parse the text of a ccx .dat file (only the TOTALS=ONLY blocks). A block header without a
 * value line is AEMS_EPARSE naming the set. */
int aems_ccx_dat_parse(const char *text, size_t len, aems_ccx_dat *out, aems_error *err);
void aems_ccx_dat_free(aems_ccx_dat *d);

/* The last block of kind `what` ("force", "volume", "mass") for set `set` (case-insensitive),
 * or NULL. */
const aems_ccx_total *aems_ccx_dat_find(const aems_ccx_dat *d, const char *what,
                                        const char *set);

/* Decide whether a finished ccx run can be trusted (the acceptance rule above). Returns 1 if
 * accepted, else 0 with the reason in why (nullable). */
int aems_ccx_run_accepted(int exit_status, const char *stdout_text, long dat_size_bytes,
                          char *why, size_t why_size);

/* The ccx executable: the first "ccx" on PATH. AEMS_ENOTFOUND (with the apt-get command to
 * install calculix-ccx in the message) when there is none. */
int aems_ccx_find(char *path, size_t size, aems_error *err);

/* Run `ccx -i JOB` in folder dir (JOB.inp must exist there, else AEMS_ENOTFOUND), save its
 * merged stdout/stderr to JOB.log (atomically), check the acceptance rule and parse JOB.dat.
 * A rejected run (a ccx killed by a signal included) is AEMS_ESOLVER with the reason and the
 * log's path; a .dat that does not parse is AEMS_EPARSE; I/O failures are AEMS_EIO. A stale
 * JOB.dat is removed first. */
int aems_ccx_run(const char *ccx, const char *dir, const char *job, aems_ccx_dat *out,
                 aems_error *err);

/* One row of the verdict: one member (axial stiffness and shell mass). */
typedef struct aems_verify_member {
    char name[AEMS_VERIFY_NAME_MAX];
    int count;                    /* identical instances n in the deck */
    double k_fe_N_per_m;          /* |RF_x of the held ring| / u */
    double k_design_N_per_m;      /* n E A / l */
    double k_dev;                 /* k_fe / k_design - 1 */
    double m_fe_kg;               /* EMAS of the member's shells */
    double m_design_kg;           /* n rho A l */
    double m_dev;
    double v_fe_m3;               /* EVOL of the member's shells */
    int pass;                     /* |k_dev| <= tol and |m_dev| <= tol and the run accepted */
    char note[256];               /* why it failed (empty if passed) */
} aems_verify_member;

/* The mass balance of the whole model (ccx_mass.inp). */
typedef struct aems_verify_mass {
    int present;                  /* 0 if the manifest has no mass deck */
    double shells_fe_kg;          /* EMAS over every part */
    double shells_design_kg;      /* the exporter's shell mass of every part */
    double lumped_fe_kg;          /* sum of ground reactions / g */
    double lumped_design_kg;      /* sum of the lumped masses written */
    double total_fe_kg;           /* shells + lumped */
    double total_design_kg;       /* LMS m = m1 + m2 */
    double dev;                   /* total_fe / total_design - 1 */
    int pass;
    char note[256];
} aems_verify_mass;

typedef struct aems_verify_report {
    aems_verify_member *members;
    size_t n_members;
    aems_verify_mass mass;
    double tol;                   /* relative tolerance used */
    int pass;                     /* every row passed */
} aems_verify_report;

/* Progress of the ccx jobs: called before job i (1-based) of n starts (seconds < 0) and
 * after it ended (seconds: its wall time; accepted: 1 when ccx's run was accepted). */
typedef void (*aems_verify_progress_fn)(const char *job, size_t i, size_t n, double seconds,
                                        int accepted, void *user);

/* The files ccx writes beside JOB.dat that aems does not read: removed after each job unless
 * aems_verify_options.keep (JOB.dat and JOB.log stay). */
#define AEMS_VERIFY_SCRATCH_EXT {".frd", ".sta", ".cvg", ".12d"}
#define AEMS_VERIFY_SCRATCH_FILE "spooles.out"

typedef struct aems_verify_options {
    const char *ccx;              /* ccx executable; NULL: search PATH */
    double tol;                   /* <= 0: the manifest's, else AEMS_VERIFY_TOL_DEFAULT */
    /* --- additive fields (issue 14) --- */
    int keep;                     /* 1: keep ccx's scratch files (JOB.frd for cgx, ...) */
    aems_verify_progress_fn progress; /* NULL: silent */
    void *progress_user;
} aems_verify_options;

struct cJSON;

/* The report as the JSON object of `aems verify --json` (src/verify/verify_json.c): dir, tolerance,
 * members[], mass (when present), pass. NULL when out of memory. */
struct cJSON *aems_verify_report_json(const char *dir, const aems_verify_report *r);

/* Run every deck named by dir/ccx_verify.json and fill the report. Unusable input (a dir
 * that does not exist or is not a folder, no manifest, malformed manifest, a deck it names
 * missing) is AEMS_ENOTFOUND/AEMS_EPARSE;
 * ccx missing is AEMS_ESOLVER with the install command (checked after the manifest); a
 * failure that says nothing about the model (a JOB.log that cannot be written, fork, memory)
 * is AEMS_EIO/AEMS_ENOMEM. A ccx run that is rejected (or whose .dat does not parse) or a
 * deviation beyond tol is not an error: the row fails with the reason in its note and
 * report->pass is 0. */
int aems_verify_dir(const char *dir, const aems_verify_options *opt, aems_verify_report *out,
                    aems_error *err);
void aems_verify_report_free(aems_verify_report *r);

#ifdef __cplusplus
}
#endif
#endif
