/* number.h — the one reading of a decimal number from text (issue 12, fresh attack): what
 * the design schema's `number` type allows, `[+-]digits[.digits][e[+-]digits]`, and nothing
 * strtod would also take (hexadecimal "0x10" read as 16, "inf", "nan", "1e", locale
 * forms). Every command-line value, sweep grid, layout and budget number goes through it. */
#ifndef AEMS_UTIL_NUMBER_H
#define AEMS_UTIL_NUMBER_H

/* Read the decimal number at s after any blanks (space, tab, CR, LF) into *out and set
 * *end past it. Returns 0, or -1 (nothing read, *end = s) when s does not start with a
 * decimal number or it is not finite in a double (1e400). A number below the smallest
 * double (1e-400) reads as 0 only if it is written as zero. */
int aems_decimal_parse(const char *s, double *out, const char **end);

#endif
