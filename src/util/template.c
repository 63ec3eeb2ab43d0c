/* template.c — the deck template engine (include/aems/template.h): templates hold the
 * control cards and output requests of a deck, with named placeholders {{name}} filled by the
 * exporters, so that an analyst edits a control card without recompiling. */
#include "file_read.h"
#include "aems/template.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "embedded.h"
#include "grow.h"

#define TEMPLATE_MAX_BYTES (4u << 20)

typedef struct tvar {
    char *name;
    char *value;                 /* text, or NULL for a block */
    aems_template_block_fn fn;
    void *user;
} tvar;

struct aems_template_vars {
    tvar *v;
    size_t n, cap;
};

aems_template_vars *aems_template_vars_new(void)
{
    return calloc(1, sizeof(aems_template_vars));
}

void aems_template_vars_free(aems_template_vars *v)
{
    if (!v)
        return;
    for (size_t i = 0; i < v->n; i++) {
        free(v->v[i].name);
        free(v->v[i].value);
    }
    free(v->v);
    free(v);
}

static int name_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '.';
}

static const tvar *find(const aems_template_vars *v, const char *name, size_t len)
{
    for (size_t i = 0; i < v->n; i++)
        if (strlen(v->v[i].name) == len && !memcmp(v->v[i].name, name, len))
            return &v->v[i];
    return NULL;
}

/* The slot for `name`, created if new; NULL when out of memory or the name is not valid. */
static tvar *slot(aems_template_vars *v, const char *name)
{
    size_t len = strlen(name);
    if (len == 0)
        return NULL;
    for (size_t i = 0; i < len; i++)
        if (!name_char(name[i]))
            return NULL;
    tvar *t = (tvar *)find(v, name, len);
    if (t) {
        free(t->value);
        t->value = NULL;
        return t;
    }
    tvar *nv = grow_array(v->v, &v->cap, v->n, sizeof *nv, 32);
    if (!nv)
        return NULL;
    v->v = nv;
    t = &v->v[v->n];
    memset(t, 0, sizeof *t);
    t->name = strdup(name);
    if (!t->name)
        return NULL;
    v->n++;
    return t;
}

int aems_template_set(aems_template_vars *v, const char *name, const char *value)
{
    tvar *t = slot(v, name);
    if (!t)
        return AEMS_EINVAL;
    t->fn = NULL;
    t->value = strdup(value);
    return t->value ? AEMS_OK : AEMS_ENOMEM;
}

int aems_template_setf(aems_template_vars *v, const char *name, const char *fmt, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= sizeof buf)
        return AEMS_EINVAL;
    return aems_template_set(v, name, buf);
}

int aems_template_set_block(aems_template_vars *v, const char *name, aems_template_block_fn fn,
                            void *user)
{
    tvar *t = slot(v, name);
    if (!t)
        return AEMS_EINVAL;
    t->fn = fn;
    t->user = user;
    return AEMS_OK;
}

int aems_template_load(const char *dir, const char *rel, aems_template *out, aems_error *err)
{
    memset(out, 0, sizeof *out);
    size_t n = (dir ? strlen(dir) : 9) + strlen(rel) + 2;
    out->name = malloc(n);
    if (!out->name)
        return aems_error_set(err, AEMS_ENOMEM, "template %s: out of memory", rel);
    snprintf(out->name, n, "%s/%s", dir ? dir : "templates", rel);
    if (!dir) {
        const aems_embedded_file *f = aems_embedded_find(out->name);
        if (!f) {
            int rc = aems_error_at(err, AEMS_ENOTFOUND,
                                    out->name, 0, "template missing (not embedded)");
            aems_template_release(out);
            return rc;
        }
        out->text = malloc(f->size + 1);
        if (!out->text) {
            aems_template_release(out);
            return aems_error_set(err, AEMS_ENOMEM, "template %s: out of memory", rel);
        }
        memcpy(out->text, f->data, f->size + 1);
        out->size = f->size;
        return AEMS_OK;
    }
    /* a regular file of at most 4 MiB, never blocking on a FIFO (file_read.h) */
    aems_read_info info;
    aems_read_status st = aems_file_read(out->name, TEMPLATE_MAX_BYTES, &out->text, &out->size,
                                         &info);
    if (st != AEMS_READ_OK) {
        char why[160];
        int code = AEMS_EIO;
        if (st == AEMS_READ_CANNOT_OPEN) {
            snprintf(why, sizeof why, "template missing or unreadable: %s",
                     strerror(info.errnum));
            code = info.errnum == ENOENT ? AEMS_ENOTFOUND : AEMS_EIO;
        } else if (st == AEMS_READ_TOO_LARGE) {
            snprintf(why, sizeof why, "template larger than 4 MiB");
            code = AEMS_EPARSE;
        } else {
            char r[140];
            aems_read_reason(st, &info, TEMPLATE_MAX_BYTES, r, sizeof r);
            snprintf(why, sizeof why, "template %s", r);
            code = st == AEMS_READ_NO_MEMORY    ? AEMS_ENOMEM
                   : st == AEMS_READ_NOT_REGULAR ? AEMS_EINVAL /* a bad argument: exit 2 */
                                                 : AEMS_EIO;
        }
        int rc = aems_error_at(err, code, out->name, 0, "%s", why);
        aems_template_release(out);
        return rc;
    }
    return AEMS_OK;
}

