/* aems — design of experiments around the LMS choice, run as a Slurm job array (issue 15).
 *
 * A study is a design file with a <doe> element (docs/doe.md): factors (a member's wall
 * thickness, a scale of every thickness, r, γ, V0, ρ, element size), each with levels or a
 * range, combined as a full factorial or a Latin hypercube. The data flow:
 *
 *   aems_doe_plan_load()   the design file's <doe> → an aems_doe_plan (factors, points)
 *   aems_doe_generate()    one folder per point: its design file and everything `aems run`
 *                          writes for it (through aems_pipeline_compute/write: no second
 *                          copy of any stage), doe.csv, doe.json, submit.sbatch
 *   aems_doe_task()        one point's solver task (CalculiX verification, OpenRadioss, or
 *                          none), its status.json saying how it ended and under which Slurm
 *                          job; the body of every array task and of `aems doe run`
 *   aems_doe_collect()     every point's factors, LMS predictions, FE results and status in
 *                          one table (collect.csv, collect.json, doe_report.html)
 *
 * Every file is written atomically (aems/io.h). */
#ifndef AEMS_DOE_H
#define AEMS_DOE_H

#include <stddef.h>
#include <stdint.h>

#include "aems/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The design quantity a factor sets in each point's design file. */
typedef enum aems_doe_quantity {
    AEMS_DOE_THICKNESS = 0,   /* one member's wall t (attribute member=, unit mm|m) */
    AEMS_DOE_THICKNESS_SCALE, /* every member's t multiplied by the factor (no unit) */
    AEMS_DOE_R,               /* <energy><r> */
    AEMS_DOE_GAMMA,           /* <energy><gamma> */
    AEMS_DOE_V0,              /* <vehicle><v0> (unit as the design file takes it) */
    AEMS_DOE_RHO,             /* <vehicle><rho> */
    AEMS_DOE_ELEMENT_SIZE,    /* <export><element-size> (unit mm|m) */
    AEMS_DOE_QUANTITY_COUNT
} aems_doe_quantity;

/* "thickness", "thickness-scale", "r", "gamma", "v0", "rho", "element-size"; NULL if out
 * of range. */
const char *aems_doe_quantity_name(int q);

typedef enum aems_doe_method {
    AEMS_DOE_FULL_FACTORIAL = 0, /* every combination of the factors' levels */
    AEMS_DOE_LATIN_HYPERCUBE     /* `points` points, one per stratum of each factor */
} aems_doe_method;

/* The solver each point's task runs on its decks. */
typedef enum aems_doe_solver {
    AEMS_DOE_SOLVER_NONE = 0,    /* the LMS and column results only */
    AEMS_DOE_SOLVER_CALCULIX,    /* `aems verify` on the point's CalculiX decks */
    AEMS_DOE_SOLVER_OPENRADIOSS  /* Starter and Engine on the point's LS-DYNA deck */
} aems_doe_solver;
const char *aems_doe_solver_name(int solver); /* "none", "calculix", "openradioss" */

#define AEMS_DOE_MAX_FACTORS 8
#define AEMS_DOE_MAX_LEVELS 64
#define AEMS_DOE_MAX_POINTS 10000

typedef struct aems_doe_factor {
    int quantity;                  /* aems_doe_quantity */
    char member[AEMS_NAME_MAX];/* AEMS_DOE_THICKNESS: the member's name */
    char unit[16];                 /* written with the value; "" for ratios */
    size_t n_levels;               /* levels given (or from/to/count expanded) */
    double levels[AEMS_DOE_MAX_LEVELS];
    int has_range;                 /* from/to given (Latin hypercube samples in it) */
    double from, to;
    int line;                      /* the <factor>'s line in the design file */
    char label[96];                /* column name: "t_k1p_mm", "v0_km/h", "r", ... */
} aems_doe_factor;

typedef struct aems_doe_plan {
    char design_path[4096];        /* the study's design file */
    int method;                    /* aems_doe_method */
    int solver;                    /* aems_doe_solver */
    uint64_t seed;                 /* Latin hypercube */
    int max_parallel;              /* the %M of --array (0: no limit) */
    size_t n_factors;
    aems_doe_factor factor[AEMS_DOE_MAX_FACTORS];
    size_t n_points;
    double *values;                /* n_points x n_factors, row-major (owned) */
} aems_doe_plan;

