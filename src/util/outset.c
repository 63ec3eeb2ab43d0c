/* outset.c — a set of output files committed into a folder together (include/aems/io.h):
 * all new or all old.
 *
 * The files are written into a staging folder .aems-staging-PID: inside OUTDIR when it
 * exists, else beside it (in OUTDIR's parent), so that a failed run never creates OUTDIR.
 * The commit then is:
 *   - OUTDIR missing: one rename of the staging folder to OUTDIR (atomic).
 *   - OUTDIR exists: (1) every final name is checked: absent, a regular file or a symlink
 *     (replaced itself, its target untouched); a folder, FIFO, device... refuses the commit
 *     before anything moved; (2) every existing final name is hard-linked into
 *     staging/.old/ (a backup that costs no copy; where hard links are refused the old file
 *     is moved there just before the new one replaces it); (3) each new file is renamed over
 *     its final name; if a rename fails, every file already moved is put back from its
 *     backup (or removed, if it was new) and the message says whether that worked.
 * Stale staging folders (of a run whose process is gone) are removed only when they are
 * provably ours: a real folder (never a symlink: lstat, O_NOFOLLOW, and the opened folder's
 * device and inode must be those lstat saw) owned by this user, holding only regular files,
 * symlinks (unlinked, never followed) and a .old folder of the same; everything is removed
 * relative to the folder's descriptor (unlinkat), so a name swapped for a symlink meanwhile
 * cannot redirect the removal. */
#include "aems/io.h"
#include "file_read.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define STAGING_PREFIX ".aems-staging-"
#define BACKUP_DIR ".old"
#define OUTSET_MAX_FILES 256
#define OUTSET_NAME_MAX 256

/* Fault injection for tests/test_io_faults.c: the rename that moves a file into place. */
int (*aems_outset_renameat)(int, const char *, int, const char *) = renameat;
/* The rename that puts a previous file back after a failed commit (tests inject failures). */
int (*aems_outset_restoreat)(int, const char *, int, const char *) = renameat;

struct aems_outset {
    char *outdir;  /* as given, without trailing slashes */
    char *parent;  /* the folder holding the staging folder: outdir, or outdir's parent */
    char *staging; /* parent/.aems-staging-PID */
    int outdir_existed;
    /* folders created for the parent (mkdir -p), removed again if the run fails */
    size_t n_created;
    char *created[64];
};

/* ---- removing a staging folder, without ever following a symlink ----------------------- */

/* A directory stream over a duplicate of fd, read from the start (the duplicate shares the
 * read position with fd: an earlier listing would leave it at the end). NULL on failure. */
static DIR *dir_stream(int fd)
{
    int dup_fd = dup(fd);
    DIR *d = dup_fd >= 0 ? fdopendir(dup_fd) : NULL;
    if (!d) {
        if (dup_fd >= 0)
            close(dup_fd);
        return NULL;
    }
    rewinddir(d);
    return d;
}

/* Whether the directory `name` in dirfd is a real folder owned by us: opened without
 * following a symlink and the same inode that lstat saw. Returns its descriptor or -1. */
static int open_own_dir(int dirfd, const char *name)
{
    struct stat a, b;
    if (fstatat(dirfd, name, &a, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISDIR(a.st_mode) ||
        a.st_uid != geteuid())
        return -1;
    int fd = openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0)
        return -1;
    if (fstat(fd, &b) != 0 || b.st_dev != a.st_dev || b.st_ino != a.st_ino) {
        close(fd);
        return -1;
    }
    return fd;
}

/* Whether folder fd holds only what a staging folder can hold: regular files, symlinks and
 * (when allow_sub) a .old folder of the same. Nothing is removed unless this holds. */
