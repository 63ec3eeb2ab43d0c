/* crush.c — the mean crushing force of a progressively folding rectangular tube (issue 13,
 * spec crush-model.md §1, docs/crush-model.md). Each law is one formula of the spec's table;
 * the sources are cited at each function and in include/aems/crush.h. */
#include <math.h>
#include <string.h>

#include "aems/crush.h"
#include "ceilings.h"
#include "crush_law.h"
#include "names.h"

static const char *const mode_names[] = {"auto", "symmetric", "mixed", "extensional"};
static const char *const flow_names[] = {"ultimate", "mean", "yield"};

const char *aems_crush_mode_name(int mode)
{
    return name_of(mode_names, 4, mode, NULL);
}

int aems_crush_mode_parse(const char *s, aems_crush_mode *out)
{
    int k = name_index(mode_names, 4, s);
    return k < 0 ? AEMS_EINVAL : (*out = (aems_crush_mode)k, AEMS_OK);
}

const char *aems_flow_stress_name(int flow)
{
    return name_of(flow_names, 3, flow, NULL);
}

int aems_flow_stress_parse(const char *s, aems_flow_stress *out)
{
    int k = name_index(flow_names, 3, s);
    return k < 0 ? AEMS_EINVAL : (*out = (aems_flow_stress)k, AEMS_OK);
}

/* W&A 1983 eqs. 7.1–7.4: a rectangular tube b × h folds like a square tube of side (b + h)/2. */
double aems_crush_mean_side_m(double b_m, double h_m)
{
    return 0.5 * (b_m + h_m);
}

double aems_crush_m0_N(double sigma0_Pa, double t_m)
{
    return 0.25 * sigma0_Pa * t_m * t_m;
}

/* Symmetric mode: Pm = 52.22 M0 (C/t)^(1/3) = 13.06 σ0 t^(5/3) C^(1/3); 52.22 = 38.12/0.73,
 * W&A 1983's super-folding element with Abramowicz 1983's effective crushing distance 0.73
 * (A&J 1986). */
double aems_crush_pm_symmetric_N(double sigma0_Pa, double t_m, double c_m)
{
    return 52.22 * aems_crush_m0_N(sigma0_Pa, t_m) * cbrt(c_m / t_m);
}

/* Asymmetric mixed mode B: Pm = M0 [45.90 (C/t)^(1/3) + 1.75 (C/t)^(2/3) + 1.02]
 * (A&J 1984 eq. 33, with the effective crushing distance 0.77 of A&J 1986). */
double aems_crush_pm_mixed_N(double sigma0_Pa, double t_m, double c_m)
{
    double x = cbrt(c_m / t_m);
    return aems_crush_m0_N(sigma0_Pa, t_m) * (45.90 * x + 1.75 * x * x + 1.02);
}

/* Extensional mode (thick walls): Pm = M0 [32.64 (C/t)^(1/2) + 8.16] (A&J 1986). */
double aems_crush_pm_extensional_N(double sigma0_Pa, double t_m, double c_m)
{
    return aems_crush_m0_N(sigma0_Pa, t_m) * (32.64 * sqrt(c_m / t_m) + 8.16);
}

/* Extensional below the C/t where its force equals the symmetric one, symmetric above
 * (docs/crush-model.md "Mode rule"). */
aems_crush_mode aems_crush_mode_auto(double c_over_t)
{
    return c_over_t < AEMS_CRUSH_CT_EXTENSIONAL_MAX ? AEMS_CRUSH_EXTENSIONAL
                                                    : AEMS_CRUSH_SYMMETRIC;
}

/* δe/2H: 0.73 for the symmetric mode (Abramowicz 1983), 0.77 for the others (A&J 1986). */
double aems_crush_effective_ratio(aems_crush_mode mode)
{
    return mode == AEMS_CRUSH_SYMMETRIC ? 0.73 : 0.77;
}

/* H = 0.99 t^(1/3) C^(2/3) (W&A 1983). */
double aems_crush_fold_half_wavelength_m(double t_m, double c_m)
{
    return 0.99 * cbrt(t_m) * cbrt(c_m * c_m);
}

