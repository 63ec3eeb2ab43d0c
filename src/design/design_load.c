/* design_load.c — read a design file: safe libxml2 parsing, validation against the embedded
 * schema, conversion of every quantity to SI, and range and cross-field checks. Every error
 * of a file is collected (not only the first), each with its line, naming the element and
 * attribute. Untrusted input: XML_PARSE_NONET only, a DOCTYPE stops the parser before its
 * internal subset is read, and files above AEMS_DESIGN_FILE_MAX are refused unread. */
#include "ceilings.h"
#include "file_read.h"
#include "aems/design.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlschemas.h>

#include "aems/layout.h"
#include "aems/filter.h"
#include "aems/mesh.h"
#include "design_internal.h"
#include "design_units.h"
#include "embedded.h"
#include "utf8.h"

#define SCHEMA_PATH "schema/aems-design.xsd"

typedef struct loader {
    const char *file;
    aems_design_diags *diags;
    size_t n_errors;
    int doctype_seen;
    int parser_errors; /* well-formedness errors seen: only the first is reported */
    xmlParserCtxtPtr ctxt; /* while parsing: the line of errors that carry none */
    int root_line;   /* line of the root element: where whole-design errors point */
    /* Elements the schema found fault with (an attribute error marks its element): their
     * values are unusable, so the value checks skip them instead of repeating the schema's
     * message, while every other element is still read and checked (all errors at once). */
    const void *bad_nodes[256];
    size_t n_bad_nodes;
    int bad_overflow;       /* more than fit: then no value checks run after the schema */
    int members_dropped;    /* a <member> could not be read: region counts are incomplete */
} loader;

#define HISTORY_MAX_SAMPLES AEMS_LMS_MAX_SAMPLES /* the LMS stage's limit of one history */
#define A1_DT_S AEMS_DECEL_DT_S /* the pipeline records a1 at 10 kHz for the CFC filter */
#define SWEEP_MAX_POINTS 1e7    /* a sweep of more points would run for hours (1e6 ~ 60 s) */
#define ELEMENT_SIZE_MIN_M 1e-4 /* the FE stage's smallest shell size (0.1 mm) */

static void mark_bad(loader *L, const xmlNode *n)
{
    if (n && n->type == XML_ATTRIBUTE_NODE)
        n = n->parent;
    if (!n)
        return;
    if (L->n_bad_nodes < sizeof L->bad_nodes / sizeof L->bad_nodes[0])
        L->bad_nodes[L->n_bad_nodes++] = n;
    else
        L->bad_overflow = 1;
}

/* 1 if the schema reported an error on element n (its value is unusable). */
static int is_bad(const loader *L, const xmlNode *n)
{
    for (size_t i = 0; n && i < L->n_bad_nodes; i++)
        if (L->bad_nodes[i] == n)
            return 1;
    return 0;
}

/* Make a message one printable line: libxml2's messages can hold a newline ("... indicate
 * encoding !\nBytes: 0xFF ...") and echo the file's raw bytes; a newline or tab becomes a
 * space, any other control byte and any byte that is not part of valid UTF-8 becomes '?',
 * so that each error stays exactly one "FILE:LINE: error:" line and no terminal escape
 * from an untrusted file reaches the engineer's terminal. */
static void one_line(char *s)
{
    unsigned char *p = (unsigned char *)s;
    while (*p) {
        unsigned c = *p;
        size_t len = aems_utf8_len(p);
        if (!len) {
            *p++ = '?';
            continue;
        }
        if (len == 1 && (c == '\n' || c == '\r' || c == '\t'))
            *p = ' ';
        else if (len == 1 && (c < 0x20 || c == 0x7F))
            *p = '?';
        p += len;
    }
    /* trailing blanks left by a final newline */
    size_t n = strlen(s);
    while (n && s[n - 1] == ' ')
        s[--n] = '\0';
}

/* Record one error (line 0: unknown) about subject (an element name, nullable). */
static void vdiag(loader *L, int line, const char *subject, const char *fmt, va_list ap)
{
    L->n_errors++;
    aems_design_diags *d = L->diags;
    d->n_total++;
    if (d->n >= sizeof d->items / sizeof d->items[0])
        return;
    aems_design_diag *it = &d->items[d->n++];
    it->line = line;
    snprintf(it->subject, sizeof it->subject, "%s", subject ? subject : "");
    vsnprintf(it->message, sizeof it->message, fmt, ap);
    one_line(it->message);
}

