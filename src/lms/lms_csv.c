/* lms_csv.c — the LMS time history as CSV (include/aems/lms.h): the one writer of
 * lms_history.csv and of `aems lms --csv`, so that both files have the same columns.
 *
 * The last column, decel1_cfc60_g, is the payload deceleration through the SAE J211-1
 * CFC 60 filter (phaseless: a forward and a backward pass, aems_cfc_filter). That filter
 * needs the whole record, so it reads the run's uniform 10 kHz a1 samples (result.a1_m_per_s2,
 * options.a1_dt_s = AEMS_DECEL_DT_S) after the run, and each history row gets the filtered
 * record linearly interpolated at its time t_s (rows fall between the 10 kHz samples when
 * --dt is not a multiple of 0.1 ms, and at event times). A streamed history (aems lms --csv)
 * is spooled as binary samples into an unlinked temporary file while the run goes and
 * written as CSV in a second pass, so the history is never held in memory. */
#include "aems/filter.h"
#include "aems/lms.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The CFC class of the history's filtered column (its name says it). */
#define HISTORY_CFC_HZ 60.0

void aems_lms_history_write_csv_header(FILE *fp)
{
    fprintf(fp, "t_s,x1_m,x2_m,v1_m_per_s,v2_m_per_s,a1_m_per_s2,a2_m_per_s2,decel1_g,"
                "d1_m,d2_m,f1_N,f2_N,ke_J,work1_J,work2_J,stored1_J,stored2_J,mode1,mode2,"
                "event,decel1_cfc60_g\n");
}

/* decel1_g is -a1/g (+ 0.0: no "-0"), d1 = x1 - x2, d2 = x2; decel1_cfc60_g as given, an
 * empty field when it is not finite (no 10 kHz record). */
void aems_lms_history_write_csv_row(FILE *fp, const aems_lms_sample *s, double decel_cfc60_g)
{
    fprintf(fp, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                "%.10g,%.10g,%.10g,%.10g,%.10g,%s,%s,%d,",
            s->t_s, s->x1_m, s->x2_m, s->v1_m_per_s, s->v2_m_per_s, s->a1_m_per_s2,
            s->a2_m_per_s2, -s->a1_m_per_s2 / AEMS_G_M_PER_S2 + 0.0, s->x1_m - s->x2_m, s->x2_m,
            s->f_N[0], s->f_N[1], s->ke_J, s->work_J[0], s->work_J[1], s->stored_J[0],
            s->stored_J[1], aems_spring_mode_name(s->mode[0]), aems_spring_mode_name(s->mode[1]),
            s->is_event);
    if (isfinite(decel_cfc60_g))
        fprintf(fp, "%.10g\n", decel_cfc60_g + 0.0);
    else
        fputc('\n', fp);
}

int aems_lms_history_cfc60(const aems_lms_result *r, double **decel_g, size_t *n,
                           aems_error *err)
{
    *decel_g = NULL;
    *n = 0;
    if (!r->n_a1 || !(r->a1_dt_s > 0.0))
        return AEMS_OK;
    double *g = malloc(r->n_a1 * sizeof *g);
    if (!g)
        return aems_error_set(err, AEMS_ENOMEM, "LMS history CSV: out of memory");
    aems_decel_from_a1(r->a1_m_per_s2, r->n_a1, g);
    int rc = aems_cfc_filter(HISTORY_CFC_HZ, r->a1_dt_s, g, g, r->n_a1, err);
    if (rc != AEMS_OK) {
        free(g);
        return rc;
    }
    *decel_g = g;
    *n = r->n_a1;
    return AEMS_OK;
}

double aems_lms_history_cfc_at(const double *decel_g, size_t n, double dt_s, double t_s)
{
    if (!decel_g || n == 0 || !(dt_s > 0.0) || !isfinite(t_s))
        return NAN;
    double u = t_s / dt_s;
    if (!(u > 0.0))
        return decel_g[0];
    double k = floor(u);
    if (k >= (double)(n - 1))
        return decel_g[n - 1];
    size_t i = (size_t)k;
    double w = u - k;
    return decel_g[i] + w * (decel_g[i + 1] - decel_g[i]);
}

