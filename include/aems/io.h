/* aems — atomic output files.
 *
 * Every file aems writes goes to a temporary name in the same folder and is renamed over the
 * final name only once it is complete and flushed, so a failed or killed run never leaves a
 * half-written file under a final name and never damages the previous run's file. */
#ifndef AEMS_IO_H
#define AEMS_IO_H

#include <stdio.h>

#include "aems/error.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct aems_atomic_file aems_atomic_file;

/* Open a temporary file beside `path` for writing; *fp is the stream to write to. */
int aems_atomic_open(const char *path, aems_atomic_file **out, FILE **fp, aems_error *err);

/* Flush, fsync and close the stream, then rename it over `path`. Frees the handle whatever
 * happens; on failure the temporary file is removed and `path` is untouched. */
int aems_atomic_commit(aems_atomic_file *f, aems_error *err);

/* Close and remove the temporary file; `path` is untouched. Frees the handle. NULL is ok. */
void aems_atomic_abort(aems_atomic_file *f);

/* Write a whole buffer to `path` atomically. */
int aems_atomic_write(const char *path, const void *data, size_t len, aems_error *err);

/* The same for a file in a folder aems manages (a study's doe.csv, a point's status.json),
 * not a name the user gave: the final name itself is replaced, a symlink there included
 * (never written through: a planted status.json -> /etc/passwd stays untouched), and
 * anything else that is not a regular file is refused. */
int aems_atomic_write_owned(const char *path, const void *data, size_t len, aems_error *err);

/* ---- a set of files committed together -------------------------------------------------
 *
 * A run's (or an export's) files replace the previous ones as a set: all new or all old.
 * aems_outset_begin prepares a staging folder, OUTDIR/.aems-staging-PID when OUTDIR exists,
 * else OUTDIR's-parent/.aems-staging-PID (a failed run never creates OUTDIR; missing parents
 * are created and removed again on failure). Write the files into aems_outset_dir() (with
 * the atomic writer above or any other way), then aems_outset_commit: it refuses, before
 * anything moves, when a final name is a folder or any other non-file (a symlink under a
 * final name is replaced itself, its target untouched); it keeps each previous file as a
 * backup (a hard link) and, should a rename fail half way, puts every file back and says so.
 * OUTDIR that did not exist appears in one rename, complete. Staging folders of runs whose
 * process is gone are removed first, but only real folders owned by this user holding only
 * files (never following a symlink). A SIGKILL during the commit's renames leaves each file
 * whole, old or new. */
typedef struct aems_outset aems_outset;

/* Held by a commit error only when a restore failed too (the folder is then mixed). */
#define AEMS_OUTSET_MIXED "could not be restored"

/* Check OUTDIR (a folder, or absent), remove stale staging folders, create this process's
 * staging folder. AEMS_EIO with "PATH: REASON" (e.g. "OUTDIR: not a folder"). */
int aems_outset_begin(const char *outdir, aems_outset **out, aems_error *err);

/* The staging folder to write the files into. */
const char *aems_outset_dir(const aems_outset *s);

/* Move every non-hidden file of the staging folder over its final name in OUTDIR, in name
 * order with `last` (nullable) last, all or none; then remove the staging folder and free
 * s, whatever happened. On failure OUTDIR holds the previous files (the message says so; in
 * the unlikely case that even a restore failed, it names the files not restored). */
int aems_outset_commit(aems_outset *s, const char *last, aems_error *err);

/* Remove the staging folder and what it holds, and the folders begin created; free s.
 * NULL is ok. */
void aems_outset_abort(aems_outset *s);

/* aems_outset_abort, after rewriting the staging folder's path in err's message (a writer's
 * "STAGING/NAME: write failed: ...") to the final one, OUTDIR/NAME. */
void aems_outset_abort_named(aems_outset *s, aems_error *err);

/* Remove the stale staging folders in `dir` (of processes that are gone), as above. */
void aems_outset_remove_stale(const char *dir);

#ifdef __cplusplus
}
#endif
#endif