static void diag(loader *L, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void diag(loader *L, int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vdiag(L, line, NULL, fmt, ap);
    va_end(ap);
}

static void diag_fixed(loader *L, int line, const char *subject, const char *msg)
{
    diag(L, line, "%s", msg);
    if (L->diags->n && L->diags->n == L->diags->n_total)
        snprintf(L->diags->items[L->diags->n - 1].subject,
                 sizeof L->diags->items[L->diags->n - 1].subject, "%s", subject ? subject : "");
}

static int line_of(const xmlNode *n);

/* Record one error at element n (its line and name; n nullable). */
static void diag_el(loader *L, const xmlNode *n, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void diag_el(loader *L, const xmlNode *n, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vdiag(L, line_of(n), n ? (const char *)n->name : NULL, fmt, ap);
    va_end(ap);
}

/* libxml2's messages end in a newline and name the number pattern in full; make them one
 * line an engineer reads. */
static void diag_xml(loader *L, const xmlError *e)
{
    char msg[512];
    snprintf(msg, sizeof msg, "%s", e->message ? e->message : "malformed XML");
    size_t n = strlen(msg);
    while (n && (msg[n - 1] == '\n' || msg[n - 1] == ' '))
        msg[--n] = '\0';
    char *pat = strstr(msg, "[facet 'pattern'] ");
    if (pat) {
        char *val = strstr(pat, "The value '");
        char *end = val ? strstr(val, "' is not accepted by the pattern") : NULL;
        if (val && end) {
            char rest[512];
            snprintf(rest, sizeof rest, "the value '%.*s' is not a finite number",
                     (int)(end - val - 11), val + 11);
            snprintf(pat, sizeof msg - (size_t)(pat - msg), "%s", rest);
        }
    }
    int line = e->line;
    if (line <= 0 && L->ctxt && L->ctxt->input)
        line = L->ctxt->input->line; /* encoding errors (I18N, IO) carry no line */
    const xmlNode *el = e->node;
    if (el && el->type == XML_ATTRIBUTE_NODE)
        el = el->parent;
    if (el && el->type != XML_ELEMENT_NODE)
        el = NULL;
    /* the error's line is the node's 16-bit line field (65535 past it): ask the node */
    if (el && line >= 65535)
        line = line_of(el);
    diag_fixed(L, line, el ? (const char *)el->name : NULL, msg);
}

static void on_xml_error(void *ctx, xmlErrorPtr e)
{
    loader *L = ctx;
    if (!e || e->level == XML_ERR_WARNING)
        return;
    /* After the first well-formedness error libxml2 reports its consequences ("attributes
     * construct error", "Opening and ending tag mismatch", "Premature end of data", ...),
     * and after an encoding error its I/O consequences ("encoder error"): only the first
     * names the cause, so a malformed file gives one FILE:LINE: error: line. */
    if ((e->domain == XML_FROM_PARSER || e->domain == XML_FROM_IO ||
         e->domain == XML_FROM_I18N) && L->parser_errors++ > 0)
        return;
    /* "Element 'x': ... is not a valid value of the local atomic type." repeats the pattern
     * error just reported for the same element. */
    if (e->message && strstr(e->message, "is not a valid value of the") && L->diags->n &&
        L->diags->items[L->diags->n - 1].line == e->line)
        return;
    if (e->domain == XML_FROM_SCHEMASV) {
        const xmlNode *n = e->node;
        mark_bad(L, n);
        /* an element out of place breaks its parent's content: the parent's own "missing
         * child" checks and its list of children (members) are then unusable too */
        if (n && n->type == XML_ELEMENT_NODE && e->message &&
            strstr(e->message, "This element is not expected") && n->parent &&
            n->parent->type == XML_ELEMENT_NODE)
            mark_bad(L, n->parent);
    }
    diag_xml(L, e);
}

/* SAX hook: a DOCTYPE is refused before its internal subset (entities) is even read. */
static void on_doctype(void *ctx, const xmlChar *name, const xmlChar *ext, const xmlChar *sys)
{
    (void)ext;
    (void)sys;
    xmlParserCtxtPtr ctxt = ctx;
    loader *L = ctxt->_private;
    L->doctype_seen = 1;
    diag(L, xmlSAX2GetLineNumber(ctxt), "a DOCTYPE ('%s') is not allowed in a design file: "
         "remove the <!DOCTYPE ...> declaration", name ? (const char *)name : "");
    xmlStopParser(ctxt);
}

/* ---- tree helpers ---------------------------------------------------------------------- */

static xmlNodePtr child(xmlNodePtr parent, const char *name)
{
    if (!parent)
        return NULL;
    for (xmlNodePtr n = parent->children; n; n = n->next)
        if (n->type == XML_ELEMENT_NODE && strcmp((const char *)n->name, name) == 0)
            return n;
    return NULL;
}

static int line_of(const xmlNode *n)
{
    return n ? (int)xmlGetLineNo(n) : 0;
}

static int is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

/* The element's whole text, trimmed, in a string to free() (never cut; "" when out of
 * memory, which then reads as a missing value). */
static char *text_dup(const xmlNode *n)
{
    xmlChar *t = xmlNodeGetContent(n);
    const char *s = t ? (const char *)t : "";
    while (is_blank(*s))
        s++;
    size_t len = strlen(s);
    while (len && is_blank(s[len - 1]))
        len--;
    char *out = malloc(len + 1);
    if (out) {
        memcpy(out, s, len);
        out[len] = '\0';
    }
    xmlFree(t);
    return out ? out : calloc(1, 1);
}

/* Copy the element's text (trimmed) into buf, for names and words (numbers are read from
 * text_dup, whole). Text that does not fit is an error at the element, never silently cut. */
static void text_of(loader *L, xmlNodePtr n, char *buf, size_t size)
{
    char *t = text_dup(n);
    if (!t) {
        buf[0] = '\0';
        return;
    }
    size_t len = strlen(t);
    if (len >= size && L)
        diag_el(L, n, "element '%s': the text has %zu characters, more than the %zu it may "
                "have", (const char *)n->name, len, size - 1);
    snprintf(buf, size, "%s", t);
    free(t);
}

/* Copy attribute `name` of n into buf: 1 if given, 0 if not. A value that does not fit is an
 * error at the element (recorded when L is given), never silently cut. */
static int attr_of(loader *L, xmlNodePtr n, const char *name, char *buf, size_t size)
{
    xmlChar *v = xmlGetProp(n, (const xmlChar *)name);
    if (!v)
        return 0;
    size_t len = strlen((const char *)v);
    if (len >= size && L)
        diag_el(L, n, "element '%s', attribute '%s': the value has %zu characters, more than "
                "the %zu it may have", (const char *)n->name, name, len, size - 1);
    snprintf(buf, size, "%s", (const char *)v);
    xmlFree(v);
    return 1;
}

/* The whole value of attribute `name` of n in a string to free(), or NULL if not given. */
static char *prop_dup(xmlNodePtr n, const char *name)
{
    xmlChar *v = xmlGetProp(n, (const xmlChar *)name);
    if (!v)
        return NULL;
    char *out = strdup((const char *)v);
    xmlFree(v);
    return out ? out : calloc(1, 1);
}

/* A whole number in decimal (leading zeros allowed), clamped to [INT_MIN, INT_MAX] so that
 * a range check refuses it; 0 for text that is not one (the schema refused it already). */
static int whole_number(const char *s)
{
    char *end;
    errno = 0;
    long long v = strtoll(s, &end, 10);
    if (end == s)
        return 0;
    return v > INT_MAX ? INT_MAX : v < INT_MIN ? INT_MIN : (int)v;
}

/* One finite number from text; 0 on failure. */
static int parse_number(const char *s, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r')
        end++;
    if (end == s || *end != '\0' || !isfinite(v) || (errno == ERANGE && fabs(v) > 1.0))
        return 0;
    *out = v;
    return 1;
}

/* Value ranges a quantity must lie in. */
typedef enum range_kind {
    R_ANY = 0,
    R_POS,     /* > 0 */
    R_NONNEG,  /* >= 0 */
    R_UNIT,    /* [0, 1] */
    R_OPEN01,  /* (0, 1) */
    R_FRAC,    /* (0, 1] */
    R_GT1,     /* > 1 */
    R_GE1,     /* >= 1 */
    R_NU       /* [0, 0.5) */
} range_kind;

static const char *range_text(range_kind r)
{
    switch (r) {
    case R_POS: return "must be > 0";
    case R_NONNEG: return "must be >= 0";
    case R_UNIT: return "must lie in [0, 1]";
    case R_OPEN01: return "must lie strictly between 0 and 1";
    case R_FRAC: return "must lie in (0, 1]";
    case R_GT1: return "must be > 1";
    case R_GE1: return "must be >= 1";
    case R_NU: return "must lie in [0, 0.5)";
    default: return "";
    }
}

static int in_range(double v, range_kind r)
{
    switch (r) {
    case R_POS: return v > 0.0;
    case R_NONNEG: return v >= 0.0;
    case R_UNIT: return v >= 0.0 && v <= 1.0;
    case R_OPEN01: return v > 0.0 && v < 1.0;
    case R_FRAC: return v > 0.0 && v <= 1.0;
    case R_GT1: return v > 1.0;
    case R_GE1: return v >= 1.0;
    case R_NU: return v >= 0.0 && v < 0.5;
    default: return 1;
    }
}

/* The largest value a quantity of dimension dim may have in SI, so that no accepted number
 * overflows a later stage (a deck's fixed-width field, a float-to-int cast, a mass balance):
 * generous bounds for a road vehicle's front structure, not design limits. Ratios have none
 * (r, gamma, rho of a study may be anything positive). Issue 12 F12. */
static double dim_ceiling(aems_dim dim, const char **why)
{
    switch (dim) {
    case AEMS_DIM_LENGTH:
        *why = "100 m (a front structure is about a metre long)";
        return AEMS_CEILING_LENGTH_M;
    case AEMS_DIM_MASS: *why = "1e6 kg (a heavy truck is 4e4 kg)"; return AEMS_CEILING_MASS_KG;
    case AEMS_DIM_SPEED:
        *why = "1000 m/s (crash tests run at about 15 m/s)";
        return AEMS_CEILING_SPEED_M_PER_S;
    case AEMS_DIM_TIME: *why = "1000 s (a crash lasts about 0.1 s)"; return AEMS_CEILING_TIME_S;
    case AEMS_DIM_STRESS:
        *why = "1e12 Pa (steels yield below 2e9 Pa)";
        return AEMS_CEILING_STRESS_PA;
    case AEMS_DIM_DENSITY:
        *why = "1e5 kg/m^3 (steel is 7850 kg/m^3)";
        return AEMS_CEILING_DENSITY_KG_PER_M3;
    case AEMS_DIM_ACCEL: *why = "1e7 m/s^2 (about 1e6 g)"; return AEMS_CEILING_ACCEL_M_PER_S2;
    default: *why = ""; return INFINITY;
    }
}

/* The unit attribute of element n, checked against dimension dim. Returns 1 and sets *unit
 * (NULL: no attribute, allowed for ratios) or 0 after recording an error. */
typedef struct unit_ref {
    char buf[64];
    const char *unit;
} unit_ref;

static int unit_of(loader *L, xmlNodePtr n, aems_dim dim, unit_ref *u)
{
    int has = attr_of(L, n, "unit", u->buf, sizeof u->buf);
    u->unit = has ? u->buf : NULL;
    if (aems_unit_factor(dim, u->unit) != 0.0)
        return 1;
    if (has)
        diag_el(L, n, "element '%s', attribute 'unit': unknown %s unit '%s' (known: %s)",
             (const char *)n->name, aems_dim_name(dim), u->buf, aems_dim_units_list(dim));
    else
        diag_el(L, n, "element '%s': a %s needs a unit attribute (%s)",
             (const char *)n->name, aems_dim_name(dim), aems_dim_units_list(dim));
    return 0;
}

static double si_of(aems_dim dim, const unit_ref *u, double v)
{
    double si = NAN;
    aems_unit_to_si(dim, u->unit, v, &si);
    return si;
}

/* Read the quantity <name unit="...">value</name> under parent into *out (SI), if present.
 * Returns 1 if read, 0 if absent, -1 on error (recorded). `what` names it in messages. */
static int get_qty(loader *L, xmlNodePtr parent, const char *name, aems_dim dim,
                   range_kind range, double *out)
{
    xmlNodePtr n = child(parent, name);
    if (!n)
        return 0;
    *out = NAN; /* unusable until read: the cross-field checks skip a NaN */
    if (is_bad(L, n))
        return -1; /* the schema already said what is wrong with it */
    char *text = text_dup(n); /* the whole number: never cut */
    /* a spring's lc, p, q and s say which spring ("element 'k1', element 's': ...") */
    char spring[32] = "";
    const char *pn = parent && parent->name ? (const char *)parent->name : "";
    if (!strcmp(pn, "k1") || !strcmp(pn, "k2"))
        snprintf(spring, sizeof spring, "element '%s', ", pn);
    double v;
    if (!text || !parse_number(text, &v)) {
        diag_el(L, n, "%selement '%s': '%s' is not a finite number", spring, name,
                text ? text : "");
        free(text);
        return -1;
    }
    unit_ref u;
    if (!unit_of(L, n, dim, &u)) {
        free(text);
        return -1;
    }
    double si = si_of(dim, &u, v);
    if (!isfinite(si)) {
        diag_el(L, n, "%selement '%s': %s%s%s is too large: not a finite number in SI units",
                spring, name, text, u.unit ? " " : "", u.unit ? u.unit : "");
        free(text);
        return -1;
    }
    if (!in_range(si, range)) {
        diag_el(L, n, "%selement '%s': %s%s%s %s", spring, name, text, u.unit ? " " : "",
             u.unit ? u.unit : "", range_text(range));
        free(text);
        return -1;
    }
    const char *why;
    if (fabs(si) > dim_ceiling(dim, &why)) {
        diag_el(L, n, "element '%s': %s%s%s is too large: a %s may be at most %s", name, text,
                u.unit ? " " : "", u.unit ? u.unit : "", aems_dim_name(dim), why);
        free(text);
        return -1;
    }
    free(text);
    *out = si;
    return 1;
}

/* A required quantity: the schema guarantees presence; a missing one is reported anyway. */
static void need_qty(loader *L, xmlNodePtr parent, const char *name, aems_dim dim,
                     range_kind range, double *out)
{
    if (get_qty(L, parent, name, dim, range, out) == 0) {
        *out = NAN;
        if (parent && !is_bad(L, parent)) /* else the schema reported the missing child */
            diag_el(L, parent, "element '%s': element '%s' is missing",
                 (const char *)parent->name, name);
    }
}

/* A whitespace-separated list of numbers in unit u, to SI; returns the count or -1. Each
 * number is read whole where it stands (never copied into a buffer that could cut it). */
static int parse_list(const char *s, aems_dim dim, const unit_ref *u, double *out, size_t max)
{
    size_t n = 0;
    for (;;) {
        while (is_blank(*s))
            s++;
        if (!*s)
            break;
        char *end;
        errno = 0;
        double v = strtod(s, &end);
        if (end == s || (*end && !is_blank(*end)) || !isfinite(v) ||
            (errno == ERANGE && fabs(v) > 1.0) || n >= max)
            return -1;
        const char *why;
        double si = si_of(dim, u, v);
        if (!isfinite(si) || fabs(si) > dim_ceiling(dim, &why))
            return -1;
        out[n++] = si;
        s = end;
    }
    return (int)n;
}

/* A sweep axis <name from= to= step=/> or <name values="..."/>. */
static void get_axis(loader *L, xmlNodePtr parent, const char *name, aems_dim dim,
                     aems_design_axis *a)
{
    xmlNodePtr n = child(parent, name);
    if (!n)
        return;
    /* given, so not "missing"; unusable (no points, NaN) until read without error */
    a->swept = 1;
    a->n = 0;
    a->values[0] = NAN;
    if (is_bad(L, n))
        return;
    unit_ref u = {.unit = NULL};
    if (dim != AEMS_DIM_RATIO && !unit_of(L, n, dim, &u))
        return;
    /* the whole attribute values: a number or a list is never cut */
    char *sfrom = prop_dup(n, "from"), *sto = prop_dup(n, "to"), *sstep = prop_dup(n, "step");
    char *buf = prop_dup(n, "values");
    int has_from = sfrom != NULL, has_to = sto != NULL, has_step = sstep != NULL;
    int has_values = buf != NULL;
    int line = line_of(n);
    if (has_values && (has_from || has_to || has_step)) {
        diag(L, line, "element '%s', attribute 'values': give either values or from/to/step, "
             "not both", name);
        goto done;
    }
    if (has_values) {
        int k = parse_list(buf, dim, &u, a->values, AEMS_DESIGN_MAX_VALUES);
        if (k <= 0) {
            diag(L, line, "element '%s', attribute 'values': need 1 to %d finite numbers",
                 name, AEMS_DESIGN_MAX_VALUES);
            goto done;
        }
        for (int i = 0; i < k; i++)
            if (!(a->values[i] > 0.0)) {
                diag(L, line, "element '%s', attribute 'values': value %d is %g: every value "
                     "must be > 0", name, i + 1, a->values[i]);
                goto done;
            }
        a->swept = 1;
        a->is_range = 0;
        a->n = (size_t)k;
        goto done;
    }
    if (!has_from || !has_to || !has_step) {
        diag(L, line, "element '%s': attribute '%s' is missing (a range needs from, to and "
             "step; or give values)", name, !has_from ? "from" : !has_to ? "to" : "step");
        goto done;
    }
    double from, to, step;
    int bad = 0;
    if (!parse_number(sfrom, &from) || !(from > 0.0)) {
        diag(L, line, "element '%s', attribute 'from': '%s' must be a number > 0", name, sfrom);
        bad = 1;
    }
    if (!parse_number(sto, &to) || !(to > 0.0)) {
        diag(L, line, "element '%s', attribute 'to': '%s' must be a number > 0", name, sto);
        bad = 1;
    }
    if (!parse_number(sstep, &step) || !(step > 0.0)) {
        diag(L, line, "element '%s', attribute 'step': '%s' must be a number > 0", name, sstep);
        bad = 1;
    }
    if (bad)
        goto done;
    if (to < from) {
        diag(L, line, "element '%s', attribute 'to': %s is below from = %s", name, sto, sfrom);
        goto done;
    }
    double count = floor((to - from) / step + 1e-9) + 1.0;
    if (count > AEMS_DESIGN_MAX_VALUES) {
        diag(L, line, "element '%s', attribute 'step': %s gives %.0f points, more than the %d "
             "one axis may hold", name, sstep, count, AEMS_DESIGN_MAX_VALUES);
        goto done;
    }
    a->swept = 1;
    a->is_range = 1;
    a->from = si_of(dim, &u, from);
    a->to = si_of(dim, &u, to);
    a->step = si_of(dim, &u, step);
    a->n = (size_t)count;
    /* from + i step, rounded to 12 significant digits so that 0.3 + 13 * 0.1 is 1.6 */
    for (size_t i = 0; i < a->n; i++) {
        char num[40];
        snprintf(num, sizeof num, "%.12g", from + (double)i * step);
        a->values[i] = si_of(dim, &u, strtod(num, NULL));
    }
done:
    free(sfrom);
    free(sto);
    free(sstep);
    free(buf);
}

/* "VALUE UNIT" of a quantity element as the file gives it, for messages. */
static void qty_text(xmlNodePtr n, char *buf, size_t size)
{
    char *text = text_dup(n), unit[64];
    if (attr_of(NULL, n, "unit", unit, sizeof unit))
        snprintf(buf, size, "%s %s", text ? text : "", unit);
    else
        snprintf(buf, size, "%s", text ? text : "");
    free(text);
}

static void get_name(loader *L, xmlNodePtr parent, const char *name, char *out, size_t size)
{
    xmlNodePtr n = child(parent, name);
    if (n)
        text_of(L, n, out, size);
}

/* ---- sections of the file -------------------------------------------------------------- */

static void read_spring(loader *L, xmlNodePtr springs, const char *name, aems_spring_params *s)
{
    xmlNodePtr k = child(springs, name);
    if (!k) {
        if (!is_bad(L, springs))
            diag_el(L, springs, "element 'springs': element '%s' is missing", name);
        s->lc_m = NAN;
        return;
    }
    need_qty(L, k, "lc", AEMS_DIM_LENGTH, R_POS, &s->lc_m);
    need_qty(L, k, "p", AEMS_DIM_RATIO, R_OPEN01, &s->p);
    need_qty(L, k, "q", AEMS_DIM_RATIO, R_OPEN01, &s->q);
    need_qty(L, k, "s", AEMS_DIM_RATIO, R_GT1, &s->s);
    if (s->p > 0.0 && s->q > 0.0 && !(s->p < s->q)) {
        diag_el(L, child(k, "q"), "element '%s', element 'q': q = %g must be greater "
             "than p = %g (the softening zone ends after the elastic zone)", name, s->q, s->p);
        s->q = NAN; /* reported: the whole-case check skips it */
    }
}

static void read_energy_sweep(loader *L, xmlNodePtr root, aems_design *d)
{
    xmlNodePtr energy = child(root, "energy");
    xmlNodePtr sweep = child(root, "sweep");
    int has_r = get_qty(L, energy, "r", AEMS_DIM_RATIO, R_POS, &d->lms.r);
    int has_g = get_qty(L, energy, "gamma", AEMS_DIM_RATIO, R_POS, &d->lms.gamma);
    aems_design_sweep *s = &d->sweep;
    get_axis(L, sweep, "r", AEMS_DIM_RATIO, &s->r);
    get_axis(L, sweep, "gamma", AEMS_DIM_RATIO, &s->gamma);
    get_axis(L, sweep, "rho", AEMS_DIM_RATIO, &s->rho);
    get_axis(L, sweep, "v0", AEMS_DIM_SPEED, &s->v0_m_per_s);
    const char *names[2] = {"r", "gamma"};
    aems_design_axis *axes[2] = {&s->r, &s->gamma};
    int given[2] = {has_r, has_g};
    double *value[2] = {&d->lms.r, &d->lms.gamma};
    for (int i = 0; i < 2; i++) {
        if (axes[i]->swept && given[i] == 1)
            diag_el(L, child(energy, names[i]), "element 'energy', element '%s': %s is "
                 "also swept in <sweep>: give one or the other", names[i], names[i]);
        else if (!axes[i]->swept && given[i] == 0 && !child(sweep, names[i])) {
            *value[i] = NAN;
            if (!is_bad(L, energy ? energy : root))
                diag_el(L, energy ? energy : root, "element '%s': %s is missing: give "
                     "<energy><%s> or a range in <sweep><%s>", energy ? "energy" : "aems-design",
                     names[i], names[i], names[i]);
        }
        if (axes[i]->swept)
            *value[i] = axes[i]->values[0];
    }
    aems_design_fixed_axes(d);
    xmlNodePtr th = child(sweep, "threads");
    if (th && !is_bad(L, th)) {
        char *t = text_dup(th);
        double v;
        if (!t || !parse_number(t, &v) || v < 0 || v > 256 || v != floor(v))
            diag_el(L, th, "element 'threads': '%s' must be a whole number in [0, 256]",
                    t ? t : "");
        else
            s->threads = (int)v;
        free(t);
    }
    xmlNodePtr cr = child(sweep, "criteria");
    if (cr) {
        aems_design_criteria *c = &s->criteria;
        get_qty(L, cr, "robust-dr", AEMS_DIM_RATIO, R_NONNEG, &c->robust_dr);
        get_qty(L, cr, "max-impact-loss", AEMS_DIM_RATIO, R_UNIT, &c->max_impact_loss_frac);
        get_qty(L, cr, "max-ke-end", AEMS_DIM_RATIO, R_UNIT, &c->max_ke_end_frac);
        double a;
        if (get_qty(L, cr, "max-filtered-decel", AEMS_DIM_ACCEL, R_POS, &a) == 1)
            c->max_decel_filtered_g = a / AEMS_G_M_PER_S2;
        get_qty(L, cr, "cfc", AEMS_DIM_RATIO, R_POS, &c->cfc_hz);
        xmlNodePtr k1 = child(cr, "allow-k1-full");
        if (k1) {
            char t[16];
            text_of(L, k1, t, sizeof t);
            c->allow_k1_full = !strcmp(t, "true") || !strcmp(t, "1");
        }
    }
}

static int parse_axis_name(const char *s)
{
    aems_axis a;
    return aems_axis_parse(s, &a) == AEMS_OK ? (int)a : AEMS_AXIS_WEAK; /* the schema's enum */
}

static void read_member(loader *L, xmlNodePtr n, aems_design *d, int *share_given)
{
    aems_design_columns *c = &d->columns;
    if (c->n_members >= AEMS_DESIGN_MAX_MEMBERS) {
        if (!is_bad(L, n->parent)) /* else the schema refused the extra <member> already */
            diag_el(L, n, "element 'member': more than %d members",
                 AEMS_DESIGN_MAX_MEMBERS);
        L->members_dropped |= 1;
        return;
    }
    aems_design_member *m = &c->members[c->n_members];
    memset(m, 0, sizeof *m);
    m->line = line_of(n);
    attr_of(L, n, "name", m->name, sizeof m->name);
    /* whole numbers read whole: "0001" is 1, and no value is cut to a buffer's length */
    char *sregion = prop_dup(n, "region"), *scount = prop_dup(n, "count");
    m->region = sregion ? whole_number(sregion) : 0;
    m->count = scount ? whole_number(scount) : 1;
    free(scount);
    if (m->region != 1 && m->region != 2) {
        if (!is_bad(L, n))
            diag(L, m->line, "element 'member', attribute 'region': '%s' must be 1 or 2",
                 sregion ? sregion : "");
        free(sregion);
        L->members_dropped |= 1;
        return;
    }
    free(sregion);
    need_qty(L, n, "b", AEMS_DIM_LENGTH, R_POS, &m->b_m);
    need_qty(L, n, "h", AEMS_DIM_LENGTH, R_POS, &m->h_m);
    if (get_qty(L, n, "l", AEMS_DIM_LENGTH, R_POS, &m->l_m) != 1)
        m->l_m = d->lms.spring[m->region - 1].lc_m;
    get_qty(L, n, "t", AEMS_DIM_LENGTH, R_POS, &m->t_m);
    /* given even if unusable (NaN): then the share sum is skipped, not "no share" reported */
    *share_given = get_qty(L, n, "share", AEMS_DIM_RATIO, R_FRAC, &m->share) != 0;
    m->axis = c->axis;
    xmlNodePtr ax = child(n, "axis");
    if (ax) {
        char t[16];
        text_of(L, ax, t, sizeof t);
        m->axis = parse_axis_name(t);
    }
    c->n_members++;
}

/* <flow-curve unit="MPa">eps1 s1 eps2 s2 ...</flow-curve> of <material> (issue 16): 2 to
 * AEMS_DESIGN_MAX_FLOW pairs of effective plastic strain and flow stress for the FE decks,
 * from (0, the yield strength), strains rising, stresses not falling. */
static void read_flow_curve(loader *L, xmlNodePtr mat, aems_design_material *m)
{
    xmlNodePtr fc = child(mat, "flow-curve");
    if (!fc || is_bad(L, fc))
        return;
    unit_ref u;
    if (!unit_of(L, fc, AEMS_DIM_STRESS, &u))
        return;
    char *buf = text_dup(fc);
    double v[2 * AEMS_DESIGN_MAX_FLOW + 1];
    /* raw numbers first (the strains have no unit: a ratio without unit is read as is, with
     * no ceiling), then each stress to SI */
    unit_ref one = {.unit = NULL};
    int k = buf ? parse_list(buf, AEMS_DIM_RATIO, &one, v, 2 * AEMS_DESIGN_MAX_FLOW + 1) : -1;
    if (k < 4 || k % 2 || k > 2 * AEMS_DESIGN_MAX_FLOW) {
        diag_el(L, fc, "element 'flow-curve': need 2 to %d pairs 'plastic-strain stress' of "
                "finite numbers, got %s", AEMS_DESIGN_MAX_FLOW, buf ? buf : "nothing");
        free(buf);
        return;
    }
    size_t n = (size_t)k / 2;
    for (size_t i = 0; i < n; i++) {
        m->flow_eps[i] = v[2 * i];
        m->flow_sig_Pa[i] = si_of(AEMS_DIM_STRESS, &u, v[2 * i + 1]);
        if (!isfinite(m->flow_sig_Pa[i]) || !(m->flow_eps[i] >= 0 && m->flow_eps[i] <= 100)) {
            diag_el(L, fc, "element 'flow-curve': point %zu (%g, %g) is not a plastic strain "
                    "in [0, 100] and a finite stress", i + 1, v[2 * i], v[2 * i + 1]);
            free(buf);
            return;
        }
    }
    if (m->flow_eps[0] != 0.0 || !(fabs(m->flow_sig_Pa[0] - m->sy_Pa) <= 1e-9 * m->sy_Pa)) {
        diag_el(L, fc, "element 'flow-curve': the first point must be (0, the yield strength "
                "%g MPa), not (%g, %g MPa)", m->sy_Pa / 1e6, m->flow_eps[0],
                m->flow_sig_Pa[0] / 1e6);
        free(buf);
        return;
    }
    for (size_t i = 1; i < n; i++)
        if (!(m->flow_eps[i] > m->flow_eps[i - 1]) ||
            !(m->flow_sig_Pa[i] >= m->flow_sig_Pa[i - 1])) {
            diag_el(L, fc, "element 'flow-curve': point %zu (%g, %g MPa) must have a larger "
                    "strain and no smaller stress than point %zu", i + 1, m->flow_eps[i],
                    m->flow_sig_Pa[i] / 1e6, i);
            free(buf);
            return;
        }
    m->flow_sig_Pa[0] = m->sy_Pa; /* exactly Sy, as the FE material's check wants */
    m->n_flow = n;
    free(buf);
}

static void read_columns(loader *L, xmlNodePtr root, aems_design *d)
{
    xmlNodePtr cols = child(root, "columns");
    if (!cols) {
        if (!is_bad(L, root))
            diag_el(L, root, "element 'aems-design': element 'columns' is missing");
        L->members_dropped = 1;
        return;
    }
    if (is_bad(L, cols))
        L->members_dropped = 1; /* its content broke the schema: the member list is partial */
    aems_design_columns *c = &d->columns;
    xmlNodePtr mat = child(cols, "material");
    if (mat) {
        attr_of(L, mat, "name", c->material.name, sizeof c->material.name);
        need_qty(L, mat, "yield", AEMS_DIM_STRESS, R_POS, &c->material.sy_Pa);
        get_qty(L, mat, "ultimate", AEMS_DIM_STRESS, R_POS, &c->material.su_Pa);
        need_qty(L, mat, "modulus", AEMS_DIM_STRESS, R_POS, &c->material.e_Pa);
        get_qty(L, mat, "poisson", AEMS_DIM_RATIO, R_NU, &c->material.nu);
        get_qty(L, mat, "density", AEMS_DIM_DENSITY, R_POS, &c->material.density_kg_per_m3);
        if (c->material.su_Pa > 0.0 && c->material.sy_Pa > 0.0 &&
            c->material.su_Pa < c->material.sy_Pa)
            diag_el(L, child(mat, "ultimate"), "element 'ultimate': %g MPa is below the "
                 "yield strength %g MPa", c->material.su_Pa / 1e6, c->material.sy_Pa / 1e6);
        if (c->material.sy_Pa > 0.0 && c->material.e_Pa > 0.0 &&
            c->material.sy_Pa >= c->material.e_Pa)
            diag_el(L, child(mat, "yield"), "element 'yield': %g MPa is not below the "
                 "modulus %g MPa (check the units)", c->material.sy_Pa / 1e6,
                 c->material.e_Pa / 1e6);
        read_flow_curve(L, mat, &c->material);
        get_qty(L, mat, "rate-d", AEMS_DIM_RATE, R_POS, &c->material.fe_rate_d_per_s);
        get_qty(L, mat, "rate-q", AEMS_DIM_RATIO, R_POS, &c->material.fe_rate_q);
    } else if (!is_bad(L, cols)) {
        diag_el(L, cols, "element 'columns': element 'material' is missing");
    }
    char t[32] = "";
    aems_section_model sm;
    get_name(L, cols, "section", t, sizeof t);
    if (t[0])
        c->section = aems_section_model_parse(t, &sm) == AEMS_OK ? (int)sm : AEMS_SECTION_EXACT;
    t[0] = '\0';
    get_name(L, cols, "axis", t, sizeof t);
    if (t[0])
        c->axis = parse_axis_name(t);
    get_qty(L, cols, "end-condition", AEMS_DIM_RATIO, R_POS, &c->end_condition_c);
    get_qty(L, cols, "hardening", AEMS_DIM_RATIO, R_GE1, &c->eta);
    get_qty(L, cols, "matching-tolerance", AEMS_DIM_RATIO, R_FRAC, &c->matching_tolerance);
    xmlNodePtr g = child(cols, "gauge");
    if (g) {
        char r[16];
        aems_gauge_round gr;
        if (attr_of(L, g, "rounding", r, sizeof r))
            c->gauge.rounding = aems_gauge_round_parse(r, &gr) == AEMS_OK ? (int)gr
                                                                         : AEMS_ROUND_NEAREST;
        xmlNodePtr list = child(g, "list");
        if (get_qty(L, g, "step", AEMS_DIM_LENGTH, R_POS, &c->gauge.step_m) == 1) {
            c->gauge.mode = AEMS_GAUGE_STEP;
        } else if (list && !is_bad(L, list)) {
            unit_ref u;
            int unit_ok = unit_of(L, list, AEMS_DIM_LENGTH, &u);
            char *buf = text_dup(list);
            int k = !buf ? -1 : unit_ok ? parse_list(buf, AEMS_DIM_LENGTH, &u, c->gauge.list_m,
                                         AEMS_DESIGN_MAX_GAUGES) : 0;
            if (unit_ok && k <= 0) {
                diag_el(L, list, "element 'list': need 1 to %d finite thicknesses",
                     AEMS_DESIGN_MAX_GAUGES);
            } else if (k > 0) {
                c->gauge.mode = AEMS_GAUGE_LIST;
                c->gauge.n_list = (size_t)k;
                for (int i = 0; i < k; i++)
                    if (!(c->gauge.list_m[i] > 0.0) ||
                        (i > 0 && !(c->gauge.list_m[i] > c->gauge.list_m[i - 1]))) {
                        diag_el(L, list, "element 'list': thickness %d (%s) must be > 0 "
                             "and greater than the one before: give them in ascending order",
                             i + 1, buf);
                        break;
                    }
            }
            free(buf);
        }
    }
    int shares[3] = {0, 0, 0}, members[3] = {0, 0, 0};
    for (xmlNodePtr n = cols->children; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE || strcmp((const char *)n->name, "member"))
            continue;
        int given = 0;
        size_t before = c->n_members;
        read_member(L, n, d, &given);
        if (c->n_members > before) {
            int reg = c->members[before].region;
            members[reg]++;
            shares[reg] += given;
        }
    }
    /* default: equal shares within a region; some given and some not is an error */
    for (int reg = 1; reg <= 2; reg++) {
        if (shares[reg] == 0) {
            for (size_t i = 0; i < c->n_members; i++)
                if (c->members[i].region == reg)
                    c->members[i].share = 1.0 / members[reg];
        } else if (shares[reg] != members[reg]) {
            for (size_t i = 0; i < c->n_members; i++)
                if (c->members[i].region == reg && c->members[i].share == 0.0) {
                    diag(L, c->members[i].line, "element 'member': member '%s' gives no share "
                         "while other members of region %d do: give a share for all or none",
                         c->members[i].name, reg);
                    break;
                }
        }
    }
}

static void read_export(loader *L, xmlNodePtr root, aems_design *d)
{
    xmlNodePtr ex = child(root, "export");
    if (!ex)
        return;
    aems_design_export *e = &d->export_;
    get_name(L, ex, "layout", e->layout, sizeof e->layout);
    aems_error le;
    aems_layout layout;
    xmlNodePtr ln = child(ex, "layout");
    size_t nl = strlen(e->layout);
    int is_file = strchr(e->layout, '/') || (nl > 4 && !strcmp(e->layout + nl - 4, ".xml"));
    const char *slash = strrchr(L->file, '/');
    if (ln && !is_bad(L, ln) && is_file && e->layout[0] != '/' && slash) {
        /* a relative layout file is the design file's neighbour */
        char path[sizeof e->layout];
        int w = snprintf(path, sizeof path, "%.*s/%s", (int)(slash - L->file), L->file,
                         e->layout);
        if (w < 0 || (size_t)w >= sizeof path)
            diag_el(L, ln, "element 'layout': the path of '%s' beside %s is longer than %zu "
                    "characters", e->layout, L->file, sizeof path - 1);
        else
            memcpy(e->layout, path, (size_t)w + 1);
    }
    if (ln && !is_bad(L, ln) && is_file && aems_layout_read_file(e->layout, &layout, &le) != AEMS_OK)
        diag_el(L, ln, "element 'layout': %s%s%s", strstr(le.message, e->layout) ? "" : e->layout,
                strstr(le.message, e->layout) ? "" : ": ", le.message);
    else if (ln && !is_bad(L, ln) && !is_file &&
             aems_layout_builtin(e->layout, &layout, &le) != AEMS_OK)
        diag_el(L, ln, "element 'layout': no built-in layout '%s' (front-half, "
             "front-half-mirrored, single-column) and not a layout file (a path with '/' or "
             "ending in .xml)", e->layout);
    char units[AEMS_NAME_MAX] = "";
    get_name(L, ex, "units", units, sizeof units);
    xmlNodePtr un = child(ex, "units");
    if (un && !is_bad(L, un) && strcmp(units, "default") != 0 &&
        aems_units_parse(units, &e->units, &le) != AEMS_OK)
        diag_el(L, un, "element 'units': %s (or default)", le.message);
    xmlNodePtr f = child(ex, "formats");
    if (f && !is_bad(L, f)) {
        char *buf = text_dup(f), *save = NULL;
        unsigned bits = 0;
        for (char *tok = buf ? strtok_r(buf, " \t\r\n", &save) : NULL; tok;
             tok = strtok_r(NULL, " \t\r\n", &save)) {
            if (!strcmp(tok, "lsdyna")) bits |= AEMS_FORMAT_LSDYNA;
            else if (!strcmp(tok, "abaqus")) bits |= AEMS_FORMAT_ABAQUS;
            else if (!strcmp(tok, "calculix")) bits |= AEMS_FORMAT_CALCULIX;
            else if (!strcmp(tok, "vtu")) bits |= AEMS_FORMAT_VTU;
            else if (!strcmp(tok, "all")) bits |= AEMS_FORMAT_ALL;
            else diag_el(L, f, "element 'formats': unknown format '%s' (lsdyna, abaqus, "
                      "calculix, vtu, all)", tok);
        }
        e->formats = bits;
        free(buf);
    }
    if (get_qty(L, ex, "element-size", AEMS_DIM_LENGTH, R_POS, &e->element_size_m) == 1 &&
        e->element_size_m < ELEMENT_SIZE_MIN_M) {
        char q[160];
        qty_text(child(ex, "element-size"), q, sizeof q);
        diag_el(L, child(ex, "element-size"), "element 'element-size': %s must be at "
             "least 0.1 mm (a smaller shell would give a mesh of billions of elements)", q);
        e->element_size_m = NAN;
    }
    get_qty(L, ex, "wall-gap", AEMS_DIM_LENGTH, R_NONNEG, &e->wall_gap_m);
    xmlNodePtr mo = child(ex, "motion"); /* issue 16: how the decks' rigid bodies may move */
    if (mo && !is_bad(L, mo)) {
        char t[16];
        text_of(L, mo, t, sizeof t);
        if (!strcmp(t, "axial"))
            e->motion = 0;
        else if (!strcmp(t, "free"))
            e->motion = 1;
        else
            diag_el(L, mo, "element 'motion': '%s' is neither axial (the engine and body held to "
                    "x motion, the LMS's assumption) nor free", t);
    }
    xmlNodePtr tr = child(ex, "trigger"); /* issue 16: crush-initiation dents, off by default */
    if (tr && !is_bad(L, tr)) {
        char t[16];
        text_of(L, tr, t, sizeof t);
        if (!strcmp(t, "none") || !strcmp(t, "dents"))
            e->trigger = !strcmp(t, "dents");
        else
            diag_el(L, tr, "element 'trigger': '%s' is neither none nor dents", t);
    }
}

/* <crush>: the crush check in the verdict, its tolerance, the rate law (issue 13). */
static void read_crush(loader *L, xmlNodePtr root, aems_design *d)
{
    xmlNodePtr cr = child(root, "crush");
    if (!cr)
        return;
    xmlNodePtr v = child(cr, "verdict");
    if (v && !is_bad(L, v)) {
        char t[16];
        text_of(L, v, t, sizeof t); /* the schema allows warn|force|all */
        d->crush.verdict = !strcmp(t, "all") ? 2 : !strcmp(t, "force") ? 1 : 0;
    }
    get_qty(L, cr, "tolerance", AEMS_DIM_RATIO, R_POS, &d->crush.tolerance);
    get_qty(L, cr, "rate-d", AEMS_DIM_RATE, R_POS, &d->crush.rate_d_per_s);
    get_qty(L, cr, "rate-q", AEMS_DIM_RATIO, R_POS, &d->crush.rate_q);
}

/* Convert a schema-valid tree into the design, recording every value error. */
static void read_design(loader *L, xmlNodePtr root, aems_design *d)
{
    get_name(L, root, "title", d->title, sizeof d->title);
    xmlNodePtr veh = child(root, "vehicle");
    if (!veh && !is_bad(L, root))
        diag_el(L, root, "element 'aems-design': element 'vehicle' is missing");
    need_qty(L, veh, "m1", AEMS_DIM_MASS, R_POS, &d->lms.m1_kg);
    need_qty(L, veh, "rho", AEMS_DIM_RATIO, R_POS, &d->lms.rho);
    need_qty(L, veh, "v0", AEMS_DIM_SPEED, R_POS, &d->lms.v0_m_per_s);
    xmlNodePtr springs = child(root, "springs");
    if (!springs) {
        if (!is_bad(L, root))
            diag_el(L, root, "element 'aems-design': element 'springs' is missing");
        for (int k = 0; k < 2; k++)
            d->lms.spring[k].lc_m = NAN;
    } else {
        read_spring(L, springs, "k1", &d->lms.spring[0]);
        read_spring(L, springs, "k2", &d->lms.spring[1]);
        char tu[16];
        if (attr_of(L, springs, "tuning", tu, sizeof tu)) /* the schema allows paper|crush */
            d->spring_tuning = strcmp(tu, "crush") == 0 ? AEMS_DESIGN_TUNING_CRUSH
                                                        : AEMS_DESIGN_TUNING_PAPER;
    }
    xmlNodePtr sim = child(root, "simulation");
    get_qty(L, sim, "restitution", AEMS_DIM_RATIO, R_UNIT, &d->lms.e_restitution);
    get_qty(L, sim, "v-lock", AEMS_DIM_SPEED, R_POS, &d->lms.v_lock_m_per_s);
    get_qty(L, sim, "t-end", AEMS_DIM_TIME, R_POS, &d->lms.t_end_s);
    get_qty(L, sim, "rtol", AEMS_DIM_RATIO, R_OPEN01, &d->lms_options.rtol);
    read_energy_sweep(L, root, d);
    read_columns(L, root, d);
    read_export(L, root, d);
    read_crush(L, root, d);
    get_qty(L, child(root, "output"), "history-interval", AEMS_DIM_TIME, R_POS,
            &d->output.history_dt_s);
    d->lms_options.output_dt_s = d->output.history_dt_s;
}

/* Sizes that would make a run that never ends, checked where the file gives them: the
 * samples of the history (t-end over history-interval) and of the 10 kHz deceleration record
 * (bounded by the LMS stage at 1e7 each), and the points of a sweep. */
static void check_sizes(loader *L, xmlNodePtr root, const aems_design *d)
{
    xmlNodePtr sim = child(root, "simulation"), out = child(root, "output");
    xmlNodePtr te = child(sim, "t-end"), hi = child(out, "history-interval");
    double t_end = d->lms.t_end_s, dt = d->output.history_dt_s;
    char q[160];
    if (isfinite(t_end) && t_end / A1_DT_S > HISTORY_MAX_SAMPLES) {
        qty_text(te, q, sizeof q);
        diag_el(L, te ? te : root, "element 't-end': %s gives %.3g samples of the 10 kHz "
             "deceleration record (and %.3g of the history), more than the %.0e a history may "
             "hold: give at most %g s (a crash lasts about 0.1 s)", te ? q : "the default",
             t_end / A1_DT_S, isfinite(dt) ? t_end / dt : NAN, HISTORY_MAX_SAMPLES,
             HISTORY_MAX_SAMPLES * A1_DT_S);
    } else if (isfinite(t_end) && isfinite(dt) && t_end / dt > HISTORY_MAX_SAMPLES) {
        xmlNodePtr at = hi ? hi : te ? te : root;
        qty_text(at, q, sizeof q);
        diag_el(L, at, "element '%s': %s gives %.3g samples over t-end = %g s, more than "
             "the %.0e a history may hold: give a history-interval of at least %g s",
             hi ? "history-interval" : "t-end", q, t_end / dt, t_end, HISTORY_MAX_SAMPLES,
             t_end / HISTORY_MAX_SAMPLES);
    }
    const aems_design_sweep *sw = &d->sweep;
    const aems_design_axis *ax[4] = {&sw->r, &sw->gamma, &sw->rho, &sw->v0_m_per_s};
    double points = 1.0;
    for (int i = 0; i < 4; i++)
        points *= (double)ax[i]->n; /* 0 for an axis already reported as unusable */
    if (points > SWEEP_MAX_POINTS) {
        xmlNodePtr sn = child(root, "sweep");
        diag_el(L, sn ? sn : root, "element 'sweep': %zu x %zu x %zu x %zu = %.3g points "
             "(r x gamma x rho x v0), more than the %.0e a sweep may run: use coarser steps",
             ax[0]->n, ax[1]->n, ax[2]->n, ax[3]->n, points, SWEEP_MAX_POINTS);
    }
}

/* The members one tube of the export layout joins must share b and h (the mesh stage needs
 * one section per tube): checked here to point at the member's line. */
static void check_tubes(loader *L, const aems_design *d)
{
    aems_layout layout;
    aems_error le;
    if (aems_layout_load(d->export_.layout, &layout, &le) != AEMS_OK)
        return; /* reported by read_export */
    const aems_design_columns *c = &d->columns;
    for (size_t t = 0; t < layout.n_tubes; t++) {
        const aems_layout_tube *tu = &layout.tube[t];
        const aems_design_member *first = NULL;
        for (size_t s = 0; s < tu->n_segments; s++) {
            const aems_design_member *m = NULL;
            for (size_t i = 0; i < c->n_members && !m; i++)
                if (strcmp(c->members[i].name, tu->segment[s].member) == 0)
                    m = &c->members[i];
            if (!m || !isfinite(m->b_m) || !isfinite(m->h_m))
                continue; /* not in the design (the mesh stage says so) or unusable */
            if (!first) {
                first = m;
                continue;
            }
            if (m->b_m != first->b_m || m->h_m != first->h_m)
                diag(L, m->line, "element 'member', element 'b': member '%s' is %g x %g mm but "
                     "'%s' (line %d) is %g x %g mm, and tube '%s' of layout '%s' joins them: "
                     "the members of one tube must share b and h", m->name, m->b_m * 1e3,
                     m->h_m * 1e3, first->name, first->line, first->b_m * 1e3,
                     first->h_m * 1e3, tu->name, layout.name);
        }
    }
}

static void report_check(void *ctx, int line, const char *msg)
{
    loader *L = ctx;
    diag(L, line > 0 ? line : L->root_line, "%s", msg);
}

/* Validate doc against the embedded schema, recording every violation. */
/* The embedded schema, parsed once per process (pthread_once: safe from any thread) and
 * only read afterwards; parsing it took two thirds of a load (0.3 of 0.44 ms), which made
 * fuzzing the loader three times slower. Never freed: it lives as long as the process. */
static pthread_once_t schema_once = PTHREAD_ONCE_INIT;
static xmlSchemaPtr schema_cached;
static int schema_status = AEMS_OK;

static void schema_parse_once(void)
{
    const aems_embedded_file *xsd = aems_embedded_find(SCHEMA_PATH);
    if (!xsd) {
        schema_status = AEMS_ENOTFOUND;
        return;
    }
    xmlSchemaParserCtxtPtr pc = xmlSchemaNewMemParserCtxt((const char *)xsd->data,
                                                          (int)xsd->size);
    if (!pc) {
        schema_status = AEMS_ENOMEM;
        return;
    }
    schema_cached = xmlSchemaParse(pc);
    xmlSchemaFreeParserCtxt(pc);
    if (!schema_cached)
        schema_status = AEMS_EPARSE;
}

/* An error about the whole file (no line): message, file. */
static int file_error(aems_error *err, int code, const char *file, const char *msg)
{
    aems_error_set(err, code, "%s", msg);
    aems_error_locate(err, file, 0);
    return code;
}

static int validate(loader *L, xmlDocPtr doc, aems_error *err)
{
    if (pthread_once(&schema_once, schema_parse_once) != 0 || schema_status == AEMS_ENOMEM)
        return file_error(err, AEMS_ENOMEM, L->file, "cannot read the built-in schema");
    if (schema_status == AEMS_ENOTFOUND)
        return file_error(err, AEMS_ENOTFOUND, L->file, "schema " SCHEMA_PATH " is not built in");
    if (schema_status != AEMS_OK)
        return aems_error_set(err, AEMS_EPARSE, "built-in %s does not parse", SCHEMA_PATH);
    xmlSchemaValidCtxtPtr vc = xmlSchemaNewValidCtxt(schema_cached);
    if (!vc)
        return file_error(err, AEMS_ENOMEM, L->file, "out of memory");
    xmlSchemaSetValidStructuredErrors(vc, on_xml_error, L);
    size_t before = L->n_errors;
    int rc = xmlSchemaValidateDoc(vc, doc);
    xmlSchemaFreeValidCtxt(vc);
    if (rc != 0 && L->n_errors == before)
        diag(L, 0, "the file does not follow schema/aems-design.xsd (libxml2 code %d)", rc);
    return AEMS_OK;
}

/* Order the errors by line (stable: those of one line keep the order they were found in),
 * so that the schema's and the value checks' messages read top to bottom. */
static void sort_by_line(aems_design_diags *d)
{
    for (size_t i = 1; i < d->n; i++) {
        aems_design_diag tmp = d->items[i];
        size_t k = i;
        while (k > 0 && d->items[k - 1].line > tmp.line) {
            d->items[k] = d->items[k - 1];
            k--;
        }
        d->items[k] = tmp;
    }
}

/* Record where each element outside <member> stands (first occurrence of each name), for
 * aems_design_line_of: depth first, so that a parent comes before its children. */
static void record_where(xmlNodePtr n, aems_design *d)
{
    for (; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE || strcmp((const char *)n->name, "member") == 0)
            continue;
        const char *name = (const char *)n->name;
        int seen = strlen(name) >= sizeof d->where[0].element;
        for (size_t i = 0; i < d->n_where && !seen; i++)
            seen = strcmp(d->where[i].element, name) == 0;
        if (!seen && d->n_where < AEMS_DESIGN_MAX_WHERE) {
            snprintf(d->where[d->n_where].element, sizeof d->where[0].element, "%s", name);
            d->where[d->n_where++].line = line_of(n);
        }
        record_where(n->children, d);
    }
}

