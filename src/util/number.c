/* number.c — a decimal number read from text, the schema's grammar only (number.h). */
#include "number.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>

static int is_digit(char c)
{
    return c >= '0' && c <= '9';
}

/* Length of the decimal number at s (0: none): [+-]digits[.digits] or [+-].digits, then an
 * optional exponent e[+-]digits (an "e" without digits is not part of it). */
static size_t decimal_span(const char *s)
{
    size_t i = 0, digits = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    while (is_digit(s[i]))
        i++, digits++;
    if (s[i] == '.') {
        i++;
        while (is_digit(s[i]))
            i++, digits++;
    }
    if (digits == 0)
        return 0;
    if (s[i] == 'e' || s[i] == 'E') {
        size_t j = i + 1;
        if (s[j] == '+' || s[j] == '-')
            j++;
        if (is_digit(s[j])) {
            while (is_digit(s[j]))
                j++;
            i = j;
        }
    }
    return i;
}

int aems_decimal_parse(const char *s, double *out, const char **end)
{
    *end = s;
    const char *p = s;
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
        p++;
    size_t n = decimal_span(p);
    if (n == 0)
        return -1;
    char *stop;
    errno = 0;
    double v = strtod(p, &stop);
    if (stop != p + n || !isfinite(v) || (errno == ERANGE && fabs(v) > 1.0))
        return -1;
    *out = v;
    *end = p + n;
    return 0;
}
