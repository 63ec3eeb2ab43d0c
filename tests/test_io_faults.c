/* test_io_faults.c — the atomic output files of include/aems/io.h under faults: a missing or
 * read-only folder, a file-size limit hit half way (a write that fails), a full disk (a
 * 64 KiB tmpfs, when this runs as root and may mount), a final name that is a folder. Each
 * time: AEMS_EIO with a message naming the final path and the system's reason, the previous
 * file under the final name byte-identical, and no file left behind in the folder (the
 * dot-prefixed temporary .NAME.tmpPID of src/io.c included). */
#include <dirent.h>
#include <errno.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "aems/io.h"

/* A fresh empty folder under TMPDIR for one test. */
static void make_dir(char *buf, size_t n)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(buf, n, "%s/aems-io-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    assert_non_null(mkdtemp(buf));
}

/* Number of entries in a folder other than . and .. (hidden ones included). */
static int count_entries(const char *dir)
{
    DIR *d = opendir(dir);
    assert_non_null(d);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            n++;
    closedir(d);
    return n;
}

/* Write a small file with plain stdio (the "previous run's" file). */
static void put_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fputs(text, f) >= 0, 1);
    assert_int_equal(fclose(f), 0);
}

/* Assert that a file holds exactly `text`. */
static void assert_file_is(const char *path, const char *text)
{
    char buf[256];
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    assert_string_equal(buf, text);
}

/* The message starts with the final path and holds the system's reason. */
static void assert_message(const aems_error *err, const char *path, const char *reason)
{
    size_t n = strlen(path);
    if (strncmp(err->message, path, n) != 0 || err->message[n] != ':')
        fail_msg("message does not start with '%s:': '%s'", path, err->message);
    if (!strstr(err->message, reason))
        fail_msg("message lacks '%s': '%s'", reason, err->message);
}

