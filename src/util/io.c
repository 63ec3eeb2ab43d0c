/* io.c — atomic output files (include/aems/io.h): write to a temporary, then rename. */
#include "aems/io.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct aems_atomic_file {
    FILE *fp;
    char *path;
    char *tmp_path;
};

int aems_atomic_open(const char *path, aems_atomic_file **out, FILE **fp, aems_error *err)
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
    /* A dot-prefixed name in the same folder: same file system, so rename() is atomic. */
    const char *slash = strrchr(path, '/');
    size_t dir_len = slash ? (size_t)(slash - path) + 1 : 0;
    snprintf(f->tmp_path, n + 32, "%.*s.%s.tmp%ld", (int)dir_len, path, path + dir_len,
             (long)getpid());
    f->fp = fopen(f->tmp_path, "wb");
    if (!f->fp) {
        int e = errno;
        free(f->path);
        free(f->tmp_path);
        free(f);
        return aems_error_set(err, AEMS_EIO, "%s: cannot write: %s", path, strerror(e));
    }
    *out = f;
    *fp = f->fp;
    return AEMS_OK;
}

static void atomic_free(aems_atomic_file *f)
{
    free(f->path);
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
    if (!failed && fsync(fileno(f->fp)) != 0 && errno != EINVAL) {
        failed = 1;
        e = errno;
    }
    if (fclose(f->fp) != 0 && !failed) {
        failed = 1;
        e = errno;
    }
    if (!failed && rename(f->tmp_path, f->path) != 0) {
        failed = 1;
        e = errno;
    }
    if (failed) {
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
    unlink(f->tmp_path);
    atomic_free(f);
}

int aems_atomic_write(const char *path, const void *data, size_t len, aems_error *err)
{
    aems_atomic_file *f;
    FILE *fp;
    int rc = aems_atomic_open(path, &f, &fp, err);
    if (rc != AEMS_OK)
        return rc;
    if (len && fwrite(data, 1, len, fp) != len) {
        int e = errno;
        aems_atomic_abort(f);
        return aems_error_set(err, AEMS_EIO, "%s: write failed: %s", path, strerror(e));
    }
    return aems_atomic_commit(f, err);
}
