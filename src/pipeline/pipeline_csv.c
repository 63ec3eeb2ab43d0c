/* pipeline_csv.c — lms_history.csv: the LMS time history, one row per sample (output
 * interval plus every event), a header with units, numbers in a fixed %.10g format. */
#include "pipeline_internal.h"

#include <stdio.h>
#include <stdlib.h>

int aems_pipeline_history_csv(const aems_pipeline_result *r, char **out, size_t *len)
{
    char *buf = NULL;
    size_t n = 0;
    FILE *fp = open_memstream(&buf, &n);
    if (!fp)
        return -1;
    fprintf(fp, "t_s,x1_m,x2_m,v1_m_per_s,v2_m_per_s,a1_m_per_s2,a2_m_per_s2,decel1_g,"
                "d1_m,d2_m,f1_N,f2_N,ke_J,work1_J,work2_J,stored1_J,stored2_J,mode1,mode2,"
                "event\n");
    for (size_t i = 0; i < r->lms.n_history; i++) {
        const aems_lms_sample *s = &r->lms.history[i];
        fprintf(fp, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                    "%.10g,%.10g,%.10g,%.10g,%.10g,%s,%s,%d\n",
                s->t_s, s->x1_m, s->x2_m, s->v1_m_per_s, s->v2_m_per_s, s->a1_m_per_s2,
                s->a2_m_per_s2, -s->a1_m_per_s2 / AEMS_G_M_PER_S2 + 0.0, s->x1_m - s->x2_m, s->x2_m,
                s->f_N[0], s->f_N[1], s->ke_J, s->work_J[0], s->work_J[1], s->stored_J[0],
                s->stored_J[1], aems_spring_mode_name(s->mode[0]),
                aems_spring_mode_name(s->mode[1]), s->is_event);
    }
    if (fclose(fp) != 0) {
        free(buf);
        return -1;
    }
    *out = buf;
    *len = n;
    return 0;
}
