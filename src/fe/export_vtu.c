/* export_vtu.c — the FE model as a VTK XML unstructured grid (.vtu) for ParaView, written
 * through libxml2's xmlTextWriter (docs/fe-model.md). Points are all nodes (point index =
 * node id - 1, reference nodes included, without cells); cells are the quad shells (VTK type
 * 9) with cell data part_id, member_index, region, thickness and instance. ASCII data. */
#include "aems/export.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/xmlwriter.h>

#include "export_common.h"
#include "fe_format.h"

#define CHUNK (1u << 16)

typedef struct vtu {
    xmlTextWriterPtr w;
    char buf[CHUNK];
    size_t n;
    int failed;
    FILE *fp;        /* the atomic temporary the XML goes to */
    int write_errno; /* errno of the first failed fwrite, 0 if none */
} vtu;

/* libxml2's output callback: fwrite into the temporary, keeping the errno of a failure so
 * that the message can name the reason (ENOSPC, EFBIG) rather than libxml2's "I/O error". */
static int vtu_write(void *ctx, const char *buf, int len)
{
    vtu *v = ctx;
    if (len > 0 && fwrite(buf, 1, (size_t)len, v->fp) != (size_t)len) {
        if (!v->write_errno)
            v->write_errno = errno ? errno : EIO;
        return -1;
    }
    return len;
}

/* libxml2 reports a failed write itself ("I/O error : ..."); aems reports it once, with the
 * path, so libxml2's messages are dropped while the file is written. */
static void vtu_quiet(void *ctx, xmlErrorPtr e)
{
    (void)ctx;
    (void)e;
}

static void vflush(vtu *v)
{
    if (v->n && xmlTextWriterWriteRawLen(v->w, (const xmlChar *)v->buf, (int)v->n) < 0)
        v->failed = 1;
    v->n = 0;
}

static char *vreserve(vtu *v, size_t len)
{
    if (CHUNK - v->n < len)
        vflush(v);
    return v->buf + v->n;
}

/* An integer (fe_put_int) and a blank. */
static size_t put_int(char *dst, long x)
{
    size_t n = fe_put_int(dst, x);
    dst[n] = ' ';
    return n + 1;
}

/* A fixed-point number (fe_put_fixed: no padding, no trailing zeros) and a blank. */
static size_t put_fixed(char *dst, double x, int dec)
{
    size_t n = fe_put_fixed(dst, x, dec);
    if (!n)
        return 0;
    dst[n] = ' ';
    return n + 1;
}

static void vnl(vtu *v)
{
    char *p = vreserve(v, 1);
    *p = '\n';
    v->n++;
}

/* One part's cell value `item` (len bytes) for each of its `count` elements, `per_line` to a
 * line, then a newline. */
static void cell_repeat(vtu *v, const char *item, size_t len, long count, long per_line)
{
    for (long k = 0; k < count; k++) {
        char *d = vreserve(v, len);
        memcpy(d, item, len);
        v->n += len;
        if (k % per_line == per_line - 1)
            vnl(v);
    }
    vnl(v);
}

/* Start a <DataArray> with its attributes; `ncomp` 0 leaves NumberOfComponents out. */
static int array_start(vtu *v, const char *type, const char *name, int ncomp)
{
    int rc = xmlTextWriterStartElement(v->w, BAD_CAST "DataArray");
    rc |= xmlTextWriterWriteAttribute(v->w, BAD_CAST "type", BAD_CAST type);
    rc |= xmlTextWriterWriteAttribute(v->w, BAD_CAST "Name", BAD_CAST name);
    if (ncomp)
        rc |= xmlTextWriterWriteFormatAttribute(v->w, BAD_CAST "NumberOfComponents", "%d", ncomp);
    rc |= xmlTextWriterWriteAttribute(v->w, BAD_CAST "format", BAD_CAST "ascii");
    rc |= xmlTextWriterWriteString(v->w, BAD_CAST "\n");
    return rc < 0 ? -1 : 0;
}

static int array_end(vtu *v)
{
    vflush(v);
    return v->failed || xmlTextWriterEndElement(v->w) < 0 ? -1 : 0;
}

