/* test_calculix.c — the CalculiX verification stage without CalculiX: the .dat parser on a
 * real ccx 2.20 output, the run-acceptance rule of ccx 2.20 (exit 0 is not enough), finding
 * ccx on PATH, the whole verify comparison driven by a stand-in "ccx" script whose .dat holds
 * hand-computed numbers, and the exporter's decks and manifest (the real solver runs in
 * tests/t_ccx_verify.sh). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "aems/pipeline.h"
#include "aems/export.h"
#include "aems/layout.h"
#include "aems/mesh.h"
#include "aems/verify.h"

/* err as the one line aems prints ("FILE:LINE: error: MESSAGE" when it names a file) */
static const char *errtext(const aems_error *e)
{
    static char text[8192];
    aems_error_format(e, text, sizeof text);
    return text;
}


/* The .dat that ccx 2.20 wrote for a 1.5 mm tube (mid-surface 88.5 x 148.5 mm, l 0.35 m,
 * E 210 GPa, u 1e-4 m): E A / l u = 210e9 * 7.11e-4 / 0.35 * 1e-4 = 42660 N. */
static const char *DAT_TUBE =
    "\n"
    " total force (fx,fy,fz) for set END0 and time  0.1000000E+01\n"
    "\n"
    "       -4.266000E+04  2.131132E-10  1.129321E-09\n"
    "\n"
    " total force (fx,fy,fz) for set END1 and time  0.1000000E+01\n"
    "\n"
    "        4.266000E+04  6.192589E-11  9.007777E-11\n"
    "\n"
    " total volume for set EALL and time  0.1000000E+01\n"
    "\n"
    "        2.488500E-04\n"
    "\n"
    " total mass for set EALL and time  0.1000000E+01\n"
    "\n"
    "        1.953472E+00\n"
    "\n"
    " total mass moment of inertia (xx,yy,zz,xy,xz,yz) for set EALL and time  0.1000000E+01\n"
    "\n"
    "        7.976679E-02  2.873030E-03  6.271052E-03  1.355253E-19 -5.759824E-20  8.470329E-22\n"
    "\n"
    " center of gravity for set EALL and time  0.1000000E+01\n"
    "\n"
    "        1.750000E-01 -4.319560E-18  2.228723E-19\n";

static void test_dat_parse(void **state)
{
    (void)state;
    aems_ccx_dat d;
    aems_error err;
    assert_int_equal(aems_ccx_dat_parse(DAT_TUBE, strlen(DAT_TUBE), &d, &err), AEMS_OK);
    assert_int_equal(d.n, 5); /* 2 forces, volume, mass, mass moment (cg has no "total") */
    const aems_ccx_total *f = aems_ccx_dat_find(&d, "force", "end0");
    assert_non_null(f);
    assert_string_equal(f->set, "END0");
    assert_int_equal(f->n, 3);
    assert_true(f->v[0] == -4.266e4);
    assert_true(fabs(f->time - 1.0) < 1e-12);
    const aems_ccx_total *v = aems_ccx_dat_find(&d, "volume", "EALL");
    assert_non_null(v);
    assert_int_equal(v->n, 1);
    assert_true(v->v[0] == 2.4885e-4);
    const aems_ccx_total *m = aems_ccx_dat_find(&d, "mass", "EALL");
    assert_non_null(m);
    assert_true(m->v[0] == 1.953472);
    const aems_ccx_total *mi = aems_ccx_dat_find(&d, "mass moment of inertia", "EALL");
    assert_non_null(mi);
    assert_int_equal(mi->n, 6);
    assert_null(aems_ccx_dat_find(&d, "mass", "END0"));
    aems_ccx_dat_free(&d);
}

/* A file cut after a header, or a header followed by text, is a parse error naming the set. */
static void test_dat_parse_bad(void **state)
{
    (void)state;
    aems_ccx_dat d;
    aems_error err;
    const char *cut = " total mass for set K1P and time  0.1000000E+01\n\n";
    assert_int_equal(aems_ccx_dat_parse(cut, strlen(cut), &d, &err), AEMS_EPARSE);
    assert_non_null(strstr(errtext(&err), "K1P"));
    const char *junk = " total mass for set K1P and time  0.1E+01\n\n   garbage here\n";
    assert_int_equal(aems_ccx_dat_parse(junk, strlen(junk), &d, &err), AEMS_EPARSE);
    assert_non_null(strstr(errtext(&err), "garbage"));
    /* NaN is what ccx prints for an empty set: it parses (and then fails the comparison) */
    const char *nan = " total mass for set X and time  0.1E+01\n\n      NaN\n";
    assert_int_equal(aems_ccx_dat_parse(nan, strlen(nan), &d, &err), AEMS_OK);
    assert_int_equal(d.n, 1);
    assert_true(isnan(d.totals[0].v[0]));
    aems_ccx_dat_free(&d);
}