int aems_design_line_of(const aems_design *d, const char *element)
{
    for (size_t i = 0; element && i < d->n_where; i++)
        if (strcmp(d->where[i].element, element) == 0)
            return d->where[i].line;
    return 0;
}

/* The first error of the file as err: its message, the file, the line and the element. */
static void first_error_to(const loader *L, aems_error *err, int code)
{
    if (!err)
        return;
    if (L->diags->n) {
        const aems_design_diag *it = &L->diags->items[0];
        aems_error_set(err, code, "%s", it->message);
        aems_error_locate(err, L->file, it->line);
        if (it->subject[0])
            aems_error_set_subject(err, AEMS_SUBJECT_ELEMENT, it->subject, NULL);
    } else {
        aems_error_set(err, code, "unusable design file");
        aems_error_locate(err, L->file, 0);
    }
}

/* A UTF-32 document (by its byte-order mark or by "<" as four bytes): libxml2 cannot read
 * it and would call it empty. */
static int is_utf32(const char *data, size_t len)
{
    const unsigned char *p = (const unsigned char *)data;
    if (len < 4)
        return 0;
    static const unsigned char sig[4][4] = {
        {0x00, 0x00, 0xFE, 0xFF}, {0xFF, 0xFE, 0x00, 0x00}, /* BOM, big and little endian */
        {0x00, 0x00, 0x00, 0x3C}, {0x3C, 0x00, 0x00, 0x00}, /* "<" without a BOM */
    };
    for (int i = 0; i < 4; i++)
        if (memcmp(p, sig[i], 4) == 0)
            return 1;
    return 0;
}

