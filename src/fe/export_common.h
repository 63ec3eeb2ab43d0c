/* export_common.h — what the deck writers share (internal): opening an atomic output with a
 * large stdio buffer, and the template lookup. */
#ifndef AEMS_EXPORT_COMMON_H
#define AEMS_EXPORT_COMMON_H

#include <stdio.h>

#include "aems/error.h"
#include "aems/io.h"

typedef struct fe_file {
    aems_atomic_file *af;
    FILE *fp;
    char *vbuf;
    char *path; /* the final path, named by a write error */
} fe_file;

/* Largest |coordinate| (SI m) of any node of the mesh, from the parts' bounding boxes and
 * the reference nodes: sizes the fixed-point decimals of the writers. */
struct aems_mesh;
double fe_max_coordinate(const struct aems_mesh *m);

/* Open `path` atomically with a 1 MiB stdio buffer. */
int fe_file_open(fe_file *f, const char *path, aems_error *err);
/* Commit (rc == AEMS_OK) or abort (otherwise); returns the final status. A write error
 * (rc == AEMS_EIO with the stream in error) is reported as "PATH: write failed: REASON". */
int fe_file_close(fe_file *f, int rc, aems_error *err);

/* After a failed write to `fp` (the atomic temporary of `path`): if rc is AEMS_EIO and the
 * stream failed, replace the block-level message by "PATH: write failed: strerror" (the
 * errno of the failed write, or of a retried flush), the form aems_atomic_commit uses, so
 * that a full disk names the file and the reason. Returns rc. */
int fe_write_failed(FILE *fp, const char *path, int rc, aems_error *err);

/* The three comment lines of the mass balance (paper Table 3 bookkeeping), each opened by
 * the deck's comment marker cc ("$" for LS-DYNA, "**" for Abaqus/CalculiX), into line. */
struct aems_fe_mass_balance;
void fe_mass_balance_comment(char *line, size_t size, const char *cc,
                             const struct aems_fe_mass_balance *b);

/* Render a loaded, checked template with its values to `path` through fe_file_open and
 * fe_file_close: the one way every deck writer turns a template into a file. */
struct aems_template;
struct aems_template_vars;
int fe_render_file(const struct aems_template *t, const struct aems_template_vars *v,
                   const char *path, aems_error *err);

/* The whole template-to-deck sequence of a writer: load template `rel` (from dir, NULL: the
 * embedded one), check it against v, call before(user) when given (a file the deck needs
 * first: the Abaqus mesh include), then fe_render_file to path; the template released. */
int fe_render_template(const char *dir, const char *rel, const struct aems_template_vars *v,
                       const char *path, int (*before)(void *user, aems_error *err), void *user,
                       aems_error *err);

/* `text` (a title or name from the user) made safe as a deck's title card or inside a
 * comment, the one sanitiser every writer uses (issue 12, X1): leading blanks, '*' and '$'
 * removed (a line starting with '*' is a keyword in LS-DYNA and Abaqus/CalculiX, '$' a
 * comment in LS-DYNA), control and non-ASCII bytes made spaces (a newline would end the
 * card), "--" made "-_" (it ends an XML comment), at most FE_SAFE_TEXT_MAX characters (an
 * LS-DYNA title card is 80 columns); "aems" if nothing is left. */
#define FE_SAFE_TEXT_MAX 78
void fe_safe_text(char *out, size_t size, const char *text);

/* The crash decks' provenance lines after the version line (issue 16, docs/fe-model.md
 * "Deck header"): `<c> aems-design: SOURCE` when the options name the design, and
 * `<c> aems-run: verdict: TEXT` when they carry aems run's verdict (its text, e.g. PASS); c is the
 * comment marker ("$" or "**"). Printable ASCII, at most 200 characters a line. Tools that
 * compare aems export's decks with aems run's ignore the lines that start `<c> aems-run:`. */
struct aems_export_options;
void fe_provenance(char *dst, size_t size, const char *c,
                   const struct aems_export_options *o);

#endif