/* The acceptance rule of ccx 2.20 (it exits 0 on a missing include or a bad keyword). */
static void test_run_accepted(void **state)
{
    (void)state;
    char why[256];
    const char *good = " STEP 1\n Static analysis was selected\n Job finished\n";
    assert_int_equal(aems_ccx_run_accepted(0, good, 864, why, sizeof why), 1);
    assert_string_equal(why, "");
    assert_int_equal(aems_ccx_run_accepted(1, good, 864, why, sizeof why), 0);
    assert_non_null(strstr(why, "status 1"));
    const char *missing =
        " *ERROR in readinput: cannot open file nofile.inp\n Job finished\n";
    assert_int_equal(aems_ccx_run_accepted(0, missing, 864, why, sizeof why), 0);
    assert_non_null(strstr(why, "nofile.inp"));
    const char *interp = " *WARNING: the value cannot be interpolated\n Job finished\n";
    assert_int_equal(aems_ccx_run_accepted(0, interp, 864, why, sizeof why), 0);
    assert_non_null(strstr(why, "interpolated"));
    const char *early = " STEP 1\n Static analysis was selected\n";
    assert_int_equal(aems_ccx_run_accepted(0, early, 864, why, sizeof why), 0);
    assert_non_null(strstr(why, "Job finished"));
    assert_int_equal(aems_ccx_run_accepted(0, good, 0, why, sizeof why), 0);
    assert_int_equal(aems_ccx_run_accepted(0, good, -1, NULL, 0), 0);
}

/* ---- a stand-in ccx: copies JOB.fake to JOB.dat and says "Job finished"; kills itself
 * with SIGKILL (as the out-of-memory killer would) when JOB.kill exists ------------------ */

static char tmpdir[256];
static char bindir[300];

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    assert_true(fputs(text, f) >= 0);
    assert_int_equal(fclose(f), 0);
}

static int setup_dir(void **state)
{
    (void)state;
    snprintf(tmpdir, sizeof tmpdir, "/tmp/aems-test-calculix-XXXXXX");
    if (!mkdtemp(tmpdir))
        return -1;
    snprintf(bindir, sizeof bindir, "%s/bin", tmpdir);
    if (mkdir(bindir, 0755) != 0)
        return -1;
    char path[400];
    snprintf(path, sizeof path, "%s/ccx", bindir);
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    /* $1 = -i, $2 = job; runs in the deck's folder like ccx */
    fputs("#!/bin/sh\n"
          "[ \"$1\" = -i ] || exit 9\n"
          "[ -f \"$2.inp\" ] || { echo \"*ERROR in readinput: cannot open $2.inp\"; exit 0; }\n"
          "[ -f \"$2.kill\" ] && kill -KILL $$\n"
          "[ -f \"$2.fake\" ] && cp \"$2.fake\" \"$2.dat\"\n"
          "echo ' Job finished'\n",
          f);
    fclose(f);
    chmod(path, 0755);
    return 0;
}

static int teardown_dir(void **state)
{
    (void)state;
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    return system(cmd) == 0 ? 0 : -1;
}

static void test_ccx_find(void **state)
{
    (void)state;
    char *old = getenv("PATH") ? strdup(getenv("PATH")) : NULL;
    char path[4096];
    aems_error err;
    char p[700];
    snprintf(p, sizeof p, "/nonexistent:%s", bindir);
    setenv("PATH", p, 1);
    assert_int_equal(aems_ccx_find(path, sizeof path, &err), AEMS_OK);
    char want[400];
    snprintf(want, sizeof want, "%s/ccx", bindir);
    assert_string_equal(path, want);
    setenv("PATH", "/nonexistent", 1);
    assert_int_equal(aems_ccx_find(path, sizeof path, &err), AEMS_ENOTFOUND);
    assert_non_null(strstr(errtext(&err), "calculix-ccx"));
    if (old) {
        setenv("PATH", old, 1);
        free(old);
    }
}