void aems_doe_plan_init(aems_doe_plan *p);
void aems_doe_plan_free(aems_doe_plan *p);

/* Read the <doe> of a design file (the file must load as a design: it is checked with the
 * design loader first) and compute its points. Errors read FILE:LINE: error: MESSAGE at the
 * <doe> or <factor>; AEMS_EPARSE for a file without <doe>. */
int aems_doe_plan_load(const char *design_path, aems_doe_plan *plan, aems_error *err);

/* The points of a plan's factors: full factorial (the last factor varies fastest) or a Latin
 * hypercube of plan->n_points points with plan->seed (splitmix64; docs/doe.md). Fills
 * plan->values. Used by aems_doe_plan_load; public for tests. */
int aems_doe_plan_points(aems_doe_plan *plan, aems_error *err);

typedef struct aems_doe_generate_options {
    const char *aems_exe;          /* the aems binary the job array runs (absolute path) */
    int max_parallel;              /* overrides the plan's %M when > 0 */
    int quiet;                     /* no progress lines on stderr */
} aems_doe_generate_options;

/* Write the study into outdir: points/NNNN/ (design.xml and everything `aems run` writes),
 * doe.csv, doe.json (the manifest: factors, points, folders, LMS predictions), submit.sbatch
 * and run-task.sh. A point whose design cannot be realised is kept in the manifest with its
 * reason (status "invalid") and no task; unusable input writes nothing. */
int aems_doe_generate(const aems_doe_plan *plan, const char *outdir,
                      const aems_doe_generate_options *opt, aems_error *err);

typedef struct aems_doe_task_options {
    const char *ccx;               /* CalculiX executable (NULL: PATH) */
    const char *openradioss;       /* OpenRadioss install (NULL: AEMS_OPENRADIOSS, PATH) */
    int threads;                   /* solver threads (the task's --cpus-per-task) */
} aems_doe_task_options;

/* Run the task of point `id` of the study in dir and write points/NNNN/status.json:
 * {"state": "ok"|"failed"|"invalid", "reason", "slurm_job_id", "slurm_array_job_id",
 * "slurm_array_task_id", "host", "solver", "wall_s", FE results}. Returns AEMS_OK when the
 * task ran and its checks passed; a failed task is still recorded (the return says why). */
int aems_doe_task(const char *dir, long id, const aems_doe_task_options *opt, aems_error *err);

/* The point ids of the study whose status is missing or not "ok" (invalid points are not
 * rerun), ascending; *n receives the count. The array is malloc'ed (free it). */
int aems_doe_pending(const char *dir, long **ids, size_t *n, aems_error *err);

/* Format ids as a Slurm --array list ("0,3-5,9"). */
void aems_doe_array_spec(const long *ids, size_t n, char *buf, size_t size);

/* Run the tasks of ids (NULL: every point) with up to jobs processes at once, each a fork
 * of this process running aems_doe_task; progress on stderr. Returns AEMS_OK when every
 * task ended ok. */
int aems_doe_run_local(const char *dir, const long *ids, size_t n, int jobs,
                       const aems_doe_task_options *opt, aems_error *err);

/* One row of the collected table. */
typedef struct aems_doe_row {
    long id;
    double factor[AEMS_DOE_MAX_FACTORS];
    char folder[32];
    char state[16];                /* "ok", "failed", "invalid", "missing" */
    char reason[256];
    double x1_max_m, crush_m[2], peak_decel_g, cfc60_peak_g, absorbed_J[2];
    int crash_mode;                /* LMS: 1 or 2 */
    int verdict_pass;
    double fe_mass_kg, fe_mass_dev, fe_stiffness_dev_max; /* CalculiX; NAN without */
    double fe_crush_m[2];          /* OpenRadioss: each region's largest crush; NAN without */
    long slurm_array_job_id, slurm_array_task_id;         /* -1 outside Slurm */
} aems_doe_row;

typedef struct aems_doe_table {
    aems_doe_plan plan;            /* factors as in doe.json */
    size_t n_rows;
    aems_doe_row *rows;
    size_t n_ok, n_failed, n_missing, n_invalid;
} aems_doe_table;

/* Read doe.json and every point's status into one table, and write collect.csv,
 * collect.json and doe_report.html into dir. */
int aems_doe_collect(const char *dir, aems_doe_table *table, aems_error *err);
void aems_doe_table_free(aems_doe_table *t);

#ifdef __cplusplus
}
#endif
#endif
