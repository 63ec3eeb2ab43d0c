/* cmd_crush.c — `aems crush`: the mean crushing force of one thin-walled rectangular tube
 * (issue 13 item 2; aems/crush.h, docs/crush-model.md). SI units on the command line (m, Pa,
 * m/s, s⁻¹). Options come from one static cli_option table, read by cli_parse and printed
 * by cli_usage as --help. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aems/crush.h"
#include "aems/crush_report.h"
#include "aems/pipeline.h"
#include "cli.h"

enum {
    OPT_B = 1, OPT_H, OPT_T, OPT_L, OPT_SU, OPT_SY, OPT_E, OPT_V, OPT_RATE, OPT_MODE, OPT_FLOW,
    OPT_JSON
};

/* The option table: cli_parse reads argv from it and cli_usage prints --help from it. */
static const cli_option options[] = {
    {"b", OPT_B, 0, "B", "outer width b (m; required; a square tube: --b C --h C)"},
    {"h", OPT_H, 0, "H", "outer height h (m; required)"},
    {"t", OPT_T, 0, "T", "wall thickness t (m; required; t < min(b, h)/2)"},
    {"su", OPT_SU, 0, "SU", "ultimate tensile stress (Pa; required)"},
    {"sy", OPT_SY, 0, "SY", "yield stress (Pa; needed by --flow mean|yield)"},
    {"l", OPT_L, 0, "L", "member length (m; gives the usable stroke and folds)"},
    {"e", OPT_E, 0, "E", "elastic modulus (Pa; checked, not used by the laws)"},
    {"v", OPT_V, 0, "V", "closing speed (m/s; default 0: quasi-static)"},
    {"rate", OPT_RATE, 0, "D,Q",
     "Cowper-Symonds D (1/s) and q (default 6844,3.91: A&J's fit to the ultimate stress)"},
    {"mode", OPT_MODE, 0, "M",
     "auto (default: extensional below C/t 10.80, symmetric above), symmetric, mixed or\n"
     "extensional"},
    {"flow", OPT_FLOW, 0, "F",
     "flow stress: ultimate (default, A&J's choice), mean (of sy and su) or yield"},
    {"json", OPT_JSON, 0, NULL, "print one JSON object instead of the summary"},
    {0},
};

static const cli_command command = {
    "crush", "--b B --h H --t T --su SU [OPTIONS]",
    "Mean crushing force of a thin-walled rectangular steel tube folding progressively\n"
    "(Abramowicz & Jones 1984/1986, Wierzbicki & Abramowicz 1983; docs/crush-model.md).\n",
    options,
    "exit status: 0 ok, 2 unusable input, 3 internal error\n",
};

/* "D,Q": two finite numbers */
static int parse_rate(const char *val, double *d, double *q)
{
    const char *comma = val ? strchr(val, ',') : NULL;
    if (!comma || comma == val || !comma[1]) {
        fprintf(stderr, "aems crush: --rate: '%s' is not D,Q (two numbers, e.g. 6844,3.91)\n",
                val ? val : "");
        return -1;
    }
    char dbuf[64];
    size_t n = (size_t)(comma - val);
    if (n >= sizeof dbuf) {
        fprintf(stderr, "aems crush: --rate: '%s' is not D,Q\n", val);
        return -1;
    }
    memcpy(dbuf, val, n);
    dbuf[n] = '\0';
    return cli_parse_double("--rate (D)", dbuf, d) || cli_parse_double("--rate (q)", comma + 1, q)
               ? -1
               : 0;
}

/* The JSON object of `aems crush --json`: the inputs echoed, then every result with units. */
static cJSON *result_json(const aems_crush_member *m, const aems_crush_options *opt,
                          const aems_crush_result *r)
{
    cJSON *o = cJSON_CreateObject();
    cJSON *in = cJSON_AddObjectToObject(o, "input");
    cJSON_AddNumberToObject(in, "b_m", m->b_m);
    cJSON_AddNumberToObject(in, "h_m", m->h_m);
    cJSON_AddNumberToObject(in, "t_m", m->t_m);
    cJSON_AddNumberToObject(in, "l_m", m->l_m);
    cJSON_AddNumberToObject(in, "sy_Pa", m->sy_Pa);
    cJSON_AddNumberToObject(in, "su_Pa", m->su_Pa);
    cJSON_AddNumberToObject(in, "rate_d_per_s", m->rate_d_per_s);
    cJSON_AddNumberToObject(in, "rate_q", m->rate_q);
    cJSON_AddStringToObject(in, "mode", aems_crush_mode_name(opt->mode));
    cJSON_AddStringToObject(in, "flow", aems_flow_stress_name(opt->flow));
    if (aems_crush_result_add_json(o, r, m->l_m > 0) != 0) {
        cJSON_Delete(o);
        return NULL;
    }
    return o;
}