/* XML reads a lone CR as a line end (XML 1.0 §2.11) but libxml2 counts only LF, so a file
 * with CR-only line ends (classic Mac) put every error on line 1. When the file holds a lone
 * CR and is in an encoding where byte 0x0D is always CR (not UTF-16: no NUL byte in its first
 * four), *out is a copy with each lone CR made LF (the parsed content is the same, as the
 * parser normalises CR to LF anyway) and CRLF kept; else *out is NULL. -1: out of memory. */
static int lone_cr_to_lf(const char *data, size_t len, char **out)
{
    *out = NULL;
    if (len >= 2 && ((unsigned char)data[0] == 0xFE || (unsigned char)data[0] == 0xFF))
        return 0; /* a UTF-16 byte-order mark */
    if (memchr(data, '\0', len < 4 ? len : 4))
        return 0; /* UTF-16 without a mark */
    const char *cr = memchr(data, '\r', len);
    while (cr && (size_t)(cr - data) + 1 < len && cr[1] == '\n')
        cr = memchr(cr + 2, '\r', len - (size_t)(cr + 2 - data));
    if (!cr)
        return 0;
    char *copy = malloc(len ? len : 1);
    if (!copy)
        return -1;
    memcpy(copy, data, len);
    for (size_t i = 0; i < len; i++)
        if (copy[i] == '\r' && !(i + 1 < len && copy[i + 1] == '\n'))
            copy[i] = '\n';
    *out = copy;
    return 0;
}

