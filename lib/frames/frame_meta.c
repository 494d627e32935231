/* Frame metadata: an ordered list of key=value pairs, validated on entry so
 * that whatever is in a pv_meta can always be written and read back. */
#include "frame.h"
#include "frame_priv.h"
#include "units.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

int pv_meta_valid_key(const char *key)
{
    if (!key || !*key)
        return 0;
    for (const char *c = key; *c; c++) {
        unsigned char u = (unsigned char)*c;
        int ok = (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || (u >= '0' && u <= '9') ||
                 u == '_' || u == '.' || u == ':' || u == '-';
        if (!ok)
            return 0;
    }
    return 1;
}

/* Length of the valid UTF-8 sequence at s (at most n bytes), 0 if invalid.
 * Overlong forms, surrogates and code points above U+10FFFF are invalid. */
size_t pv_utf8_seq(const unsigned char *s, size_t n)
{
    unsigned c = s[0];
    size_t len;
    unsigned cp;
    if (c < 0x80)
        return 1;
    if (c >= 0xC2 && c <= 0xDF) {
        len = 2;
        cp = c & 0x1F;
    } else if (c >= 0xE0 && c <= 0xEF) {
        len = 3;
        cp = c & 0x0F;
    } else if (c >= 0xF0 && c <= 0xF4) {
        len = 4;
        cp = c & 0x07;
    } else {
        return 0;
    }
    if (n < len)
        return 0;
    for (size_t i = 1; i < len; i++) {
        if ((s[i] & 0xC0) != 0x80)
            return 0;
        cp = (cp << 6) | (s[i] & 0x3F);
    }
    if ((len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
        (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    return len;
}

int pv_meta_value_ok_n(const char *val, size_t n)
{
    const unsigned char *s = (const unsigned char *)val;
    size_t i = 0;
    while (i < n) {
        if (s[i] < 0x20 && s[i] != '\t')
            return 0;
        if (s[i] == 0x7F)
            return 0;
        size_t len = pv_utf8_seq(s + i, n - i);
        if (!len)
            return 0;
        i += len;
    }
    return 1;
}

int pv_meta_valid_value(const char *val)
{
    return val && pv_meta_value_ok_n(val, strlen(val));
}

static char *vformat(const char *fmt, va_list ap)
{
    va_list ap2;
    va_copy(ap2, ap);
    int n = vsnprintf(NULL, 0, fmt, ap2);
    va_end(ap2);
    if (n < 0)
        return NULL;
    char *s = malloc((size_t)n + 1);
    if (s)
        vsnprintf(s, (size_t)n + 1, fmt, ap);
    return s;
}

static int meta_append(pv_meta *m, char *key, char *val)
{
    if (m->n == m->cap) {
        size_t cap = m->cap ? 2 * m->cap : 16;
        pv_kv *kv = realloc(m->kv, cap * sizeof *kv);
        if (!kv)
            return -1;
        m->kv = kv;
        m->cap = cap;
    }
    m->kv[m->n].key = key;
    m->kv[m->n].val = val;
    m->n++;
    return 0;
}

void pv_meta_mark_failed(pv_meta *m, const char *key)
{
    if (m->failed)
        return;
    m->failed = 1;
    snprintf(m->failed_key, sizeof m->failed_key, "%s", key ? key : "?");
}

/* Takes ownership of val; replace: overwrite the first entry with that key. */
static int meta_put(pv_meta *m, const char *key, char *val, int replace)
{
    if (!val || !pv_meta_valid_key(key) || !pv_meta_valid_value(val)) {
        free(val);
        pv_meta_mark_failed(m, key);
        return -1;
    }
    if (replace) {
        for (size_t i = 0; i < m->n; i++) {
            if (strcmp(m->kv[i].key, key) == 0) {
                free(m->kv[i].val);
                m->kv[i].val = val;
                return 0;
            }
        }
    }
    char *k = strdup(key);
    if (!k || meta_append(m, k, val) != 0) {
        free(k);
        free(val);
        pv_meta_mark_failed(m, key);
        return -1;
    }
    return 0;
}

int pv_meta_set(pv_meta *m, const char *key, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *val = vformat(fmt, ap);
    va_end(ap);
    return meta_put(m, key, val, 1);
}

int pv_meta_add(pv_meta *m, const char *key, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *val = vformat(fmt, ap);
    va_end(ap);
    return meta_put(m, key, val, 0);
}

const char *pv_meta_get(const pv_meta *m, const char *key)
{
    for (size_t i = 0; i < m->n; i++)
        if (strcmp(m->kv[i].key, key) == 0)
            return m->kv[i].val;
    return NULL;
}

int pv_meta_get_double(const pv_meta *m, const char *key, double *out)
{
    const char *s = pv_meta_get(m, key);
    if (!s || !*s)
        return -1;
    double v;
    if (pv_parse_decimal(s, &v) != PV_DEC_OK)
        return -1;
    *out = v;
    return 0;
}

int pv_meta_get_long(const pv_meta *m, const char *key, long *out)
{
    const char *s = pv_meta_get(m, key);
    if (!s || !*s)
        return -1;
    long v;
    if (pv_parse_integer(s, &v) != 0)
        return -1;
    *out = v;
    return 0;
}

int pv_meta_copy(pv_meta *dst, const pv_meta *src)
{
    if (src->failed)
        pv_meta_mark_failed(dst, src->failed_key);
    for (size_t i = 0; i < src->n; i++)
        if (pv_meta_add(dst, src->kv[i].key, "%s", src->kv[i].val) != 0)
            return -1;
    return 0;
}

int pv_meta_del(pv_meta *m, const char *key)
{
    size_t j = 0;
    int removed = 0;
    for (size_t i = 0; i < m->n; i++) {
        if (strcmp(m->kv[i].key, key) == 0) {
            free(m->kv[i].key);
            free(m->kv[i].val);
            removed++;
        } else {
            m->kv[j++] = m->kv[i];
        }
    }
    m->n = j;
    return removed;
}

void pv_meta_free(pv_meta *m)
{
    for (size_t i = 0; i < m->n; i++) {
        free(m->kv[i].key);
        free(m->kv[i].val);
    }
    free(m->kv);
    m->kv = NULL;
    m->n = m->cap = 0;
    m->failed = 0;
    m->failed_key[0] = '\0';
}

/* ---- wire form ---- */

int pv_meta_encode(const pv_meta *m, char **text, size_t *len)
{
    size_t n = 0;
    for (size_t i = 0; i < m->n; i++) {
        if (!pv_meta_valid_key(m->kv[i].key) || !pv_meta_valid_value(m->kv[i].val))
            return -1;
        n += strlen(m->kv[i].key) + strlen(m->kv[i].val) + 2;
    }
    char *s = malloc(n + 1);
    if (!s)
        return -1;
    char *p = s;
    for (size_t i = 0; i < m->n; i++)
        p += sprintf(p, "%s=%s\n", m->kv[i].key, m->kv[i].val);
    *text = s;
    *len = n;
    return 0;
}

int pv_meta_decode(pv_meta *m, const char *text, size_t len, char *why, size_t whylen)
{
    size_t pos = 0, line = 1;
    while (pos < len) {
        const char *start = text + pos;
        const char *nl = memchr(start, '\n', len - pos);
        if (!nl) {
            snprintf(why, whylen, "metadata line %zu (byte %zu) does not end with a newline",
                     line, pos);
            return -1;
        }
        size_t n = (size_t)(nl - start);
        const char *eq = memchr(start, '=', n);
        if (memchr(start, '\0', n)) {
            snprintf(why, whylen, "metadata line %zu (byte %zu) contains a NUL byte", line, pos);
            return -1;
        }
        if (!eq) {
            snprintf(why, whylen, "metadata line %zu (byte %zu) is not key=value", line, pos);
            return -1;
        }
        size_t klen = (size_t)(eq - start), vlen = n - klen - 1;
        char *key = strndup(start, klen);
        char *val = strndup(eq + 1, vlen);
        if (!key || !val) {
            free(key);
            free(val);
            snprintf(why, whylen, "out of memory reading metadata");
            return -1;
        }
        if (!pv_meta_valid_key(key) || !pv_meta_value_ok_n(val, vlen)) {
            snprintf(why, whylen, "metadata line %zu (byte %zu) has an invalid %s", line, pos,
                     pv_meta_valid_key(key) ? "value (control character or bad UTF-8)"
                                            : "key (allowed: A-Z a-z 0-9 _ . : -)");
            free(key);
            free(val);
            return -1;
        }
        if (meta_append(m, key, val) != 0) {
            free(key);
            free(val);
            snprintf(why, whylen, "out of memory reading metadata");
            return -1;
        }
        pos += n + 1;
        line++;
    }
    return 0;
}
