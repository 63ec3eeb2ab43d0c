/* aems — the FE deck writers (docs/fe-model.md, README "FE decks (aems export)").
 *
 * Each writer streams the implicit mesh (mesh.h) through a template (template.h) into one
 * file written atomically (io.h): a failed export leaves any previous file untouched.
 * Units: the mesh input's unit system, or the format's default when AEMS_UNITS_DEFAULT
 * (LS-DYNA mm-ms-kg-kN-GPa, Abaqus mm-s-tonne-N-MPa, VTU SI).
 *
 * Files written by aems_export_all into DIR (the names are fixed, see AEMS_EXPORT_*):
 *   DIR/aems_crash.k          LS-DYNA / OpenRadioss keyword deck
 *   DIR/aems_crash.inp        Abaqus/Explicit deck; *INCLUDEs aems_crash_mesh.inp
 *   DIR/aems_crash_mesh.inp   *NODE (all nodes, one block), *ELEMENT TYPE=S4R, *NSET, *ELSET
 *                             only: the file to give meshio (no point masses in it)
 *   DIR/aems_model.vtu        VTK XML unstructured grid with cell data
 * The CalculiX verification decks are written by the calculix writer (another module). */
#ifndef AEMS_EXPORT_H
#define AEMS_EXPORT_H

#include <stdio.h>

#include "aems/error.h"
#include "aems/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

#define AEMS_EXPORT_LSDYNA "aems_crash.k"
#define AEMS_EXPORT_ABAQUS "aems_crash.inp"
#define AEMS_EXPORT_ABAQUS_MESH "aems_crash_mesh.inp"
#define AEMS_EXPORT_VTU "aems_model.vtu"
/* The crash decks' history output interval: t_end / 1000, but never more than this (0.1 ms:
 * 10 kHz, what a CFC 60 channel wants whatever t_end). */
#define AEMS_FE_HISTORY_DT_MAX_S 1e-4

/* Coulomb friction between the vehicle and the rigid wall, the same in the LS-DYNA and Abaqus
 * decks (issue 16: it was 0 in one, 0.2 in the other); also the members' self-contact. */
#define AEMS_FE_WALL_FRICTION 0.2

typedef struct aems_export_options {
    const char *templates_dir; /* NULL: the templates embedded in the library */
    /* --- additive fields (issue 16): the crash decks' provenance lines --- */
    const char *design_source; /* "$ aems-design: ..." (the design file, or "built-in"); NULL:
                                * no line */
    int has_verdict;           /* 1: aems run's verdict line "$ aems-run: verdict: TEXT", which
                                * aems export (no verdict computed) never writes */
    int verdict_pass;          /* for an empty text: PASS or FAIL */
    const char *verdict;       /* the verdict's text (aems_pipeline_result.verdict) */
} aems_export_options;

/* The unit system a format uses for this input ("lsdyna", "abaqus", "vtu"). */
aems_unit_system aems_export_units(const aems_fe_input *in, const char *format);

/* LS-DYNA keyword deck (templates/lsdyna/main.k) at `path`. */
int aems_export_lsdyna(const aems_mesh *m, const char *path, const aems_export_options *o,
                       aems_error *err);

/* Abaqus/Explicit deck (templates/abaqus/main.inp) at `path` and its mesh include beside it,
 * named `mesh_name` (a file name in the same folder, e.g. AEMS_EXPORT_ABAQUS_MESH). */
int aems_export_abaqus(const aems_mesh *m, const char *path, const char *mesh_name,
                       const aems_export_options *o, aems_error *err);

/* VTK XML .vtu at `path`, written with libxml2's xmlTextWriter. Points in the VTU unit
 * system; cell data: part_id, member_index (-1 bumper), region (0 bumper), thickness,
 * instance. The member names are listed, index by index, in an XML comment at the top. */
int aems_export_vtu(const aems_mesh *m, const char *path, const aems_export_options *o,
                    aems_error *err);

/* CalculiX ccx 2.20 verification decks (templates/calculix/axial.inp, mass.inp) into the
 * folder `dir`, in SI units: ccx_axial_<part label>.inp per member part (linear *STATIC,
 * ends held axially only), ccx_mass.inp (shell EVOL/EMAS and the lumped masses weighed by
 * gravity) and the manifest ccx_verify.json that `aems verify DIR` runs (aems/verify.h,
 * docs/calculix-verification.md). Each file is written atomically. */
int aems_export_calculix(const aems_mesh *m, const char *dir, const aems_export_options *o,
                         aems_error *err);

/* ---- the Abaqus-syntax mesh block, shared with the CalculiX verification decks ---------- */

typedef struct aems_inp_mesh_options {
    double length_scale;      /* SI m -> deck length unit (1e3 for mm) */
    const char *element_type; /* "S4R" (Abaqus crash), "S4" (CalculiX) */
    int with_ref_nodes;       /* 1: the reference nodes are in the *NODE block */
    int only_part;            /* 0: every part; else write only this part id (its nodes,
                               * a ring shared with the member in front included, and its
                               * elements) */
} aems_inp_mesh_options;

/* Write *NODE (one block), *ELEMENT (one block per part, ELSET=<label>), and the sets
 * documented in docs/fe-model.md: *ELSET per part and per region (REGION1, REGION2,
 * MEMBERS), *NSET <label>_FRONT / <label>_REAR (end rings of each member part),
 * ENGINE_TIE, BODY_TIE, BUMPER_TIE, and ENGINE_REF, BODY_REF, BUMPER_REF (when the
 * reference nodes are written). */
int aems_inp_write_mesh(FILE *out, const aems_mesh *m, const aems_inp_mesh_options *o,
                        aems_error *err);

#ifdef __cplusplus
}
#endif
#endif