static int staging_contents_ok(int fd, int allow_sub)
{
    DIR *d = dir_stream(fd);
    if (!d)
        return 0;
    int ok = 1;
    struct dirent *e;
    while (ok && (e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        struct stat st;
        if (fstatat(fd, e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0)
            ok = 0;
        else if (S_ISDIR(st.st_mode)) {
            int sub = allow_sub && !strcmp(e->d_name, BACKUP_DIR) ? open_own_dir(fd, e->d_name)
                                                                   : -1;
            ok = sub >= 0 && staging_contents_ok(sub, 0);
            if (sub >= 0)
                close(sub);
        } else if (!S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode))
            ok = 0;
    }
    closedir(d);
    return ok;
}

/* Unlink every non-directory entry of folder fd and the .old folder inside it. */
static void empty_dir(int fd)
{
    DIR *d = dir_stream(fd);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        struct stat st;
        if (fstatat(fd, e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0)
            continue;
        if (!S_ISDIR(st.st_mode)) {
            unlinkat(fd, e->d_name, 0); /* a symlink is removed itself, never followed */
        } else if (!strcmp(e->d_name, BACKUP_DIR)) {
            int sub = open_own_dir(fd, e->d_name);
            if (sub >= 0) {
                empty_dir(sub);
                close(sub);
                unlinkat(fd, e->d_name, AT_REMOVEDIR);
            }
        }
    }
    closedir(d);
}

/* Remove the staging folder `name` of dirfd if it is provably a staging folder (see the
 * header); anything else is left as it is. */
static void remove_staging_at(int dirfd, const char *name)
{
    int fd = open_own_dir(dirfd, name);
    if (fd < 0)
        return;
    if (staging_contents_ok(fd, 1))
        empty_dir(fd);
    close(fd);
    unlinkat(dirfd, name, AT_REMOVEDIR); /* only if empty now */
}

/* Whether NAME (.aems-staging-PID) belongs to a run still alive: another process with that
 * PID exists (kill with signal 0 succeeds, or is refused: EPERM). Our own PID counts as
 * alive (the folder is this run's). A name not of that form is not a staging folder. */
static int staging_name_stale(const char *name)
{
    size_t np = strlen(STAGING_PREFIX);
    if (strncmp(name, STAGING_PREFIX, np) != 0)
        return 0;
    const char *s = name + np;
    if (*s < '1' || *s > '9')
        return 0;
    char *end;
    errno = 0;
    long pid = strtol(s, &end, 10);
    if (errno || *end != '\0' || pid <= 0 || (pid_t)pid != pid || (pid_t)pid == getpid())
        return 0;
    return !(kill((pid_t)pid, 0) == 0 || errno == EPERM);
}

void aems_outset_remove_stale(const char *dir)
{
    int dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd < 0)
        return;
    DIR *d = dir_stream(dfd);
    if (d) {
        struct dirent *e;
        /* collect first: removing while reading may skip entries */
        char (*names)[OUTSET_NAME_MAX] = NULL;
        size_t n = 0, cap = 0;
        while ((e = readdir(d))) {
            if (!staging_name_stale(e->d_name) || strlen(e->d_name) >= OUTSET_NAME_MAX)
                continue;
            if (n == cap) {
                size_t nc = cap ? 2 * cap : 8;
                void *p = nc <= 4096 ? realloc(names, nc * sizeof *names) : NULL;
                if (!p)
                    break;
                names = p;
                cap = nc;
            }
            snprintf(names[n++], OUTSET_NAME_MAX, "%s", e->d_name);
        }
        closedir(d);
        for (size_t i = 0; i < n; i++)
            remove_staging_at(dfd, names[i]);
        free(names);
    }
    close(dfd);
}

/* ---- begin, commit, abort ------------------------------------------------------------- */

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

static void outset_free(aems_outset *s)
{
    if (!s)
        return;
    free(s->outdir);
    free(s->parent);
    free(s->staging);
    for (size_t i = 0; i < s->n_created; i++)
        free(s->created[i]);
    free(s);
}