static void remove_tree(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    char p[4096];
    while ((e = readdir(d)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
        if (unlink(p) != 0)
            remove_tree(p); /* a folder (a backup or staging folder left behind) */
    }
    closedir(d);
    rmdir(dir);
}

/* A buffer of n bytes of deck-like text. */
static char *big_buffer(size_t n)
{
    char *b = malloc(n);
    assert_non_null(b);
    for (size_t i = 0; i < n; i++)
        b[i] = (i % 80 == 79) ? '\n' : (char)('0' + i % 10);
    return b;
}

/* While a file is open, only the dot-prefixed temporary exists; the final name appears only
 * at commit. A killed writer therefore leaves no partial file under a final name. */
static void test_temp_name_until_commit(void **state)
{
    (void)state;
    char dir[256], path[512], tmp[512];
    make_dir(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/deck.k", dir);
    snprintf(tmp, sizeof tmp, "%s/.deck.k.tmp%ld", dir, (long)getpid());
    aems_atomic_file *f;
    FILE *fp;
    aems_error err;
    assert_int_equal(aems_atomic_open(path, &f, &fp, &err), AEMS_OK);
    assert_true(fputs("*KEYWORD\n", fp) >= 0);
    assert_int_equal(fflush(fp), 0);
    assert_int_equal(access(path, F_OK), -1);
    assert_int_equal(access(tmp, F_OK), 0);
    assert_int_equal(aems_atomic_commit(f, &err), AEMS_OK);
    assert_int_equal(access(tmp, F_OK), -1);
    assert_file_is(path, "*KEYWORD\n");
    assert_int_equal(count_entries(dir), 1);
    remove_tree(dir);
}

/* An aborted file leaves the folder as it was: the old file intact, no temporary. */
static void test_abort_keeps_old(void **state)
{
    (void)state;
    char dir[256], path[512];
    make_dir(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/summary.json", dir);
    put_file(path, "old\n");
    aems_atomic_file *f;
    FILE *fp;
    assert_int_equal(aems_atomic_open(path, &f, &fp, NULL), AEMS_OK);
    assert_true(fputs("new, half written", fp) >= 0);
    aems_atomic_abort(f);
    aems_atomic_abort(NULL);
    assert_file_is(path, "old\n");
    assert_int_equal(count_entries(dir), 1);
    remove_tree(dir);
}

/* A folder that does not exist: EIO naming the path and ENOENT's text. */
static void test_missing_folder(void **state)
{
    (void)state;
    char dir[256], path[512];
    make_dir(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/no-such-folder/report.md", dir);
    aems_error err;
    aems_error_clear(&err);
    assert_int_equal(aems_atomic_write(path, "x", 1, &err), AEMS_EIO);
    assert_int_equal(err.code, AEMS_EIO);
    assert_message(&err, path, strerror(ENOENT));
    assert_int_equal(count_entries(dir), 0);
    remove_tree(dir);
}

/* A write that fails half way (the file-size limit, with SIGXFSZ ignored so that write()
 * returns EFBIG): EIO naming the path, the previous file intact, no temporary left. This is
 * the full-disk case without needing root. */
static void test_write_fails_half_way(void **state)
{
    (void)state;
    char dir[256], path[512];
    make_dir(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/model.inp", dir);
    put_file(path, "previous run\n");
    size_t n = 1 << 20;
    char *buf = big_buffer(n);

    struct rlimit old, lim;
    assert_int_equal(getrlimit(RLIMIT_FSIZE, &old), 0);
    lim = old;
    lim.rlim_cur = 64 * 1024;
    void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &lim), 0);
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_atomic_write(path, buf, n, &err);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &old), 0);
    signal(SIGXFSZ, old_handler);

    assert_int_equal(rc, AEMS_EIO);
    assert_message(&err, path, strerror(EFBIG));
    assert_file_is(path, "previous run\n");
    assert_int_equal(count_entries(dir), 1);
    free(buf);
    remove_tree(dir);
}

/* The same through the streaming interface: a deck written with fprintf in many small
 * pieces, failing somewhere in the middle; the failure must surface at commit. */
static void test_stream_fails_half_way(void **state)
{
    (void)state;
    char dir[256], path[512];
    make_dir(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/model.k", dir);
    put_file(path, "previous run\n");

    struct rlimit old, lim;
    assert_int_equal(getrlimit(RLIMIT_FSIZE, &old), 0);
    lim = old;
    lim.rlim_cur = 64 * 1024;
    void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &lim), 0);
    aems_atomic_file *f;
    FILE *fp;
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_atomic_open(path, &f, &fp, &err);
    if (rc == AEMS_OK) {
        for (int i = 0; i < 20000; i++)
            fprintf(fp, "%8d%16.6e%16.6e%16.6e\n", i, i * 1e-3, 0.0, 1.0);
        rc = aems_atomic_commit(f, &err);
    }
    assert_int_equal(setrlimit(RLIMIT_FSIZE, &old), 0);
    signal(SIGXFSZ, old_handler);

    assert_int_equal(rc, AEMS_EIO);
    assert_message(&err, path, strerror(EFBIG));
    assert_file_is(path, "previous run\n");
    assert_int_equal(count_entries(dir), 1);
    remove_tree(dir);
}

/* Mount a tmpfs of `opts` on a fresh folder; 0 if this process may not mount (not root, or
 * a container without CAP_SYS_ADMIN). */
static int mount_tmpfs(char *dir, size_t n, unsigned long flags, const char *opts)
{
    make_dir(dir, n);
    if (mount("tmpfs", dir, "tmpfs", flags, opts) != 0) {
        rmdir(dir);
        return 0;
    }
    return 1;
}

/* A full disk: a 64 KiB tmpfs holding the previous file; writing 1 MiB fails with ENOSPC. */
static void test_full_disk(void **state)
{
    (void)state;
    char dir[256], path[512];
    if (!mount_tmpfs(dir, sizeof dir, 0, "size=64k")) {
        print_message("  (not allowed to mount a tmpfs here: full disk covered by the "
                      "file-size-limit tests)\n");
        skip();
    }
    snprintf(path, sizeof path, "%s/report.html", dir);
    put_file(path, "previous run\n");
    size_t n = 1 << 20;
    char *buf = big_buffer(n);
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_atomic_write(path, buf, n, &err);
    free(buf);
    int entries = count_entries(dir);
    /* check the file before unmounting, then clean up whatever happens */
    FILE *f = fopen(path, "rb");
    char old[64] = "";
    if (f) {
        size_t k = fread(old, 1, sizeof old - 1, f);
        old[k] = '\0';
        fclose(f);
    }
    assert_int_equal(umount(dir), 0);
    rmdir(dir);
    assert_int_equal(rc, AEMS_EIO);
    assert_message(&err, path, strerror(ENOSPC));
    assert_string_equal(old, "previous run\n");
    assert_int_equal(entries, 1);
}

