/* doe_plan.c — the <doe> element of a design file as a plan: factors with their levels or
 * ranges, and the points of a full factorial or a Latin hypercube (docs/doe.md). */
#include "aems/design.h"
#include "aems/doe.h"
#include "doe_internal.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>
#include <libxml/tree.h>

static const char *const quantity_names[AEMS_DOE_QUANTITY_COUNT] = {
    "thickness", "thickness-scale", "r", "gamma", "v0", "rho", "element-size"};
static const char *const solver_names[] = {"none", "calculix", "openradioss"};

const char *aems_doe_quantity_name(int q)
{
    return q >= 0 && q < AEMS_DOE_QUANTITY_COUNT ? quantity_names[q] : NULL;
}

const char *aems_doe_solver_name(int s)
{
    return s >= 0 && s < 3 ? solver_names[s] : NULL;
}

void aems_doe_plan_init(aems_doe_plan *p)
{
    memset(p, 0, sizeof *p);
    p->method = AEMS_DOE_FULL_FACTORIAL;
    p->solver = AEMS_DOE_SOLVER_CALCULIX;
    p->seed = 1;
}

void aems_doe_plan_free(aems_doe_plan *p)
{
    if (!p)
        return;
    free(p->values);
    p->values = NULL;
    p->n_points = 0;
}

/* splitmix64 (Steele, Lea and Flood 2014): a small seeded generator whose sequence is the
 * same on every machine, so a study's Latin hypercube is reproducible from its seed. */
static uint64_t splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* A uniform number in [0, 1) from the top 53 bits. */
static double uniform01(uint64_t *state)
{
    return (double)(splitmix64(state) >> 11) * 0x1.0p-53;
}

/* Full factorial: point k's level of factor f is the f-th digit of k in the mixed radix of
 * the level counts, the last factor varying fastest. */
static int points_factorial(aems_doe_plan *p, aems_error *err)
{
    size_t n = 1;
    for (size_t f = 0; f < p->n_factors; f++) {
        if (p->factor[f].n_levels == 0)
            return aems_error_set(err, AEMS_EINVAL,
                                  "%s:%d: error: element 'factor': a full factorial needs "
                                  "levels=\"...\" or from, to and count",
                                  p->design_path, p->factor[f].line);
        n *= p->factor[f].n_levels;
        if (n > AEMS_DOE_MAX_POINTS)
            return aems_error_set(err, AEMS_EINVAL,
                                  "%s:%d: error: element 'doe': the full factorial has more "
                                  "than %d points", p->design_path, p->factor[f].line,
                                  AEMS_DOE_MAX_POINTS);
    }
    p->values = malloc(n * p->n_factors * sizeof *p->values);
    if (!p->values)
        return aems_error_set(err, AEMS_ENOMEM, "out of memory for %zu DOE points", n);
    for (size_t k = 0; k < n; k++) {
        size_t rest = k;
        for (size_t f = p->n_factors; f-- > 0;) {
            size_t nl = p->factor[f].n_levels;
            p->values[k * p->n_factors + f] = p->factor[f].levels[rest % nl];
            rest /= nl;
        }
    }
    p->n_points = n;
    return AEMS_OK;
}

/* Latin hypercube (McKay, Beckman and Conover 1979): each factor's range is cut into
 * n equal strata and every stratum holds exactly one point; the strata of the factors are
 * paired by independent random permutations (Fisher–Yates), the point placed uniformly
 * inside its stratum. A factor given by levels takes the level of its stratum's share. */