/* A job dir with a manifest for one member k1p (b 0.09, h 0.15, t 1.5 mm, l 0.35 m, E 210 GPa,
 * rho 7850) and the .dat the stand-in ccx will "compute". A = 0.09*0.15 - 0.087*0.147 =
 * 7.11e-4 m2: k = E A / l = 4.266e8 N/m, m = rho A l = 1.9534725 kg. */
static void write_case_x(const char *sub, const char *force, const char *mass, int with_dat,
                         const char *run_extra)
{
    char dir[400], path[500];
    snprintf(dir, sizeof dir, "%s/%s", tmpdir, sub);
    assert_int_equal(mkdir(dir, 0755), 0);
    snprintf(path, sizeof path, "%s/%s", dir, AEMS_VERIFY_MANIFEST);
    char manifest[1024];
    snprintf(manifest, sizeof manifest,
               "{\"format\": \"aems-calculix-verify\", \"version\": 1, \"tolerance\": 0.01,\n"
               " \"members\": [{\"name\": \"k1p\", \"E_Pa\": 2.1e11, \"density_kg_m3\": 7850,\n"
               "   \"b_m\": 0.09, \"h_m\": 0.15, \"t_m\": 0.0015, \"l_m\": 0.35,\n"
               "   \"runs\": [{\"job\": \"ccx_axial_k1p\", \"held_nset\": \"K1P_FRONT\",%s\n"
               "     \"moved_nset\": \"K1P_REAR\", \"elset\": \"k1p\", \"u_m\": 1e-4}]}]}\n",
               run_extra);
    write_text(path, manifest);
    snprintf(path, sizeof path, "%s/ccx_axial_k1p.inp", dir);
    write_text(path, "** stand-in deck\n");
    if (!with_dat)
        return;
    char dat[1024];
    snprintf(dat, sizeof dat,
             " total force (fx,fy,fz) for set K1P_FRONT and time  0.1000000E+01\n\n"
             "       -%s  0.0  0.0\n\n"
             " total force (fx,fy,fz) for set K1P_REAR and time  0.1000000E+01\n\n"
             "        %s  0.0  0.0\n\n"
             " total volume for set K1P and time  0.1000000E+01\n\n        2.488500E-04\n\n"
             " total mass for set K1P and time  0.1000000E+01\n\n        %s\n",
             force, force, mass);
    snprintf(path, sizeof path, "%s/ccx_axial_k1p.fake", dir);
    write_text(path, dat);
}

static void write_case(const char *sub, const char *force, const char *mass, int with_dat)
{
    write_case_x(sub, force, mass, with_dat, "");
}

static void run_case(const char *sub, aems_verify_report *r, int want_rc)
{
    char dir[400], ccx[400];
    snprintf(dir, sizeof dir, "%s/%s", tmpdir, sub);
    snprintf(ccx, sizeof ccx, "%s/ccx", bindir);
    aems_verify_options o = {.ccx = ccx, .tol = 0.0};
    aems_error err;
    aems_error_clear(&err);
    int rc = aems_verify_dir(dir, &o, r, &err);
    if (rc != want_rc)
        fail_msg("verify %s: rc %d (%s), want %d", sub, rc, err.message, want_rc);
}

static void test_verify_exact(void **state)
{
    (void)state;
    write_case("exact", "4.266000E+04", "1.953472E+00", 1);
    aems_verify_report r;
    run_case("exact", &r, AEMS_OK);
    assert_int_equal(r.n_members, 1);
    assert_true(fabs(r.tol - 0.01) < 1e-15);
    const aems_verify_member *m = &r.members[0];
    assert_string_equal(m->name, "k1p");
    assert_int_equal(m->count, 1);
    assert_true(fabs(m->k_design_N_per_m - 4.266e8) < 1e-3);
    assert_true(fabs(m->k_fe_N_per_m - 4.266e8) < 1e-3);
    assert_true(fabs(m->m_design_kg - 1.9534725) < 1e-12);
    assert_true(fabs(m->m_dev) < 1e-6);
    assert_true(fabs(m->v_fe_m3 - 2.4885e-4) < 1e-15);
    assert_int_equal(m->pass, 1);
    assert_int_equal(r.mass.present, 0);
    assert_int_equal(r.pass, 1);
    char log[500];
    snprintf(log, sizeof log, "%s/exact/ccx_axial_k1p.log", tmpdir);
    assert_int_equal(access(log, R_OK), 0);
    aems_verify_report_free(&r);
}

