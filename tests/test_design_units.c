/* test_design_units.c — unit conversion of the design file: hand-checked factors, exact
 * decimal conversions, and the schema's unit enumerations equal to the converter's table
 * (so no unit is accepted by one and refused by the other). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include <libxml/parser.h>
#include <libxml/tree.h>

#include "design_units.h"
#include "embedded.h"

static void test_factors(void **state)
{
    (void)state;
    double v;
    assert_int_equal(aems_unit_to_si(AEMS_DIM_SPEED, "km/h", 36.0, &v), 0);
    assert_true(v == 10.0);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_LENGTH, "mm", 90.0, &v), 0);
    assert_true(v == 0.09); /* exactly the literal: division, not multiplication by 1e-3 */
    assert_int_equal(aems_unit_to_si(AEMS_DIM_LENGTH, "mm", 1.5, &v), 0);
    assert_true(v == 1.5e-3);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_STRESS, "GPa", 210.0, &v), 0);
    assert_true(v == 210e9);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_STRESS, "N/mm2", 180.0, &v), 0);
    assert_true(v == 180e6);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_MASS, "t", 0.82, &v), 0);
    assert_true(fabs(v - 820.0) < 1e-12);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_DENSITY, "t/mm3", 7.85e-9, &v), 0);
    assert_true(fabs(v - 7850.0) < 1e-9);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_ACCEL, "g", 30.0, &v), 0);
    assert_true(fabs(v - 294.3) < 1e-12);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_RATIO, "%", 5.0, &v), 0);
    assert_true(v == 0.05);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_RATIO, NULL, 0.25, &v), 0);
    assert_true(v == 0.25);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_RATE, "1/ms", 6.844, &v), 0);
    assert_true(v == 6844.0);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_RATE, NULL, 6844.0, &v), -1);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_TIME, "ms", 0.1, &v), 0);
    assert_true(v == 1e-4);
    /* unknown or dimension-crossing units are refused */
    assert_int_equal(aems_unit_to_si(AEMS_DIM_SPEED, "mph", 1.0, &v), -1);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_LENGTH, "kg", 1.0, &v), -1);
    assert_int_equal(aems_unit_to_si(AEMS_DIM_LENGTH, NULL, 1.0, &v), -1);
    assert_true(aems_unit_factor(AEMS_DIM_MASS, "g") == 1e-3);
}

/* every <xs:simpleType name="...Unit"> of the schema lists exactly the converter's units */
static void test_schema_matches_table(void **state)
{
    (void)state;
    static const struct { const char *type; aems_dim dim; } map[] = {
        {"lengthUnit", AEMS_DIM_LENGTH}, {"massUnit", AEMS_DIM_MASS},
        {"speedUnit", AEMS_DIM_SPEED}, {"timeUnit", AEMS_DIM_TIME},
        {"stressUnit", AEMS_DIM_STRESS}, {"densityUnit", AEMS_DIM_DENSITY},
        {"accelerationUnit", AEMS_DIM_ACCEL}, {"ratioUnit", AEMS_DIM_RATIO},
        {"rateUnit", AEMS_DIM_RATE}};
    const aems_embedded_file *f = aems_embedded_find("schema/aems-design.xsd");
    assert_non_null(f);
    xmlDocPtr doc = xmlReadMemory((const char *)f->data, (int)f->size, "xsd", NULL, XML_PARSE_NONET);
    assert_non_null(doc);
    int seen = 0;
    for (xmlNodePtr t = xmlDocGetRootElement(doc)->children; t; t = t->next) {
        if (t->type != XML_ELEMENT_NODE || strcmp((const char *)t->name, "simpleType"))
            continue;
        xmlChar *name = xmlGetProp(t, (const xmlChar *)"name");
        int k = -1;
        for (int i = 0; i < (int)(sizeof map / sizeof map[0]); i++)
            if (name && !strcmp((const char *)name, map[i].type))
                k = i;
        xmlFree(name);
        if (k < 0)
            continue;
        seen++;
        int n = 0;
        for (xmlNodePtr r = t->children; r; r = r->next)
            for (xmlNodePtr e = r->children; e; e = e->next) {
                if (e->type != XML_ELEMENT_NODE || strcmp((const char *)e->name, "enumeration"))
                    continue;
                xmlChar *v = xmlGetProp(e, (const xmlChar *)"value");
                if (aems_unit_factor(map[k].dim, (const char *)v) == 0.0)
                    fail_msg("schema unit '%s' of %s unknown to the converter", v, map[k].type);
                xmlFree(v);
                n++;
            }
        const char *names[32];
        assert_int_equal(n, aems_dim_units(map[k].dim, names, 32));
    }
    xmlFreeDoc(doc);
    assert_int_equal(seen, (int)(sizeof map / sizeof map[0]));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_factors),
        cmocka_unit_test(test_schema_matches_table),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
