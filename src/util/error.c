/* error.c — the shared error record (include/aems/error.h) and its one rendering. */
#include "aems/error.h"

#include "utf8.h"

#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void clear_where(aems_error *err)
{
    err->file[0] = '\0';
    err->line = 0;
    err->subject_kind = AEMS_SUBJECT_NONE;
    err->subject[0] = '\0';
    err->field[0] = '\0';
    err->flags = 0;
}

void aems_error_clear(aems_error *err)
{
    if (!err)
        return;
    err->code = AEMS_OK;
    err->message[0] = '\0';
    clear_where(err);
}

int aems_error_vset(aems_error *err, int code, const char *fmt, va_list ap)
{
    if (err) {
        /* the arguments may point into *err (re-wrapping its own message): format first */
        char msg[AEMS_ERROR_MSG_MAX];
        vsnprintf(msg, sizeof msg, fmt, ap);
        err->code = code;
        memcpy(err->message, msg, sizeof msg);
        clear_where(err);
    }
    return code;
}

int aems_error_set(aems_error *err, int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    aems_error_vset(err, code, fmt, ap);
    va_end(ap);
    return code;
}

int aems_error_at(aems_error *err, int code, const char *file, long line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    aems_error_vset(err, code, fmt, ap);
    va_end(ap);
    aems_error_locate(err, file, line > INT_MAX ? INT_MAX : (int)line);
    return code;
}

void aems_error_locate(aems_error *err, const char *file, int line)
{
    if (!err)
        return;
    if (file && file != err->file)
        snprintf(err->file, sizeof err->file, "%s", file);
    err->line = line > 0 ? line : 0;
}

void aems_error_set_subject(aems_error *err, int kind, const char *subject, const char *field)
{
    if (!err)
        return;
    err->subject_kind = kind;
    snprintf(err->subject, sizeof err->subject, "%s", subject ? subject : "");
    snprintf(err->field, sizeof err->field, "%s", field ? field : "");
}

size_t aems_utf8_len(const unsigned char *p)
{
    unsigned c = *p;
    size_t len = c < 0x80 ? 1 : (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3
               : (c & 0xF8) == 0xF0 ? 4 : 0;
    if (len == 0 || (len == 2 && c < 0xC2) || (len == 4 && c > 0xF4))
        return 0;
    for (size_t k = 1; k < len; k++)
        if ((p[k] & 0xC0) != 0x80)
            return 0;
    return len;
}

int aems_error_member(aems_error *err, const char *member, int code)
{
    aems_error_set_subject(err, AEMS_SUBJECT_MEMBER, member, NULL);
    return code;
}

/* ---- rendering ------------------------------------------------------------------------- */

typedef struct sink {
    char *buf;
    size_t size, len; /* len counts every byte of the line, also those past size */
} sink;

static void put(sink *s, const char *p, size_t n)
{
    if (s->len + 1 < s->size) {
        size_t room = s->size - 1 - s->len;
        memcpy(s->buf + s->len, p, n < room ? n : room);
    }
    s->len += n;
}

/* Text with every control character escaped: C0 and DEL as \n, \r, \t or \xHH, the C1
 * controls (U+0080..U+009F, which some terminals obey) and bytes that are not valid UTF-8
 * as \xHH; printable UTF-8 (ε, P̄) is kept. */
static void put_escaped(sink *s, const char *text)
{
    const unsigned char *p = (const unsigned char *)text;
    while (*p) {
        unsigned c = *p;
        size_t len = aems_utf8_len(p);
        int ok = len > 0;
        if (ok && len == 2 && c == 0xC2 && p[1] < 0xA0)
            ok = 0; /* C1 control: escape both bytes */
        if (ok && (len > 1 || (c >= 0x20 && c != 0x7F))) {
            put(s, (const char *)p, len);
            p += len;
            continue;
        }
        char esc[8];
        if (c == '\n')
            snprintf(esc, sizeof esc, "\\n");
        else if (c == '\r')
            snprintf(esc, sizeof esc, "\\r");
        else if (c == '\t')
            snprintf(esc, sizeof esc, "\\t");
        else
            snprintf(esc, sizeof esc, "\\x%02x", c);
        put(s, esc, strlen(esc));
        p++;
    }
}

size_t aems_error_format_parts(const char *file, int line, const char *message, char *buf,
                               size_t size)
{
    sink s = {buf, size, 0};
    if (file && file[0]) {
        put_escaped(&s, file);
        if (line > 0) {
            char num[24];
            snprintf(num, sizeof num, ":%d", line);
            put(&s, num, strlen(num));
        }
        put(&s, ": error: ", 9);
    }
    put_escaped(&s, message ? message : "");
    if (size > 0)
        buf[s.len < size ? s.len : size - 1] = '\0';
    return s.len;
}

size_t aems_error_format(const aems_error *err, char *buf, size_t size)
{
    if (!err)
        return aems_error_format_parts(NULL, 0, "", buf, size);
    return aems_error_format_parts(err->file, err->line, err->message, buf, size);
}

int aems_error_print_parts(FILE *out, const char *file, int line, const char *message)
{
    char small[2048];
    size_t n = aems_error_format_parts(file, line, message, small, sizeof small);
    char *text = small;
    if (n >= sizeof small) {
        text = malloc(n + 1);
        if (text)
            aems_error_format_parts(file, line, message, text, n + 1);
        else
            text = small; /* out of memory: the cut line still says FILE:LINE: error: */
    }
    int rc = fprintf(out, "%s\n", text) < 0 ? -1 : 0;
    if (text != small)
        free(text);
    return rc;
}

int aems_error_print(FILE *out, const aems_error *err)
{
    if (!err)
        return aems_error_print_parts(out, NULL, 0, "");
    return aems_error_print_parts(out, err->file, err->line, err->message);
}

const char *aems_status_name(int code)
{
    switch (code) {
    case AEMS_OK: return "ok";
    case AEMS_EINVAL: return "invalid input";
    case AEMS_ENOMEM: return "out of memory";
    case AEMS_ESOLVER: return "solver failure";
    case AEMS_EIO: return "i/o error";
    case AEMS_EDESIGN: return "design infeasible";
    case AEMS_ENOTFOUND: return "not found";
    case AEMS_EPARSE: return "parse error";
    default: return "unknown error";
    }
}
