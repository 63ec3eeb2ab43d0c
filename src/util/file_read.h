/* file_read.h — the one way aems reads an input file it was given (internal): a design
 * file, a layout, a template, the verify manifest, a solver's output. Never blocks and
 * never reads without bound (issue 12, F07 F15): the file is opened with O_NONBLOCK (a FIFO
 * opens at once instead of waiting for a writer), must be a regular file (fstat; a FIFO,
 * device such as /dev/zero, socket or folder is refused unread), and at most `max` bytes
 * are read (a larger file, or one that grows past `max` while read, is refused). */
#ifndef AEMS_FILE_READ_H
#define AEMS_FILE_READ_H

#include <stddef.h>

typedef enum aems_read_status {
    AEMS_READ_OK = 0,
    AEMS_READ_CANNOT_OPEN, /* errnum: why (ENOENT: no such file) */
    AEMS_READ_NOT_REGULAR, /* type: "a FIFO", "a folder", "a device", "a socket" */
    AEMS_READ_TOO_LARGE,   /* size: the size seen (max + 1 when it grew while read) */
    AEMS_READ_ERROR,       /* errnum: the read's */
    AEMS_READ_NO_MEMORY
} aems_read_status;

typedef struct aems_read_info {
    int errnum;
    const char *type;
    long long size;
} aems_read_info;

/* Read the regular file `path` (at most max bytes) into a new NUL-terminated buffer
 * (*data, free() it; *len bytes without the NUL). Returns AEMS_READ_OK or what went
 * wrong, with the details in *info; *data is NULL then. */
aems_read_status aems_file_read(const char *path, size_t max, char **data, size_t *len,
                                aems_read_info *info);

/* What a file of st_mode `mode` is, for messages: "a folder", "a FIFO", "a device", "a
 * socket", "a symlink", "a special file". */
const char *aems_file_type_name(unsigned mode);

/* "cannot open: REASON", "not a regular file (a FIFO)", "larger than N bytes (M)",
 * "read error: REASON", "out of memory": a reason for a message "PATH: error: ...". */
void aems_read_reason(aems_read_status st, const aems_read_info *info, size_t max, char *buf,
                      size_t size);

#endif