/* mkdir -p `path`, recording every folder created in s->created. */
static int make_parents(aems_outset *s, const char *path, aems_error *err)
{
    size_t n = strlen(path);
    char *buf = dup_str(path);
    if (!buf)
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
    int rc = AEMS_OK;
    for (size_t i = 1; i <= n && rc == AEMS_OK; i++) {
        if (buf[i] != '/' && buf[i] != '\0')
            continue;
        char c = buf[i];
        buf[i] = '\0';
        struct stat st;
        if (stat(buf, &st) == 0) {
            if (!S_ISDIR(st.st_mode))
                rc = aems_error_set(err, AEMS_EIO, "%s: not a folder", buf);
        } else if (errno != ENOENT) {
            rc = aems_error_set(err, AEMS_EIO, "%s: %s", buf, strerror(errno));
        } else if (mkdir(buf, 0777) != 0) {
            rc = aems_error_set(err, AEMS_EIO, "%s: cannot create folder: %s", buf,
                                strerror(errno));
        } else if (s->n_created < sizeof s->created / sizeof s->created[0]) {
            s->created[s->n_created] = dup_str(buf);
            if (s->created[s->n_created])
                s->n_created++;
        }
        buf[i] = c;
    }
    free(buf);
    return rc;
}

static void remove_created(aems_outset *s)
{
    while (s->n_created > 0) {
        s->n_created--;
        rmdir(s->created[s->n_created]); /* only if still empty */
        free(s->created[s->n_created]);
    }
}

int aems_outset_begin(const char *outdir, aems_outset **out, aems_error *err)
{
    *out = NULL;
    size_t n = strlen(outdir);
    while (n > 1 && outdir[n - 1] == '/')
        n--;
    if (n == 0)
        return aems_error_set(err, AEMS_EINVAL, "the output folder name is empty");
    if (n >= 4000)
        return aems_error_set(err, AEMS_EINVAL, "%.60s...: output path too long (%zu bytes)",
                              outdir, n);
    aems_outset *s = calloc(1, sizeof *s);
    if (!s || !(s->outdir = malloc(n + 1))) {
        free(s);
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", outdir);
    }
    memcpy(s->outdir, outdir, n);
    s->outdir[n] = '\0';
    int rc = AEMS_OK;
    struct stat st;
    if (stat(s->outdir, &st) == 0) {
        if (!S_ISDIR(st.st_mode)) {
            rc = aems_error_set(err, AEMS_EIO, "%s: not a folder", s->outdir);
            goto fail;
        }
        s->outdir_existed = 1;
        s->parent = dup_str(s->outdir);
    } else if (errno != ENOENT) {
        rc = aems_error_set(err, AEMS_EIO, "%s: %s", s->outdir, strerror(errno));
        goto fail;
    } else {
        /* OUTDIR is created by the commit: stage beside it */
        const char *slash = strrchr(s->outdir, '/');
        if (!slash)
            s->parent = dup_str(".");
        else if (slash == s->outdir)
            s->parent = dup_str("/");
        else if ((s->parent = malloc((size_t)(slash - s->outdir) + 1))) {
            memcpy(s->parent, s->outdir, (size_t)(slash - s->outdir));
            s->parent[slash - s->outdir] = '\0';
        }
        if (s->parent && (rc = make_parents(s, s->parent, err)) != AEMS_OK)
            goto fail;
    }
    if (!s->parent || !(s->staging = malloc(strlen(s->parent) + 40))) {
        rc = aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", s->outdir);
        goto fail;
    }
    aems_outset_remove_stale(s->parent);
    sprintf(s->staging, "%s/" STAGING_PREFIX "%ld", s->parent, (long)getpid());
    if (mkdir(s->staging, 0777) != 0) {
        rc = aems_error_set(err, AEMS_EIO, "%s: cannot create folder: %s", s->staging,
                            strerror(errno));
        goto fail;
    }
    *out = s;
    return AEMS_OK;
fail:
    remove_created(s);
    outset_free(s);
    return rc;
}

const char *aems_outset_dir(const aems_outset *s)
{
    return s->staging;
}

