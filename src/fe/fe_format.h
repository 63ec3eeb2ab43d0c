/* fe_format.h — fast fixed-width number formatting and a chunked output buffer for the deck
 * writers (internal to aems). Numbers are formatted without printf in the hot loops (nodes,
 * elements) so that large decks stream at disk speed; the output is deterministic. */
#ifndef AEMS_FE_FORMAT_H
#define AEMS_FE_FORMAT_H

#include <stddef.h>
#include <stdio.h>

#define FE_OB_SIZE (1u << 16)

typedef struct fe_out {
    FILE *fp;
    size_t n;
    int failed;               /* a write failed */
    char buf[FE_OB_SIZE];
} fe_out;

void fe_out_init(fe_out *o, FILE *fp);
/* Append len bytes. */
void fe_out_put(fe_out *o, const char *s, size_t len);
void fe_out_str(fe_out *o, const char *s);
/* Reserve room for `len` bytes and return where to write them; fe_out_commit(o, len) after. */
char *fe_out_reserve(fe_out *o, size_t len);
void fe_out_commit(fe_out *o, size_t len);
/* Write what is buffered to the FILE; returns 0, or -1 if any write failed. */
int fe_out_flush(fe_out *o);

/* `v` right-aligned in exactly `width` characters; returns 0, or -1 if it does not fit. */
int fe_fmt_int(char *dst, long v, int width);

/* A real right-aligned in exactly `width` characters with as many significant digits as fit
 * in width - 1 (always with a '.' or an exponent so every reader takes it as real; the
 * first column stays blank, so neighbouring fields never run together: --units si wrote
 * "0.3180000000." for ν = 0.3, Sy = 1.8e8 Pa). -1 if not finite. */
int fe_fmt_real(char *dst, double v, int width);

/* Fixed point with `decimals` digits after the point, right-aligned in `width`; -1 if it does
 * not fit. Fast (no printf). */
int fe_fmt_fixed(char *dst, double v, int decimals, int width);

/* Free-format integer: fe_fmt_int without the padding. Writes at most 20 bytes (no NUL) and
 * returns how many. */
size_t fe_put_int(char *dst, long v);

/* Free-format fixed point: fe_fmt_fixed without the padding and without trailing zeros (one
 * digit kept after the point), so round coordinates stay short. Writes at most 30 bytes (no
 * NUL) and returns how many; 0 if it does not fit. */
size_t fe_put_fixed(char *dst, double v, int dec);

/* Decimals of fe_fmt_fixed that fit any |v| <= maxabs in `width` (at most 10). */
int fe_fixed_decimals(double maxabs, int width);

/* Shortest-roundtrip-ish general real for free-format decks ("%.*g" with 10 digits). */
int fe_fmt_g(char *dst, size_t size, double v);

#endif
