/* sweep_pool.c — the sweep's thread pool (src/sweep_pool.h): items handed out one at a time
 * from an atomic counter, so a slow point never holds up a whole block of others. */
#include "sweep_pool.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct pool {
    size_t n;
    const aems_pool_ops *ops;
    void *ctx;
    aems_sweep_progress_fn progress;
    void *progress_user;
    atomic_size_t next;
    atomic_size_t done;
    atomic_int stop;
    pthread_mutex_t lock;      /* progress calls and the error record */
    size_t err_index;          /* lowest failing index so far (n: none) */
    aems_error err;
} pool;

int aems_pool_threads(int threads, size_t n)
{
    long t = threads;
    if (t <= 0) {
        t = sysconf(_SC_NPROCESSORS_ONLN);
        if (t < 1)
            t = 1;
    }
    if ((size_t)t > n)
        t = (long)n;
    if (t < 1)
        t = 1;
    if (t > 1024)
        t = 1024;
    return (int)t;
}

/* Keep the error of the lowest index, so that the reported failure does not depend on the
 * thread timing. */
static void record_error(pool *p, size_t i, const aems_error *e, int rc)
{
    pthread_mutex_lock(&p->lock);
    if (i < p->err_index) {
        p->err_index = i;
        p->err = *e;
        p->err.code = rc;
    }
    pthread_mutex_unlock(&p->lock);
    atomic_store(&p->stop, 1);
}

static void *worker(void *arg)
{
    pool *p = arg;
    void *state = NULL;
    aems_error e;
    aems_error_clear(&e);
    if (p->ops->thread_init) {
        int rc = p->ops->thread_init(&state, p->ctx, &e);
        if (rc != AEMS_OK) {
            record_error(p, 0, &e, rc);
            return NULL;
        }
    }
    while (!atomic_load(&p->stop)) {
        size_t i = atomic_fetch_add(&p->next, 1);
        if (i >= p->n)
            break;
        int rc = p->ops->task(state, i, p->ctx, &e);
        if (rc != AEMS_OK) {
            record_error(p, i, &e, rc);
            break;
        }
        size_t d = atomic_fetch_add(&p->done, 1) + 1;
        if (p->progress) {
            pthread_mutex_lock(&p->lock);
            p->progress(d, p->n, p->progress_user);
            pthread_mutex_unlock(&p->lock);
        }
    }
    if (p->ops->thread_fini)
        p->ops->thread_fini(state);
    return NULL;
}

int aems_pool_run(size_t n, int threads, const aems_pool_ops *ops, void *ctx,
                  aems_sweep_progress_fn progress, void *progress_user, aems_error *err)
{
    pool p;
    memset(&p, 0, sizeof p);
    p.n = n;
    p.ops = ops;
    p.ctx = ctx;
    p.progress = progress;
    p.progress_user = progress_user;
    atomic_init(&p.next, 0);
    atomic_init(&p.done, 0);
    atomic_init(&p.stop, 0);
    p.err_index = (size_t)-1;
    if (pthread_mutex_init(&p.lock, NULL) != 0)
        return aems_error_set(err, AEMS_ENOMEM, "sweep: cannot create a mutex");
    if (n == 0) {
        pthread_mutex_destroy(&p.lock);
        return AEMS_OK;
    }
    int nt = aems_pool_threads(threads, n);
    if (nt == 1) {
        worker(&p);
    } else {
        pthread_t *tid = calloc((size_t)nt, sizeof *tid);
        if (!tid) {
            pthread_mutex_destroy(&p.lock);
            return aems_error_set(err, AEMS_ENOMEM, "sweep: out of memory for %d threads", nt);
        }
        int started = 0;
        for (; started < nt; started++)
            if (pthread_create(&tid[started], NULL, worker, &p) != 0)
                break;
        if (started == 0) /* no thread at all: do the work here */
            worker(&p);
        for (int k = 0; k < started; k++)
            pthread_join(tid[k], NULL);
        free(tid);
    }
    pthread_mutex_destroy(&p.lock);
    if (p.err_index != (size_t)-1) {
        if (err)
            *err = p.err;
        return p.err.code ? p.err.code : AEMS_ESOLVER;
    }
    return AEMS_OK;
}