/* 2 % too stiff (a wall 2 % too thick would do it): the row fails, the call does not. */
static void test_verify_off(void **state)
{
    (void)state;
    write_case("off", "4.351320E+04", "1.953472E+00", 1);
    aems_verify_report r;
    run_case("off", &r, AEMS_OK);
    assert_true(fabs(r.members[0].k_dev - 0.02) < 1e-6);
    assert_int_equal(r.members[0].pass, 0);
    assert_non_null(strstr(r.members[0].note, "stiffness"));
    assert_int_equal(r.pass, 0);
    aems_verify_report_free(&r);
}

/* A ccx killed by SIGKILL (what the kernel does when a fine mesh exhausts memory), even with
 * a complete .dat from its "run": rejected, the note names the signal and the likely cause. */
static void test_verify_killed(void **state)
{
    (void)state;
    write_case("killed", "4.266000E+04", "1.953472E+00", 1);
    char path[500];
    snprintf(path, sizeof path, "%s/killed/ccx_axial_k1p.kill", tmpdir);
    write_text(path, "");
    aems_verify_report r;
    run_case("killed", &r, AEMS_OK);
    assert_int_equal(r.members[0].pass, 0);
    assert_true(isnan(r.members[0].k_fe_N_per_m));
    assert_non_null(strstr(r.members[0].note, "run rejected: ccx was killed by signal 9"));
    assert_non_null(strstr(r.members[0].note, "out of memory?"));
    assert_int_equal(r.pass, 0);
    aems_verify_report_free(&r);
}

/* JOB.log cannot be written (a folder of that name): that says nothing about the model, so
 * it is an I/O error naming the path (exit 3 in the CLI), not a failed row. */
static void test_verify_log_unwritable(void **state)
{
    (void)state;
    write_case("nolog", "4.266000E+04", "1.953472E+00", 1);
    char path[500];
    snprintf(path, sizeof path, "%s/nolog/ccx_axial_k1p.log", tmpdir);
    assert_int_equal(mkdir(path, 0755), 0);
    char dir[400], ccx[400];
    snprintf(dir, sizeof dir, "%s/nolog", tmpdir);
    snprintf(ccx, sizeof ccx, "%s/ccx", bindir);
    aems_verify_options o = {.ccx = ccx, .tol = 0.0};
    aems_verify_report r;
    aems_error err;
    aems_error_clear(&err);
    assert_int_equal(aems_verify_dir(dir, &o, &r, &err), AEMS_EIO);
    assert_non_null(strstr(errtext(&err), "ccx_axial_k1p.log"));
    assert_null(r.members);
}

/* 1.2 % too soft with a front ring on a 1.0 mm member's mid-surface (two members of one
 * region in a tube share their interface ring; a custom layout may do that with different
 * walls): the note says why. */
static void test_verify_taper_hint(void **state)
{
    (void)state;
    write_case_x("taper", "4.214808E+04", "1.953472E+00", 1,
                 " \"front_ring_of\": \"k2p\", \"front_ring_t_m\": 0.001,");
    aems_verify_report r;
    run_case("taper", &r, AEMS_OK);
    assert_true(fabs(r.members[0].k_dev + 0.012) < 1e-6);
    assert_int_equal(r.members[0].pass, 0);
    assert_non_null(strstr(r.members[0].note, "off by -1.200 %"));
    assert_non_null(strstr(r.members[0].note, "k2p's last ring"));
    assert_non_null(strstr(r.members[0].note, "1 mm wall (this one 1.5 mm)"));
    aems_verify_report_free(&r);
}

/* ccx "finished" but wrote no .dat (a print request it skipped): rejected, the row fails. */
static void test_verify_no_dat(void **state)
{
    (void)state;
    write_case("nodat", "", "", 0);
    aems_verify_report r;
    run_case("nodat", &r, AEMS_OK);
    assert_int_equal(r.members[0].pass, 0);
    assert_non_null(strstr(r.members[0].note, ".dat"));
    assert_int_equal(r.pass, 0);
    aems_verify_report_free(&r);
}

