/* sweep_pool.h — internal: a fixed pool of pthreads that runs task(i) for i = 0..n-1, each
 * thread with its own state (the sweep gives each its own LMS solver). Tasks write their
 * result at index i, so the outcome never depends on which thread ran which index. */
#ifndef AEMS_SWEEP_POOL_H
#define AEMS_SWEEP_POOL_H

#include <stddef.h>

#include "aems/error.h"
#include "aems/sweep.h"

typedef struct aems_pool_ops {
    /* Create one thread's private state (NULL allowed); non-OK aborts the run. */
    int (*thread_init)(void **state, void *ctx, aems_error *err);
    void (*thread_fini)(void *state);
    /* Do item i. A non-OK return is fatal: the pool stops handing out items and returns the
     * error of the lowest failing index. */
    int (*task)(void *state, size_t i, void *ctx, aems_error *err);
} aems_pool_ops;

/* The number of threads `threads` resolves to: <= 0 means one per online core; never more
 * than n (and at least 1). */
int aems_pool_threads(int threads, size_t n);

/* Run n items on aems_pool_threads(threads, n) threads (1: in the calling thread). progress,
 * if not NULL, is called under a lock after each item with the number done so far. */
int aems_pool_run(size_t n, int threads, const aems_pool_ops *ops, void *ctx,
                  aems_sweep_progress_fn progress, void *progress_user, aems_error *err);

#endif