/* The readable summary of `aems crush`, in mm, MPa and kN. */
static void print_summary(const aems_crush_member *m, const aems_crush_result *r)
{
    printf("tube %g x %g x %g mm, C %.2f mm, C/t %.2f%s\n", m->b_m * 1e3, m->h_m * 1e3,
           m->t_m * 1e3, r->c_m * 1e3, r->c_over_t,
           r->extrapolated ? " (outside the tested C/t 7-32: extrapolated)" : "");
    printf("mode %s (%s), flow stress %.2f MPa, M0 %.3f N\n", aems_crush_mode_name(r->mode),
           r->mode_forced ? "forced" : "auto rule", r->flow_stress_Pa / 1e6, r->m0_N);
    printf("Pm static %.4f kN (symmetric %.4f, mixed %.4f, extensional %.4f kN)\n",
           r->pm_static_N / 1e3, r->pm_symmetric_N / 1e3, r->pm_mixed_N / 1e3,
           r->pm_extensional_N / 1e3);
    printf("V %g m/s: strain rate %.4g 1/s, rate factor %.4f, Pm dynamic %.4f kN\n",
           r->closing_speed_m_per_s, r->strain_rate_per_s, r->rate_factor, r->pm_dynamic_N / 1e3);
    printf("fold half-wavelength H %.3f mm, effective crush ratio %.2f, crush per fold %.3f mm\n",
           r->fold_half_wavelength_m * 1e3, r->effective_crush_ratio, r->fold_stroke_m * 1e3);
    if (m->l_m > 0)
        printf("length %g mm: usable stroke %.1f mm, %.1f folds\n", m->l_m * 1e3,
               r->usable_stroke_m * 1e3, r->folds);
}

/* `aems crush`: parse the options (SI values), compute the tube's mean crushing force through
 * the pipeline's step and print it (summary or JSON). */
int aems_cli_crush(int argc, char **argv)
{
    aems_crush_member m;
    aems_crush_member_init(&m);
    aems_crush_options opt = {AEMS_CRUSH_AUTO, AEMS_FLOW_ULTIMATE};
    double v = 0.0;
    int json = 0, have_b = 0, have_h = 0, have_t = 0, have_su = 0;
    cli_args a;
    int early = cli_begin(&command, argc, argv, &a);
    if (early >= 0)
        return early;
    for (int i = 0; i < a.n_opts; i++) {
        const char *val = a.opt[i].value;
        double *dst = NULL;
        switch (a.opt[i].key) {
        case OPT_B: dst = &m.b_m; have_b = 1; break;
        case OPT_H: dst = &m.h_m; have_h = 1; break;
        case OPT_T: dst = &m.t_m; have_t = 1; break;
        case OPT_L: dst = &m.l_m; break;
        case OPT_SU: dst = &m.su_Pa; have_su = 1; break;
        case OPT_SY: dst = &m.sy_Pa; break;
        case OPT_E: dst = &m.e_Pa; break;
        case OPT_V: dst = &v; break;
        case OPT_RATE:
            if (parse_rate(val, &m.rate_d_per_s, &m.rate_q) != 0)
                return AEMS_EXIT_INPUT;
            continue;
        case OPT_MODE:
            if (aems_crush_mode_parse(val, &opt.mode) != AEMS_OK) {
                fprintf(stderr, "aems crush: --mode: '%s' is not auto, symmetric, mixed or "
                        "extensional\n", val);
                return AEMS_EXIT_INPUT;
            }
            continue;
        case OPT_FLOW:
            if (aems_flow_stress_parse(val, &opt.flow) != AEMS_OK) {
                fprintf(stderr, "aems crush: --flow: '%s' is not ultimate, mean or yield\n", val);
                return AEMS_EXIT_INPUT;
            }
            continue;
        case OPT_JSON: json = 1; continue;
        default: continue;
        }
        if (cli_parse_double(a.opt[i].name, val, dst) != 0)
            return AEMS_EXIT_INPUT;
    }
    if (a.n_pos > 0) {
        fprintf(stderr, "aems crush: unexpected argument '%s'\n", a.pos[0]);
        return AEMS_EXIT_INPUT;
    }
    const char *missing = !have_b ? "--b" : !have_h ? "--h" : !have_t ? "--t" : !have_su ? "--su"
                                                                                  : NULL;
    if (missing) {
        fprintf(stderr, "aems crush: %s is required (aems crush --help)\n", missing);
        return AEMS_EXIT_INPUT;
    }
    aems_error err;
    aems_crush_result r;
    if (aems_pipeline_crush(&m, &opt, v, &r, &err) != AEMS_OK) {
        /* the message starts with the field, which is the option's name */
        fprintf(stderr, "aems crush: --%s\n", err.message);
        return AEMS_EXIT_INPUT;
    }
    if (json) {
        if (cli_print_json(result_json(&m, &opt, &r)) != 0) {
            fprintf(stderr, "aems crush: cannot print the JSON result\n");
            return AEMS_EXIT_INTERNAL;
        }
    } else {
        print_summary(&m, &r);
    }
    return AEMS_EXIT_OK;
}