/* No manifest: unusable input, the message says how to write the decks. */
static void test_verify_no_manifest(void **state)
{
    (void)state;
    aems_verify_report r;
    char dir[400];
    snprintf(dir, sizeof dir, "%s/empty", tmpdir);
    assert_int_equal(mkdir(dir, 0755), 0);
    aems_error err;
    assert_int_equal(aems_verify_dir(dir, NULL, &r, &err), AEMS_ENOTFOUND);
    assert_non_null(strstr(errtext(&err), "aems export --format calculix"));
    /* a manifest naming a deck that is not there */
    write_case("nodeck", "", "", 0);
    char inp[500];
    snprintf(inp, sizeof inp, "%s/nodeck/ccx_axial_k1p.inp", tmpdir);
    assert_int_equal(unlink(inp), 0);
    run_case("nodeck", &r, AEMS_ENOTFOUND);
}

/* ---- the exporter (no ccx needed) ------------------------------------------------------ */

/* The single-column model: the default input reduced to k1p (t 1.5 mm, l 0.35 m), n = 1. */
static aems_mesh *single_column(void)
{
    aems_fe_input in;
    aems_fe_input_default(&in);
    int k = aems_fe_input_find(&in, "k1p");
    assert_true(k >= 0);
    in.member[0] = in.member[k];
    in.member[0].count = 1;
    in.n_members = 1;
    aems_layout l;
    aems_error err;
    assert_int_equal(aems_layout_builtin("single-column", &l, &err), AEMS_OK);
    aems_mesh *m = NULL;
    if (aems_mesh_build(&in, &l, &m, &err) != AEMS_OK)
        fail_msg("mesh: %s", err.message);
    return m;
}

static char *slurp_file(const char *path, long *size)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)n + 1);
    assert_non_null(buf);
    assert_int_equal(fread(buf, 1, (size_t)n, f), (size_t)n);
    buf[n] = '\0';
    fclose(f);
    if (size)
        *size = n;
    return buf;
}

/* The decks of one column: every placeholder filled, the held ring, the two lateral nodes at
 * the (y-, z-) and (y+, z-) corners of the front ring, u = 1e-4 l, the lumped masses of the
 * balance, and a manifest with the design values. */
static void test_export_single_column(void **state)
{
    (void)state;
    aems_mesh *m = single_column();
    char dir[400], path[700];
    snprintf(dir, sizeof dir, "%s/export1", tmpdir);
    assert_int_equal(mkdir(dir, 0755), 0);
    aems_error err;
    if (aems_export_calculix(m, dir, NULL, &err) != AEMS_OK)
        fail_msg("export: %s", err.message);

    const aems_mesh_part *p = aems_mesh_part_get(m, 0);
    assert_int_equal(p->kind, AEMS_PART_MEMBER);
    long a = aems_mesh_ring_node(m, p, 0, 0), b = aems_mesh_ring_node(m, p, 0, p->nb);
    double xa[3], xb[3];
    assert_int_equal(aems_mesh_node_xyz(m, a, xa), AEMS_OK);
    assert_int_equal(aems_mesh_node_xyz(m, b, xb), AEMS_OK);
    /* mid-surface 0.0885 x 0.1485 m about the tube centre (y 0, z 0.35) */
    assert_true(fabs(xa[1] + 0.04425) < 1e-12 && fabs(xb[1] - 0.04425) < 1e-12);
    assert_true(fabs(xa[2] - (0.35 - 0.07425)) < 1e-12 && fabs(xb[2] - xa[2]) < 1e-15);

    snprintf(path, sizeof path, "%s/ccx_axial_%s.inp", dir, p->label);
    char *deck = slurp_file(path, NULL);
    assert_non_null(deck);
    assert_null(strstr(deck, "{{"));
    char want[256];
    snprintf(want, sizeof want, "*BOUNDARY\n%s_FRONT, 1, 1\n%ld, 2, 3\n%ld, 3, 3\n", p->label,
             a, b);
    assert_non_null(strstr(deck, want));
    snprintf(want, sizeof want, "*BOUNDARY\n%s_REAR, 1, 1, 3.5e-05\n", p->label);
    assert_non_null(strstr(deck, want));
    assert_non_null(strstr(deck, "*ELEMENT, TYPE=S4, ELSET="));
    assert_null(strstr(deck, "TYPE=S4R"));
    assert_null(strstr(deck, "\n*PLASTIC"));
    assert_non_null(strstr(deck, "*ELASTIC\n210000000000, 0.3\n"));
    assert_non_null(strstr(deck, "OFFSET=0\n0.0015\n"));
    free(deck);

    aems_fe_mass_balance bal;
    assert_int_equal(aems_fe_mass_balance_compute(m, &bal, &err), AEMS_OK);
    snprintf(path, sizeof path, "%s/ccx_mass.inp", dir);
    deck = slurp_file(path, NULL);
    assert_non_null(deck);
    assert_null(strstr(deck, "{{"));
    snprintf(want, sizeof want, "*MASS, ELSET=ENGINE_MASS\n%.12g\n", bal.engine_lumped_kg);
    assert_non_null(strstr(deck, want));
    snprintf(want, sizeof want, "*MASS, ELSET=BODY_MASS\n%.12g\n", bal.body_lumped_kg);
    assert_non_null(strstr(deck, want));
    assert_true(fabs(bal.engine_lumped_kg + bal.body_lumped_kg + bal.structure_kg - 1025.0) <
                1e-9);
    snprintf(want, sizeof want, "*ELSET, ELSET=SHELLS, GENERATE\n1, %ld, 1\n",
             aems_mesh_element_count(m));
    assert_non_null(strstr(deck, want));
    free(deck);

    snprintf(path, sizeof path, "%s/%s", dir, AEMS_VERIFY_MANIFEST);
    char *js = slurp_file(path, NULL);
    assert_non_null(js);
    assert_non_null(strstr(js, "\"format\":\t\"aems-calculix-verify\""));
    assert_non_null(strstr(js, "\"t_m\":\t0.0015"));
    assert_non_null(strstr(js, "\"l_m\":\t0.35"));
    assert_non_null(strstr(js, "\"u_m\":\t3.5e-05"));
    assert_non_null(strstr(js, "\"total_design_kg\":\t1025"));
    free(js);
    aems_mesh_free(m);
}

