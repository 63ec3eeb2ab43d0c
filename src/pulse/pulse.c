/* pulse.c — the vehicle pulse handed to an occupant (sled) model: resampled, optionally
 * CFC-filtered, written as an LS-DYNA *DEFINE_CURVE include with a prescribed-motion stub,
 * or as CSV (docs/pulse.md). */
#include "aems/filter.h"
#include "aems/lms.h"
#include "aems/pulse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void aems_pulse_init(aems_pulse *p)
{
    memset(p, 0, sizeof *p);
}

void aems_pulse_free(aems_pulse *p)
{
    if (!p)
        return;
    free(p->v_m_per_s);
    free(p->decel_g);
    aems_pulse_init(p);
}

/* The largest sample count a pulse may have (10^7: 1000 s at 10 kHz). */
#define PULSE_MAX_SAMPLES 10000000u

int aems_pulse_make(const double *decel_g, size_t n, double dt_in, double v0, double cfc_hz,
                    double dt_out, aems_pulse *out, aems_error *err)
{
    aems_pulse_init(out);
    if (n < 2 || !(dt_in > 0) || !isfinite(dt_in) || !(v0 > 0) || !(cfc_hz >= 0) ||
        !(dt_out >= 0) || !isfinite(dt_out))
        return aems_error_set(err, AEMS_EINVAL, "pulse: need 2 or more samples, dt > 0, v0 > 0, "
                              "CFC >= 0 and an output interval >= 0");
    if (dt_out == 0)
        dt_out = dt_in;
    double t_end = (double)(n - 1) * dt_in;
    double m_d = floor(t_end / dt_out * (1 + 1e-12)) + 1;
    if (m_d > PULSE_MAX_SAMPLES)
        return aems_error_set(err, AEMS_EINVAL, "pulse: %.0f output samples (interval %g s "
                              "over %g s) is more than %u", m_d, dt_out, t_end,
                              PULSE_MAX_SAMPLES);
    size_t m = (size_t)m_d;
    double *a = malloc(n * sizeof *a), *v = malloc(n * sizeof *v);
    out->v_m_per_s = malloc(m * sizeof *out->v_m_per_s);
    out->decel_g = malloc(m * sizeof *out->decel_g);
    if (!a || !v || !out->v_m_per_s || !out->decel_g) {
        free(a);
        free(v);
        aems_pulse_free(out);
        return aems_error_set(err, AEMS_ENOMEM, "pulse: out of memory for %zu samples", m);
    }
    for (size_t k = 0; k < n; k++)
        if (!isfinite(decel_g[k])) {
            free(a);
            free(v);
            aems_pulse_free(out);
            return aems_error_set(err, AEMS_EINVAL, "pulse: sample %zu is not finite", k);
        }
    memcpy(a, decel_g, n * sizeof *a);
    int rc = cfc_hz > 0 ? aems_cfc_filter(cfc_hz, dt_in, a, a, n, err) : AEMS_OK;
    if (rc == AEMS_OK) {
        v[0] = v0;
        for (size_t k = 1; k < n; k++)
            v[k] = v[k - 1] - 0.5 * (a[k - 1] + a[k]) * AEMS_G_M_PER_S2 * dt_in;
        for (size_t i = 0; i < m; i++) {
            double x = (double)i * dt_out / dt_in;
            size_t k = (size_t)x;
            if (k >= n - 1)
                k = n - 2;
            double u = fmin(1.0, x - (double)k);
            out->v_m_per_s[i] = v[k] + u * (v[k + 1] - v[k]);
            out->decel_g[i] = a[k] + u * (a[k + 1] - a[k]);
        }
        out->n = m;
        out->dt_s = dt_out;
        out->cfc_hz = cfc_hz;
        out->v0_m_per_s = v0;
    } else {
        aems_pulse_free(out);
    }
    free(a);
    free(v);
    return rc;
}

/* Factors from SI for the include's unit system: time, speed, acceleration. */
static int unit_factors(const char *units, double *ft, double *fv, double *fa, const char **names)
{
    if (!units || !strcmp(units, "mm-ms-kg")) {
        *ft = 1e3, *fv = 1, *fa = 1e-3;
        *names = "time ms, velocity mm/ms, acceleration mm/ms^2 (mm-ms-kg)";
    } else if (!strcmp(units, "si")) {
        *ft = 1, *fv = 1, *fa = 1;
        *names = "time s, velocity m/s, acceleration m/s^2 (SI)";
    } else if (!strcmp(units, "mm-s-tonne")) {
        *ft = 1, *fv = 1e3, *fa = 1e3;
        *names = "time s, velocity mm/s, acceleration mm/s^2 (mm-s-tonne)";
    } else {
        return -1;
    }
    return 0;
}