/* ε̇ = k V/C (A&J 1986): k = 0.33 symmetric, 0.39 mixed, 0.25 extensional. */
double aems_crush_strain_rate_per_s(aems_crush_mode mode, double v_m_per_s, double c_m)
{
    double k = mode == AEMS_CRUSH_MIXED ? 0.39 : mode == AEMS_CRUSH_EXTENSIONAL ? 0.25 : 0.33;
    return k * v_m_per_s / c_m;
}

/* Cowper–Symonds, applied to the whole Pm (A&J 1986): 1 + (ε̇/D)^(1/q). */
double aems_crush_rate_factor(double strain_rate_per_s, double d_per_s, double q)
{
    if (!(strain_rate_per_s > 0))
        return 1.0;
    return 1.0 + pow(strain_rate_per_s / d_per_s, 1.0 / q);
}

void aems_crush_member_init(aems_crush_member *m)
{
    memset(m, 0, sizeof *m);
    m->rate_d_per_s = AEMS_CRUSH_RATE_D_PER_S;
    m->rate_q = AEMS_CRUSH_RATE_Q;
}

static int positive(double v)
{
    return isfinite(v) && v > 0;
}

static int non_negative(double v)
{
    return isfinite(v) && v >= 0;
}

static const aems_crush_options defaults = {AEMS_CRUSH_AUTO, AEMS_FLOW_ULTIMATE};

int aems_crush_check(const aems_crush_member *m, const aems_crush_options *opt,
                     double v_m_per_s, aems_error *err)
{
    if (!opt)
        opt = &defaults;
    if (!aems_crush_mode_name(opt->mode))
        return aems_error_set(err, AEMS_EINVAL, "mode: %d is not auto, symmetric, mixed or "
                              "extensional", (int)opt->mode);
    if (!aems_flow_stress_name(opt->flow))
        return aems_error_set(err, AEMS_EINVAL, "flow: %d is not ultimate, mean or yield",
                              (int)opt->flow);
    /* the ceilings of the design file's quantities (length 100 m, stress 1e12 Pa, speed
     * 1000 m/s): past them the laws give inf or numbers no tube has (--b 1e300: H inf) */
    const struct {
        const char *name;
        double v;
        int need_positive;
        double max;
        const char *unit;
    } f[] = {{"b", m->b_m, 1, AEMS_CEILING_LENGTH_M, "m"},
             {"h", m->h_m, 1, AEMS_CEILING_LENGTH_M, "m"},
             {"t", m->t_m, 1, AEMS_CEILING_LENGTH_M, "m"},
             {"su", m->su_Pa, 1, AEMS_CEILING_STRESS_PA, "Pa"},
             {"rate D", m->rate_d_per_s, 1, 1e12, "1/s"},
             {"rate q", m->rate_q, 1, 1e3, ""},
             {"l", m->l_m, 0, AEMS_CEILING_LENGTH_M, "m"},
             {"sy", m->sy_Pa, 0, AEMS_CEILING_STRESS_PA, "Pa"},
             {"e", m->e_Pa, 0, 1e13, "Pa"},
             {"v", v_m_per_s, 0, AEMS_CEILING_SPEED_M_PER_S, "m/s"}};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
        if (f[i].need_positive ? !positive(f[i].v) : !non_negative(f[i].v))
            return aems_error_set(err, AEMS_EINVAL, "%s: %g must be a finite number %s 0",
                                  f[i].name, f[i].v, f[i].need_positive ? ">" : ">=");
        if (f[i].v > f[i].max)
            return aems_error_set(err, AEMS_EINVAL, "%s: %g %s is too large: at most %g %s",
                                  f[i].name, f[i].v, f[i].unit, f[i].max, f[i].unit);
    }
    double half = 0.5 * fmin(m->b_m, m->h_m);
    if (m->t_m >= half)
        return aems_error_set(err, AEMS_EINVAL, "t: %g m must be below min(b, h)/2 = %g m",
                              m->t_m, half);
    if (m->su_Pa < m->sy_Pa)
        return aems_error_set(err, AEMS_EINVAL, "su: %g Pa is below sy = %g Pa", m->su_Pa,
                              m->sy_Pa);
    if (opt->flow != AEMS_FLOW_ULTIMATE && !(m->sy_Pa > 0))
        return aems_error_set(err, AEMS_EINVAL, "sy: flow stress '%s' needs the yield stress",
                              aems_flow_stress_name(opt->flow));
    return AEMS_OK;
}

