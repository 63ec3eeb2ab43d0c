/* io.c — atomic output files (include/aems/io.h): write to a temporary, then rename.
 *
 * What the output path is decides how it is written (issue 12, X2):
 *   - absent or a regular file: a temporary beside it, renamed over it when complete;
 *   - a symlink (or a chain of them) ending at a regular file or nothing: the same, at the
 *     link's resolved target (the link stays a link; its target gets the new content);
 *   - a character device, FIFO or socket (/dev/null, /dev/stdout on a terminal or pipe, a
 *     named pipe): written directly, never replaced (it cannot be written atomically); a
 *     FIFO that no process reads is refused at once instead of blocking;
 *   - a folder or a block device: refused. */
#define _XOPEN_SOURCE 700 /* realpath */
#include "aems/io.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

struct aems_atomic_file {
    FILE *fp;
    char *path;     /* as given: named by messages */
    char *target;   /* what the rename replaces: path, or a symlink's resolved target */
    char *tmp_path; /* NULL: written directly (a device, FIFO or socket) */
};

/* If `path` is a symlink chain through one of this process's descriptors (/dev/stdout ->
 * /proc/self/fd/1, /dev/fd/N, /proc/PID/fd/N), that descriptor; else -1. */
static int own_fd_link(const char *path)
{
    char cur[PATH_MAX], link[PATH_MAX];
    if (strlen(path) >= sizeof cur)
        return -1;
    strcpy(cur, path);
    for (int hop = 0; hop < 8; hop++) {
        int fd;
        char tail;
        long pid;
        if (sscanf(cur, "/proc/self/fd/%d%c", &fd, &tail) == 1 ||
            sscanf(cur, "/dev/fd/%d%c", &fd, &tail) == 1 ||
            (sscanf(cur, "/proc/%ld/fd/%d%c", &pid, &fd, &tail) == 2 && pid == (long)getpid()))
            return fd >= 0 ? fd : -1;
        ssize_t n = readlink(cur, link, sizeof link - 1);
        if (n <= 0)
            return -1;
        link[n] = '\0';
        if (link[0] == '/') {
            strcpy(cur, link);
        } else {
            char *slash = strrchr(cur, '/');
            size_t dl = slash ? (size_t)(slash - cur) + 1 : 0;
            if (dl + (size_t)n >= sizeof cur)
                return -1;
            memcpy(cur + dl, link, (size_t)n + 1);
        }
    }
    return -1;
}

/* Open a character device, FIFO or socket for writing, without blocking on a FIFO that has
 * no reader. Returns the stream or NULL with errno set. */
static FILE *open_direct(const char *path)
{
    int fd = open(path, O_WRONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return NULL;
    struct stat st;
    int fl = fcntl(fd, F_GETFL);
    if (fstat(fd, &st) != 0 || fl < 0 || fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) != 0 ||
        S_ISREG(st.st_mode) || S_ISDIR(st.st_mode) || S_ISBLK(st.st_mode)) {
        int e = errno;
        close(fd);
        errno = S_ISREG(st.st_mode) || S_ISDIR(st.st_mode) || S_ISBLK(st.st_mode) ? EAGAIN : e;
        return NULL;
    }
    FILE *fp = fdopen(fd, "wb");
    if (!fp)
        close(fd);
    return fp;
}

/* aems_atomic_open; owned: the final name is replaced itself (a symlink there too, never
 * followed) and must be a regular file, a symlink or absent (aems_atomic_write_owned). */
