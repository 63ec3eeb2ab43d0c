/* bench_export.c — writes a 10^6-shell model (the front-half vehicle at 1 mm) in each format
 * and prints MB/s, elements/s and peak RSS; then times meshio (Debian's python3-meshio)
 * writing the same mesh in Abaqus format and prints the ratio. Goal: >= 100 MB/s and
 * >= 10x meshio. Usage: build/bench/bench_export [ELEMENT_SIZE_M] [RUNS]. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "aems/pipeline.h"
#include "aems/export.h"
#include "aems/layout.h"
#include "aems/mesh.h"

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double file_mb(const char *path)
{
    struct stat st;
    return stat(path, &st) ? 0 : (double)st.st_size / 1e6;
}

static double peak_rss_mb(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_maxrss / 1024.0; /* Linux: kilobytes */
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    double size = argc > 1 ? atof(argv[1]) : 0.001;
    int runs = argc > 2 ? atoi(argv[2]) : 3;
    if (runs < 1 || runs > 20 || !(size > 0)) {
        fprintf(stderr, "usage: bench_export [ELEMENT_SIZE_M] [RUNS 1..20]\n");
        return 2;
    }
    aems_fe_input in;
    aems_layout l;
    aems_error err;
    aems_fe_input_default(&in);
    in.element_size_m = size;
    aems_mesh *m = NULL;
    if (aems_layout_builtin("front-half", &l, &err) || aems_mesh_build(&in, &l, &m, &err)) {
        fprintf(stderr, "bench_export: %s\n", err.message);
        return 1;
    }
    char dir[] = "/tmp/aems-bench-XXXXXX";
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    long ne = aems_mesh_element_count(m);
    printf("model: %ld shells, %ld nodes (element size %.4g m), %d runs, median\n", ne,
           aems_mesh_node_count(m), size, runs);
    printf("peak RSS after building the mesh: %.1f MB\n", peak_rss_mb());
    static const char *const fmt[] = {"lsdyna", "abaqus", "vtu"};
    char path[256], mesh_path[256];
    double abaqus_s = 0, abaqus_mb = 0;
    for (int f = 0; f < 3; f++) {
        double t[20], mb = 0;
        for (int r = 0; r < runs; r++) {
            double t0 = now_s();
            int rc;
            if (f == 0) {
                snprintf(path, sizeof path, "%s/%s", dir, AEMS_EXPORT_LSDYNA);
                rc = aems_export_lsdyna(m, path, NULL, &err);
                mb = file_mb(path);
            } else if (f == 1) {
                snprintf(path, sizeof path, "%s/%s", dir, AEMS_EXPORT_ABAQUS);
                snprintf(mesh_path, sizeof mesh_path, "%s/%s", dir, AEMS_EXPORT_ABAQUS_MESH);
                rc = aems_export_abaqus(m, path, AEMS_EXPORT_ABAQUS_MESH, NULL, &err);
                mb = file_mb(path) + file_mb(mesh_path);
            } else {
                snprintf(path, sizeof path, "%s/%s", dir, AEMS_EXPORT_VTU);
                rc = aems_export_vtu(m, path, NULL, &err);
                mb = file_mb(path);
            }
            t[r] = now_s() - t0;
            if (rc) {
                fprintf(stderr, "bench_export: %s\n", err.message);
                return 1;
            }
        }
        qsort(t, (size_t)runs, sizeof t[0], cmp_d);
        double med = t[runs / 2];
        printf("%-7s %8.1f MB in %6.3f s: %7.1f MB/s, %6.2f M elements/s, peak RSS %.1f MB\n",
               fmt[f], mb, med, mb / med, ne / med / 1e6, peak_rss_mb());
        if (f == 1)
            abaqus_s = med, abaqus_mb = mb;
    }
    /* meshio: read our mesh include (untimed), time meshio.write of the same mesh (nodes,
     * quads, node sets; its element sets are dropped: meshio 5.0 fails writing the sets it
     * read from set names). */
    char cmd[1024], out[256] = "";
    snprintf(cmd, sizeof cmd,
             "/usr/bin/python3 -c \"import time, meshio; m = meshio.read('%s', "
             "file_format='abaqus'); m.cell_sets = {}; t = time.perf_counter(); meshio.write('%s/meshio.inp', m, "
             "file_format='abaqus'); print(time.perf_counter() - t)\" 2>&1",
             mesh_path, dir);
    FILE *p = popen(cmd, "r");
    double meshio_s = 0;
    if (p && fgets(out, sizeof out, p))
        meshio_s = atof(out);
    if (p)
        pclose(p);
    snprintf(path, sizeof path, "%s/meshio.inp", dir);
    if (meshio_s > 0)
        printf("meshio  %8.1f MB in %6.3f s: %7.1f MB/s (Abaqus mesh only, one run); aems "
               "abaqus is %.1fx faster in time, %.1fx in MB/s\n", file_mb(path), meshio_s,
               file_mb(path) / meshio_s, meshio_s / abaqus_s,
               (abaqus_mb / abaqus_s) / (file_mb(path) / meshio_s));
    else
        printf("meshio: not measured (%s)\n", out[0] ? out : "python3-meshio missing?");
    static const char *const names[] = {AEMS_EXPORT_LSDYNA, AEMS_EXPORT_ABAQUS,
                                        AEMS_EXPORT_ABAQUS_MESH, AEMS_EXPORT_VTU, "meshio.inp"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        unlink(path);
    }
    rmdir(dir);
    aems_mesh_free(m);
    return 0;
}
