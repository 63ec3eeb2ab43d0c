/* aems — error codes and error messages shared by every stage.
 *
 * Every library function that can fail returns an int status (AEMS_OK = 0, or a negative
 * aems_status) and, when the caller passes a non-NULL aems_error, fills it with a message a
 * crash engineer can act on (which member, which field, which number). */
#ifndef AEMS_ERROR_H
#define AEMS_ERROR_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum aems_status {
    AEMS_OK = 0,
    AEMS_EINVAL = -1,    /* an input value is out of range, not finite, or inconsistent */
    AEMS_ENOMEM = -2,    /* an allocation failed */
    AEMS_ESOLVER = -3,   /* the ODE solver (CVODE) failed: message holds time and state */
    AEMS_EIO = -4,       /* a file could not be read or written: message names the path */
    AEMS_EDESIGN = -5,   /* the design cannot be realised (no root, slender member, ...) */
    AEMS_ENOTFOUND = -6, /* a named item (template, member, layout) does not exist */
    AEMS_EPARSE = -7     /* an input file is malformed or fails its schema */
} aems_status;

#define AEMS_ERROR_MSG_MAX 1024
#define AEMS_ERROR_FILE_MAX 4096   /* PATH_MAX of Linux */
/* The one length limit of a name, NUL included: members, tubes, layouts, materials, elements
 * and fields, in the design file, the column design, the mesh and the errors alike. */
#define AEMS_NAME_MAX 64
#define AEMS_ERROR_SUBJECT_MAX AEMS_NAME_MAX /* an element, member or field name */

/* What the subject of an error names. */
typedef enum aems_error_subject_kind {
    AEMS_SUBJECT_NONE = 0,
    AEMS_SUBJECT_ELEMENT = 1,      /* an element of a design or layout file ("m1", "member") */
    AEMS_SUBJECT_MEMBER = 2        /* an energy-absorbing member, by its name ("k1p") */
} aems_error_subject_kind;

/* Bits of aems_error.flags: facts about the failure that a caller acts on. */
enum {
    /* a commit of an output set failed and its restore failed too: the output folder now
     * mixes this run's files and the previous ones (AEMS_OUTSET_MIXED in the message) */
    AEMS_ERROR_OUTPUT_MIXED = 1u << 0
};

/* An error as data: the message alone, and where it points as fields. A caller never parses
 * the message for them; aems_error_format renders "FILE:LINE: error: MESSAGE" from them. */
typedef struct aems_error {
    int code;                          /* the aems_status returned with it */
    char message[AEMS_ERROR_MSG_MAX];  /* one line, no trailing newline, no FILE:LINE prefix */
    char file[AEMS_ERROR_FILE_MAX];    /* the input file it is about, "" if none */
    int line;                          /* 1-based line in file, 0 if unknown */
    int subject_kind;                  /* aems_error_subject_kind */
    char subject[AEMS_ERROR_SUBJECT_MAX]; /* element or member name, "" if none */
    char field[AEMS_ERROR_SUBJECT_MAX];   /* attribute or field of the subject, "" if unknown */
    unsigned flags;                    /* AEMS_ERROR_* bits, 0 if none */
} aems_error;

/* Clear an error record (code AEMS_OK, empty message, no file, line or subject). NULL is
 * allowed. */
void aems_error_clear(aems_error *err);

/* Fill err (if non-NULL) with code and a printf-style message, clearing file, line and
 * subject; returns code so that callers can write `return aems_error_set(err, AEMS_EINVAL,
 * "...")`. */
int aems_error_set(aems_error *err, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* aems_error_set with a va_list: the one place a message is formatted (aems_error_set,
 * aems_error_at and the loaders' own located-error helpers all come here). */
int aems_error_vset(aems_error *err, int code, const char *fmt, va_list ap)
    __attribute__((format(printf, 3, 0)));

/* aems_error_set, then point err at FILE:LINE (line 0: the file as a whole). */
int aems_error_at(aems_error *err, int code, const char *file, long line, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

/* Point err (if non-NULL) at FILE:LINE (file NULL keeps the file; line 0 = unknown). */
void aems_error_locate(aems_error *err, const char *file, int line);

/* Name what err is about (kind aems_error_subject_kind; subject and field nullable). */
void aems_error_set_subject(aems_error *err, int kind, const char *subject, const char *field);

/* Name member as err's subject (AEMS_SUBJECT_MEMBER) and return code, for
 * `return aems_error_member(err, m->name, aems_error_set(err, ...))`. */
int aems_error_member(aems_error *err, const char *member, int code);

/* The one rendering of an error, as one printable line without a newline:
 *   "FILE:LINE: error: MESSAGE"   file and line known
 *   "FILE: error: MESSAGE"        file known, line not
 *   "MESSAGE"                     neither (the caller says which command or stage)
 * Control characters in FILE and MESSAGE are escaped (a newline as \n, ESC as \x1b), so a
 * file name can neither split the line nor reach the terminal. Writes at most size bytes
 * with a NUL (size > 0) and returns the length of the whole line. */
size_t aems_error_format(const aems_error *err, char *buf, size_t size);

/* The same from the parts (file nullable), for lists of diagnostics of one file. */
size_t aems_error_format_parts(const char *file, int line, const char *message, char *buf,
                               size_t size);

/* Write aems_error_format's line and a newline to out; returns 0 or -1 on a write error. */
int aems_error_print(FILE *out, const aems_error *err);
int aems_error_print_parts(FILE *out, const char *file, int line, const char *message);

/* A short constant name for a status code ("invalid input", "solver failure", ...). */
const char *aems_status_name(int code);

#ifdef __cplusplus
}
#endif
#endif