/* Two exports are byte-identical; a missing template is an error that writes nothing. */
static void test_export_determinism_and_missing_template(void **state)
{
    (void)state;
    aems_mesh *m = single_column();
    aems_error err;
    char d1[400], d2[400], d3[400], p1[500], p2[500];
    snprintf(d1, sizeof d1, "%s/det1", tmpdir);
    snprintf(d2, sizeof d2, "%s/det2", tmpdir);
    snprintf(d3, sizeof d3, "%s/notemplates", tmpdir);
    assert_int_equal(mkdir(d1, 0755), 0);
    assert_int_equal(mkdir(d2, 0755), 0);
    assert_int_equal(mkdir(d3, 0755), 0);
    assert_int_equal(aems_export_calculix(m, d1, NULL, &err), AEMS_OK);
    assert_int_equal(aems_export_calculix(m, d2, NULL, &err), AEMS_OK);
    const char *files[] = {"ccx_axial_k1p.inp", "ccx_mass.inp", AEMS_VERIFY_MANIFEST};
    for (size_t i = 0; i < 3; i++) {
        snprintf(p1, sizeof p1, "%s/%s", d1, files[i]);
        snprintf(p2, sizeof p2, "%s/%s", d2, files[i]);
        long n1, n2;
        char *a = slurp_file(p1, &n1), *b = slurp_file(p2, &n2);
        assert_non_null(a);
        assert_non_null(b);
        assert_int_equal(n1, n2);
        assert_memory_equal(a, b, (size_t)n1);
        free(a);
        free(b);
    }
    aems_export_options o = {.templates_dir = d3}; /* holds no calculix/ folder */
    assert_int_equal(aems_export_calculix(m, d3, &o, &err), AEMS_ENOTFOUND);
    assert_non_null(strstr(errtext(&err), "calculix/axial.inp"));
    snprintf(p1, sizeof p1, "%s/ccx_axial_k1p.inp", d3);
    assert_int_not_equal(access(p1, F_OK), 0);
    snprintf(p1, sizeof p1, "%s/%s", d3, AEMS_VERIFY_MANIFEST);
    assert_int_not_equal(access(p1, F_OK), 0);
    aems_mesh_free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dat_parse),
        cmocka_unit_test(test_dat_parse_bad),
        cmocka_unit_test(test_run_accepted),
        cmocka_unit_test(test_ccx_find),
        cmocka_unit_test(test_verify_exact),
        cmocka_unit_test(test_verify_off),
        cmocka_unit_test(test_verify_taper_hint),
        cmocka_unit_test(test_verify_no_dat),
        cmocka_unit_test(test_verify_killed),
        cmocka_unit_test(test_verify_log_unwritable),
        cmocka_unit_test(test_verify_no_manifest),
        cmocka_unit_test(test_export_single_column),
        cmocka_unit_test(test_export_determinism_and_missing_template),
    };
    return cmocka_run_group_tests(tests, setup_dir, teardown_dir);
}
