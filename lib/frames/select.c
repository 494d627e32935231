/* pvdump's select= terms against the axes of one frame (select.h). */
#include "select.h"
#include "units.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Which axis a term names: its label, else its 1-based number; -1 if none. */
static int find_axis(const pv_axis *ax, int naxes, const char *spec)
{
    for (int i = 0; i < naxes; i++)
        if (strcmp(ax[i].label, spec) == 0)
            return i;
    long k;
    if (pv_parse_integer(spec, &k) == 0 && k >= 1 && k <= naxes)
        return (int)k - 1;
    return -1;
}

/* Index of what along ax: a name, else a 0-based index; -1 if neither. */
static long find_index(const pv_axis *ax, const char *what)
{
    long j = pv_axis_find_label(ax, what);
    if (j >= 0)
        return j;
    if (pv_parse_integer(what, &j) != 0 || j < 0 || (size_t)j >= ax->n)
        return -1;
    return j;
}

static int no_index(const pv_axis *ax, int i, const char *what, pv_err *err)
{
    if (ax->n == 0)
        return pv_fail(err, PV_ERR_USAGE, "select: no '%s' on axis %d '%s' (the axis is empty)",
                       what, i + 1, ax->label);
    char names[256] = "";
    size_t n = 0;
    for (size_t k = 0; ax->labels && k < ax->n && n < sizeof names; k++)
        n += (size_t)snprintf(names + n, sizeof names - n, "%s%s", k ? ", " : "", ax->labels[k]);
    return pv_fail(err, PV_ERR_USAGE, "select: no '%s' on axis %d '%s' (%s%sindex 0..%zu)", what,
                   i + 1, ax->label, names, *names ? "; or " : "", ax->n - 1);
}

int pv_select_parse(const char *select, const pv_axis *ax, int naxes, uint64_t frame,
                    long *fixed, pv_err *err)
{
    for (int i = 0; i < naxes; i++)
        fixed[i] = -1;
    if (!select)
        return 0;
    char *copy = strdup(select);
    if (!copy)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    int rc = 0;
    char *save = NULL;
    for (char *term = strtok_r(copy, ",", &save); term && rc == 0;
         term = strtok_r(NULL, ",", &save)) {
        char *colon = strchr(term, ':');
        if (!colon) {
            rc = pv_fail(err, PV_ERR_USAGE, "select=%s: expected AXIS:NAME_OR_INDEX", select);
            break;
        }
        *colon = '\0';
        const char *what = colon + 1;
        int i = find_axis(ax, naxes, term);
        if (i < 0) {
            rc = pv_fail(err, PV_ERR_FORMAT, "frame %llu has no axis '%s' (select=%s)",
                         (unsigned long long)frame, term, select);
            break;
        }
        long j = find_index(&ax[i], what);
        if (j < 0)
            rc = no_index(&ax[i], i, what, err);
        else
            fixed[i] = j;
    }
    free(copy);
    return rc;
}