/* A real in a 20-character field (E format, never wider). */
static void put_e20(FILE *out, double x)
{
    fprintf(out, "%20.11E", x);
}

/* One *DEFINE_CURVE_TITLE: card 1 (8 fields of 10), then the pairs (2E20.0). */
static void write_curve(FILE *out, long lcid, const char *title, const aems_pulse *p,
                        double ft, double fy, int decel)
{
    fprintf(out, "*DEFINE_CURVE_TITLE\n%.80s\n", title);
    fprintf(out, "$#    lcid      sidr       sfa       sfo      offa      offo    dattyp     lcint\n");
    fprintf(out, "%10ld%10d%10.1f%10.1f%10.1f%10.1f%10d%10d\n", lcid, 0, 1.0, 1.0, 0.0, 0.0, 0, 0);
    fprintf(out, "$#                a1                  o1\n");
    for (size_t i = 0; i < p->n; i++) {
        put_e20(out, (double)i * p->dt_s * ft);
        /* the sled moves in +x as the vehicle did: its acceleration is −decel g */
        put_e20(out, decel ? -p->decel_g[i] * AEMS_G_M_PER_S2 * fy : p->v_m_per_s[i] * fy);
        fputc('\n', out);
    }
}

int aems_pulse_write_lsdyna(const aems_pulse *p, const aems_pulse_write_options *opt,
                            FILE *out, aems_error *err)
{
    double ft, fv, fa;
    const char *names;
    const char *units = opt ? opt->units : NULL;
    if (unit_factors(units, &ft, &fv, &fa, &names) != 0)
        return aems_error_set(err, AEMS_EINVAL, "pulse: unknown unit system '%s' (si, "
                              "mm-ms-kg, mm-s-tonne)", units);
    long lcid = opt && opt->curve_id > 0 ? opt->curve_id : 9001;
    long pid = opt && opt->sled_pid > 0 ? opt->sled_pid : 1;
    int kind = opt ? opt->kind : AEMS_PULSE_VELOCITY;
    char filt[32] = "raw (unfiltered)";
    if (p->cfc_hz > 0)
        snprintf(filt, sizeof filt, "SAE J211 CFC %g", p->cfc_hz);
    fprintf(out, "*KEYWORD\n");
    fprintf(out, "$ aems pulse: the LMS payload (m1) pulse for an occupant/sled model\n");
    if (opt && opt->title && opt->title[0]) {
        fputs("$ ", out);
        for (const char *c = opt->title; *c && c - opt->title < 76; c++)
            fputc((unsigned char)*c < 0x20 ? ' ' : *c, out);
        fputc('\n', out);
    }
    fprintf(out, "$ units: %s\n", names);
    fprintf(out, "$ deceleration %s, %zu samples every %g s, v0 %.6g m/s\n", filt, p->n, p->dt_s,
            p->v0_m_per_s);
    fprintf(out, "$ curve %ld: sled x velocity; the stub below prescribes it (VAD 0) on part %ld\n",
            lcid, pid);
    write_curve(out, lcid, "aems vehicle velocity pulse", p, ft, fv, 0);
    if (kind == AEMS_PULSE_DECELERATION) {
        fprintf(out, "$ curve %ld: sled x acceleration (-deceleration); for VAD 1 use it instead\n",
                lcid + 1);
        write_curve(out, lcid + 1, "aems vehicle acceleration pulse", p, ft, fa, 1);
    }
    fprintf(out, "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n");
    fprintf(out, "$#     pid       dof       vad      lcid        sf       vid     death     birth\n");
    fprintf(out, "%10ld%10d%10d%10ld%10.1f%10d%10.3E%10.1f\n", pid, 1, 0, lcid, 1.0, 0, 1e28, 0.0);
    fprintf(out, "*END\n");
    if (ferror(out))
        return aems_error_set(err, AEMS_EIO, "pulse: write failed");
    return AEMS_OK;
}

int aems_pulse_write_csv(const aems_pulse *p, FILE *out, aems_error *err)
{
    if (p->cfc_hz > 0)
        fprintf(out, "# aems pulse: deceleration filtered SAE J211 CFC %g\n", p->cfc_hz);
    else
        fprintf(out, "# aems pulse: deceleration raw (unfiltered)\n");
    fprintf(out, "t_s,v_m_per_s,decel_g\n");
    for (size_t i = 0; i < p->n; i++)
        fprintf(out, "%.10g,%.10g,%.10g\n", (double)i * p->dt_s, p->v_m_per_s[i], p->decel_g[i]);
    if (ferror(out))
        return aems_error_set(err, AEMS_EIO, "pulse: write failed");
    return AEMS_OK;
}