static double flow_stress_Pa(const aems_crush_member *m, aems_flow_stress flow)
{
    switch (flow) {
    case AEMS_FLOW_YIELD:
        return m->sy_Pa;
    case AEMS_FLOW_MEAN:
        return 0.5 * (m->sy_Pa + m->su_Pa);
    default:
        return m->su_Pa;
    }
}

/* Quasi-static Pm of a mode (never AUTO). */
static double pm_static_N(aems_crush_mode mode, double s0_Pa, double t_m, double c_m)
{
    return mode == AEMS_CRUSH_SYMMETRIC ? aems_crush_pm_symmetric_N(s0_Pa, t_m, c_m)
           : mode == AEMS_CRUSH_MIXED   ? aems_crush_pm_mixed_N(s0_Pa, t_m, c_m)
                                        : aems_crush_pm_extensional_N(s0_Pa, t_m, c_m);
}

/* Mode used at C/t: the forced one, or the mode rule's. */
static aems_crush_mode mode_used(const aems_crush_options *opt, double c_over_t)
{
    return opt->mode != AEMS_CRUSH_AUTO ? opt->mode : aems_crush_mode_auto(c_over_t);
}

int aems_crush_compute(const aems_crush_member *m, const aems_crush_options *opt,
                       double v_m_per_s, aems_crush_result *out, aems_error *err)
{
    if (!opt)
        opt = &defaults;
    memset(out, 0, sizeof *out);
    int rc = aems_crush_check(m, opt, v_m_per_s, err);
    if (rc != AEMS_OK)
        return rc;
    double c = aems_crush_mean_side_m(m->b_m, m->h_m), t = m->t_m;
    double s0 = flow_stress_Pa(m, opt->flow);
    out->c_m = c;
    out->c_over_t = c / t;
    out->extrapolated =
        out->c_over_t < AEMS_CRUSH_CT_TESTED_MIN || out->c_over_t > AEMS_CRUSH_CT_TESTED_MAX;
    out->mode_forced = opt->mode != AEMS_CRUSH_AUTO;
    out->mode = mode_used(opt, out->c_over_t);
    out->flow_stress_Pa = s0;
    out->m0_N = aems_crush_m0_N(s0, t);
    out->pm_symmetric_N = aems_crush_pm_symmetric_N(s0, t, c);
    out->pm_mixed_N = aems_crush_pm_mixed_N(s0, t, c);
    out->pm_extensional_N = aems_crush_pm_extensional_N(s0, t, c);
    out->pm_static_N = pm_static_N(out->mode, s0, t, c);
    out->closing_speed_m_per_s = v_m_per_s;
    out->strain_rate_per_s = aems_crush_strain_rate_per_s(out->mode, v_m_per_s, c);
    out->rate_factor = aems_crush_rate_factor(out->strain_rate_per_s, m->rate_d_per_s, m->rate_q);
    out->pm_dynamic_N = out->pm_static_N * out->rate_factor;
    out->fold_half_wavelength_m = aems_crush_fold_half_wavelength_m(t, c);
    out->effective_crush_ratio = aems_crush_effective_ratio(out->mode);
    out->fold_stroke_m = out->effective_crush_ratio * 2.0 * out->fold_half_wavelength_m;
    out->usable_stroke_m = out->effective_crush_ratio * m->l_m;
    out->folds = m->l_m / (2.0 * out->fold_half_wavelength_m);
    return AEMS_OK;
}

void crush_law_init(crush_law *law, const aems_crush_member *m, const aems_crush_options *opt,
                    double v_m_per_s)
{
    memset(law, 0, sizeof *law);
    law->m = *m;
    law->opt = opt ? *opt : defaults;
    law->v_m_per_s = v_m_per_s;
    law->half_m = 0.5 * fmin(m->b_m, m->h_m);
    /* a wall the t checks pass (when b and h pass theirs, which come first) */
    law->m.t_m = 0.5 * law->half_m;
    law->checked = aems_crush_check(&law->m, &law->opt, v_m_per_s, NULL) == AEMS_OK;
    law->c_m = aems_crush_mean_side_m(m->b_m, m->h_m);
    law->s0_Pa = flow_stress_Pa(m, law->opt.flow);
    for (int k = 0; k < 4; k++)
        law->rate_factor[k] = NAN;
}