static int points_lhs(aems_doe_plan *p, aems_error *err)
{
    size_t n = p->n_points;
    if (n < 1 || n > AEMS_DOE_MAX_POINTS)
        return aems_error_set(err, AEMS_EINVAL,
                              "%s: error: element 'doe', attribute 'points': a Latin "
                              "hypercube needs 1 to %d points", p->design_path,
                              AEMS_DOE_MAX_POINTS);
    p->values = malloc(n * p->n_factors * sizeof *p->values);
    size_t *perm = malloc(n * sizeof *perm);
    if (!p->values || !perm) {
        free(perm);
        return aems_error_set(err, AEMS_ENOMEM, "out of memory for %zu DOE points", n);
    }
    uint64_t state = p->seed;
    for (size_t f = 0; f < p->n_factors; f++) {
        const aems_doe_factor *fc = &p->factor[f];
        for (size_t i = 0; i < n; i++)
            perm[i] = i;
        for (size_t i = n; i > 1; i--) {
            size_t j = (size_t)(uniform01(&state) * (double)i);
            size_t tmp = perm[i - 1];
            perm[i - 1] = perm[j];
            perm[j] = tmp;
        }
        for (size_t k = 0; k < n; k++) {
            double u = ((double)perm[k] + uniform01(&state)) / (double)n; /* in [0, 1) */
            double v;
            if (fc->has_range) {
                v = fc->from + u * (fc->to - fc->from);
            } else {
                size_t li = (size_t)(u * (double)fc->n_levels);
                if (li >= fc->n_levels)
                    li = fc->n_levels - 1;
                v = fc->levels[li];
            }
            p->values[k * p->n_factors + f] = v;
        }
    }
    free(perm);
    return AEMS_OK;
}

int aems_doe_plan_points(aems_doe_plan *p, aems_error *err)
{
    free(p->values);
    p->values = NULL;
    if (p->n_factors == 0)
        return aems_error_set(err, AEMS_EINVAL, "%s: error: element 'doe': no factor",
                              p->design_path);
    if (p->method == AEMS_DOE_LATIN_HYPERCUBE)
        return points_lhs(p, err);
    return points_factorial(p, err);
}

/* The attribute's text, or NULL; the caller frees. */
static char *attr(xmlNodePtr n, const char *name)
{
    return (char *)xmlGetProp(n, (const xmlChar *)name);
}

/* A number the schema has already checked for syntax (numberList, number): only its range
 * is left to check here; 0 on success. */
static int parse_number(const char *s, double *out)
{
    errno = 0;
    *out = strtod(s, NULL);
    return errno == ERANGE || !isfinite(*out) ? -1 : 0;
}

/* Whether `unit` is one the design file accepts for the factor's quantity. */
static int unit_ok(int q, const char *unit)
{
    static const char *const length[] = {"m", "cm", "mm", NULL};
    static const char *const speed[] = {"m/s", "km/h", "mm/ms", "mm/s", NULL};
    const char *const *set = NULL;
    if (q == AEMS_DOE_THICKNESS || q == AEMS_DOE_ELEMENT_SIZE)
        set = length;
    else if (q == AEMS_DOE_V0)
        set = speed;
    if (!set)
        return unit[0] == 0;
    for (size_t i = 0; set[i]; i++)
        if (!strcmp(set[i], unit))
            return 1;
    return 0;
}

