/* layout.c — vehicle layouts (docs/layout-format.md) read from XML with libxml2. The parser
 * is run without network access, entity substitution, DTD loading or XInclude, and a
 * document with a DOCTYPE is refused, so a layout file can never pull in other content. */
#include "file_read.h"
#include "number.h"
#include "aems/layout.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>
#include <libxml/tree.h>

#include "embedded.h"

/* A parse error located at element e of file (the loader's one way to report one). */
__attribute__((format(printf, 4, 5)))
static int parse_error(aems_error *err, const char *file, xmlNode *e, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    aems_error_vset(err, AEMS_EPARSE, fmt, ap);
    va_end(ap);
    long line = xmlGetLineNo(e);
    aems_error_locate(err, file, line > INT_MAX ? INT_MAX : (int)line);
    return AEMS_EPARSE;
}

/* Attribute `name` of e (xmlFree it), or NULL with *rc: an error when it is required. */
static xmlChar *get_attr(const char *file, xmlNode *e, const char *name, int required, int *rc,
                         aems_error *err)
{
    xmlChar *v = xmlGetProp(e, (const xmlChar *)name);
    *rc = !v && required ? parse_error(err, file, e, "<%s> needs the attribute %s",
                                       (const char *)e->name, name)
                         : AEMS_OK;
    return v;
}

/* Attribute `name` of element `e` as a finite double; `*present` tells whether it exists. */
static int attr_double(const char *file, xmlNode *e, const char *name, int required, double *out,
                       aems_error *err)
{
    int rc;
    xmlChar *v = get_attr(file, e, name, required, &rc, err);
    if (!v)
        return rc;
    const char *end;
    double d = 0.0;
    int bad = aems_decimal_parse((const char *)v, &d, &end) != 0 || *end != '\0';
    if (bad) {
        parse_error(err, file, e, "<%s %s=\"%s\">: not a finite number (metres)", (const char *)e->name, name, (const char *)v);
        xmlFree(v);
        return AEMS_EPARSE;
    }
    xmlFree(v);
    *out = d;
    return AEMS_OK;
}

/* Attribute `name` copied into buf (required when `required`). */
static int attr_string(const char *file, xmlNode *e, const char *name, int required, char *buf,
                       size_t size, aems_error *err)
{
    int rc;
    xmlChar *v = get_attr(file, e, name, required, &rc, err);
    if (!v)
        return rc;
    size_t n = strlen((const char *)v);
    if (n == 0 || n >= size) {
        parse_error(err, file, e, "<%s %s>: length %zu, must be 1..%zu", (const char *)e->name, name, n, size - 1);
        xmlFree(v);
        return AEMS_EPARSE;
    }
    memcpy(buf, v, n + 1);
    xmlFree(v);
    return AEMS_OK;
}

/* A name attribute (required): as the design file's schema has it, a letter, then letters,
 * digits, '_' or '-'. Names become part labels and set names in the decks, where a newline,
 * a comma or a leading '*' would start a card or split a parameter (issue 12). */
static int attr_name(const char *file, xmlNode *e, char *buf, size_t size, aems_error *err)
{
    int rc = attr_string(file, e, "name", 1, buf, size, err);
    for (size_t i = 0; rc == AEMS_OK && buf[i]; i++) {
        unsigned char c = (unsigned char)buf[i];
        int letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
        if (!letter && (i == 0 || !((c >= '0' && c <= '9') || c == '_' || c == '-')))
            rc = parse_error(err, file, e, "<%s name>: character %zu is not allowed in a name (a letter, "
                               "then letters, digits, '_' or '-')", (const char *)e->name, i + 1);
    }
    return rc;
}

/* Reject attributes not in the NULL-terminated list `allowed` (catches misspellings). */
static int attrs_known(const char *file, xmlNode *e, const char *const *allowed, aems_error *err)
{
    for (xmlAttr *a = e->properties; a; a = a->next) {
        int ok = 0;
        for (const char *const *k = allowed; *k; k++)
            ok |= !strcmp((const char *)a->name, *k);
        if (!ok)
            return parse_error(err, file, e, "<%s>: unknown attribute %s", (const char *)e->name,
                                  (const char *)a->name);
    }
    return AEMS_OK;
}

static int attr_bool(const char *file, xmlNode *e, const char *name, int *out, aems_error *err)
{
    char buf[8] = "";
    int rc = attr_string(file, e, name, 0, buf, sizeof buf, err);
    if (rc || !buf[0])
        return rc;
    if (!strcmp(buf, "true") || !strcmp(buf, "1"))
        *out = 1;
    else if (!strcmp(buf, "false") || !strcmp(buf, "0"))
        *out = 0;
    else
        return parse_error(err, file, e, "<%s %s=\"%s\">: use true or false", (const char *)e->name, name, buf);
    return AEMS_OK;
}

