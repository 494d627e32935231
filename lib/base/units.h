/* Physical quantities on the command line and in text files: a number with an
 * optional unit suffix of its dimension ("250km/h", "5MPa"), converted to SI.
 * Used by the command-line parser and by the train file reader. */
#ifndef PV_UNITS_H
#define PV_UNITS_H

#include <stddef.h>

#include "pv_common.h"

typedef enum {
    PV_U_NONE,       /* dimensionless */
    PV_U_LENGTH,     /* m (also km, cm, mm) */
    PV_U_SPEED,      /* m/s (also km/h) */
    PV_U_FREQ,       /* Hz (also kHz) */
    PV_U_ANGFREQ,    /* rad/s (also Hz, converted by 2 pi) */
    PV_U_STRESS,     /* Pa (also kPa, MPa, GPa); moduli and pressures */
    PV_U_DENSITY,    /* kg/m^3 (also t/m^3, g/cm^3) */
    PV_U_FORCE,      /* N (also kN, MN) */
    PV_U_TIME,       /* s (also ms) */
    PV_U_WAVENUMBER, /* 1/m (also rad/m) */
    PV_U_VISCOUS,    /* N s/m^4 (b = eta / k) */
    PV_U_AREA,       /* m^2 (also cm^2) */
    PV_U_INERTIA     /* m^4 (also cm^4) */
} pv_unit;

/* Parses one number with an optional unit suffix of dimension u into SI. */
int pv_parse_quantity(const char *text, pv_unit u, double *out, pv_err *err);
const char *pv_unit_si(pv_unit u); /* "m/s", ... ; "" for none */
/* Length of the plain decimal number at the start of s ([+-]d[.d][e[+-]d]); 0 if none. */
size_t pv_number_span(const char *s);

/* The number reader of every text format: the command line and par= files,
 * train, site, timetable and band files, frame metadata (pvcat set=). It
 * reads a plain decimal [+-]d[.d][e[+-]d] at s and nothing else that strtod
 * would take: no hex float (0x98 is not 152), inf, nan(...) or leading
 * blank. Returns PV_DEC_OK with *out and *len (the characters read; what
 * follows is the caller's to check), PV_DEC_NONE when s does not start with
 * such a number or strtod would read more of it (0x98), PV_DEC_RANGE when it
 * is out of the range of a double (1e400) or below its normal range (1e-320:
 * strtod's ERANGE). */
enum { PV_DEC_OK = 0, PV_DEC_NONE = -1, PV_DEC_RANGE = -2 };
int pv_decimal_read(const char *s, double *out, size_t *len);
/* The whole of s is one such number: PV_DEC_OK, else PV_DEC_NONE (trailing
 * text too) or PV_DEC_RANGE. */
int pv_parse_decimal(const char *s, double *out);
/* The whole of s is [+-]digits in the range of a long: 0, else -1. */
int pv_parse_integer(const char *s, long *out);
/* The accepted suffixes of a dimension, "m/s, km/h", into buf. */
void pv_unit_alternatives(pv_unit u, char *buf, size_t len);

#endif
