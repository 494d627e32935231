/* Frame index sets ("0,2,5-9") for tools that pick frames from a stream. */
#include "frameset.h"

#include <ctype.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>

static int parse_index(const char **p, uint64_t *out)
{
    if (!isdigit((unsigned char)**p))
        return -1;
    char *end;
    errno = 0;
    unsigned long long v = strtoull(*p, &end, 10);
    if (errno == ERANGE)
        return -1;
    *out = v;
    *p = end;
    return 0;
}

int pv_frameset_parse(pv_frameset *s, const char *text, pv_err *err)
{
    memset(s, 0, sizeof *s);
    if (!text || !*text)
        return 0;
    const char *p = text;
    for (;;) {
        if (s->n == PV_FRAMESET_MAX)
            return pv_fail(err, PV_ERR_USAGE, "frames=%s: more than %d ranges", text,
                           PV_FRAMESET_MAX);
        uint64_t lo, hi;
        if (parse_index(&p, &lo) != 0)
            return pv_fail(err, PV_ERR_USAGE,
                           "frames=%s: expected a frame index (0-based) at '%s'", text, p);
        hi = lo;
        if (*p == '-') {
            p++;
            if (*p == ',' || *p == '\0')
                hi = UINT64_MAX;
            else if (parse_index(&p, &hi) != 0 || hi < lo)
                return pv_fail(err, PV_ERR_USAGE, "frames=%s: bad range ending at '%s'", text,
                               p);
        }
        s->lo[s->n] = lo;
        s->hi[s->n] = hi;
        s->n++;
        if (*p == '\0')
            return 0;
        if (*p != ',')
            return pv_fail(err, PV_ERR_USAGE, "frames=%s: unexpected '%s'", text, p);
        p++;
    }
}

int pv_frameset_has(const pv_frameset *s, uint64_t index)
{
    if (s->n == 0)
        return 1;
    for (size_t i = 0; i < s->n; i++)
        if (index >= s->lo[i] && index <= s->hi[i])
            return 1;
    return 0;
}

int pv_frameset_done(const pv_frameset *s, uint64_t index)
{
    if (s->n == 0)
        return 0;
    for (size_t i = 0; i < s->n; i++)
        if (s->hi[i] >= index)
            return 0;
    return 1;
}
