/* fe_listing.c — the OpenRadioss Starter and Engine listings (RUN_0000.out, RUN_0001.out),
 * as in ../shared/fe-results/validation-h20: the Starter's "N ERROR(S)" / "N WARNING(S)"
 * totals and its "WARNING ID :  343" blocks (the next line says what), its "ELAPSED
 * TIME...........=  4.43 s"; the Engine's "NORMAL TERMINATION", "TOTAL NUMBER OF CYCLES  :
 * 162625", "ELAPSED TIME     =   1856.00 s" and the cycle lines under "CYCLE    TIME ..."
 * (cycle, time, time step, element kind, element, energy error in %, ...). */
#include "aems/feresults.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void aems_fe_listing_init(aems_fe_listing *l)
{
    memset(l, 0, sizeof *l);
    l->starter_errors = l->starter_warnings = -1;
    l->starter_wall_s = l->engine_wall_s = NAN;
    l->cycles = -1;
    l->t_last = NAN;
    l->energy_error_last = NAN;
}

/* Lines of text one after the other. */
typedef struct lines {
    const char *p, *end;
} lines;

/* The next line (without its "\n" or "\r\n") as a NUL-ended string in buf, truncated to
 * size - 1 bytes; 0 at the end of the text (buf untouched). */
static int next_line(lines *ls, char *buf, size_t size)
{
    if (ls->p >= ls->end)
        return 0;
    const char *s = ls->p, *e = memchr(s, '\n', (size_t)(ls->end - s));
    if (!e)
        e = ls->end;
    size_t n = (size_t)(e - s);
    if (n && s[n - 1] == '\r')
        n--;
    ls->p = e < ls->end ? e + 1 : e;
    size_t k = n < size - 1 ? n : size - 1;
    memcpy(buf, s, k);
    buf[k] = '\0';
    return 1;
}

static void add_message(aems_fe_message *list, size_t *n, int id, const char *text)
{
    for (size_t i = 0; i < *n; i++)
        if (list[i].id == id) {
            list[i].count++;
            return;
        }
    if (*n == AEMS_FE_MSG_MAX)
        return;
    aems_fe_message *m = &list[(*n)++];
    m->id = id;
    m->count = 1;
    while (*text == ' ')
        text++;
    snprintf(m->text, sizeof m->text, "%s", text);
    size_t k = strlen(m->text);
    while (k && m->text[k - 1] == ' ')
        m->text[--k] = '\0';
}

/* "ELAPSED TIME" followed by dots or spaces, '=', a number and "s". */
static int elapsed(const char *line, double *out)
{
    const char *e = strstr(line, "ELAPSED TIME");
    if (!e)
        return 0;
    const char *eq = strchr(e, '=');
    if (!eq)
        return 0;
    char *stop;
    double v = strtod(eq + 1, &stop);
    if (stop == eq + 1)
        return 0;
    *out = v;
    return 1;
}

void aems_fe_listing_parse_starter(const char *text, size_t len, aems_fe_listing *l)
{
    lines ls = {text, text + len};
    char line[512];
    l->starter_found = 1;
    while (next_line(&ls, line, sizeof line)) {
        int count;
        char word[16];
        if (sscanf(line, " %d %15s", &count, word) == 2 && !strncmp(line, "      ", 6)) {
            if (!strcmp(word, "ERROR(S)"))
                l->starter_errors = count;
            else if (!strcmp(word, "WARNING(S)"))
                l->starter_warnings = count;
        }
        int id;
        int is_warn = sscanf(line, "WARNING ID : %d", &id) == 1;
        int is_err = !is_warn && sscanf(line, "ERROR ID : %d", &id) == 1;
        if (is_warn || is_err) {
            char what[512] = "";
            next_line(&ls, what, sizeof what);
            if (is_warn)
                add_message(l->warnings, &l->n_warnings, id, what);
            else
                add_message(l->errors, &l->n_errors, id, what);
        }
        double v;
        if (elapsed(line, &v))
            l->starter_wall_s = v;
        if (!l->version[0] && strstr(line, "OpenRadioss"))
            snprintf(l->version, sizeof l->version, "OpenRadioss");
    }
}

void aems_fe_listing_parse_engine(const char *text, size_t len, aems_fe_listing *l)
{
    lines ls = {text, text + len};
    char line[512];
    l->engine_found = 1;
    int in_cycles = 0;
    while (next_line(&ls, line, sizeof line)) {
        if (strstr(line, "NORMAL TERMINATION"))
            l->completed = 1;
        long cyc;
        const char *tc = strstr(line, "TOTAL NUMBER OF CYCLES");
        if (tc && sscanf(strchr(tc, ':') ? strchr(tc, ':') + 1 : "", "%ld", &cyc) == 1)
            l->cycles = cyc;
        double v;
        if (elapsed(line, &v))
            l->engine_wall_s = v;
        if (strstr(line, "CYCLE") && strstr(line, "TIME-STEP") && strstr(line, "ERROR")) {
            in_cycles = 1;
            continue;
        }
        if (in_cycles) {
            long c;
            double t, dt, errp;
            char kind[16];
            long elem;
            if (sscanf(line, "%ld %lf %lf %15s %ld %lf%%", &c, &t, &dt, kind, &elem, &errp) == 6 &&
                kind[0] >= 'A' && kind[0] <= 'Z') {
                l->t_last = t;
                l->energy_error_last = errp / 100.0;
            }
        }
        if (!l->version[0] && strstr(line, "OpenRadioss"))
            snprintf(l->version, sizeof l->version, "OpenRadioss");
    }
}
