/* file_read.c — bounded, non-blocking reading of a regular input file (file_read.h). */
#include "file_read.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

const char *aems_file_type_name(unsigned mode)
{
    mode_t m = (mode_t)mode;
    if (S_ISDIR(m))
        return "a folder";
    if (S_ISFIFO(m))
        return "a FIFO";
    if (S_ISCHR(m) || S_ISBLK(m))
        return "a device";
    if (S_ISSOCK(m))
        return "a socket";
    if (S_ISLNK(m))
        return "a symlink";
    return "a special file";
}

aems_read_status aems_file_read(const char *path, size_t max, char **data, size_t *len,
                                aems_read_info *info)
{
    *data = NULL;
    *len = 0;
    memset(info, 0, sizeof *info);
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        info->errnum = errno;
        return AEMS_READ_CANNOT_OPEN;
    }
    struct stat st;
    if (fstat(fd, &st) != 0) {
        info->errnum = errno;
        close(fd);
        return AEMS_READ_ERROR;
    }
    if (!S_ISREG(st.st_mode)) {
        info->type = aems_file_type_name((unsigned)st.st_mode);
        close(fd);
        return AEMS_READ_NOT_REGULAR;
    }
    info->size = (long long)st.st_size;
    if ((unsigned long long)st.st_size > max) {
        close(fd);
        return AEMS_READ_TOO_LARGE;
    }
    /* regular files never block; clear O_NONBLOCK anyway (some file systems honour it) */
    int fl = fcntl(fd, F_GETFL);
    if (fl >= 0)
        fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    size_t cap = (size_t)st.st_size + 1; /* one byte more: a file that grew is seen */
    if (cap > max + 1)
        cap = max + 1;
    char *buf = malloc(cap + 1);
    if (!buf) {
        close(fd);
        return AEMS_READ_NO_MEMORY;
    }
    size_t n = 0;
    for (;;) {
        if (n == cap) {
            if (cap > max)
                break;
            size_t nc = cap * 2 > max + 1 ? max + 1 : cap * 2;
            char *g = realloc(buf, nc + 1);
            if (!g) {
                free(buf);
                close(fd);
                return AEMS_READ_NO_MEMORY;
            }
            buf = g;
            cap = nc;
        }
        ssize_t got = read(fd, buf + n, cap - n);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0) {
            info->errnum = errno;
            free(buf);
            close(fd);
            return AEMS_READ_ERROR;
        }
        if (got == 0)
            break;
        n += (size_t)got;
    }
    close(fd);
    if (n > max) {
        info->size = (long long)n;
        free(buf);
        return AEMS_READ_TOO_LARGE;
    }
    buf[n] = '\0';
    *data = buf;
    *len = n;
    return AEMS_READ_OK;
}

void aems_read_reason(aems_read_status st, const aems_read_info *info, size_t max, char *buf,
                      size_t size)
{
    switch (st) {
    case AEMS_READ_OK: snprintf(buf, size, "ok"); break;
    case AEMS_READ_CANNOT_OPEN: snprintf(buf, size, "cannot open: %s", strerror(info->errnum)); break;
    case AEMS_READ_NOT_REGULAR:
        snprintf(buf, size, "not a regular file (%s)", info->type ? info->type : "?");
        break;
    case AEMS_READ_TOO_LARGE:
        snprintf(buf, size, "larger than %zu bytes (%lld)", max, info->size);
        break;
    case AEMS_READ_ERROR: snprintf(buf, size, "read error: %s", strerror(info->errnum)); break;
    case AEMS_READ_NO_MEMORY: snprintf(buf, size, "out of memory"); break;
    }
}
