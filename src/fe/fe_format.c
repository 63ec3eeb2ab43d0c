/* fe_format.c — number formatting and buffered output for the deck writers (fe_format.h). */
#include "fe_format.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

void fe_out_init(fe_out *o, FILE *fp)
{
    o->fp = fp;
    o->n = 0;
    o->failed = 0;
}

int fe_out_flush(fe_out *o)
{
    if (o->n && fwrite(o->buf, 1, o->n, o->fp) != o->n)
        o->failed = 1;
    o->n = 0;
    return o->failed ? -1 : 0;
}

void fe_out_put(fe_out *o, const char *s, size_t len)
{
    if (len > FE_OB_SIZE - o->n) {
        fe_out_flush(o);
        if (len > FE_OB_SIZE) {
            if (fwrite(s, 1, len, o->fp) != len)
                o->failed = 1;
            return;
        }
    }
    memcpy(o->buf + o->n, s, len);
    o->n += len;
}

void fe_out_str(fe_out *o, const char *s)
{
    fe_out_put(o, s, strlen(s));
}

char *fe_out_reserve(fe_out *o, size_t len)
{
    if (len > FE_OB_SIZE - o->n)
        fe_out_flush(o);
    return o->buf + o->n;
}

void fe_out_commit(fe_out *o, size_t len)
{
    o->n += len;
}

/* Right-align in `width` columns the n characters that tmp holds last-first (digits are
 * produced least significant first); -1 if they do not fit. */
static int put_reversed(char *dst, const char *tmp, int n, int width)
{
    if (n > width)
        return -1;
    int pad = width - n;
    memset(dst, ' ', (size_t)pad);
    for (int i = 0; i < n; i++)
        dst[pad + i] = tmp[n - 1 - i];
    return 0;
}

/* The whole part u (its digits, at least one, then '-' when neg) after the n characters that
 * tmp already holds last-first, all right-aligned in `width` (put_reversed). */
static int put_whole(char *dst, char *tmp, int n, uint64_t u, int neg, int width)
{
    do {
        tmp[n++] = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    if (neg)
        tmp[n++] = '-';
    return put_reversed(dst, tmp, n, width);
}

int fe_fmt_int(char *dst, long v, int width)
{
    char tmp[24];
    int neg = v < 0;
    unsigned long u = neg ? 0UL - (unsigned long)v : (unsigned long)v;
    return put_whole(dst, tmp, 0, u, neg, width);
}

int fe_fmt_real(char *dst, double v, int width)
{
    char tmp[64];
    if (!isfinite(v))
        return -1;
    if (v == 0) {
        memset(dst, ' ', (size_t)width);
        memcpy(dst + width - 3, "0.0", 3);
        return 0;
    }
    for (int p = width; p >= 1; p--) {
        int n = snprintf(tmp, sizeof tmp, "%.*g", p, v);
        if (!strpbrk(tmp, ".e")) { /* "100" -> "100.0", or "100." when tight */
            tmp[n++] = '.';
            if (n < width - 1)
                tmp[n++] = '0';
            tmp[n] = '\0';
        }
        if (n <= width - 1) { /* one blank column before the value */
            memset(dst, ' ', (size_t)(width - n));
            memcpy(dst + width - n, tmp, (size_t)n);
            return 0;
        }
    }
    return -1;
}

int fe_fixed_decimals(double maxabs, int width)
{
    int digits = 1;
    for (double p = 10; p <= maxabs + 0.5 && digits < 18; p *= 10)
        digits++;
    int d = width - 2 - digits - 1; /* sign, point, one spare column */
    return d > 10 ? 10 : d < 1 ? 1 : d;
}

int fe_fmt_fixed(char *dst, double v, int decimals, int width)
{
    static const double pow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10};
    if (!isfinite(v) || decimals < 1 || decimals > 10)
        return -1;
    double s = v * pow10[decimals];
    if (fabs(s) > 9e17)
        return -1;
    int64_t q = llround(s);
    int neg = q < 0;
    uint64_t u = neg ? (uint64_t)(-q) : (uint64_t)q;
    char tmp[32];
    int n = 0;
    for (int i = 0; i < decimals; i++) {
        tmp[n++] = (char)('0' + u % 10);
        u /= 10;
    }
    tmp[n++] = '.';
    return put_whole(dst, tmp, n, u, neg, width);
}

size_t fe_put_int(char *dst, long v)
{
    char tmp[24];
    fe_fmt_int(tmp, v, 20);
    size_t s = 0;
    while (tmp[s] == ' ')
        s++;
    memcpy(dst, tmp + s, 20 - s);
    return 20 - s;
}

size_t fe_put_fixed(char *dst, double v, int dec)
{
    char tmp[32];
    if (fe_fmt_fixed(tmp, v, dec, 30))
        return 0;
    size_t s = 0, e = 30;
    while (tmp[s] == ' ')
        s++;
    while (tmp[e - 1] == '0' && tmp[e - 2] != '.')
        e--;
    memcpy(dst, tmp + s, e - s);
    return e - s;
}

int fe_fmt_g(char *dst, size_t size, double v)
{
    int n = snprintf(dst, size, "%.10g", v == 0 ? 0.0 : v);
    if (n < 0 || (size_t)n >= size)
        return -1;
    if (!strpbrk(dst, ".e") && (size_t)n + 1 < size) {
        dst[n++] = '.';
        dst[n] = '\0';
    }
    return n;
}
