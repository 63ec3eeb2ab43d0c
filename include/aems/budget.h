/* aems — the resource budget of a run (issue 12 F13, docs/reliability.md "Budget").
 *
 * Sizes the design file and the options accept (t_end up to 1000 s, 10^7 history samples,
 * 256 threads, 10^7 sweep points) can combine into runs that need gigabytes of memory or
 * days of CPU. Before a run starts, aems estimates its peak memory and its wall time from
 * the sizes alone (samples, points, threads) with per-item costs measured on the reference
 * machine (docs/reliability.md "Budget": the figures and the commands that measure them),
 * and refuses a run past the budget with the
 * estimate, what drives it and the option that raises the limit. The estimate is an order
 * of magnitude, not a promise: it is meant to stop a run that would take 6 days, not to
 * police one that takes 61 s instead of 50 s. */
#ifndef AEMS_BUDGET_H
#define AEMS_BUDGET_H

#include <stddef.h>

#include "aems/error.h"
#include "aems/lms.h"
#include "aems/sweep.h"

/* The default limits: 2 GiB of memory, one hour of wall time. */
#define AEMS_BUDGET_MEMORY_DEFAULT_BYTES (2.0 * 1024.0 * 1024.0 * 1024.0)
#define AEMS_BUDGET_WALL_DEFAULT_S 3600.0

/* The limits a run must stay within; a limit <= 0 means none. */
typedef struct aems_budget {
    double memory_bytes;
    double wall_s;
} aems_budget;

/* What a run is estimated to need, and the sizes that drive it. */
typedef struct aems_budget_estimate {
    double memory_bytes;      /* peak resident memory */
    double cpu_s;             /* CPU time over all threads */
    double wall_s;            /* cpu_s over the threads that run at once (<= the cores) */
    double points;            /* LMS runs (sweep points plus the one single run) */
    double history_samples;   /* samples of the single run's history (held or streamed) */
    double history_bytes;     /* the part of memory_bytes that is the held history */
    double a1_samples;        /* samples of the 10 kHz deceleration record of one run */
    int threads;              /* threads the sweep runs on (1 without a sweep) */
    int history_streamed;     /* 1: the history goes to a file as it is made, not held */
} aems_budget_estimate;

/* The default budget (2 GiB, 1 h). */
void aems_budget_default(aems_budget *b);

/* Start an estimate at the cost of the program itself (no run). */
void aems_budget_estimate_init(aems_budget_estimate *e);

/* Add one LMS run of case c with options o (its history unless o->record_history is 0 or
 * `streamed` is 1, its 10 kHz record when o->a1_dt_s > 0). crush: the springs are the
 * tubes' own envelopes (the crush tuning costs about 8 times the paper's per run). */
void aems_budget_add_run(aems_budget_estimate *e, const aems_lms_case *c,
                         const aems_lms_options *o, int crush, int streamed);

/* Add the sweep of cfg: every point (and the rule-1 companions, at most one per point), the
 * buffers of each thread, and the result the sweep holds. */
void aems_budget_add_sweep(aems_budget_estimate *e, const aems_sweep_config *cfg);

/* AEMS_OK when e fits b; else AEMS_EINVAL with a message that gives the estimate, what
 * drives it (samples, points, threads), the limit and the option that raises it
 * (`--max-memory`, `--max-time`). */
int aems_budget_check(const aems_budget_estimate *e, const aems_budget *b, aems_error *err);

/* Parse a memory size for --max-memory: a number with an optional K, M, G or T suffix
 * (powers of 1024; no suffix: bytes), or "none" (no limit, stored as 0). Returns 0 or -1. */
int aems_budget_memory_parse(const char *text, double *bytes);

/* Parse a duration for --max-time: a number with an optional s, min or h suffix (no
 * suffix: seconds), or "none" (no limit, stored as 0). Returns 0 or -1. */
int aems_budget_time_parse(const char *text, double *seconds);

#endif