static int atomic_open(const char *path, int owned, aems_atomic_file **out, FILE **fp,
                       aems_error *err)
{
    *out = NULL;
    *fp = NULL;
    aems_atomic_file *f = calloc(1, sizeof *f);
    size_t n = strlen(path);
    if (!f)
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
    f->path = malloc(n + 1);
    f->tmp_path = malloc(n + 32);
    if (!f->path || !f->tmp_path) {
        free(f->path);
        free(f->tmp_path);
        free(f);
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
    }
    memcpy(f->path, path, n + 1);
    const char *target = path;
    char *resolved = NULL;
    struct stat st;
    const char *refuse = NULL;
    int exists = lstat(path, &st) == 0;
    if (!exists || (owned && S_ISLNK(st.st_mode))) {
        st.st_mode = S_IFREG; /* absent: a new regular file (fopen names other errors) */
    } else if (owned && !S_ISREG(st.st_mode)) {
        refuse = S_ISDIR(st.st_mode) ? strerror(EISDIR) : "not a regular file";
    } else if (S_ISLNK(st.st_mode)) {
        /* a symlink: replace what it ends at, never the link itself; one of our own
         * descriptors (/dev/stdout) is written through that descriptor */
        int fd = own_fd_link(path);
        if (fd >= 0) {
            int d = fcntl(fd, F_DUPFD_CLOEXEC, 3);
            free(f->tmp_path);
            f->tmp_path = NULL;
            if (d < 0 || !(f->fp = fdopen(d, "wb"))) {
                if (d >= 0)
                    close(d);
                refuse = strerror(errno);
            }
            st.st_mode = 0;
        } else if (stat(path, &st) == 0) {
            if (S_ISREG(st.st_mode) && !(resolved = realpath(path, NULL)))
                refuse = strerror(errno);
        } else {
            refuse = "a symlink to nothing (give the target's path)";
        }
        target = resolved ? resolved : path;
    }
    if (!refuse && (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode))) {
        free(f->tmp_path);
        f->tmp_path = NULL;
        f->fp = open_direct(path);
        if (!f->fp)
            refuse = errno == ENXIO ? "a FIFO that no process reads" : strerror(errno);
    } else if (!refuse && S_ISBLK(st.st_mode)) {
        refuse = "a block device (aems never writes one)";
    } else if (!refuse && S_ISDIR(st.st_mode)) {
        refuse = strerror(EISDIR);
    }
    if (refuse) {
        free(resolved);
        free(f->path);
        free(f->tmp_path);
        free(f);
        return aems_error_set(err, AEMS_EIO, "%s: cannot write: %s", path, refuse);
    }
    if (f->tmp_path) {
        size_t tn = strlen(target);
        char *tmp = realloc(f->tmp_path, tn + 32);
        f->target = resolved ? resolved : malloc(tn + 1);
        if (!tmp || !f->target) {
            free(tmp ? tmp : f->tmp_path);
            if (f->target != resolved)
                free(f->target);
            free(resolved);
            free(f->path);
            free(f);
            return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
        }
        f->tmp_path = tmp;
        if (!resolved)
            memcpy(f->target, target, tn + 1);
        /* A dot-prefixed name in the same folder: same file system, so rename() is atomic. */
        const char *slash = strrchr(target, '/');
        size_t dir_len = slash ? (size_t)(slash - target) + 1 : 0;
        snprintf(f->tmp_path, tn + 32, "%.*s.%s.tmp%ld", (int)dir_len, target, target + dir_len,
                 (long)getpid());
        /* a new file, never through a symlink planted under the temporary name */
        unlink(f->tmp_path);
        int fd = open(f->tmp_path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        f->fp = fd >= 0 ? fdopen(fd, "wb") : NULL;
        if (!f->fp) {
            int e = errno;
            if (fd >= 0) {
                close(fd);
                unlink(f->tmp_path);
            }
            free(f->path);
            free(f->target);
            free(f->tmp_path);
            free(f);
            return aems_error_set(err, AEMS_EIO, "%s: cannot write: %s", path, strerror(e));
        }
    }
    *out = f;
    *fp = f->fp;
    return AEMS_OK;
}

int aems_atomic_open(const char *path, aems_atomic_file **out, FILE **fp, aems_error *err)
{
    return atomic_open(path, 0, out, fp, err);
}

static void atomic_free(aems_atomic_file *f)
{
    free(f->path);
    free(f->target);
    free(f->tmp_path);
    free(f);
}

int aems_atomic_commit(aems_atomic_file *f, aems_error *err)
{
    int rc = AEMS_OK;
    int failed = ferror(f->fp) != 0;
    int e = failed ? EIO : 0;
    if (fflush(f->fp) != 0) {
        failed = 1;
        e = errno;
    }
    if (!failed && f->tmp_path && fsync(fileno(f->fp)) != 0 && errno != EINVAL) {
        failed = 1;
        e = errno;
    }
    if (fclose(f->fp) != 0 && !failed) {
        failed = 1;
        e = errno;
    }
    if (!failed && f->tmp_path && rename(f->tmp_path, f->target) != 0) {
        failed = 1;
        e = errno;
    }
    if (failed) {
        if (f->tmp_path)
            unlink(f->tmp_path);
        rc = aems_error_set(err, AEMS_EIO, "%s: write failed: %s", f->path, strerror(e));
    }
    atomic_free(f);
    return rc;
}

void aems_atomic_abort(aems_atomic_file *f)
{
    if (!f)
        return;
    fclose(f->fp);
    if (f->tmp_path)
        unlink(f->tmp_path);
    atomic_free(f);
}

/* aems_atomic_write (owned: aems_atomic_write_owned). */
static int atomic_write(const char *path, int owned, const void *data, size_t len,
                        aems_error *err)
{
    aems_atomic_file *f;
    FILE *fp;
    int rc = atomic_open(path, owned, &f, &fp, err);
    if (rc != AEMS_OK)
        return rc;
    if (len && fwrite(data, 1, len, fp) != len) {
        int e = errno;
        aems_atomic_abort(f);
        return aems_error_set(err, AEMS_EIO, "%s: write failed: %s", path, strerror(e));
    }
    return aems_atomic_commit(f, err);
}

int aems_atomic_write(const char *path, const void *data, size_t len, aems_error *err)
{
    return atomic_write(path, 0, data, len, err);
}

int aems_atomic_write_owned(const char *path, const void *data, size_t len, aems_error *err)
{
    return atomic_write(path, 1, data, len, err);
}
