/* pipeline_steps.c — the pipeline's steps (include/aems/pipeline.h): each is one or a few
 * stage calls on plain structs. aems_pipeline_compute chains them for `aems run`; every
 * other command of the CLI runs the ones it needs, so that no command reaches a stage by
 * itself (docs/architecture.md). */
#include "aems/pipeline.h"
#include "aems/filter.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pipeline_internal.h"

int aems_pipeline_load(const char *path, aems_design *d, aems_design_diags *diags,
                       aems_error *err)
{
    if (!path) {
        aems_design_default(d);
        if (diags)
            diags->n = 0;
        return AEMS_OK;
    }
    return aems_design_load_file(path, d, diags, err);
}

int aems_pipeline_lms(const aems_lms_case *c, const aems_lms_options *o, aems_lms_result *r,
                      aems_error *err)
{
    aems_lms_tuning t;
    int rc = aems_lms_tune(c, &t, err);
    if (rc != AEMS_OK)
        return rc;
    if (!(o->rtol > 0.0 && o->rtol < 1.0) || !(o->output_dt_s > 0.0))
        return aems_error_set(err, AEMS_EINVAL,
                              "rtol %g / dt %g: need 0 < rtol < 1 and dt > 0 s", o->rtol,
                              o->output_dt_s);
    /* the uniform a1 the OLC needs (10 kHz), when the caller did not ask for it */
    aems_lms_options lo = *o;
    if (!(lo.a1_dt_s > 0.0))
        lo.a1_dt_s = 1e-4;
    rc = aems_lms_simulate(c, &lo, r, err);
    if (rc != AEMS_OK)
        return rc;
    aems_olc_result olc;
    rc = aems_pipeline_olc_of(r, c->v0_m_per_s, AEMS_OLC_CFC_DEFAULT, &olc, err);
    r->metrics.olc_g = olc.olc_g;
    return rc;
}

int aems_pipeline_lms_csv(const aems_lms_case *c, const aems_lms_options *o,
                          aems_lms_result *r, FILE *csv, aems_error *err)
{
    aems_lms_history_spool *spool = NULL;
    int rc = aems_lms_history_spool_open(&spool, err);
    if (rc != AEMS_OK)
        return rc;
    aems_lms_options lo = *o;
    lo.record_history = 1;
    lo.a1_dt_s = AEMS_DECEL_DT_S; /* the 10 kHz record of the CFC 60 column */
    lo.history_sink = aems_lms_history_spool_sink;
    lo.history_sink_user = spool;
    rc = aems_pipeline_lms(c, &lo, r, err);
    if (rc == AEMS_OK)
        rc = aems_lms_history_spool_write_csv(spool, r, csv, err);
    aems_lms_history_spool_close(spool);
    return rc;
}

double *aems_pipeline_decel_g(const aems_lms_result *lms)
{
    double *g = lms->n_a1 ? malloc(lms->n_a1 * sizeof *g) : NULL;
    for (size_t k = 0; g && k < lms->n_a1; k++) {
        double a = lms->a1_m_per_s2[k];
        g[k] = isfinite(a) ? -a / AEMS_G_M_PER_S2 : 0.0;
    }
    return g;
}

/* One writer of the pulse into a memory buffer. */
static int pulse_text(const aems_pulse *p, const aems_pulse_write_options *o, char **out,
                      size_t *len, aems_error *err)
{
    FILE *fp = open_memstream(out, len);
    if (!fp)
        return aems_error_set(err, AEMS_ENOMEM, "pulse: out of memory");
    int rc = o ? aems_pulse_write_lsdyna(p, o, fp, err) : aems_pulse_write_csv(p, fp, err);
    if (fclose(fp) != 0 && rc == AEMS_OK)
        rc = aems_error_set(err, AEMS_ENOMEM, "pulse: out of memory");
    if (rc != AEMS_OK) {
        free(*out);
        *out = NULL;
    }
    return rc;
}