/* Most attributes one element of a design file may carry: the schema's elements have at most
 * seven (a DOE <factor>), and libxml2's check for duplicate
 * attributes is quadratic in their number (100 000 attributes: ~55 s). Issue 12 F06. */
#define DESIGN_MAX_ATTRIBUTES 64

/* The line of the first start tag with more than `max` attributes, or 0: one linear pass
 * that counts the '=' outside quotes of each tag and skips comments, CDATA sections,
 * processing instructions and declarations (a DOCTYPE is refused later anyway). Not a
 * parser: an ill-formed file is left to libxml2, which reports it properly. */
static int line_of_attribute_flood(const char *s, size_t len, int max)
{
    int line = 1;
    for (size_t i = 0; i < len; i++) {
        if (s[i] == '\n')
            line++;
        if (s[i] != '<' || i + 1 >= len)
            continue;
        const char *end_mark = NULL; /* what closes a non-tag construct */
        if (len - i >= 4 && memcmp(s + i, "<!--", 4) == 0)
            end_mark = "-->";
        else if (len - i >= 9 && memcmp(s + i, "<![CDATA[", 9) == 0)
            end_mark = "]]>";
        else if (s[i + 1] == '?')
            end_mark = "?>";
        else if (s[i + 1] == '!' || s[i + 1] == '/')
            end_mark = ">";
        if (end_mark) {
            size_t m = strlen(end_mark);
            for (i++; i < len && !(len - i >= m && memcmp(s + i, end_mark, m) == 0); i++)
                if (s[i] == '\n')
                    line++;
            i += m - 1;
            continue;
        }
        int tag_line = line, n_attr = 0;
        char quote = 0;
        for (i++; i < len; i++) {
            if (s[i] == '\n')
                line++;
            if (quote) {
                if (s[i] == quote)
                    quote = 0;
            } else if (s[i] == '"' || s[i] == '\'') {
                quote = s[i];
            } else if (s[i] == '=') {
                if (++n_attr > max)
                    return tag_line;
            } else if (s[i] == '>' || s[i] == '<') {
                break;
            }
        }
        if (i < len && s[i] == '<')
            i--; /* a new tag starts here: look at it again */
    }
    return 0;
}