/* A read-only folder (a read-only tmpfs as root, where permission bits do not stop root;
 * mode 0555 otherwise): EIO naming the path, nothing created. */
static void test_read_only_folder(void **state)
{
    (void)state;
    char dir[256], path[512];
    int mounted = mount_tmpfs(dir, sizeof dir, MS_RDONLY, "size=64k");
    if (!mounted) {
        if (geteuid() == 0)
            skip();
        make_dir(dir, sizeof dir);
        assert_int_equal(chmod(dir, 0555), 0);
    }
    snprintf(path, sizeof path, "%s/design.json", dir);
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_atomic_write(path, "{}\n", 3, &err);
    int entries = count_entries(dir);
    if (mounted)
        assert_int_equal(umount(dir), 0);
    else
        chmod(dir, 0755);
    rmdir(dir);
    assert_int_equal(rc, AEMS_EIO);
    assert_message(&err, path, mounted ? strerror(EROFS) : strerror(EACCES));
    assert_int_equal(entries, 0);
}

/* The final name is a folder: the rename fails at commit; the folder and what it holds are
 * left alone and the temporary is removed. */
static void test_final_name_is_folder(void **state)
{
    (void)state;
    char dir[256], path[512], inner[600];
    make_dir(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/lms_history.csv", dir);
    assert_int_equal(mkdir(path, 0755), 0);
    snprintf(inner, sizeof inner, "%s/keep", path);
    put_file(inner, "keep\n");
    aems_error err;
    aems_error_clear(&err);
    assert_int_equal(aems_atomic_write(path, "t_s\n", 4, &err), AEMS_EIO);
    assert_message(&err, path, strerror(EISDIR));
    assert_file_is(inner, "keep\n");
    assert_int_equal(count_entries(dir), 1);
    unlink(inner);
    rmdir(path);
    remove_tree(dir);
}

/* NULL err is allowed on every failure path (no crash, same status). */
static void test_null_error_record(void **state)
{
    (void)state;
    assert_int_equal(aems_atomic_write("/nonexistent-aems-dir/x", "x", 1, NULL), AEMS_EIO);
}

/* ---- aems_outset: a set of files, all new or all old (issue 12, F09) -------------------- */

extern int (*aems_outset_renameat)(int, const char *, int, const char *);
extern int (*aems_outset_restoreat)(int, const char *, int, const char *);
static int renames_left;
static int failing_renameat(int a, const char *b, int c, const char *d)
{
    if (renames_left-- <= 0) {
        errno = EXDEV;
        return -1;
    }
    return renameat(a, b, c, d);
}

/* Stage files a, b, c, d (new content "new X") into outdir through an outset. */
static aems_outset *stage_four(const char *outdir)
{
    aems_outset *s;
    aems_error err;
    assert_int_equal(aems_outset_begin(outdir, &s, &err), AEMS_OK);
    const char *names[] = {"a", "b", "c", "d"};
    for (int i = 0; i < 4; i++) {
        char p[4200], text[16];
        snprintf(p, sizeof p, "%s/%s", aems_outset_dir(s), names[i]);
        snprintf(text, sizeof text, "new %s", names[i]);
        assert_int_equal(aems_atomic_write(p, text, strlen(text), &err), AEMS_OK);
    }
    return s;
}

/* A rename that fails after two files moved: both are put back (a, b old again; c new file
 * never appears, d untouched), the message says so, no staging folder is left. */
/* A folder holding old files a, b and d, a, b, c, d staged into it (stage_four), and the
 * rename of the commit set to fail after two files moved. */
static aems_outset *old_abd_staged(char *dir, size_t size)
{
    char p[300];
    make_dir(dir, size);
    const char *old[] = {"a", "b", "d"};
    for (int i = 0; i < 3; i++) {
        snprintf(p, sizeof p, "%s/%s", dir, old[i]);
        put_file(p, old[i]);
    }
    aems_outset *s = stage_four(dir);
    renames_left = 2;
    aems_outset_renameat = failing_renameat;
    return s;
}

static void test_outset_rename_fails_half_way(void **state)
{
    (void)state;
    char dir[256], p[300];
    const char *old[] = {"a", "b", "d"};
    aems_outset *s = old_abd_staged(dir, sizeof dir);
    aems_error err;
    int rc = aems_outset_commit(s, "a", &err); /* order b, c, d, a: fails at d */
    aems_outset_renameat = renameat;
    assert_int_equal(rc, AEMS_EIO);
    snprintf(p, sizeof p, "%s/d", dir);
    assert_message(&err, p, "the previous files were restored");
    assert_non_null(strstr(err.message, strerror(EXDEV)));
    assert_null(strstr(err.message, AEMS_OUTSET_MIXED));
    assert_int_equal(err.flags & AEMS_ERROR_OUTPUT_MIXED, 0);
    for (int i = 0; i < 3; i++) {
        snprintf(p, sizeof p, "%s/%s", dir, old[i]);
        assert_file_is(p, old[i]);
    }
    assert_int_equal(count_entries(dir), 3); /* c removed again, no staging folder */
    /* and the same set commits when nothing fails: summary-like "a" last */
    s = stage_four(dir);
    assert_int_equal(aems_outset_commit(s, "a", &err), AEMS_OK);
    snprintf(p, sizeof p, "%s/c", dir);
    assert_file_is(p, "new c");
    snprintf(p, sizeof p, "%s/a", dir);
    assert_file_is(p, "new a");
    assert_int_equal(count_entries(dir), 4);
    remove_tree(dir);
}

static int never_renameat(int a, const char *b, int c, const char *d)
{
    (void)a, (void)b, (void)c, (void)d;
    errno = EIO;
    return -1;
}

/* A rename that fails half way and a restore that fails too: the folder is mixed, and the
 * error says so as a flag (AEMS_ERROR_OUTPUT_MIXED), not only in its text (cmd_run.c used to
 * look for the text). */
static void test_outset_restore_fails(void **state)
{
    (void)state;
    char dir[256], p[300];
    aems_outset *s = old_abd_staged(dir, sizeof dir);
    aems_error err;
    aems_outset_restoreat = never_renameat;
    int rc = aems_outset_commit(s, "a", &err); /* b moved, c moved, d fails; b not restored */
    aems_outset_renameat = renameat;
    aems_outset_restoreat = renameat;
    assert_int_equal(rc, AEMS_EIO);
    assert_int_equal(err.code, AEMS_EIO);
    assert_true(err.flags & AEMS_ERROR_OUTPUT_MIXED);
    assert_non_null(strstr(err.message, AEMS_OUTSET_MIXED));
    snprintf(p, sizeof p, "%s/b", dir);
    assert_file_is(p, "new b"); /* this run's b stays: the folder is mixed */
    aems_error_set(&err, AEMS_EIO, "again");
    assert_int_equal(err.flags, 0); /* a new error clears the flag */
    remove_tree(dir);
}

/* OUTDIR missing: nothing exists until the commit, which makes it in one rename; an abort
 * leaves no folder, not even the missing parents. */
static void test_outset_new_folder(void **state)
{
    (void)state;
    char dir[256], out[300], p[400];
    make_dir(dir, sizeof dir);
    snprintf(out, sizeof out, "%s/x/y/out", dir);
    aems_outset *s = stage_four(out);
    struct stat st;
    assert_int_equal(stat(out, &st), -1);
    aems_outset_abort(s);
    assert_int_equal(count_entries(dir), 0);
    s = stage_four(out);
    aems_error err;
    assert_int_equal(aems_outset_commit(s, NULL, &err), AEMS_OK);
    assert_int_equal(count_entries(out), 4);
    snprintf(p, sizeof p, "%s/b", out);
    assert_file_is(p, "new b");
    snprintf(p, sizeof p, "%s/x/y", dir);
    assert_int_equal(count_entries(p), 1);
    remove_tree(out);
    remove_tree(p);
    snprintf(p, sizeof p, "%s/x", dir);
    remove_tree(p);
    remove_tree(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_temp_name_until_commit),
        cmocka_unit_test(test_abort_keeps_old),
        cmocka_unit_test(test_missing_folder),
        cmocka_unit_test(test_write_fails_half_way),
        cmocka_unit_test(test_stream_fails_half_way),
        cmocka_unit_test(test_full_disk),
        cmocka_unit_test(test_read_only_folder),
        cmocka_unit_test(test_final_name_is_folder),
        cmocka_unit_test(test_null_error_record),
        cmocka_unit_test(test_outset_rename_fails_half_way),
        cmocka_unit_test(test_outset_restore_fails),
        cmocka_unit_test(test_outset_new_folder),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
