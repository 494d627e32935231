/* Numbers with unit suffixes ("250km/h", "5MPa", "30Hz") converted to SI.
 * Each dimension lists the suffixes it accepts; the first one is its SI unit. */
#include "units.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.283185307179586476925286766559

typedef struct {
    const char *suffix;
    double factor; /* SI value of one suffix unit */
} unit_alt;

typedef struct {
    const char *what; /* "a speed" */
    unit_alt alts[8];
} unit_dim;

static const unit_dim dims[] = {
    [PV_U_NONE] = {"dimensionless", {{"", 1}}},
    [PV_U_LENGTH] = {"a length", {{"m", 1}, {"km", 1e3}, {"cm", 1e-2}, {"mm", 1e-3}}},
    [PV_U_SPEED] = {"a speed", {{"m/s", 1}, {"km/h", 1 / 3.6}}},
    [PV_U_FREQ] = {"a frequency", {{"Hz", 1}, {"kHz", 1e3}}},
    [PV_U_ANGFREQ] = {"an angular frequency",
                      {{"rad/s", 1}, {"Hz", TWO_PI}, {"kHz", TWO_PI * 1e3}}},
    [PV_U_STRESS] = {"a stress or modulus",
                     {{"Pa", 1}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}, {"N/m^2", 1},
                      {"kN/m^2", 1e3}}},
    [PV_U_DENSITY] = {"a density", {{"kg/m^3", 1}, {"t/m^3", 1e3}, {"g/cm^3", 1e3}}},
    [PV_U_FORCE] = {"a force", {{"N", 1}, {"kN", 1e3}, {"MN", 1e6}}},
    [PV_U_TIME] = {"a time", {{"s", 1}, {"ms", 1e-3}}},
    [PV_U_WAVENUMBER] = {"a wavenumber", {{"1/m", 1}, {"rad/m", 1}}},
    [PV_U_VISCOUS] = {"a flow resistivity (eta/k)",
                      {{"N s/m^4", 1}, {"Ns/m^4", 1}, {"N*s/m^4", 1}, {"N.s/m^4", 1},
                       {"Pa s/m^2", 1}, {"kN s/m^4", 1e3}, {"MN s/m^4", 1e6}}},
    [PV_U_AREA] = {"an area", {{"m^2", 1}, {"cm^2", 1e-4}, {"mm^2", 1e-6}}},
    [PV_U_INERTIA] = {"a second moment of area", {{"m^4", 1}, {"cm^4", 1e-8}, {"mm^4", 1e-12}}},
};
#define NDIMS (sizeof dims / sizeof dims[0])

const char *pv_unit_si(pv_unit u)
{
    return (size_t)u < NDIMS ? dims[u].alts[0].suffix : "";
}

void pv_unit_alternatives(pv_unit u, char *buf, size_t len)
{
    size_t n = 0;
    buf[0] = '\0';
    if ((size_t)u >= NDIMS)
        return;
    for (int i = 0; i < 8 && dims[u].alts[i].suffix && n < len; i++)
        n += (size_t)snprintf(buf + n, len - n, "%s%s", i ? ", " : "", dims[u].alts[i].suffix);
}

/* Length of a plain decimal number at s: [+-]digits[.digits][e[+-]digits]. */
size_t pv_number_span(const char *s)
{
    size_t i = 0, digits = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    while (isdigit((unsigned char)s[i]))
        i++, digits++;
    if (s[i] == '.') {
        i++;
        while (isdigit((unsigned char)s[i]))
            i++, digits++;
    }
    if (!digits)
        return 0;
    if (s[i] == 'e' || s[i] == 'E') {
        size_t j = i + 1;
        if (s[j] == '+' || s[j] == '-')
            j++;
        if (isdigit((unsigned char)s[j])) {
            while (isdigit((unsigned char)s[j]))
                j++;
            i = j;
        }
    }
    return i;
}

int pv_decimal_read(const char *s, double *out, size_t *len)
{
    size_t n = pv_number_span(s);
    *len = n;
    if (n == 0)
        return PV_DEC_NONE;
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end != s + n) /* strtod read another syntax: 0x98, 0x1p4 */
        return PV_DEC_NONE;
    if (errno == ERANGE || !isfinite(v))
        return PV_DEC_RANGE;
    *out = v;
    return PV_DEC_OK;
}

