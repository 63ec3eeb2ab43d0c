/* fe_testutil.c — helpers of the FE export tests (fe_testutil.h). */
#include "fe_testutil.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "aems/pipeline.h"
#include "aems/layout.h"

char *fe_test_tmpdir(void)
{
    char *d = strdup("/tmp/aems-fe-test-XXXXXX");
    if (d && !mkdtemp(d)) {
        free(d);
        return NULL;
    }
    return d;
}

void fe_test_rmdir(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    char path[4096];
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            unlink(path);
        }
    closedir(d);
    rmdir(dir);
}

char *fe_test_slurp(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    fclose(f);
    if (b) {
        b[n] = '\0';
        if (size)
            *size = (size_t)n;
    }
    return b;
}

int fe_test_write(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    int ok = fputs(text, f) >= 0;
    return fclose(f) == 0 && ok ? 0 : -1;
}

aems_mesh *fe_test_mesh(const char *layout, double size)
{
    aems_fe_input in;
    aems_layout l;
    aems_fe_input_default(&in);
    in.element_size_m = size;
    if (aems_layout_builtin(layout, &l, NULL))
        return NULL;
    if (!strcmp(layout, "single-column"))
        in.n_members = 1;
    if (!strcmp(layout, "front-half-mirrored"))
        for (size_t i = 0; i < in.n_members; i++)
            in.member[i].count = 2;
    aems_mesh *m = NULL;
    aems_mesh_build(&in, &l, &m, NULL);
    return m;
}
