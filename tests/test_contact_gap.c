/* test_contact_gap.c — initial penetrations of the LS-DYNA deck's self-contact (issue 16 item
 * 2: OpenRadioss Starter warnings 1167 and 343 of the shared validation run, "104 initial
 * penetrations concerning 104 nodes" in *CONTACT_AUTOMATIC_SINGLE_SURFACE_ID 1).
 *
 * A deck is read back as the solver sees it: its *NODE, *ELEMENT_SHELL, the T1 of each
 * *SECTION_SHELL and the part set of the contact. A node of a contact shell penetrates when it
 * lies closer to a contact segment it does not belong to than the contact distance
 * (t_node + t_segment)/2 (each shell's contact surface at half its thickness from the
 * mid-surface; t_node the thickest shell at the node). The segments are planar rectangles, so
 * the closest point is the clamped orthogonal projection.
 *
 * The shared run's deck (tests/data/fe/validation-h20/aems_crash.k) gives 104 nodes, the
 * Starter's own count: the k2 and k1 rings at the engine mount (2 tubes x 2 rings x 26 nodes),
 * 0.25 mm apart on their mid-surfaces against a contact distance of 1.25 (k2p/k1p) or 1.1 mm
 * (k2pp/k1ppp). Today's deck of the same case has none: the rigid spacers of
 * aems_mesh_joint_gap (engine mount t2 + t1 = 2.5 mm, bumper 3 + 1 = 4 mm) leave a minimum
 * gap - contact distance of sqrt(2.5^2 + 0.25^2) - 1.25 = 1.2625 mm (k2p's rear ring to k1p's
 * first row; the bumper's 4 - 2 = 2 mm is larger). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "aems/export.h"
#include "fe_testutil.h"

typedef struct deck {
    long nn, ne;
    double (*x)[3];          /* node id -> coordinates */
    long (*e)[5];            /* pid, n1..n4 */
    double t[64];            /* section (= part) id -> T1 */
    int contact[64];         /* part id in the contact's part set */
} deck;

/* Next line after p, or NULL at the end. */
static const char *next_line(const char *p)
{
    p = strchr(p, '\n');
    return p ? p + 1 : NULL;
}

/* The first data line after the keyword line at p (comments skipped). */
static const char *data(const char *p, int skip)
{
    for (p = next_line(p); p; p = next_line(p))
        if (*p != '$' && skip-- == 0)
            return p;
    return NULL;
}

static long field_long(const char *l, int col, int w)
{
    char b[32];
    memcpy(b, l + col, (size_t)w);
    b[w] = 0;
    return strtol(b, NULL, 10);
}

static double field_real(const char *l, int col, int w)
{
    char b[32];
    memcpy(b, l + col, (size_t)w);
    b[w] = 0;
    return strtod(b, NULL);
}

static void read_deck(const char *text, deck *d)
{
    memset(d, 0, sizeof *d);
    long cap_n = 1024, cap_e = 1024, ssid = -1;
    d->x = calloc((size_t)cap_n, sizeof *d->x);
    d->e = calloc((size_t)cap_e, sizeof *d->e);
    for (const char *p = text; p; p = next_line(p)) {
        if (!strncmp(p, "*NODE\n", 6)) {
            for (const char *l = data(p, 0); l && *l != '*'; l = next_line(l)) {
                if (*l == '$')
                    continue;
                long id = field_long(l, 0, 8);
                while (id >= cap_n)
                    d->x = realloc(d->x, (size_t)(cap_n *= 2) * sizeof *d->x);
                for (int c = 0; c < 3; c++)
                    d->x[id][c] = field_real(l, 8 + 16 * c, 16);
                d->nn = id > d->nn ? id : d->nn;
            }
        } else if (!strncmp(p, "*ELEMENT_SHELL\n", 15)) {
            for (const char *l = data(p, 0); l && *l != '*'; l = next_line(l)) {
                if (*l == '$')
                    continue;
                if (d->ne + 1 >= cap_e)
                    d->e = realloc(d->e, (size_t)(cap_e *= 2) * sizeof *d->e);
                for (int c = 0; c < 5; c++)
                    d->e[d->ne][c] = field_long(l, 8 + 8 * c, 8);
                d->ne++;
            }
        } else if (!strncmp(p, "*SECTION_SHELL\n", 15)) {
            long sid = field_long(data(p, 0), 0, 10);
            assert_true(sid > 0 && sid < 64);
            d->t[sid] = field_real(data(p, 1), 0, 10);
        } else if (!strncmp(p, "*CONTACT_AUTOMATIC_SINGLE_SURFACE", 33)) {
            ssid = field_long(data(p, 1), 0, 10);
        }
    }
    assert_true(ssid > 0);
    /* the contact's part set */
    for (const char *p = text; p; p = next_line(p))
        if (!strncmp(p, "*SET_PART_LIST\n", 15) && field_long(data(p, 0), 0, 10) == ssid) {
            for (const char *l = data(p, 1); l && *l != '*'; l = next_line(l))
                for (int c = 0; c + 10 <= (int)strcspn(l, "\n"); c += 10) {
                    long pid = field_long(l, c, 10);
                    assert_true(pid > 0 && pid < 64);
                    d->contact[pid] = 1;
                }
            break;
        }
}

