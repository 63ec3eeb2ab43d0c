/* aems — member crush decks and the mesh study (issue 16 items 4 and 5, docs/fe-study.md).
 *
 * Member crush test (item 4), the component test of crash practice: per design member a
 * deck of its tube alone, meshed and written by the same mesher and LS-DYNA writer as the
 * full deck (same element size, material, section-force and rigid-wall output), crushed at
 * its region's closing speed (the crush check's V_j) by a rigid mass, the share of the
 * region's mass the member carries. `aems fe --members OUT` writes them, `aems fe OUT` reads
 * what the solver wrote for them back: the first force peak against P̄cr (eq. 17), the mean
 * crushing force against the crush model's Pm,dyn and the member's share of F̄s,j.
 *
 * Mesh study (item 5): the full validation deck at three element sizes (H/5 of the member
 * with the shortest fold half-wavelength, 2x and 4x that), each in its own folder, plus the
 * member crush decks at the finest size; `aems fe OUT` gives the region mean crush forces
 * and the energy split per size and the coarsest size from which a refinement changes them
 * by less than AEMS_MESH_STUDY_TOL.
 *
 * None of these decks has been run in a solver here (no OpenRadioss installed): the
 * read-back is tested on made-up results in LS-DYNA's ASCII layout. */
#ifndef AEMS_FE_STUDY_H
#define AEMS_FE_STUDY_H

#include <stddef.h>

#include "aems/error.h"
#include "aems/export.h"
#include "aems/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

#define AEMS_MEMBERS_MANIFEST "members.json"
#define AEMS_MESH_STUDY_MANIFEST "mesh_study.json"
#define AEMS_MESH_STUDY_SIZES 3
#define AEMS_MESH_STUDY_TOL 0.05

/* One member crush deck (its manifest entry). */
typedef struct aems_member_deck {
    char name[AEMS_NAME_MAX];
    char folder[2 * AEMS_NAME_MAX];  /* relative to OUT: "members/k1p" */
    int region;                      /* the member's region in the design (1|2) */
    long count;                      /* members of this name in the design */
    double closing_speed_m_per_s;    /* the crush check's V of its region */
    double region_mass_kg;           /* region 1: m1; region 2: m1 + m2 */
    double mass_share;               /* Pm,dyn / Σ n Pm,dyn of the region */
    double mass_kg;                  /* region_mass × share: the rigid mass behind the tube */
    double plate_kg;                 /* the rigid front plate (one element row of the tube) */
    double stroke_m;                 /* crush the deck runs to: the usable stroke, else 0.7 l */
    double t_end_s;                  /* (gap + stroke) / V */
    double element_size_m;
    double fold_half_wavelength_m;   /* H of the crush model */
    double pcr_N;                    /* P̄cr (eq. 17) at the gauge t */
    double pm_dynamic_N;             /* the crush model's Pm,dyn at V */
    double fs_region_N;              /* F̄s,j of the region's LMS spring */
    double fs_share_N;               /* F̄s,j × mass_share: the member's part of it */
    long nodes, elements;
} aems_member_deck;

typedef struct aems_member_decks {
    size_t n;
    aems_member_deck deck[AEMS_FE_MAX_MEMBERS];
} aems_member_decks;

/* One element size of the mesh study. */
typedef struct aems_mesh_study_size {
    char folder[32];                 /* "size-1" (finest) .. "size-3" */
    double element_size_m;
    long nodes, elements;
} aems_mesh_study_size;

typedef struct aems_mesh_study {
    double h_min_m;                  /* the shortest fold half-wavelength of the members */
    char h_member[AEMS_NAME_MAX];    /* its member */
    aems_mesh_study_size size[AEMS_MESH_STUDY_SIZES];
    aems_member_decks members;       /* at size-1's element size */
} aems_mesh_study;

/* Written by the pipeline's steps aems_pipeline_member_decks and aems_pipeline_mesh_study
 * (aems/pipeline.h). */

/* ---- reading back (aems fe OUT) ------------------------------------------------------- */

/* What the solver gave for one member crush deck. */
typedef struct aems_member_crush_fe {
    aems_member_deck deck;
    int has_results;                 /* a time history was found in its folder */
    char solver[32];
    double crush_max_m;              /* the tube's shortening (rear mass - front plate) */
    double peak_N;                   /* first force peak: the largest wall force while the
                                      * crush is below 2H (the first fold) */
    double crush_at_peak_m;
    double mean_N;                   /* (1/δmax) ∫ F dδ of the wall force over the crush */
    double section_mean_N;           /* the same of the section force (LS-DYNA secforc, with
                                      * matsum); NAN without */
    double peak_over_pcr, mean_over_pm, mean_over_fs_share;
} aems_member_crush_fe;

typedef struct aems_member_crush_set {
    size_t n, n_results;
    aems_member_crush_fe m[AEMS_FE_MAX_MEMBERS];
} aems_member_crush_set;

/* One size's results of the mesh study. */
typedef struct aems_mesh_study_fe {
    aems_mesh_study_size size;
    int has_results;
    double mean_force_N[2];          /* regions 1, 2: energy / max crush (aems fe) */
    double energy_share2;            /* region 2's share of the absorbed energy */
    double change_to_finer;          /* max relative change of the three to the next finer
                                      * size (NAN for the finest or without results) */
    double wall_s_per_ms;
} aems_mesh_study_fe;

typedef struct aems_mesh_study_set {
    int present;                     /* OUT/mesh_study.json was read */
    size_t n;
    aems_mesh_study_fe s[AEMS_MESH_STUDY_SIZES];
    double converged_size_m;         /* the coarsest size whose every refinement changes the
                                      * three by < AEMS_MESH_STUDY_TOL; NAN: none */
} aems_mesh_study_set;

/* Read OUT/members.json (ENOTFOUND without it) and each member folder's results. */
int aems_member_crush_read(const char *dir, aems_member_crush_set *s, aems_error *err);
/* The first peak and mean of a force-crush history (n samples, crush increasing or not):
 * peak = max F while crush < peak_window_m; mean = (1/δmax) ∫ F dδ over loading steps. */
void aems_member_crush_force(const double *crush_m, const double *force_N, size_t n,
                             double peak_window_m, double *peak_N, double *crush_at_peak_m,
                             double *mean_N, double *crush_max_m);
/* Read OUT/mesh_study.json (ENOTFOUND without it) and each size folder's results through
 * aems_fe_read_dir (writing each folder's own fe.json, fe_history.csv, fe_report.html). */
int aems_mesh_study_read(const char *dir, aems_mesh_study_set *s, aems_error *err);

/* OUT/fe.json ({"format": "aems-fe-study 1", "member_crush": [...], "mesh_study": {...}})
 * and OUT/fe_report.html (the tables),
 * atomically. Either set may be empty (n = 0, present = 0). */
int aems_fe_study_write(const char *dir, const aems_member_crush_set *mc,
                        const aems_mesh_study_set *ms, aems_error *err);

/* That fe_report.html page (*out malloc'ed). */
int aems_report_fe_study_html(const char *dir, const aems_member_crush_set *mc,
                              const aems_mesh_study_set *ms, char **out, size_t *len,
                              aems_error *err);

#ifdef __cplusplus
}
#endif
#endif