/* The whole CSV: the header, then the n_rows samples that get(user, i, &sample) hands over
 * in order, each with the CFC 60 column of r's a1 record interpolated at its time. One body
 * for the held history and the spool, so that both give the same bytes. */
static int write_all(const aems_lms_result *r, FILE *fp, size_t n_rows,
                     int (*get)(void *user, size_t i, aems_lms_sample *p), void *user,
                     aems_error *err)
{
    double *g;
    size_t n;
    int rc = aems_lms_history_cfc60(r, &g, &n, err);
    if (rc != AEMS_OK)
        return rc;
    aems_lms_history_write_csv_header(fp);
    aems_lms_sample p;
    for (size_t i = 0; i < n_rows; i++) {
        if (get(user, i, &p) != 0) {
            free(g);
            return aems_error_set(err, AEMS_EIO, "LMS history spool: short read at sample %zu",
                                  i);
        }
        aems_lms_history_write_csv_row(fp, &p, aems_lms_history_cfc_at(g, n, r->a1_dt_s, p.t_s));
    }
    free(g);
    if (ferror(fp))
        return aems_error_set(err, AEMS_EIO, "LMS history CSV: write failed");
    return AEMS_OK;
}

/* a sample of the held history */
static int held_sample(void *user, size_t i, aems_lms_sample *p)
{
    *p = ((const aems_lms_result *)user)->history[i];
    return 0;
}

/* The header, then one row per history sample. */
int aems_lms_history_write_csv(const aems_lms_result *r, FILE *fp, aems_error *err)
{
    return write_all(r, fp, r->n_history, held_sample, (void *)r, err);
}

/* ---- the spool of a streamed history ------------------------------------------------- */

struct aems_lms_history_spool {
    FILE *fp;     /* unlinked temporary file of aems_lms_sample records */
    size_t n;     /* samples written */
    int failed;   /* a write failed (errno kept) */
    int err_no;
};

int aems_lms_history_spool_open(aems_lms_history_spool **out, aems_error *err)
{
    *out = NULL;
    aems_lms_history_spool *s = calloc(1, sizeof *s);
    if (!s)
        return aems_error_set(err, AEMS_ENOMEM, "LMS history spool: out of memory");
    const char *dir = getenv("TMPDIR");
    char path[4096];
    snprintf(path, sizeof path, "%s/aems-history-XXXXXX", dir && *dir ? dir : "/tmp");
    int fd = mkstemp(path);
    if (fd < 0) {
        int e = errno;
        free(s);
        return aems_error_set(err, AEMS_EIO, "LMS history spool: %s: %s", path, strerror(e));
    }
    unlink(path); /* gone from the folder at once: nothing is left behind, whatever happens */
    if (!(s->fp = fdopen(fd, "w+b"))) {
        close(fd);
        free(s);
        return aems_error_set(err, AEMS_ENOMEM, "LMS history spool: out of memory");
    }
    *out = s;
    return AEMS_OK;
}

int aems_lms_history_spool_sink(const aems_lms_sample *p, void *user)
{
    aems_lms_history_spool *s = user;
    if (fwrite(p, sizeof *p, 1, s->fp) != 1) {
        s->failed = 1;
        s->err_no = errno;
        return -1;
    }
    s->n++;
    return 0;
}

/* the next sample of the spool (read in order) */
static int spooled_sample(void *user, size_t i, aems_lms_sample *p)
{
    (void)i;
    return fread(p, sizeof *p, 1, (FILE *)user) == 1 ? 0 : -1;
}

int aems_lms_history_spool_write_csv(aems_lms_history_spool *s, const aems_lms_result *r,
                                     FILE *fp, aems_error *err)
{
    if (s->failed || fflush(s->fp) != 0 || fseek(s->fp, 0L, SEEK_SET) != 0)
        return aems_error_set(err, AEMS_EIO, "LMS history spool: %s",
                              strerror(s->failed ? s->err_no : errno));
    return write_all(r, fp, s->n, spooled_sample, s->fp, err);
}

void aems_lms_history_spool_close(aems_lms_history_spool *s)
{
    if (!s)
        return;
    fclose(s->fp);
    free(s);
}
