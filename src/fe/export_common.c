/* export_common.c — atomic, buffered output files for the deck writers, and the unit
 * system each format uses by default (include/aems/export.h). */
#include "export_common.h"

#include <errno.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aems/export.h"
#include "aems/template.h"

#define FE_VBUF (1u << 20)

aems_unit_system aems_export_units(const aems_fe_input *in, const char *format)
{
    if (in->units != AEMS_UNITS_DEFAULT)
        return in->units;
    if (!strcmp(format, "lsdyna"))
        return AEMS_UNITS_MM_MS_KG;
    if (!strcmp(format, "abaqus"))
        return AEMS_UNITS_MM_S_TONNE;
    return AEMS_UNITS_SI;
}

int fe_file_open(fe_file *f, const char *path, aems_error *err)
{
    memset(f, 0, sizeof *f);
    f->path = malloc(strlen(path) + 1);
    if (!f->path)
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
    strcpy(f->path, path);
    int rc = aems_atomic_open(path, &f->af, &f->fp, err);
    if (rc) {
        free(f->path);
        f->path = NULL;
        return rc;
    }
    f->vbuf = malloc(FE_VBUF);
    if (f->vbuf)
        setvbuf(f->fp, f->vbuf, _IOFBF, FE_VBUF);
    return AEMS_OK;
}

int fe_file_close(fe_file *f, int rc, aems_error *err)
{
    if (rc == AEMS_OK) {
        rc = aems_atomic_commit(f->af, err);
    } else {
        rc = fe_write_failed(f->fp, f->path, rc, err);
        aems_atomic_abort(f->af);
    }
    free(f->vbuf);
    free(f->path);
    memset(f, 0, sizeof *f);
    return rc;
}

int fe_render_file(const aems_template *t, const aems_template_vars *v, const char *path,
                   aems_error *err)
{
    fe_file f;
    int rc = fe_file_open(&f, path, err);
    if (rc)
        return rc;
    rc = aems_template_render(t, v, f.fp, err);
    return fe_file_close(&f, rc, err);
}

int fe_render_template(const char *dir, const char *rel, const aems_template_vars *v,
                       const char *path, int (*before)(void *user, aems_error *err), void *user,
                       aems_error *err)
{
    aems_template t;
    memset(&t, 0, sizeof t);
    int rc = aems_template_load(dir, rel, &t, err);
    if (!rc)
        rc = aems_template_check(&t, v, err);
    if (!rc && before)
        rc = before(user, err);
    if (!rc)
        rc = fe_render_file(&t, v, path, err);
    aems_template_release(&t);
    return rc;
}

int fe_write_failed(FILE *fp, const char *path, int rc, aems_error *err)
{
    int e = errno; /* the failed fwrite's, unless a later call changed it */
    if (rc != AEMS_EIO || !fp)
        return rc;
    int failed = ferror(fp) != 0;
    if (fflush(fp) != 0) { /* the data still buffered: its errno is fresh */
        failed = 1;
        e = errno;
    }
    if (!failed)
        return rc;
    return aems_error_set(err, AEMS_EIO, "%s: write failed: %s", path,
                          strerror(e ? e : EIO));
}

double fe_max_coordinate(const aems_mesh *m)
{
    double maxabs = 0, xyz[3];
    for (size_t i = 0; i < aems_mesh_part_count(m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        maxabs = fmax(maxabs, fmax(fabs(p->x0_m), fabs(p->x1_m)));
        maxabs = fmax(maxabs, fabs(p->yc_m) + p->bm_m);
        maxabs = fmax(maxabs, fabs(p->zc_m) + p->hm_m);
    }
    for (int r = 0; r < AEMS_REF_COUNT; r++)
        if (aems_mesh_ref_node(m, (aems_ref_node)r, xyz))
            for (int k = 0; k < 3; k++)
                maxabs = fmax(maxabs, fabs(xyz[k]));
    return maxabs;
}

void fe_mass_balance_comment(char *line, size_t size, const char *cc,
                             const struct aems_fe_mass_balance *b)
{
    snprintf(line, size,
             "%s Mass balance (kg): LMS m1 + m2 = %.6f + %.6f = %.6f\n"
             "%s   body lumped %.6f + region-1 shells %.6f = m1\n"
             "%s   engine lumped %.6f + region-2 shells %.6f + bumper %.6f = m2\n",
             cc, b->lms_m1_kg, b->lms_m2_kg, b->lms_m1_kg + b->lms_m2_kg, cc, b->body_lumped_kg,
             b->shells_region1_kg, cc, b->engine_lumped_kg, b->shells_region2_kg, b->bumper_kg);
}

void fe_safe_text(char *out, size_t size, const char *text)
{
    size_t o = 0;
    const char *c = text ? text : "";
    /* nothing a deck reader takes for a keyword ('*'), a comment ('$', '**') or a blank
     * data line at the start */
    while (*c && (*c == ' ' || *c == '*' || *c == '$' || (unsigned char)*c < 32 || *c == 127))
        c++;
    for (; *c && o + 1 < size && o < FE_SAFE_TEXT_MAX; c++) {
        unsigned char ch = (unsigned char)*c;
        char put = ch < 32 || ch >= 127 ? ' ' : (char)ch; /* a newline would start a card */
        if (put == '-' && o > 0 && out[o - 1] == '-')
            put = '_'; /* "--" ends an XML comment (VTU) */
        out[o++] = put;
    }
    while (o > 0 && out[o - 1] == ' ')
        o--;
    if (size)
        out[o] = '\0';
    if (o == 0)
        snprintf(out, size, "aems");
}

/* One provenance line: prefix, then `text` made safe and cut so the line keeps 80 columns
 * (an LS-DYNA card's width), then a newline. */
static size_t provenance_line(char *dst, size_t size, const char *prefix, const char *text)
{
    char safe[FE_SAFE_TEXT_MAX + 1];
    fe_safe_text(safe, sizeof safe, text);
    int room = 80 - (int)strlen(prefix);
    int n = snprintf(dst, size, "%s%.*s\n", prefix, room > 0 ? room : 0, safe);
    return n < 0 ? 0 : (size_t)n < size ? (size_t)n : size - 1;
}

void fe_provenance(char *dst, size_t size, const char *c, const struct aems_export_options *o)
{
    char prefix[64];
    size_t n = 0;
    dst[0] = '\0';
    if (o && o->design_source) {
        snprintf(prefix, sizeof prefix, "%s aems-design: ", c);
        n += provenance_line(dst + n, size - n, prefix, o->design_source);
    }
    if (o && o->has_verdict && n < size) {
        snprintf(prefix, sizeof prefix, "%s aems-run: verdict: ", c);
        n += provenance_line(dst + n, size - n, prefix, o->verdict && o->verdict[0] ? o->verdict
                             : o->verdict_pass ? "PASS" : "FAIL");
    }
}