static int is(xmlNode *e, const char *name)
{
    return e->type == XML_ELEMENT_NODE && !strcmp((const char *)e->name, name);
}

/* Read one <tube> element with its <member> children. */
static int read_tube(const char *file, xmlNode *e, aems_layout_tube *t, aems_error *err)
{
    static const char *const ta[] = {"name", "y", "z", "mirror", NULL};
    static const char *const ma[] = {"name", "region", NULL};
    int rc;
    if ((rc = attrs_known(file, e, ta, err)) || (rc = attr_name(file, e, t->name, sizeof t->name, err)) ||
        (rc = attr_double(file, e, "y", 1, &t->y_m, err)) ||
        (rc = attr_double(file, e, "z", 1, &t->z_m, err)) ||
        (rc = attr_bool(file, e, "mirror", &t->mirror, err)))
        return rc;
    for (xmlNode *c = e->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE)
            continue;
        if (!is(c, "member"))
            return parse_error(err, file, c, "<tube> holds only <member>, not <%s>", (const char *)c->name);
        if (t->n_segments == AEMS_LAYOUT_MAX_SEGMENTS)
            return parse_error(err, file, c, "tube %s: more than %d members", t->name, AEMS_LAYOUT_MAX_SEGMENTS);
        aems_layout_segment *s = &t->segment[t->n_segments];
        double region = 0;
        if ((rc = attrs_known(file, c, ma, err)) ||
            (rc = attr_name(file, c, s->member, sizeof s->member, err)) ||
            (rc = attr_double(file, c, "region", 1, &region, err)))
            return rc;
        if (region != 1 && region != 2)
            return parse_error(err, file, c, "member %s: region %g must be 1 or 2", s->member, region);
        s->region = (int)region;
        t->n_segments++;
    }
    if (t->mirror && t->y_m == 0)
        return parse_error(err, file, e, "tube %s: a mirrored tube needs y != 0", t->name);
    if (t->n_segments == 0)
        return parse_error(err, file, e, "tube %s holds no <member>", t->name);
    return AEMS_OK;
}

static int read_point(const char *file, xmlNode *e, double p[3], aems_error *err)
{
    static const char *const pa[] = {"x", "y", "z", NULL};
    int rc;
    if ((rc = attrs_known(file, e, pa, err)) || (rc = attr_double(file, e, "x", 0, &p[0], err)) ||
        (rc = attr_double(file, e, "y", 0, &p[1], err)) ||
        (rc = attr_double(file, e, "z", 0, &p[2], err)))
        return rc;
    return AEMS_OK;
}

/* Walk the document: <aems-layout name> with <tube>, <bumper>, <engine>, <body>. */
static int read_doc(const char *file, xmlDoc *doc, aems_layout *l, aems_error *err)
{
    xmlNode *root = xmlDocGetRootElement(doc);
    if (!root || !is(root, "aems-layout"))
        return aems_error_at(err, AEMS_EPARSE,
                              file, 0, "the root element must be <aems-layout>");
    static const char *const ra[] = {"name", "version", NULL};
    int rc;
    char version[8] = "1";
    if ((rc = attrs_known(file, root, ra, err)) ||
        (rc = attr_name(file, root, l->name, sizeof l->name, err)) ||
        (rc = attr_string(file, root, "version", 0, version, sizeof version, err)))
        return rc;
    if (strcmp(version, "1"))
        return aems_error_at(err, AEMS_EPARSE, file, 0, "layout version %s, this aems reads 1",
                              version);
    for (xmlNode *c = root->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE)
            continue;
        if (is(c, "tube")) {
            if (l->n_tubes == AEMS_LAYOUT_MAX_TUBES)
                return parse_error(err, file, c, "more than %d tubes", AEMS_LAYOUT_MAX_TUBES);
            if ((rc = read_tube(file, c, &l->tube[l->n_tubes++], err)))
                return rc;
            for (size_t u = 0; u + 1 < l->n_tubes; u++)
                if (!strcmp(l->tube[u].name, l->tube[l->n_tubes - 1].name))
                    return parse_error(err, file, c, "tube name %s given twice", l->tube[u].name);
        } else if (is(c, "bumper")) {
            static const char *const ba[] = {"thickness", "margin", NULL};
            l->has_bumper = 1;
            if ((rc = attrs_known(file, c, ba, err)) ||
                (rc = attr_double(file, c, "thickness", 1, &l->bumper_thickness_m, err)) ||
                (rc = attr_double(file, c, "margin", 0, &l->bumper_margin_m, err)))
                return rc;
            if (!(l->bumper_thickness_m > 0) || !(l->bumper_margin_m >= 0))
                return parse_error(err, file, c, "<bumper>: thickness %g m must be > 0, margin "
                                      "%g m >= 0",
                                      l->bumper_thickness_m, l->bumper_margin_m);
        } else if (is(c, "engine")) {
            if ((rc = read_point(file, c, l->engine_cg_m, err)))
                return rc;
        } else if (is(c, "body")) {
            if ((rc = read_point(file, c, l->body_cg_m, err)))
                return rc;
        } else {
            return parse_error(err, file, c, "unknown element <%s> (tube, bumper, engine, body)", (const char *)c->name);
        }
    }
    if (l->n_tubes == 0)
        return parse_error(err, file, root, "<aems-layout> holds no <tube>");
    /* what the elements above cannot show: named after the file */
    aems_error e2;
    if ((rc = aems_layout_check(l, &e2)) != AEMS_OK)
        return aems_error_at(err, rc, file, 0, "%s", e2.message);
    return AEMS_OK;
}