int crush_law_pm_dynamic(crush_law *law, double t_m, double *pm_dynamic_N, aems_error *err)
{
    /* aems_crush_check's t checks: finite, > 0, at most the length ceiling, < min(b, h)/2 */
    if (law->checked && t_m > 0.0 && t_m <= AEMS_CEILING_LENGTH_M && t_m < law->half_m) {
        aems_crush_mode mode = mode_used(&law->opt, law->c_m / t_m);
        double *f = &law->rate_factor[mode];
        if (isnan(*f))
            *f = aems_crush_rate_factor(
                aems_crush_strain_rate_per_s(mode, law->v_m_per_s, law->c_m),
                law->m.rate_d_per_s, law->m.rate_q);
        *pm_dynamic_N = pm_static_N(mode, law->s0_Pa, t_m, law->c_m) * *f;
        return AEMS_OK;
    }
    aems_crush_member cm = law->m;
    aems_crush_result r;
    cm.t_m = t_m;
    int rc = aems_crush_compute(&cm, &law->opt, law->v_m_per_s, &r, err);
    *pm_dynamic_N = r.pm_dynamic_N;
    return rc;
}

/* ---- global bending or progressive folding (spec §3; the formulas in crush.h) ---- */

static const char *const verdict_names[] = {"warn", "force", "all"};

const char *aems_crush_verdict_name(int v)
{
    return v >= 0 && v < 3 ? verdict_names[v] : NULL;
}

int aems_crush_verdict_parse(const char *s, aems_crush_verdict *out)
{
    int k = name_index(verdict_names, 3, s);
    if (k < 0)
        return AEMS_EINVAL;
    *out = (aems_crush_verdict)k;
    return AEMS_OK;
}

int aems_crush_bending_screen(const aems_member_input *m, const aems_material *mat, double t_m,
                              aems_crush_bending *out, aems_error *err)
{
    memset(out, 0, sizeof *out);
    const struct {
        const char *name;
        double v;
    } f[] = {{"b", m->b_m}, {"h", m->h_m},  {"l", m->l_m},     {"t", t_m},
             {"C", m->c_end}, {"sy", mat->sy_Pa}, {"e", mat->e_Pa}};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        if (!positive(f[i].v))
            return aems_error_set(err, AEMS_EINVAL, "%s: %g must be a finite number > 0",
                                  f[i].name, f[i].v);
    if (t_m >= 0.5 * fmin(m->b_m, m->h_m))
        return aems_error_set(err, AEMS_EINVAL, "t: %g m must be below min(b, h)/2 = %g m",
                              t_m, 0.5 * fmin(m->b_m, m->h_m));
    if (!(mat->nu >= 0.0 && mat->nu < 0.5))
        return aems_error_set(err, AEMS_EINVAL, "nu: %g must lie in [0, 0.5)", mat->nu);
    const double pi2 = 9.869604401089358; /* π² */
    double e = mat->e_Pa, sy = mat->sy_Pa, c = m->c_end;
    double w = fmax(m->b_m, m->h_m) - t_m, tw = t_m / w;
    out->plate_buckling_Pa = 4.0 * pi2 * e / (12.0 * (1.0 - mat->nu * mat->nu)) * tw * tw;
    out->fold_stress_Pa = out->plate_buckling_Pa < sy ? sqrt(out->plate_buckling_Pa * sy) : sy;
    double area, inertia;
    aems_section_properties(AEMS_SECTION_EXACT, AEMS_AXIS_WEAK, m->b_m, m->h_m, t_m, &area,
                            &inertia);
    double radius = sqrt(inertia / area);
    double lam = m->l_m / radius;
    out->slenderness = lam;
    out->p_fold_N = area * out->fold_stress_Pa;
    out->p_global_N = area * c * pi2 * e / (lam * lam); /* eq. 21 */
    out->ratio = out->p_global_N / out->p_fold_N;
    out->bending_likely = out->ratio < 1.0;
    /* C π² E / λ² = σf */
    out->critical_length_m = radius * sqrt(c * pi2 * e / out->fold_stress_Pa);
    return AEMS_OK;
}