int aems_pipeline_pulse_files(const aems_pipeline_result *r, char **k, size_t *k_len,
                              char **csv, size_t *csv_len, aems_error *err)
{
    *k = *csv = NULL;
    double *g = aems_pipeline_decel_g(&r->lms);
    if (!g)
        return aems_error_set(err, AEMS_ENOMEM, "pulse: out of memory");
    aems_olc_result olc;
    aems_pulse p;
    aems_pulse_init(&p);
    int rc = aems_pipeline_pulse(g, r->lms.n_a1, r->lms.a1_dt_s, r->design.lms.v0_m_per_s, 0.0,
                                 1e-4, &olc, &p, err);
    free(g);
    const char *u = aems_units_name(r->design.export_.units);
    aems_pulse_write_options o = {AEMS_PULSE_VELOCITY,
                                  !strcmp(u, "si") || !strcmp(u, "mm-s-tonne") ? u : "mm-ms-kg",
                                  1, 9001, r->design.title};
    if (rc == AEMS_OK)
        rc = pulse_text(&p, &o, k, k_len, err);
    if (rc == AEMS_OK)
        rc = pulse_text(&p, NULL, csv, csv_len, err);
    aems_pulse_free(&p);
    if (rc != AEMS_OK) {
        free(*k);
        *k = NULL;
    }
    return rc;
}

int aems_pipeline_olc_of(const aems_lms_result *lms, double v0_m_per_s, double cfc_hz,
                         aems_olc_result *out, aems_error *err)
{
    size_t n = lms->n_a1;
    memset(out, 0, sizeof *out);
    out->olc_g = out->t1_s = out->t2_s = out->v_t2_m_per_s = NAN;
    out->cfc_hz = cfc_hz;
    if (n < 2)
        return AEMS_OK;
    double *g = aems_pipeline_decel_g(lms);
    if (!g)
        return aems_error_set(err, AEMS_ENOMEM, "OLC: out of memory for %zu samples", n);
    int rc = aems_olc_compute(g, n, lms->a1_dt_s, v0_m_per_s, cfc_hz, out, err);
    free(g);
    return rc;
}

int aems_pipeline_sweep(const aems_sweep_config *cfg, aems_sweep_result *res, aems_error *err)
{
    return aems_sweep_run(cfg, res, err);
}

int aems_pipeline_columns(const aems_lms_case *c, aems_column_input *in, aems_lms_tuning *t,
                          aems_column_result *out, aems_error *verdict, aems_error *err)
{
    aems_lms_tuning local;
    if (!t)
        t = &local;
    int rc = aems_lms_tune(c, t, err);
    if (rc != AEMS_OK)
        return rc;
    in->fp_N[0] = t->spring[0].fp_N; /* F̄p,1: the total critical load of region 1 */
    in->fp_N[1] = t->spring[1].fp_N; /* F̄p,2 */
    rc = aems_column_design(in, out, err);
    if (rc == AEMS_OK && verdict)
        aems_column_verdict(out, verdict);
    return rc;
}

int aems_pipeline_fe_model(const aems_design *d, aems_fe_input *in, aems_error *err)
{
    static _Thread_local aems_column_input ci; /* large */
    static _Thread_local aems_column_result cr;
    aems_lms_tuning t;
    aems_pipeline_column_input(d, NULL, &ci);
    int rc = aems_pipeline_columns(&d->lms, &ci, &t, &cr, NULL, err);
    if (rc == AEMS_OK)
        rc = aems_pipeline_fe_input(d, &t, &cr, in, err);
    return rc;
}

int aems_pipeline_layout(const char *arg, aems_layout *l, aems_error *err)
{
    return aems_layout_load(arg, l, err);
}

void aems_pipeline_fit_layout(aems_fe_input *in, const aems_layout *l)
{
    size_t kept = 0;
    for (size_t i = 0; i < in->n_members; i++) {
        int n = 0;
        for (size_t t = 0; t < l->n_tubes; t++)
            for (size_t s = 0; s < l->tube[t].n_segments; s++)
                if (!strcmp(l->tube[t].segment[s].member, in->member[i].name))
                    n += l->tube[t].mirror ? 2 : 1;
        in->member[i].count = n;
        if (n > 0)
            in->member[kept++] = in->member[i];
    }
    in->n_members = kept;
}

int aems_pipeline_mesh(const aems_fe_input *in, const aems_layout *l, aems_mesh **mesh,
                       aems_fe_mass_balance *mass, aems_error *err)
{
    *mesh = NULL;
    int rc = aems_mesh_build(in, l, mesh, err);
    if (rc == AEMS_OK && mass)
        rc = aems_fe_mass_balance_compute(*mesh, mass, err);
    if (rc != AEMS_OK && *mesh) {
        aems_mesh_free(*mesh);
        *mesh = NULL;
    }
    return rc;
}