void aems_outset_abort(aems_outset *s)
{
    if (!s)
        return;
    int pfd = open(s->parent, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (pfd >= 0) {
        const char *name = strrchr(s->staging, '/') + 1;
        remove_staging_at(pfd, name);
        close(pfd);
    }
    remove_created(s);
    outset_free(s);
}

void aems_outset_abort_named(aems_outset *s, aems_error *err)
{
    if (s && err) {
        /* "STAGING/NAME: ..." names the file a writer was writing: say OUTDIR/NAME */
        size_t ls = strlen(s->staging), lo = strlen(s->outdir);
        char buf[AEMS_ERROR_MSG_MAX];
        size_t o = 0;
        for (const char *m = err->message; *m && o + 1 < sizeof buf;) {
            if (!strncmp(m, s->staging, ls) && m[ls] == '/' && o + lo + 1 < sizeof buf) {
                memcpy(buf + o, s->outdir, lo);
                o += lo;
                m += ls;
            } else {
                buf[o++] = *m++;
            }
        }
        buf[o] = '\0';
        memcpy(err->message, buf, o + 1);
    }
    aems_outset_abort(s);
}

typedef struct commit_file {
    char name[OUTSET_NAME_MAX];
    int existed; /* a previous file (or symlink) was under the final name */
    int linked;  /* its backup is a hard link in .old (else it is moved there first) */
    int moved;   /* the new file is under the final name */
} commit_file;

static int cmp_file(const void *a, const void *b)
{
    return strcmp(((const commit_file *)a)->name, ((const commit_file *)b)->name);
}

/* The non-hidden files of the staging folder, sorted, `last` moved to the end. */
static int list_staging(aems_outset *s, int sfd, const char *last, commit_file **files,
                        size_t *count, aems_error *err)
{
    DIR *d = dir_stream(sfd);
    if (!d)
        return aems_error_set(err, AEMS_EIO, "%s: cannot list: %s", s->staging,
                              strerror(errno));
    commit_file *f = NULL;
    size_t n = 0;
    int rc = AEMS_OK;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue;
        if (n >= OUTSET_MAX_FILES || strlen(e->d_name) >= OUTSET_NAME_MAX) {
            rc = aems_error_set(err, AEMS_EIO, "%s: too many or too long file names",
                                s->staging);
            break;
        }
        if (n % 16 == 0) {
            void *p = realloc(f, (n + 16) * sizeof *f);
            if (!p) {
                rc = aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", s->staging);
                break;
            }
            f = p;
        }
        memset(&f[n], 0, sizeof f[n]);
        snprintf(f[n].name, sizeof f[n].name, "%s", e->d_name);
        n++;
    }
    closedir(d);
    if (rc != AEMS_OK) {
        free(f);
        return rc;
    }
    if (n)
        qsort(f, n, sizeof *f, cmp_file);
    for (size_t i = 0; last && i + 1 < n; i++)
        if (!strcmp(f[i].name, last)) {
            commit_file t = f[i];
            memmove(&f[i], &f[i + 1], (n - i - 1) * sizeof *f);
            f[n - 1] = t;
            break;
        }
    *files = f;
    *count = n;
    return AEMS_OK;
}

/* Put back what the first `upto` renames changed; returns the number that could not be. */
static size_t roll_back(commit_file *f, size_t upto, int ofd, int bfd, char *failed,
                        size_t failed_size)
{
    size_t bad = 0;
    for (size_t i = upto; i-- > 0;) {
        int ok = 1;
        if (f[i].existed && (f[i].moved || !f[i].linked))
            ok = aems_outset_restoreat(bfd, f[i].name, ofd, f[i].name) == 0;
        else if (!f[i].existed && f[i].moved)
            ok = unlinkat(ofd, f[i].name, 0) == 0;
        if (!ok) {
            size_t l = strlen(failed);
            if (l + strlen(f[i].name) + 3 < failed_size)
                snprintf(failed + l, failed_size - l, "%s%s", bad ? ", " : "", f[i].name);
            bad++;
        }
    }
    return bad;
}

