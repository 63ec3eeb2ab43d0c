/* utf8.h — one UTF-8 sequence check, shared by the message escaper (error.c) and the design
 * loader's one-line cleaner. */
#ifndef AEMS_UTIL_UTF8_H
#define AEMS_UTIL_UTF8_H

#include <stddef.h>

/* The length (1..4) of the valid UTF-8 sequence at p, or 0 when p does not start one (an
 * overlong 2-byte form, a code point above U+10FFFF, a missing continuation byte). */
size_t aems_utf8_len(const unsigned char *p);

#endif