/* Distance from point q to the rectangle a, b = a + u, d = a + v (u perpendicular to v). */
static double rect_distance(const double q[3], const double a[3], const double b[3],
                            const double dd[3])
{
    double u[3], v[3], w[3], uu = 0, vv = 0, wu = 0, wv = 0;
    for (int c = 0; c < 3; c++) {
        u[c] = b[c] - a[c], v[c] = dd[c] - a[c], w[c] = q[c] - a[c];
        uu += u[c] * u[c], vv += v[c] * v[c], wu += w[c] * u[c], wv += w[c] * v[c];
    }
    double s = fmin(1, fmax(0, wu / uu)), t = fmin(1, fmax(0, wv / vv)), r2 = 0;
    for (int c = 0; c < 3; c++) {
        double e = q[c] - (a[c] + s * u[c] + t * v[c]);
        r2 += e * e;
    }
    return sqrt(r2);
}

/* Nodes that penetrate a contact segment (returned), and the smallest gap - contact
 * distance over every node/segment pair within 20 deck length units. */
static long penetrations(const deck *d, double *min_margin)
{
    double *tn = calloc((size_t)d->nn + 1, sizeof *tn);
    for (long k = 0; k < d->ne; k++)
        if (d->contact[d->e[k][0]])
            for (int c = 1; c <= 4; c++)
                tn[d->e[k][c]] = fmax(tn[d->e[k][c]], d->t[d->e[k][0]]);
    long count = 0;
    *min_margin = INFINITY;
    for (long n = 1; n <= d->nn; n++) {
        if (tn[n] == 0)
            continue;
        int hit = 0;
        for (long k = 0; k < d->ne; k++) {
            const long *e = d->e[k];
            if (!d->contact[e[0]] || e[1] == n || e[2] == n || e[3] == n || e[4] == n)
                continue;
            int near = 1; /* bounding box prefilter */
            for (int c = 0; c < 3 && near; c++) {
                double lo = fmin(fmin(d->x[e[1]][c], d->x[e[2]][c]),
                                 fmin(d->x[e[3]][c], d->x[e[4]][c]));
                double hi = fmax(fmax(d->x[e[1]][c], d->x[e[2]][c]),
                                 fmax(d->x[e[3]][c], d->x[e[4]][c]));
                near = d->x[n][c] > lo - 20 && d->x[n][c] < hi + 20;
            }
            if (!near)
                continue;
            double g = rect_distance(d->x[n], d->x[e[1]], d->x[e[2]], d->x[e[4]]);
            double margin = g - (tn[n] + d->t[e[0]]) / 2;
            *min_margin = fmin(*min_margin, margin);
            hit |= margin < 0;
        }
        count += hit;
    }
    free(tn);
    return count;
}

static void free_deck(deck *d)
{
    free(d->x);
    free(d->e);
}

/* The shared run's deck: the Starter's 104. */
static void test_shared_deck_has_the_starters_104(void **state)
{
    (void)state;
    char *text = fe_test_slurp("tests/data/fe/validation-h20/aems_crash.k", NULL);
    assert_non_null(text);
    deck d;
    read_deck(text, &d);
    double margin;
    long n = penetrations(&d, &margin);
    print_message("shared deck: %ld penetrating nodes, min gap - contact distance %.4g mm\n", n,
                  margin);
    assert_int_equal(n, 104);
    assert_true(fabs(margin - (0.25 - 1.25)) < 1e-9);
    free_deck(&d);
    free(text);
}

/* Today's deck of the same case (20 mm, as the shared run): none, the margin by hand. */
static void test_todays_deck_has_none(void **state)
{
    (void)state;
    char *dir = fe_test_tmpdir(), path[600];
    snprintf(path, sizeof path, "%s/a.k", dir);
    aems_mesh *m = fe_test_mesh("front-half", 0.02);
    assert_true(fabs(aems_mesh_joint_gap(m, AEMS_REF_ENGINE) - 2.5e-3) < 1e-15);
    assert_true(fabs(aems_mesh_joint_gap(m, AEMS_REF_BUMPER) - 4e-3) < 1e-15);
    assert_true(aems_mesh_joint_gap(m, AEMS_REF_BODY) == 0);
    aems_error err;
    if (aems_export_lsdyna(m, path, NULL, &err))
        fail_msg("%s", err.message);
    char *text = fe_test_slurp(path, NULL);
    deck d;
    read_deck(text, &d);
    assert_true(d.contact[5]); /* the bumper plate is in the self-contact */
    double margin;
    long n = penetrations(&d, &margin);
    print_message("today's deck: %ld penetrating nodes, min gap - contact distance %.6g mm\n", n,
                  margin);
    assert_int_equal(n, 0);
    double want = sqrt(2.5 * 2.5 + 0.25 * 0.25) - 1.25;
    if (!(fabs(margin - want) < 1e-6))
        fail_msg("min margin %.9g mm, want %.9g", margin, want);
    free_deck(&d);
    free(text);
    aems_mesh_free(m);
    fe_test_rmdir(dir);
    free(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shared_deck_has_the_starters_104),
        cmocka_unit_test(test_todays_deck_has_none),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
