/* pipeline_steps.c — the pipeline's steps (include/aems/pipeline.h): each is one or a few
 * stage calls on plain structs. aems_pipeline_compute chains them for `aems run`; every
 * other command of the CLI runs the ones it needs, so that no command reaches a stage by
 * itself (docs/architecture.md). */
#include "aems/pipeline.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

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
    return aems_lms_simulate(c, o, r, err);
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
    size_t n = strlen(arg);
    if (strchr(arg, '/') || (n > 4 && !strcmp(arg + n - 4, ".xml")))
        return aems_layout_read_file(arg, l, err);
    return aems_layout_builtin(arg, l, err);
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

int aems_pipeline_crush_check(const aems_column_input *in, const aems_column_result *cr,
                              const aems_lms_case *c, const aems_lms_tuning *t,
                              const double v_m_per_s[2], aems_crush_design_check *out,
                              aems_error *err)
{
    aems_crush_design_options o;
    aems_crush_design_options_default(&o);
    return aems_crush_check_design(in, cr, c, t, v_m_per_s, &o, out, err);
}

int aems_pipeline_crush_springs(const aems_design *d, const aems_lms_case *c,
                             const aems_column_input *in, aems_crush_tuned *out,
                             aems_error *err)
{
    int rc = aems_lms_case_check(c, err);
    if (rc != AEMS_OK)
        return rc;
    aems_crush_design_options o;
    aems_crush_design_options_default(&o);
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