/* Per-cell integer data: one value per part repeated over its elements. */
static int cell_ints(vtu *v, const aems_mesh *m, const char *name, int what)
{
    if (array_start(v, "Int32", name, 0))
        return -1;
    for (size_t i = 0; i < aems_mesh_part_count(m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        long x = what == 0 ? p->id : what == 1 ? p->member : what == 2 ? p->region : p->instance;
        char item[24];
        size_t len = put_int(item, x);
        cell_repeat(v, item, len, p->elem_count, 16);
    }
    return array_end(v);
}

static int write_grid(vtu *v, const aems_mesh *m, const aems_unit_scale *u)
{
    const aems_fe_input *in = aems_mesh_input(m);
    xmlTextWriterPtr w = v->w;
    long nn = aems_mesh_node_count(m), ne = aems_mesh_element_count(m);
    int rc = xmlTextWriterStartDocument(w, NULL, "UTF-8", NULL);
    rc |= xmlTextWriterStartElement(w, BAD_CAST "VTKFile");
    rc |= xmlTextWriterWriteAttribute(w, BAD_CAST "type", BAD_CAST "UnstructuredGrid");
    rc |= xmlTextWriterWriteAttribute(w, BAD_CAST "version", BAD_CAST "1.0");
    rc |= xmlTextWriterWriteAttribute(w, BAD_CAST "byte_order", BAD_CAST "LittleEndian");
    rc |= xmlTextWriterWriteAttribute(w, BAD_CAST "header_type", BAD_CAST "UInt64");
    char comment[1024], safe[FE_SAFE_TEXT_MAX + 1];
    fe_safe_text(safe, sizeof safe, in->title);
    int off = snprintf(comment, sizeof comment, " aems FE model '%s', units %s; member_index:",
                       safe, u->name);
    for (size_t i = 0; i < in->n_members && off < 900; i++) {
        fe_safe_text(safe, sizeof safe, in->member[i].name);
        off += snprintf(comment + off, sizeof comment - (size_t)off, " %zu=%s", i, safe);
    }
    snprintf(comment + off, sizeof comment - (size_t)off, " -1=bumper; region 0 = rigid ");
    rc |= xmlTextWriterWriteComment(w, BAD_CAST comment);
    rc |= xmlTextWriterStartElement(w, BAD_CAST "UnstructuredGrid");
    rc |= xmlTextWriterStartElement(w, BAD_CAST "Piece");
    rc |= xmlTextWriterWriteFormatAttribute(w, BAD_CAST "NumberOfPoints", "%ld", nn);
    rc |= xmlTextWriterWriteFormatAttribute(w, BAD_CAST "NumberOfCells", "%ld", ne);
    if (rc < 0)
        return -1;

    /* Points */
    double xyz[3];
    int dec = fe_fixed_decimals(fe_max_coordinate(m) * u->length, 18);
    if (xmlTextWriterStartElement(w, BAD_CAST "Points") < 0 ||
        array_start(v, "Float64", "Points", 3))
        return -1;
    long id;
    for (size_t i = 0; i < aems_mesh_part_count(m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        for (long k = 0; k < p->node_count; k++) {
            aems_mesh_part_node(m, p, k, &id, xyz);
            char *d = vreserve(v, 100), *q = d;
            for (int c = 0; c < 3; c++)
                q += put_fixed(q, xyz[c] * u->length, dec);
            q[-1] = '\n';
            v->n += (size_t)(q - d);
        }
    }
    for (int r = 0; r < AEMS_REF_COUNT; r++)
        if (aems_mesh_ref_node(m, (aems_ref_node)r, xyz)) {
            char *d = vreserve(v, 100), *q = d;
            for (int c = 0; c < 3; c++)
                q += put_fixed(q, xyz[c] * u->length, dec);
            q[-1] = '\n';
            v->n += (size_t)(q - d);
        }
    if (array_end(v) || xmlTextWriterEndElement(w) < 0)
        return -1;

    /* Cells */
    if (xmlTextWriterStartElement(w, BAD_CAST "Cells") < 0 ||
        array_start(v, "Int64", "connectivity", 0))
        return -1;
    long nd[4];
    for (size_t i = 0; i < aems_mesh_part_count(m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        for (long k = 0; k < p->elem_count; k++) {
            aems_mesh_part_element(m, p, k, &id, nd);
            char *d = vreserve(v, 100), *q = d;
            for (int c = 0; c < 4; c++)
                q += put_int(q, nd[c] - 1);
            q[-1] = '\n';
            v->n += (size_t)(q - d);
        }
    }
    if (array_end(v) || array_start(v, "Int64", "offsets", 0))
        return -1;
    for (long e = 1; e <= ne; e++) {
        char *d = vreserve(v, 24);
        size_t len = put_int(d, 4 * e);
        if (e % 16 == 0)
            d[len - 1] = '\n';
        v->n += len;
    }
    vnl(v);
    if (array_end(v) || array_start(v, "UInt8", "types", 0))
        return -1;
    for (long e = 1; e <= ne; e++) {
        char *d = vreserve(v, 2);
        d[0] = '9';
        d[1] = e % 32 == 0 ? '\n' : ' ';
        v->n += 2;
    }
    vnl(v);
    if (array_end(v) || xmlTextWriterEndElement(w) < 0)
        return -1;

    /* CellData */
    if (xmlTextWriterStartElement(w, BAD_CAST "CellData") < 0 ||
        xmlTextWriterWriteAttribute(w, BAD_CAST "Scalars", BAD_CAST "part_id") < 0 ||
        cell_ints(v, m, "part_id", 0) || cell_ints(v, m, "member_index", 1) ||
        cell_ints(v, m, "region", 2) || cell_ints(v, m, "instance", 3) ||
        array_start(v, "Float64", "thickness", 0))
        return -1;
    for (size_t i = 0; i < aems_mesh_part_count(m); i++) {
        const aems_mesh_part *p = aems_mesh_part_get(m, i);
        char item[40];
        size_t len = put_fixed(item, p->thickness_m * u->length, 10);
        cell_repeat(v, item, len, p->elem_count, 8);
    }
    if (array_end(v) || xmlTextWriterEndElement(w) < 0)
        return -1;
    if (xmlTextWriterEndElement(w) < 0 || xmlTextWriterEndElement(w) < 0 ||
        xmlTextWriterEndElement(w) < 0 || xmlTextWriterEndDocument(w) < 0)
        return -1;
    return 0;
}

int aems_export_vtu(const aems_mesh *m, const char *path, const aems_export_options *o,
                    aems_error *err)
{
    (void)o; /* the VTU file has no template */
    aems_unit_scale u = aems_units_scale(aems_export_units(aems_mesh_input(m), "vtu"));
    vtu *v = calloc(1, sizeof *v);
    if (!v)
        return aems_error_set(err, AEMS_ENOMEM, "%s: out of memory", path);
    fe_file ff;
    int rc = fe_file_open(&ff, path, err);
    if (rc) {
        free(v);
        return rc;
    }
    v->fp = ff.fp;
    xmlStructuredErrorFunc old_fn = xmlStructuredError;
    void *old_ctx = xmlStructuredErrorContext;
    xmlSetStructuredErrorFunc(NULL, vtu_quiet);
    xmlOutputBufferPtr ob = xmlOutputBufferCreateIO(vtu_write, NULL, v, NULL);
    v->w = ob ? xmlNewTextWriter(ob) : NULL;
    if (!v->w) {
        if (ob)
            xmlOutputBufferClose(ob);
        rc = aems_error_set(err, AEMS_ENOMEM, "%s: cannot create the XML writer", path);
    } else {
        xmlTextWriterSetIndent(v->w, 0);
        if (write_grid(v, m, &u) || v->failed)
            rc = aems_error_set(err, AEMS_EIO, "%s: XML write error", path);
        if (xmlTextWriterFlush(v->w) < 0 && !rc)
            rc = aems_error_set(err, AEMS_EIO, "%s: XML write error", path);
        xmlFreeTextWriter(v->w); /* closes the output buffer, not the FILE */
    }
    xmlSetStructuredErrorFunc(old_ctx, old_fn);
    if (rc == AEMS_EIO && v->write_errno)
        rc = aems_error_set(err, AEMS_EIO, "%s: write failed: %s", path,
                            strerror(v->write_errno));
    rc = fe_file_close(&ff, rc, err);
    free(v);
    return rc;
}
