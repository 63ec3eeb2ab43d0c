/* sweep_grid.c — sweep axes: ranges "A:B:STEP", lists and their mix (include/aems/sweep.h). */
#include "aems/sweep.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "number.h"

/* Largest number of values on one axis (a 10^6-point sweep needs about 10^3 per axis). */
#define GRID_MAX_VALUES 100000000.0

void aems_sweep_grid_free(aems_sweep_grid *g)
{
    if (!g)
        return;
    free(g->v);
    g->v = NULL;
    g->n = 0;
}

/* Number of points of a..b by step: (b - a)/step rounded when it is within 1e-9 of a whole
 * number (so 0.3:3.0:0.1 has 28 points although 2.7/0.1 = 26.999999999999996), else
 * floored. Returns 0 on bad input (with the message). */
static size_t range_count(double a, double b, double step, const char *name, aems_error *err)
{
    if (!isfinite(a) || !isfinite(b) || !isfinite(step)) {
        aems_error_set(err, AEMS_EINVAL, "%s: range %g:%g:%g: values must be finite", name, a,
                       b, step);
        return 0;
    }
    if (!(step > 0.0)) {
        aems_error_set(err, AEMS_EINVAL, "%s: range %g:%g:%g: STEP must be > 0", name, a, b,
                       step);
        return 0;
    }
    if (b < a) {
        aems_error_set(err, AEMS_EINVAL, "%s: range %g:%g:%g: B must be >= A", name, a, b,
                       step);
        return 0;
    }
    double q = (b - a) / step;
    double k = nearbyint(q);
    if (fabs(q - k) > 1e-9 * fmax(1.0, k))
        k = floor(q);
    if (k + 1.0 > GRID_MAX_VALUES) {
        aems_error_set(err, AEMS_EINVAL, "%s: range %g:%g:%g has %.0f points (max %.0f)", name,
                       a, b, step, k + 1.0, GRID_MAX_VALUES);
        return 0;
    }
    return (size_t)k + 1;
}

/* Value i is a + i*step (never a running sum); the last is b itself when b is on the grid. */
static void range_fill(double a, double b, double step, size_t n, double *out)
{
    for (size_t i = 0; i < n; i++)
        out[i] = a + (double)i * step;
    if (n > 1 && fabs(out[n - 1] - b) <= 1e-9 * step)
        out[n - 1] = b;
}

int aems_sweep_grid_range(aems_sweep_grid *g, double a, double b, double step, aems_error *err)
{
    size_t n = range_count(a, b, step, "range", err);
    if (n == 0)
        return AEMS_EINVAL;
    double *v = malloc(n * sizeof *v);
    if (!v)
        return aems_error_set(err, AEMS_ENOMEM, "range %g:%g:%g: out of memory for %zu values",
                              a, b, step, n);
    range_fill(a, b, step, n, v);
    aems_sweep_grid_free(g);
    g->v = v;
    g->n = n;
    return AEMS_OK;
}

int aems_sweep_grid_list(aems_sweep_grid *g, const double *vals, size_t n, aems_error *err)
{
    double *v = NULL;
    if (n > 0) {
        v = malloc(n * sizeof *v);
        if (!v)
            return aems_error_set(err, AEMS_ENOMEM, "grid: out of memory for %zu values", n);
        memcpy(v, vals, n * sizeof *v);
    }
    aems_sweep_grid_free(g);
    g->v = v;
    g->n = n;
    return AEMS_OK;
}

/* Parse one finite number that spans exactly [s, s + len). */
static int parse_number(const char *s, size_t len, double *out)
{
    char buf[64];
    if (len == 0 || len >= sizeof buf)
        return -1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    const char *end;
    double v;
    if (aems_decimal_parse(buf, &v, &end) != 0)
        return -1;
    while (*end == ' ')
        end++;
    if (*end != '\0')
        return -1;
    *out = v;
    return 0;
}

/* Parse one item ("1.2" or "A:B:STEP"): count its values, and write them when out != NULL. */
static size_t parse_item(const char *s, size_t len, const char *name, double *out,
                         aems_error *err)
{
    const char *c1 = memchr(s, ':', len);
    if (!c1) {
        double v;
        if (parse_number(s, len, &v)) {
            aems_error_set(err, AEMS_EINVAL, "%s: '%.*s' is not a number (want A:B:STEP or a "
                           "comma-separated list)", name, (int)len, s);
            return 0;
        }
        if (out)
            out[0] = v;
        return 1;
    }
    size_t l1 = (size_t)(c1 - s);
    const char *c2 = memchr(c1 + 1, ':', len - l1 - 1);
    double a, b, step;
    if (!c2 || memchr(c2 + 1, ':', len - (size_t)(c2 + 1 - s)) ||
        parse_number(s, l1, &a) || parse_number(c1 + 1, (size_t)(c2 - c1 - 1), &b) ||
        parse_number(c2 + 1, len - (size_t)(c2 + 1 - s), &step)) {
        aems_error_set(err, AEMS_EINVAL, "%s: '%.*s' is not a range A:B:STEP of three numbers",
                       name, (int)len, s);
        return 0;
    }
    size_t n = range_count(a, b, step, name, err);
    if (n && out)
        range_fill(a, b, step, n, out);
    return n;
}

/* Two passes over the comma-separated items: count, then fill. */
int aems_sweep_grid_parse(aems_sweep_grid *g, const char *text, const char *name,
                          aems_error *err)
{
    if (!name)
        name = "grid";
    if (!text || !*text)
        return aems_error_set(err, AEMS_EINVAL, "%s: empty value (want A:B:STEP or a list)",
                              name);
    double *v = NULL;
    size_t total = 0;
    for (int pass = 0; pass < 2; pass++) {
        size_t k = 0;
        const char *s = text;
        for (;;) {
            while (*s == ' ')
                s++;
            const char *e = strchr(s, ',');
            size_t len = e ? (size_t)(e - s) : strlen(s);
            size_t n = parse_item(s, len, name, pass ? v + k : NULL, err);
            if (n == 0) {
                free(v);
                return AEMS_EINVAL;
            }
            k += n;
            if (pass == 0 && (double)k > GRID_MAX_VALUES) {
                return aems_error_set(err, AEMS_EINVAL, "%s: more than %.0f values", name,
                                      GRID_MAX_VALUES);
            }
            if (!e)
                break;
            s = e + 1;
        }
        if (pass == 0) {
            total = k;
            v = malloc(total * sizeof *v);
            if (!v)
                return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory for %zu values",
                                      name, total);
        }
    }
    aems_sweep_grid_free(g);
    g->v = v;
    g->n = total;
    return AEMS_OK;
}
