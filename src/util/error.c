/* error.c — the shared error record (include/aems/error.h). */
#include "aems/error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void aems_error_clear(aems_error *err)
{
    if (!err)
        return;
    err->code = AEMS_OK;
    err->message[0] = '\0';
}

int aems_error_set(aems_error *err, int code, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        err->code = code;
        vsnprintf(err->message, sizeof err->message, fmt, ap);
        va_end(ap);
    }
    return code;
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
