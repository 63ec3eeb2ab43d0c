/* pipeline_budget.c — the resource budget of a run (include/aems/budget.h, issue 12 F13):
 * peak memory and wall time estimated from the sizes alone, checked before anything runs.
 * The per-item costs were measured on the 2-core reference machine with /usr/bin/time and
 * bench_sweep (docs/reliability.md "Budget" gives the figures and the commands). */
#include "aems/budget.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "number.h"

/* The program with its embedded schema, templates and libraries, before any run. */
#define BASE_BYTES (24.0 * 1024 * 1024)
/* One held history sample: the aems_lms_sample (120 B) with the growth slack of its array,
 * the CSV row and the report's plot points built from it (measured: 400 B per sample in
 * aems run's peak RSS, 2e5 and 1e6 samples). */
#define HISTORY_SAMPLE_BYTES 400.0
/* One sample of the 10 kHz deceleration record of a single run: the record, its CFC
 * filtered copy, the filter's scratch, the pulse (measured: ~36 B). */
#define RUN_A1_SAMPLE_BYTES 40.0
/* The same in a sweep thread: the record and the filter's buffers (measured: 16 threads at
 * t_end 999 s, 3.67 GB peak: ~24 B a sample). */
#define SWEEP_A1_SAMPLE_BYTES 24.0
/* Each sweep thread's solver (CVODE memory, vectors) and stack. */
#define THREAD_BYTES (2.0 * 1024 * 1024)

/* CPU time of one LMS run at the paper's t_end 0.2 s (metrics only, paper tuning; bench_sweep:
 * 122.6 us per point) and what grows with the run's length: each sample of the 10 kHz record
 * (~0.1 us) and each held or streamed history sample with its CSV row (~5 us, aems run). */
#define RUN_BASE_CPU_S 150e-6
#define A1_SAMPLE_CPU_S 1e-7
#define HISTORY_SAMPLE_CPU_S 5e-6
/* The crush tuning's springs (the tubes' envelopes) cost about 3 times the paper's per run
 * from a cold start (closing-speed rounds from V0: bench_sweep's one-point breakdown, 2.6-3.2
 * x paper), what a single run (aems run, aems lms) does. */
#define CRUSH_CPU_FACTOR 3.0
/* A crush-tuned sweep starts most points warm from their neighbours' closing speeds (one
 * round), so a point costs far less than a cold one: bench_sweep 20000 2, CPU per point,
 * crush / paper 1.23-1.48 in six runs (2026-12-21, docs/crush-model.md "Speed"), rounded
 * up. */
#define CRUSH_SWEEP_CPU_FACTOR 1.6

void aems_budget_default(aems_budget *b)
{
    b->memory_bytes = AEMS_BUDGET_MEMORY_DEFAULT_BYTES;
    b->wall_s = AEMS_BUDGET_WALL_DEFAULT_S;
}

void aems_budget_estimate_init(aems_budget_estimate *e)
{
    memset(e, 0, sizeof *e);
    e->memory_bytes = BASE_BYTES;
    e->threads = 1;
}

/* Samples of an interval dt over t_end (0 when dt <= 0: none kept). */
static double samples(double t_end_s, double dt_s)
{
    return dt_s > 0.0 && t_end_s > 0.0 ? floor(t_end_s / dt_s) + 1.0 : 0.0;
}

void aems_budget_add_run(aems_budget_estimate *e, const aems_lms_case *c,
                         const aems_lms_options *o, int crush, int streamed)
{
    double hist = o->record_history ? samples(c->t_end_s, o->output_dt_s) : 0.0;
    double a1 = samples(c->t_end_s, o->a1_dt_s);
    double cpu = RUN_BASE_CPU_S * (crush ? CRUSH_CPU_FACTOR : 1.0) + a1 * A1_SAMPLE_CPU_S +
                 hist * HISTORY_SAMPLE_CPU_S;
    e->points += 1.0;
    e->history_samples = fmax(e->history_samples, hist);
    e->a1_samples = fmax(e->a1_samples, a1);
    e->history_streamed = streamed && hist > 0.0;
    double held = streamed ? 0.0 : hist * HISTORY_SAMPLE_BYTES;
    e->history_bytes += held;
    e->memory_bytes += a1 * RUN_A1_SAMPLE_BYTES + held;
    e->cpu_s += cpu;
    e->wall_s += cpu;
}

/* The threads a sweep of n points runs on (as the sweep's pool chooses them) and the cores
 * they share. */
static int sweep_threads(int threads, double n, int *cores)
{
    long online = sysconf(_SC_NPROCESSORS_ONLN);
    *cores = online < 1 ? 1 : (int)online;
    double t = threads > 0 ? threads : *cores;
    if (t > n)
        t = n;
    if (t > 1024)
        t = 1024;
    return t < 1 ? 1 : (int)t;
}