/* One <factor> into f, checked against the design it varies. */
static int read_factor(const aems_doe_plan *p, const aems_design *d, xmlNodePtr n,
                       aems_doe_factor *f, aems_error *err)
{
    const char *file = p->design_path;
    int line = (int)xmlGetLineNo(n);
    int rc = AEMS_OK;
    char *q = attr(n, "quantity"), *member = attr(n, "member"), *unit = attr(n, "unit");
    char *levels = attr(n, "levels"), *from = attr(n, "from"), *to = attr(n, "to");
    char *count = attr(n, "count");
    memset(f, 0, sizeof *f);
    f->line = line;
    f->quantity = -1;
    for (int i = 0; q && i < AEMS_DOE_QUANTITY_COUNT; i++)
        if (!strcmp(q, quantity_names[i]))
            f->quantity = i;
    if (f->quantity < 0) {
        rc = aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor': unknown "
                            "quantity '%s'", file, line, q ? q : "");
        goto done;
    }
    if (f->quantity == AEMS_DOE_THICKNESS) {
        int found = 0;
        for (size_t i = 0; member && i < d->columns.n_members; i++)
            found |= !strcmp(d->columns.members[i].name, member);
        if (!found) {
            rc = aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor', attribute "
                                "'member': %s%s%s is not a <member> of the design", file, line,
                                member ? "'" : "", member ? member : "missing", member ? "'" : "");
            goto done;
        }
        snprintf(f->member, sizeof f->member, "%s", member);
    } else if (member) {
        rc = aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor', attribute "
                            "'member': only a thickness factor names a member", file, line);
        goto done;
    }
    if (f->quantity == AEMS_DOE_THICKNESS || f->quantity == AEMS_DOE_ELEMENT_SIZE)
        snprintf(f->unit, sizeof f->unit, "%s", unit ? unit : "mm");
    else if (f->quantity == AEMS_DOE_V0)
        snprintf(f->unit, sizeof f->unit, "%s", unit ? unit : "m/s");
    else if (unit)
        snprintf(f->unit, sizeof f->unit, "%s", unit);
    if (!unit_ok(f->quantity, f->unit)) {
        rc = aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor', attribute "
                            "'unit': '%s' is not a unit of %s", file, line, f->unit, q);
        goto done;
    }
    if ((from != NULL) != (to != NULL) || (!levels && !from)) {
        rc = aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor': give "
                            "levels=\"...\" or both from and to", file, line);
        goto done;
    }
    if (levels && from) {
        rc = aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor': levels and "
                            "from/to exclude each other", file, line);
        goto done;
    }
    if (levels) {
        char *save = NULL;
        for (char *tok = strtok_r(levels, " \t\r\n", &save); tok;
             tok = strtok_r(NULL, " \t\r\n", &save)) {
            if (f->n_levels == AEMS_DOE_MAX_LEVELS) {
                rc = aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor', "
                                    "attribute 'levels': more than %d levels", file, line,
                                    AEMS_DOE_MAX_LEVELS);
                goto done;
            }
            if (parse_number(tok, &f->levels[f->n_levels]) != 0) {
                rc = aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor', "
                                    "attribute 'levels': '%s' is not a number", file, line,
                                    tok);
                goto done;
            }
            f->n_levels++;
        }
    } else {
        if (parse_number(from, &f->from) != 0 || parse_number(to, &f->to) != 0 ||
            !(f->to > f->from)) {
            rc = aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor': from and "
                                "to must be numbers with from < to", file, line);
            goto done;
        }
        f->has_range = 1;
        if (count) {
            long c = strtol(count, NULL, 10);
            if (c < 1 || c > AEMS_DOE_MAX_LEVELS) {
                rc = aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor', "
                                    "attribute 'count': 1 to %d levels", file, line,
                                    AEMS_DOE_MAX_LEVELS);
                goto done;
            }
            f->n_levels = (size_t)c;
            for (long i = 0; i < c; i++)
                f->levels[i] = c == 1 ? 0.5 * (f->from + f->to)
                                      : f->from + (f->to - f->from) * (double)i / (double)(c - 1);
        }
    }
    /* Each value must be one the design file takes: positive sizes and speeds. */
    for (size_t i = 0; i < f->n_levels || (f->has_range && i < 2); i++) {
        double v = i < f->n_levels ? f->levels[i] : (i == 0 ? f->from : f->to);
        if (!(v > 0) && f->quantity != AEMS_DOE_RHO) {
            rc = aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor': %s = %g "
                                "must be positive", file, line, q, v);
            goto done;
        }
    }
    char label[sizeof f->label];
    if (f->quantity == AEMS_DOE_THICKNESS)
        snprintf(label, sizeof label, "t_%s_%s", member, f->unit);
    else if (f->unit[0])
        snprintf(label, sizeof label, "%s_%s", q, f->unit);
    else
        snprintf(label, sizeof label, "%s", q);
    memcpy(f->label, label, sizeof label);
done:
    xmlFree(q);
    xmlFree(member);
    xmlFree(unit);
    xmlFree(levels);
    xmlFree(from);
    xmlFree(to);
    xmlFree(count);
    return rc;
}