int pv_parse_decimal(const char *s, double *out)
{
    size_t n;
    double v;
    int rc = pv_decimal_read(s, &v, &n);
    if (rc == PV_DEC_OK && s[n] != '\0')
        return PV_DEC_NONE;
    if (rc == PV_DEC_OK)
        *out = v;
    return rc;
}

int pv_parse_integer(const char *s, long *out)
{
    size_t i = s[0] == '+' || s[0] == '-';
    if (!isdigit((unsigned char)s[i]))
        return -1;
    while (isdigit((unsigned char)s[i]))
        i++;
    if (s[i] != '\0')
        return -1;
    errno = 0;
    long v = strtol(s, NULL, 10);
    if (errno == ERANGE)
        return -1;
    *out = v;
    return 0;
}

int pv_parse_quantity(const char *text, pv_unit u, double *out, pv_err *err)
{
    if ((size_t)u >= NDIMS)
        return pv_fail(err, PV_ERR_USAGE, "internal error: unknown unit dimension %d", (int)u);
    while (isspace((unsigned char)*text))
        text++;
    size_t n = pv_number_span(text);
    if (n == 0)
        return pv_fail(err, PV_ERR_USAGE, "'%s' is not a number", text);
    char num[64];
    if (n >= sizeof num)
        return pv_fail(err, PV_ERR_USAGE, "'%s' is too long for a number", text);
    memcpy(num, text, n);
    num[n] = '\0';
    double v;
    size_t read;
    int dec = pv_decimal_read(text, &v, &read);
    if (dec == PV_DEC_NONE)
        return pv_fail(err, PV_ERR_USAGE, "'%s' is not a decimal number (no hex, inf or nan)", text);
    if (dec == PV_DEC_RANGE)
        return pv_fail(err, PV_ERR_USAGE, "'%s' is out of the range of a double", num);

    const char *suffix = text + n;
    while (*suffix == ' ')
        suffix++;
    size_t sl = strlen(suffix);
    while (sl && isspace((unsigned char)suffix[sl - 1]))
        sl--;
    char sfx[32];
    if (sl >= sizeof sfx)
        return pv_fail(err, PV_ERR_USAGE, "'%s': unknown unit", text);
    memcpy(sfx, suffix, sl);
    sfx[sl] = '\0';

    const unit_dim *d = &dims[u];
    if (sfx[0] == '\0') { /* a plain number is in SI */
        *out = v;
        return 0;
    }
    for (int i = 0; i < 8 && d->alts[i].suffix; i++) {
        if (strcmp(sfx, d->alts[i].suffix) == 0) {
            /* in SI too: 1e308km is no more a number than 1e309, 1e-320mm no more than 0 */
            double si = v * d->alts[i].factor;
            if (!isfinite(si) || (si != 0 && fabs(si) < DBL_MIN) || (si == 0 && v != 0))
                return pv_fail(err, PV_ERR_USAGE, "'%s' is out of the range of a double in SI (%s)",
                               text, pv_unit_si(u));
            *out = si;
            return 0;
        }
    }
    /* Tell a unit of the wrong dimension from a typo. */
    char alts[128];
    pv_unit_alternatives(u, alts, sizeof alts);
    if (u == PV_U_NONE)
        return pv_fail(err, PV_ERR_USAGE, "unit '%s' given for a dimensionless number", sfx);
    for (size_t k = 1; k < NDIMS; k++)
        for (int i = 0; i < 8 && dims[k].alts[i].suffix; i++)
            if (strcmp(sfx, dims[k].alts[i].suffix) == 0)
                return pv_fail(err, PV_ERR_USAGE, "unit '%s' is not %s (use %s)", sfx, d->what,
                               alts);
    if (!isalpha((unsigned char)sfx[0]) && sfx[0] != '1')
        return pv_fail(err, PV_ERR_USAGE, "'%s' is not a number (trailing '%s')", text, sfx);
    return pv_fail(err, PV_ERR_USAGE, "unknown unit '%s' (%s takes %s)", sfx, d->what, alts);
}