int aems_design_load_memory(const char *name, const char *data, size_t len, aems_design *d,
                            aems_design_diags *diags, aems_error *err)
{
    aems_design_diags local;
    if (!diags)
        diags = &local;
    memset(diags, 0, sizeof *diags);
    loader L = {.file = name ? name : "(memory)", .diags = diags};
    aems_design_init(d);
    snprintf(d->source, sizeof d->source, "%s", L.file);
    if (len > AEMS_DESIGN_FILE_MAX) {
        diag(&L, 1, "the file holds %zu bytes, more than the %u a design file may hold", len,
             AEMS_DESIGN_FILE_MAX);
        first_error_to(&L, err, AEMS_EPARSE);
        return AEMS_EPARSE;
    }
    if (is_utf32(data, len)) {
        diag(&L, 1, "the file is UTF-32, which this XML reader does not read: save it as "
             "UTF-8 (or UTF-16)");
        first_error_to(&L, err, AEMS_EPARSE);
        return AEMS_EPARSE;
    }
    char *lf = NULL;
    const char *text = data;
    if (lone_cr_to_lf(data, len, &lf) < 0)
        return file_error(err, AEMS_ENOMEM, L.file, "out of memory");
    if (lf)
        text = lf;
    int flood = line_of_attribute_flood(text, len, DESIGN_MAX_ATTRIBUTES);
    if (flood) {
        free(lf);
        diag(&L, flood, "an element with more than %d attributes (no element of a design file "
             "has more than 7): the file is not a design file", DESIGN_MAX_ATTRIBUTES);
        first_error_to(&L, err, AEMS_EPARSE);
        return AEMS_EPARSE;
    }
    xmlInitParser();
    xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
    if (!ctxt) {
        free(lf);
        return file_error(err, AEMS_ENOMEM, L.file, "out of memory");
    }
    ctxt->_private = &L;
    L.ctxt = ctxt;
    ctxt->sax->internalSubset = on_doctype;
    /* libxml2 2.9 routes parser errors to the thread's structured handler */
    xmlStructuredErrorFunc old_fn = xmlStructuredError;
    void *old_ctx = xmlStructuredErrorContext;
    xmlSetStructuredErrorFunc(&L, on_xml_error);
    /* XML_PARSE_BIG_LINES: lines past 65535 are reported as they are, not as 65535 */
    xmlDocPtr doc = xmlCtxtReadMemory(ctxt, text, (int)len, L.file, NULL,
                                      XML_PARSE_NONET | XML_PARSE_BIG_LINES);
    free(lf);
    xmlSetStructuredErrorFunc(old_ctx, old_fn);
    int wellformed = ctxt->wellFormed && doc && !L.doctype_seen;
    L.ctxt = NULL;
    xmlFreeParserCtxt(ctxt);
    int rc = AEMS_OK;
    if (!wellformed) {
        if (!L.n_errors)
            diag(&L, 1, "not a well-formed XML document");
        rc = AEMS_EPARSE;
    } else if (doc->intSubset || doc->extSubset) {
        diag(&L, 1, "a DOCTYPE is not allowed in a design file");
        rc = AEMS_EPARSE;
    } else {
        rc = validate(&L, doc, err);
        xmlNodePtr root = xmlDocGetRootElement(doc);
        /* After schema errors the value and cross-field checks still run (all errors of a
         * file at once), skipping the elements the schema found fault with; not when the
         * root itself is wrong (another kind of file) or the list of them overflowed. */
        char version[16] = "";
        if (rc == AEMS_OK && root && !L.bad_overflow &&
            strcmp((const char *)root->name, "aems-design") == 0 &&
            attr_of(&L, root, "version", version, sizeof version) && strcmp(version, "1") == 0) {
            L.root_line = line_of(root);
            record_where(root, d);
            read_design(&L, root, d);
            check_sizes(&L, root, d);
            check_tubes(&L, d);
            aems_design_check_all(d, L.members_dropped, report_check, &L);
        }
        if (rc == AEMS_OK && L.n_errors)
            rc = AEMS_EPARSE;
        sort_by_line(L.diags);
    }
    xmlFreeDoc(doc);
    if (rc == AEMS_EPARSE)
        first_error_to(&L, err, rc);
    return rc;
}