/* The plan's settings from the <doe> element's attributes and <solver>. */
static int read_doe(aems_doe_plan *p, const aems_design *d, xmlNodePtr doe, aems_error *err)
{
    int rc = AEMS_OK;
    char *method = attr(doe, "method"), *points = attr(doe, "points"), *seed = attr(doe, "seed");
    char *par = attr(doe, "max-parallel");
    if (method && !strcmp(method, "latin-hypercube"))
        p->method = AEMS_DOE_LATIN_HYPERCUBE;
    if (points)
        p->n_points = (size_t)strtoul(points, NULL, 10);
    if (seed)
        p->seed = strtoull(seed, NULL, 10);
    if (par)
        p->max_parallel = (int)strtol(par, NULL, 10);
    if (p->method == AEMS_DOE_LATIN_HYPERCUBE && !points)
        rc = aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'doe': a Latin "
                            "hypercube needs points=\"N\"", p->design_path,
                            (int)xmlGetLineNo(doe));
    xmlFree(method);
    xmlFree(points);
    xmlFree(seed);
    xmlFree(par);
    if (rc)
        return rc;
    for (xmlNodePtr c = doe->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE)
            continue;
        if (!xmlStrcmp(c->name, (const xmlChar *)"factor")) {
            if (p->n_factors == AEMS_DOE_MAX_FACTORS)
                return aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'doe': more "
                                      "than %d factors", p->design_path, (int)xmlGetLineNo(c),
                                      AEMS_DOE_MAX_FACTORS);
            aems_doe_factor *f = &p->factor[p->n_factors];
            if ((rc = read_factor(p, d, c, f, err)) != 0)
                return rc;
            for (size_t i = 0; i < p->n_factors; i++)
                if (p->factor[i].quantity == f->quantity && !strcmp(p->factor[i].member, f->member))
                    return aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor': "
                                          "%s is varied twice", p->design_path, f->line,
                                          f->label);
            if (p->method == AEMS_DOE_LATIN_HYPERCUBE && !f->has_range && f->n_levels == 0)
                return aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor': "
                                      "no levels", p->design_path, f->line);
            p->n_factors++;
        } else if (!xmlStrcmp(c->name, (const xmlChar *)"solver")) {
            xmlChar *s = xmlNodeGetContent(c);
            for (int i = 0; i < 3; i++)
                if (s && !strcmp((const char *)s, solver_names[i]))
                    p->solver = i;
            xmlFree(s);
        }
    }
    /* thickness-scale multiplies the given walls: every member needs one. */
    for (size_t f = 0; f < p->n_factors; f++) {
        int q = p->factor[f].quantity;
        if (q == AEMS_DOE_THICKNESS_SCALE || q == AEMS_DOE_THICKNESS)
            for (size_t i = 0; i < d->columns.n_members; i++)
                if (!(d->columns.members[i].t_m > 0) &&
                    (q == AEMS_DOE_THICKNESS_SCALE ||
                     !strcmp(d->columns.members[i].name, p->factor[f].member)))
                    return aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor': "
                                          "%s varies member %s's wall, but its <member> has "
                                          "no <t>", p->design_path, p->factor[f].line,
                                          p->factor[f].label, d->columns.members[i].name);
        if ((q == AEMS_DOE_R || q == AEMS_DOE_GAMMA) && d->swept)
            return aems_error_set(err, AEMS_EINVAL, "%s:%d: error: element 'factor': the "
                                  "design sweeps r and gamma (<sweep>); a DOE factor %s needs "
                                  "them fixed in <energy>", p->design_path, p->factor[f].line,
                                  p->factor[f].label);
    }
    return AEMS_OK;
}

int aems_doe_plan_load(const char *path, aems_doe_plan *p, aems_error *err)
{
    aems_doe_plan_init(p);
    snprintf(p->design_path, sizeof p->design_path, "%s", path);
    /* The whole file must be a valid design first (schema, units, ranges): the loader's
     * messages, and its refusals (DOCTYPE, size, non-regular files), come first. */
    static aems_design d;
    aems_design_init(&d);
    int rc = aems_design_load_file(path, &d, NULL, err);
    if (rc != AEMS_OK)
        return rc;
    xmlDocPtr doc = doe_read_doc(path, err);
    if (!doc)
        return err ? err->code : AEMS_EPARSE;
    xmlNodePtr doe = doe_child(xmlDocGetRootElement(doc), "doe");
    if (!doe)
        rc = aems_error_set(err, AEMS_EPARSE, "%s: error: no <doe> element: the factors of a "
                            "study go in <doe> (docs/doe.md)", path);
    else
        rc = read_doe(p, &d, doe, err);
    xmlFreeDoc(doc);
    if (rc == AEMS_OK)
        rc = aems_doe_plan_points(p, err);
    return rc;
}