void aems_budget_add_sweep(aems_budget_estimate *e, const aems_sweep_config *cfg)
{
    const aems_sweep_grid *g[4] = {&cfg->r, &cfg->gamma, &cfg->rho, &cfg->v0};
    double n = 1.0;
    for (int i = 0; i < 4; i++)
        n *= g[i]->n > 0 ? (double)g[i]->n : 1.0;
    double t_end = cfg->base.t_end_s;
    double a1 = samples(t_end, cfg->cfc_dt_s);
    double per_point = RUN_BASE_CPU_S * (cfg->crush_columns ? CRUSH_SWEEP_CPU_FACTOR : 1.0) +
                       a1 * A1_SAMPLE_CPU_S;
    int cores;
    int threads = sweep_threads(cfg->threads, n, &cores);
    /* the rule-1 companion at r + dr: at most one more run per point (usually far fewer) */
    double runs = cfg->rules.dr > 0.0 ? 1.25 * n : n;
    double cpu = runs * per_point;
    e->points += n;
    e->a1_samples = fmax(e->a1_samples, a1);
    e->threads = threads;
    e->memory_bytes += n * (double)sizeof(aems_sweep_point) * 1.5 /* result, rows sorted */ +
                       threads * (THREAD_BYTES + a1 * SWEEP_A1_SAMPLE_BYTES);
    e->cpu_s += cpu;
    e->wall_s += cpu / (threads < cores ? threads : cores);
}

/* "1.2 GiB", "340 MiB", "12 KiB" */
static void format_bytes(double b, char *out, size_t size)
{
    static const char *unit[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
    int u = 0;
    while (b >= 1024.0 && u < 5) {
        b /= 1024.0;
        u++;
    }
    snprintf(out, size, "%.3g %s", b, unit[u]);
}

/* "45 s", "12 min", "3.2 h", "6.1 days" */
static void format_time(double s, char *out, size_t size)
{
    if (s < 120.0)
        snprintf(out, size, "%.3g s", s);
    else if (s < 7200.0)
        snprintf(out, size, "%.3g min", s / 60.0);
    else if (s < 172800.0)
        snprintf(out, size, "%.3g h", s / 3600.0);
    else
        snprintf(out, size, "%.3g days", s / 86400.0);
}

/* What drives an estimate, for the message: "1.1e+06 points on 2 threads, 9.99e+06 samples of
 * the 10 kHz record each". */
static void format_drivers(const aems_budget_estimate *e, char *out, size_t size)
{
    int n = snprintf(out, size, "%.3g LMS run%s", e->points, e->points == 1.0 ? "" : "s");
    if (e->threads > 1 && n > 0 && (size_t)n < size)
        n += snprintf(out + n, size - (size_t)n, " on %d threads", e->threads);
    if (e->a1_samples > 0.0 && n > 0 && (size_t)n < size)
        n += snprintf(out + n, size - (size_t)n, ", %.3g samples of the 10 kHz record each",
                      e->a1_samples);
    if (e->history_samples > 0.0 && n > 0 && (size_t)n < size)
        snprintf(out + n, size - (size_t)n, ", %.3g history samples%s", e->history_samples,
                 e->history_streamed ? " (streamed to the file)" : " (held for the report)");
}

/* The refusal when `need` exceeds a set limit (limit 0: none): both amounts shown by fmt, what
 * drives the estimate, what to change (advice) and the option that raises the limit. */
static int over_budget(double need, double limit, void (*fmt)(double, char *, size_t),
                       const char *verb, const char *unit, const char *drivers,
                       const char *advice, const char *option, aems_error *err)
{
    if (!(limit > 0.0 && need > limit))
        return AEMS_OK;
    char n[32], l[32];
    fmt(need, n, sizeof n);
    fmt(limit, l, sizeof l);
    return aems_error_set(err, AEMS_EINVAL,
                          "this run would %s about %s%s (%s), more than the budget of %s: %s, "
                          "or raise the budget with %s (docs/reliability.md, Budget)",
                          verb, n, unit, drivers, l, advice, option);
}

int aems_budget_check(const aems_budget_estimate *e, const aems_budget *b, aems_error *err)
{
    char drivers[256];
    format_drivers(e, drivers, sizeof drivers);
    int rc = over_budget(e->memory_bytes, b->memory_bytes, format_bytes, "need", " of memory",
                         drivers, "use a larger history interval, a shorter t-end or fewer threads",
                         "--max-memory", err);
    if (rc == AEMS_OK)
        rc = over_budget(e->wall_s, b->wall_s, format_time, "take", "", drivers,
                         "use coarser sweep steps or a shorter t-end (a crash lasts about 0.1 s)",
                         "--max-time", err);
    return rc;
}

/* A finite number > 0 followed by one of the suffixes (case-insensitive) with its factor;
 * "none" is 0 (no limit). */
static int parse_with_suffix(const char *text, const char *const *suffix, const double *factor,
                             int n_suffix, double *out)
{
    if (!text)
        return -1;
    if (strcasecmp(text, "none") == 0) {
        *out = 0.0;
        return 0;
    }
    const char *end;
    double v;
    if (aems_decimal_parse(text, &v, &end) != 0 || !(v > 0.0))
        return -1;
    for (int i = 0; i < n_suffix; i++)
        if (strcasecmp(end, suffix[i]) == 0) {
            *out = v * factor[i];
            return isfinite(*out) ? 0 : -1;
        }
    return -1;
}

int aems_budget_memory_parse(const char *text, double *bytes)
{
    static const char *const suffix[] = {"", "B", "K", "KiB", "M", "MiB", "G", "GiB", "T", "TiB"};
    static const double k = 1024.0;
    const double factor[] = {1, 1, k, k, k * k, k * k, k * k * k, k * k * k, k * k * k * k,
                             k * k * k * k};
    return parse_with_suffix(text, suffix, factor, 10, bytes);
}

int aems_budget_time_parse(const char *text, double *seconds)
{
    static const char *const suffix[] = {"", "s", "min", "h"};
    static const double factor[] = {1.0, 1.0, 60.0, 3600.0};
    return parse_with_suffix(text, suffix, factor, 4, seconds);
}