int aems_design_load_file(const char *path, aems_design *d, aems_design_diags *diags,
                          aems_error *err)
{
    aems_design_diags local;
    if (!diags)
        diags = &local;
    memset(diags, 0, sizeof *diags);
    loader L = {.file = path, .diags = diags};
    /* a regular file of at most AEMS_DESIGN_FILE_MAX bytes, never blocking on a FIFO
     * (file_read.h); the messages are those of the loader */
    char *buf;
    size_t len;
    aems_read_info info;
    aems_read_status st = aems_file_read(path, AEMS_DESIGN_FILE_MAX, &buf, &len, &info);
    if (st == AEMS_READ_CANNOT_OPEN) {
        diag(&L, 0, "cannot open the design file: %s", strerror(info.errnum));
        aems_error_set(err, AEMS_EIO, "%s: error: cannot open the design file: %s", path,
                       strerror(info.errnum));
        return AEMS_EIO;
    }
    if (st == AEMS_READ_NOT_REGULAR) {
        diag(&L, 0, "not a regular file (%s)", info.type);
        aems_error_set(err, AEMS_EIO, "%s: error: not a regular file (%s)", path, info.type);
        return AEMS_EIO;
    }
    if (st == AEMS_READ_TOO_LARGE) {
        diag(&L, 1, "the file holds %lld bytes, more than the %u a design file may hold",
             info.size, AEMS_DESIGN_FILE_MAX);
        first_error_to(&L, err, AEMS_EPARSE);
        return AEMS_EPARSE;
    }
    if (st == AEMS_READ_NO_MEMORY)
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
    if (st != AEMS_READ_OK) {
        diag(&L, 0, "read error");
        return aems_error_set(err, AEMS_EIO, "%s: error: read error", path);
    }
    int rc = aems_design_load_memory(path, buf, len, d, diags, err);
    free(buf);
    return rc;
}

void aems_design_diags_print(const aems_design_diags *diags, const char *file, FILE *out)
{
    for (size_t i = 0; i < diags->n; i++)
        aems_error_print_parts(out, file, diags->items[i].line, diags->items[i].message);
    if (diags->n_total > diags->n) {
        char more[64];
        snprintf(more, sizeof more, "%zu more errors not shown", diags->n_total - diags->n);
        aems_error_print_parts(out, file, 0, more);
    }
}
