/* pipeline_builtin.c — the built-in case (aems_design_default, the paper's validation case)
 * as each stage's input, derived through the pipeline's own mappings so that no stage keeps
 * a second copy of the paper's numbers (issue 11). */
#include "aems/pipeline.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* one built-in design per thread (large) */
static const aems_design *builtin(void)
{
    static _Thread_local aems_design d;
    aems_design_default(&d);
    return &d;
}

void aems_lms_case_validation(aems_lms_case *c)
{
    *c = builtin()->lms;
}

void aems_material_paper_steel(aems_material *m)
{
    aems_column_input in;
    aems_pipeline_column_input(builtin(), NULL, &in);
    *m = in.material;
}

void aems_column_input_validation(aems_column_input *in)
{
    aems_pipeline_column_input(builtin(), NULL, in);
    in->fp_N[0] = in->fp_N[1] = NAN;
    memset(&in->gauge, 0, sizeof in->gauge); /* no gauge snapping */
    in->gauge.kind = AEMS_GAUGE_NONE;
    in->gauge.round = AEMS_ROUND_NEAREST;
    /* region 1 split as Table 5's walls 1.5 : 1.2 mm are, region 2 evenly */
    static const double share[4] = {5.0 / 9.0, 4.0 / 9.0, 0.5, 0.5};
    for (size_t i = 0; i < in->n_members && i < 4; i++) {
        in->members[i].t_given_m = 0.0;
        in->members[i].share = share[i];
    }
}

void aems_column_input_table5(aems_column_input *in)
{
    aems_column_input_validation(in);
    const aems_design *d = builtin();
    for (size_t i = 0; i < in->n_members && i < d->columns.n_members; i++)
        in->members[i].t_given_m = d->columns.members[i].t_m;
}

void aems_fe_input_default(aems_fe_input *in)
{
    /* the walls given by the design, snapped to its 0.05 mm gauge: Table 5's */
    if (aems_pipeline_fe_model(builtin(), in, NULL) != AEMS_OK)
        memset(in, 0, sizeof *in); /* cannot happen: tests/test_pipeline.c runs it */
}