void aems_template_release(aems_template *t)
{
    if (!t)
        return;
    free(t->name);
    free(t->text);
    memset(t, 0, sizeof *t);
}

/* One pass over the template: with out == NULL only checks, else writes. Stops at the first
 * problem, naming file:line. */
static int walk(const aems_template *t, const aems_template_vars *v, FILE *out, aems_error *err)
{
    const char *s = t->text, *end = t->text + t->size, *chunk = s;
    long line = 1;
    while (s < end) {
        if (*s == '\n') {
            line++;
            s++;
            continue;
        }
        if (s[0] != '{' || s + 1 >= end || s[1] != '{') {
            s++;
            continue;
        }
        if (out && s > chunk && fwrite(chunk, 1, (size_t)(s - chunk), out) != (size_t)(s - chunk))
            return aems_error_set(err, AEMS_EIO, "template %s: write error", t->name);
        if (s + 3 < end && s[2] == '{' && s[3] == '{') { /* "{{{{" -> "{{" */
            if (out && fputs("{{", out) < 0)
                return aems_error_set(err, AEMS_EIO, "template %s: write error", t->name);
            s += 4;
            chunk = s;
            continue;
        }
        const char *name = s + 2, *p = name;
        while (p < end && name_char(*p))
            p++;
        if (p == name || p + 1 >= end || p[0] != '}' || p[1] != '}') {
            const char *q = name;
            while (q < end && q - name < 40 && *q != '\n')
                q++;
            return aems_error_at(err, AEMS_EPARSE, t->name,
                                  line,
                                  "malformed placeholder '{{%.*s': use {{name}} "
                                  "(letters, digits, '_', '.') or {{{{ for a literal {{", (int)(q - name), name);
        }
        const tvar *tv = find(v, name, (size_t)(p - name));
        if (!tv)
            return aems_error_at(err, AEMS_ENOTFOUND, t->name, line,
                                  "unknown placeholder {{%.*s}}",
                                  (int)(p - name), name);
        if (out) {
            int rc = AEMS_OK;
            if (tv->fn)
                rc = tv->fn(out, tv->user, err);
            else if (fputs(tv->value, out) < 0)
                rc = aems_error_set(err, AEMS_EIO, "template %s: write error", t->name);
            if (rc)
                return rc;
        }
        s = p + 2;
        chunk = s;
    }
    if (out && s > chunk && fwrite(chunk, 1, (size_t)(s - chunk), out) != (size_t)(s - chunk))
        return aems_error_set(err, AEMS_EIO, "template %s: write error", t->name);
    return AEMS_OK;
}

int aems_template_check(const aems_template *t, const aems_template_vars *v, aems_error *err)
{
    return walk(t, v, NULL, err);
}

int aems_template_render(const aems_template *t, const aems_template_vars *v, FILE *out,
                         aems_error *err)
{
    int rc = walk(t, v, NULL, err);
    return rc ? rc : walk(t, v, out, err);
}

int aems_template_render_file(const char *dir, const char *rel, const aems_template_vars *v,
                              FILE *out, aems_error *err)
{
    aems_template t;
    int rc = aems_template_load(dir, rel, &t, err);
    if (rc)
        return rc;
    rc = aems_template_render(&t, v, out, err);
    aems_template_release(&t);
    return rc;
}