int aems_pipeline_decks(const aems_mesh *m, const char *dir, unsigned f,
                        const aems_export_options *o, aems_error *err)
{
    static const aems_export_options none = {0};
    if (!o)
        o = &none;
    char p[4200];
    int rc = AEMS_OK;
    if (strlen(dir) + 64 > sizeof p)
        return aems_error_set(err, AEMS_EINVAL, "%s: folder name too long", dir);
    if (!rc && (f & AEMS_FORMAT_LSDYNA)) {
        snprintf(p, sizeof p, "%s/%s", dir, AEMS_EXPORT_LSDYNA);
        rc = aems_export_lsdyna(m, p, o, err);
    }
    if (!rc && (f & AEMS_FORMAT_ABAQUS)) {
        snprintf(p, sizeof p, "%s/%s", dir, AEMS_EXPORT_ABAQUS);
        rc = aems_export_abaqus(m, p, AEMS_EXPORT_ABAQUS_MESH, o, err);
    }
    if (!rc && (f & AEMS_FORMAT_VTU)) {
        snprintf(p, sizeof p, "%s/%s", dir, AEMS_EXPORT_VTU);
        rc = aems_export_vtu(m, p, o, err);
    }
    if (!rc && (f & AEMS_FORMAT_CALCULIX))
        rc = aems_export_calculix(m, dir, o, err);
    return rc;
}

int aems_pipeline_verify(const char *dir, const aems_verify_options *o, aems_verify_report *r,
                         aems_error *err)
{
    return aems_verify_dir(dir, o, r, err);
}

int aems_pipeline_crush(const aems_crush_member *m, const aems_crush_options *o, double v,
                        aems_crush_result *r, aems_error *err)
{
    return aems_crush_compute(m, o, v, r, err);
}

void aems_pipeline_crush_options(const aems_design *d, aems_crush_design_options *o)
{
    aems_crush_design_options_default(o);
    o->tolerance = d->crush.tolerance;
    o->rate_d_per_s = d->crush.rate_d_per_s;
    o->rate_q = d->crush.rate_q;
}

int aems_pipeline_crush_check(const aems_design *d, const aems_column_input *in,
                              const aems_column_result *cr, const aems_lms_case *c,
                              const aems_lms_tuning *t, const double v_m_per_s[2],
                              aems_crush_design_check *out, aems_error *err)
{
    aems_crush_design_options o;
    aems_pipeline_crush_options(d, &o);
    return aems_crush_check_design(in, cr, c, t, v_m_per_s, &o, out, err);
}

int aems_pipeline_crush_verdict(const aems_design *d, const aems_crush_design_check *c,
                                aems_error *verdict)
{
    return aems_crush_check_verdict(c, (aems_crush_verdict)d->crush.verdict, verdict);
}

int aems_pipeline_crush_springs(const aems_design *d, const aems_lms_case *c,
                             const aems_column_input *in, aems_crush_tuned *out,
                             aems_error *err)
{
    int rc = aems_lms_case_check(c, err);
    if (rc != AEMS_OK)
        return rc;
    aems_crush_design_options o;
    aems_pipeline_crush_options(d, &o);
    aems_lms_options lo;
    aems_lms_options_default(&lo);
    lo.rtol = d->lms_options.rtol > 0 ? d->lms_options.rtol : lo.rtol;
    lo.method = d->lms_options.method;
    return aems_crush_tune(c, in, &o, &lo, out, err);
}

int aems_pipeline_openradioss(const aems_openradioss *o, const char *dir, int threads,
                              void *progress, aems_error *err)
{
    return aems_openradioss_run(o, dir, threads, progress, err);
}

int aems_pipeline_fe_read(const char *dir, aems_fe_results *r, aems_error *err)
{
    return aems_fe_read_dir(dir, r, err);
}

int aems_pipeline_fe_write(const aems_fe_results *r, aems_error *err)
{
    return aems_fe_write(r, err);
}

int aems_pipeline_pulse(const double *decel_g, size_t n, double dt_s, double v0_m_per_s,
                        double cfc_hz, double dt_out_s, aems_olc_result *olc,
                        aems_pulse *pulse, aems_error *err)
{
    int rc = aems_olc_compute(decel_g, n, dt_s, v0_m_per_s, AEMS_OLC_CFC_DEFAULT, olc, err);
    if (rc == AEMS_OK)
        rc = aems_pulse_make(decel_g, n, dt_s, v0_m_per_s, cfc_hz, dt_out_s, pulse, err);
    return rc;
}