/* The first error libxml2 reports while a layout is parsed (the cause; what follows are its
 * consequences), with its line: encoding errors carry none, so the parser's line is used. */
typedef struct xml_first {
    xmlParserCtxtPtr ctxt;
    int seen;
    int line;
    char message[400];
} xml_first;

static void on_xml_error(void *ctx, xmlErrorPtr e)
{
    xml_first *f = ctx;
    if (!e || e->level == XML_ERR_WARNING || f->seen)
        return;
    f->seen = 1;
    f->line = e->line;
    if (f->line <= 0 && f->ctxt && f->ctxt->input)
        f->line = f->ctxt->input->line;
    snprintf(f->message, sizeof f->message, "%s", e->message ? e->message : "malformed XML");
}

int aems_layout_read_memory(const char *data, size_t size, const char *name, aems_layout *out,
                            aems_error *err)
{
    memset(out, 0, sizeof *out);
    for (int k = 0; k < 3; k++)
        out->engine_cg_m[k] = out->body_cg_m[k] = NAN;
    if (size > 1u << 20)
        return aems_error_at(err, AEMS_EPARSE, name, 0, "%zu bytes, a layout is at most 1 MiB",
                              size);
    xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
    if (!ctxt)
        return aems_error_set(err, AEMS_ENOMEM, "%s: cannot create an XML parser", name);
    /* libxml2 2.9 prints encoding and I/O errors ("encoding error : input conversion
     * failed", "I/O error : encoder error") through the thread's handlers even with
     * XML_PARSE_NOERROR: catch them all and keep the first, which names the cause. */
    xml_first first = {ctxt, 0, 0, ""};
    xmlStructuredErrorFunc old_fn = xmlStructuredError;
    void *old_ctx = xmlStructuredErrorContext;
    xmlSetStructuredErrorFunc(&first, on_xml_error);
    /* No network, no entity expansion (no NOENT), no DTD loading, no XInclude. */
    xmlDoc *doc = xmlCtxtReadMemory(ctxt, data, (int)size, name, NULL,
                                    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    xmlSetStructuredErrorFunc(old_ctx, old_fn);
    int rc;
    if (!doc || first.seen) {
        const xmlError *e = xmlCtxtGetLastError(ctxt);
        int line = first.seen ? first.line : e ? e->line : 0;
        const char *msg = first.seen ? first.message
                                     : e && e->message ? e->message : "parse error";
        rc = aems_error_at(err, AEMS_EPARSE, name,
                            line > 0 ? line : 1, "not well-formed XML: %s", msg);
        /* libxml2 messages end in a newline and may hold more ("... indicate encoding !\n
         * Bytes: 0xFF ..."), and echo raw bytes of the file: make the message one printable
         * line (newlines and tabs to spaces, other control bytes to '?'). */
        if (err) {
            for (char *c = err->message; *c; c++) {
                if (*c == '\n' || *c == '\r' || *c == '\t')
                    *c = ' ';
                else if ((unsigned char)*c < 0x20 || *c == 0x7F)
                    *c = '?';
            }
            size_t n = strlen(err->message);
            while (n && err->message[n - 1] == ' ')
                err->message[--n] = '\0';
        }
    } else if (doc->intSubset || doc->extSubset) {
        rc = aems_error_at(err, AEMS_EPARSE, name, 0, "a DOCTYPE is not allowed in a layout");
    } else {
        rc = read_doc(name, doc, out, err);
    }
    xmlFreeDoc(doc);
    xmlFreeParserCtxt(ctxt);
    return rc;
}

int aems_layout_read_file(const char *path, aems_layout *out, aems_error *err)
{
    /* a regular file of at most 1 MiB, never blocking on a FIFO (file_read.h) */
    const size_t max = 1u << 20;
    char *buf;
    size_t n;
    aems_read_info info;
    aems_read_status st = aems_file_read(path, max, &buf, &n, &info);
    if (st != AEMS_READ_OK) {
        char why[160];
        aems_read_reason(st, &info, max, why, sizeof why);
        if (st == AEMS_READ_CANNOT_OPEN)
            snprintf(why, sizeof why, "cannot read: %s", strerror(info.errnum));
        return aems_error_at(err, st == AEMS_READ_NO_MEMORY ? AEMS_ENOMEM : AEMS_EIO, path, 0,
                             "%s", why);
    }
    int rc = aems_layout_read_memory(buf, n, path, out, err);
    free(buf);
    return rc;
}

int aems_layout_builtin(const char *name, aems_layout *out, aems_error *err)
{
    char path[96];
    snprintf(path, sizeof path, "meshes/%s.xml", name);
    const aems_embedded_file *f = aems_embedded_find(path);
    if (!f)
        return aems_error_set(err, AEMS_ENOTFOUND,
                              "layout %s: no built-in layout (front-half, front-half-mirrored, "
                              "single-column)", name);
    return aems_layout_read_memory((const char *)f->data, f->size, path, out, err);
}

int aems_layout_check(const aems_layout *l, aems_error *err)
{
    if (!l->name[0])
        return aems_error_set(err, AEMS_EINVAL, "layout: the name is empty");
    if (l->n_tubes < 1 || l->n_tubes > AEMS_LAYOUT_MAX_TUBES)
        return aems_error_set(err, AEMS_EINVAL, "layout %s: %zu tubes, need 1..%d", l->name,
                              l->n_tubes, AEMS_LAYOUT_MAX_TUBES);
    for (size_t t = 0; t < l->n_tubes; t++) {
        const aems_layout_tube *tu = &l->tube[t];
        if (!tu->name[0])
            return aems_error_set(err, AEMS_EINVAL, "layout %s: tube %zu has no name", l->name, t);
        for (size_t u = 0; u < t; u++)
            if (!strcmp(l->tube[u].name, tu->name))
                return aems_error_set(err, AEMS_EINVAL, "layout %s: tube name %s given twice",
                                      l->name, tu->name);
        if (!isfinite(tu->y_m) || !isfinite(tu->z_m))
            return aems_error_set(err, AEMS_EINVAL, "layout %s, tube %s: position not finite",
                                  l->name, tu->name);
        if (tu->mirror && tu->y_m == 0)
            return aems_error_set(err, AEMS_EINVAL,
                                  "layout %s, tube %s: a mirrored tube needs y != 0", l->name,
                                  tu->name);
        if (tu->n_segments < 1 || tu->n_segments > AEMS_LAYOUT_MAX_SEGMENTS)
            return aems_error_set(err, AEMS_EINVAL, "layout %s, tube %s: %zu members, need 1..%d",
                                  l->name, tu->name, tu->n_segments, AEMS_LAYOUT_MAX_SEGMENTS);
        for (size_t s = 0; s < tu->n_segments; s++) {
            const aems_layout_segment *sg = &tu->segment[s];
            if (!sg->member[0] || (sg->region != 1 && sg->region != 2))
                return aems_error_set(err, AEMS_EINVAL,
                                      "layout %s, tube %s: segment %zu needs a member name and "
                                      "region 1 or 2", l->name, tu->name, s);
        }
    }
    if (l->has_bumper && (!isfinite(l->bumper_thickness_m) || l->bumper_thickness_m <= 0 ||
                          !isfinite(l->bumper_margin_m) || l->bumper_margin_m < 0))
        return aems_error_set(err, AEMS_EINVAL,
                              "layout %s: bumper thickness %g m must be > 0, margin %g m >= 0",
                              l->name, l->bumper_thickness_m, l->bumper_margin_m);
    for (int k = 0; k < 3; k++)
        if (isinf(l->engine_cg_m[k]) || isinf(l->body_cg_m[k]))
            return aems_error_set(err, AEMS_EINVAL, "layout %s: CG position not finite", l->name);
    return AEMS_OK;
}

int aems_layout_load(const char *ref, aems_layout *out, aems_error *err)
{
    size_t n = strlen(ref);
    if (strchr(ref, '/') || (n > 4 && !strcmp(ref + n - 4, ".xml")))
        return aems_layout_read_file(ref, out, err);
    return aems_layout_builtin(ref, out, err);
}
