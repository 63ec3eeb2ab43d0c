/* lms_csv.c — the LMS time history as CSV (include/aems/lms.h): the one writer of
 * lms_history.csv and of `aems lms --csv`, so that both files have the same columns. */
#include "aems/lms.h"

#include <stdio.h>

void aems_lms_history_write_csv_header(FILE *fp)
{
    fprintf(fp, "t_s,x1_m,x2_m,v1_m_per_s,v2_m_per_s,a1_m_per_s2,a2_m_per_s2,decel1_g,"
                "d1_m,d2_m,f1_N,f2_N,ke_J,work1_J,work2_J,stored1_J,stored2_J,mode1,mode2,"
                "event\n");
}

/* decel1_g is -a1/g (+ 0.0: no "-0"), d1 = x1 - x2, d2 = x2. */
void aems_lms_history_write_csv_row(FILE *fp, const aems_lms_sample *s)
{
    fprintf(fp, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                "%.10g,%.10g,%.10g,%.10g,%.10g,%s,%s,%d\n",
            s->t_s, s->x1_m, s->x2_m, s->v1_m_per_s, s->v2_m_per_s, s->a1_m_per_s2,
            s->a2_m_per_s2, -s->a1_m_per_s2 / AEMS_G_M_PER_S2 + 0.0, s->x1_m - s->x2_m, s->x2_m,
            s->f_N[0], s->f_N[1], s->ke_J, s->work_J[0], s->work_J[1], s->stored_J[0],
            s->stored_J[1], aems_spring_mode_name(s->mode[0]), aems_spring_mode_name(s->mode[1]),
            s->is_event);
}

/* The header, then one row per history sample. */
int aems_lms_history_write_csv(const aems_lms_result *r, FILE *fp, aems_error *err)
{
    aems_lms_history_write_csv_header(fp);
    for (size_t i = 0; i < r->n_history; i++)
        aems_lms_history_write_csv_row(fp, &r->history[i]);
    if (ferror(fp))
        return aems_error_set(err, AEMS_EIO, "LMS history CSV: write failed");
    return AEMS_OK;
}