int aems_outset_commit(aems_outset *s, const char *last, aems_error *err)
{
    int rc = AEMS_OK;
    if (!s->outdir_existed) {
        /* the whole folder appears at once */
        if (rename(s->staging, s->outdir) != 0) {
            rc = aems_error_set(err, AEMS_EIO, "%s: cannot create folder: %s", s->outdir,
                                strerror(errno));
            aems_outset_abort(s);
            return rc;
        }
        outset_free(s);
        return AEMS_OK;
    }
    commit_file *f = NULL;
    size_t n = 0;
    int ofd = open(s->outdir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    int sfd = open(s->staging, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    int bfd = -1;
    if (ofd < 0 || sfd < 0) {
        rc = aems_error_set(err, AEMS_EIO, "%s: %s", ofd < 0 ? s->outdir : s->staging,
                            strerror(errno));
        goto done;
    }
    if ((rc = list_staging(s, sfd, last, &f, &n, err)) != AEMS_OK)
        goto done;
    /* 1. every final name must be replaceable, before anything moves */
    for (size_t i = 0; i < n; i++) {
        struct stat st;
        if (fstatat(ofd, f[i].name, &st, AT_SYMLINK_NOFOLLOW) == 0) {
            if (!S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode)) {
                rc = aems_error_set(err, AEMS_EIO, "%s/%s: cannot replace: it is %s, not a file",
                                    s->outdir, f[i].name,
                                    aems_file_type_name((unsigned)st.st_mode));
                goto done;
            }
            f[i].existed = 1;
        } else if (errno != ENOENT) {
            rc = aems_error_set(err, AEMS_EIO, "%s/%s: %s", s->outdir, f[i].name,
                                strerror(errno));
            goto done;
        }
    }
    /* 2. backups of the previous files: hard links in staging/.old */
    if (mkdirat(sfd, BACKUP_DIR, 0700) != 0 ||
        (bfd = openat(sfd, BACKUP_DIR, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC)) < 0) {
        rc = aems_error_set(err, AEMS_EIO, "%s/%s: cannot create folder: %s", s->staging,
                            BACKUP_DIR, strerror(errno));
        goto done;
    }
    for (size_t i = 0; i < n; i++)
        if (f[i].existed)
            f[i].linked = linkat(ofd, f[i].name, bfd, f[i].name, 0) == 0;
    /* 3. the renames; on a failure, everything moved so far goes back */
    for (size_t i = 0; i < n; i++) {
        const char *why = NULL;
        int e = 0;
        if (f[i].existed && !f[i].linked && renameat(ofd, f[i].name, bfd, f[i].name) != 0) {
            e = errno;
            why = "cannot keep the previous file";
            f[i].existed = 0; /* nothing was moved for it */
        } else if (aems_outset_renameat(sfd, f[i].name, ofd, f[i].name) != 0) {
            e = errno;
            why = "cannot move into place";
        }
        if (why) {
            char failed[512] = "";
            size_t bad = roll_back(f, i + 1, ofd, bfd, failed, sizeof failed);
            if (bad == 0)
                rc = aems_error_set(err, AEMS_EIO, "%s/%s: %s: %s; the previous files were "
                                    "restored", s->outdir, f[i].name, why, strerror(e));
            else
                rc = aems_error_set(err, AEMS_EIO, "%s/%s: %s: %s; %zu file(s) "
                                    AEMS_OUTSET_MIXED " (%s): %s mixes this run's files and the "
                                    "previous ones", s->outdir, f[i].name, why, strerror(e),
                                    bad, failed, s->outdir);
            if (bad && err)
                err->flags |= AEMS_ERROR_OUTPUT_MIXED; /* the caller must not say "unchanged" */
            goto done;
        }
        f[i].moved = 1;
    }
    fsync(ofd);
done:
    if (bfd >= 0)
        close(bfd);
    if (sfd >= 0)
        close(sfd);
    if (ofd >= 0)
        close(ofd);
    free(f);
    aems_outset_abort(s); /* removes the staging folder and the backups */
    return rc;
}
