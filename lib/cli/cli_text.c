/* The text side of parameter tables: the --help page and the "key=value"
 * summary that tools record in history lines. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_priv.h"


/* Appends s to the growing summary. */
static int sum_put(char **s, size_t *len, size_t *cap, const char *piece)
{
    size_t n = strlen(piece);
    if (*len + n + 1 > *cap) {
        size_t c = (*cap + n + 1) * 2;
        char *ns = realloc(*s, c);
        if (!ns)
            return -1;
        *s = ns;
        *cap = c;
    }
    memcpy(*s + *len, piece, n + 1);
    *len += n;
    return 0;
}

/* Appends w to the summary: as it is, or in single quotes when it holds
 * blanks or shell characters (newlines become blanks). */
static int sum_word(char **s, size_t *len, size_t *cap, const char *w)
{
    if (*w && !strpbrk(w, " \t\n\r'\"\\$`;&|<>*?()"))
        return sum_put(s, len, cap, w);
    char *q = malloc(4 * strlen(w) + 3), *o = q;
    if (!q)
        return -1;
    *o++ = '\'';
    for (const char *c = w; *c; c++) {
        if (*c == '\'') {
            memcpy(o, "'\\''", 4);
            o += 4;
        } else {
            *o++ = (*c == '\n' || *c == '\r') ? ' ' : *c;
        }
    }
    *o++ = '\'';
    *o = '\0';
    int rc = sum_put(s, len, cap, q);
    free(q);
    return rc;
}

const char *pv_args_summary(const pv_args *a)
{
    pv_args *m = (pv_args *)a; /* the cache is not part of the observable state */
    free(m->summary);
    m->summary = NULL;
    char *s = NULL;
    size_t len = 0, cap = 0;
    int rc = sum_put(&s, &len, &cap, "");
    for (size_t i = 0; i < a->t->nparams && rc == 0; i++) {
        const pv_param *p = &a->t->params[i];
        const pval *v = &a->v[i];
        if (!v->have && !((p->type == PV_P_STRING || p->type == PV_P_FILE) && v->text))
            continue;
        char head[160], num[40];
        snprintf(head, sizeof head, "%s%s=", len ? " " : "", p->name);
        rc = sum_put(&s, &len, &cap, head);
        switch (p->type) {
        case PV_P_DOUBLE:
            pv_fmt_exact(num, sizeof num, v->d);
            rc |= sum_put(&s, &len, &cap, num);
            break;
        case PV_P_INT:
            snprintf(num, sizeof num, "%ld", v->l);
            rc |= sum_put(&s, &len, &cap, num);
            break;
        case PV_P_BOOL: rc |= sum_put(&s, &len, &cap, v->choice ? "y" : "n"); break;
        case PV_P_STRING:
        case PV_P_FILE:
        case PV_P_CHOICE: rc |= sum_word(&s, &len, &cap, v->text ? v->text : ""); break;
        case PV_P_LIST:
            for (size_t j = 0; j < v->nlist && rc == 0; j++) {
                num[0] = ',';
                pv_fmt_exact(num + 1, sizeof num - 1, v->list[j]);
                rc |= sum_put(&s, &len, &cap, j ? num : num + 1);
            }
            break;
        }
    }
    for (size_t i = 0; i < a->nfiles && rc == 0; i++) {
        if (len)
            rc |= sum_put(&s, &len, &cap, " ");
        rc |= sum_word(&s, &len, &cap, a->files[i]);
    }
    m->summary = s;
    return s ? s : "";
}

/* ---- help ---- */

const char *pv_param_type_name(const pv_param *p)
{
    switch (p->type) {
    case PV_P_INT: return "integer";
    case PV_P_STRING: return "text";
    case PV_P_FILE: return "file";
    case PV_P_CHOICE: return "choice";
    case PV_P_BOOL: return "y/n";
    case PV_P_LIST: return "list";
    default: return "";
    }
}

const char *pv_param_names_note(const pv_param *p)
{
    if (!p->choices)
        return NULL;
    return p->type == PV_P_FILE ? " (or a file)" : "";
}

void pv_usage(const pv_tool *t, FILE *fp)
{
    fprintf(fp, "%s - %s\n\nusage: %s\n", t->name, t->purpose ? t->purpose : "",
            t->synopsis ? t->synopsis : t->name);
    size_t wn = 4, wd = 7, wu = 4, wr = 5;
    for (size_t i = 0; i < t->nparams; i++) {
        const pv_param *p = &t->params[i];
        char r[80];
        pv_param_range_text(p, r, sizeof r);
        size_t dl = p->def ? strlen(p->def) : strlen("(required)");
        const char *u = p->unit != PV_U_NONE ? pv_unit_si(p->unit) : pv_param_type_name(p);
        wn = strlen(p->name) > wn ? strlen(p->name) : wn;
        wd = dl > wd ? dl : wd;
        wu = strlen(u) > wu ? strlen(u) : wu;
        wr = strlen(r) > wr ? strlen(r) : wr;
    }
    wd = wd > 24 ? 24 : wd;
    if (t->nparams) {
        fprintf(fp, "\nparameters (key=value; numbers may carry a unit suffix, held in SI):\n");
        fprintf(fp, "  %-*s  %-*s  %-*s  %-*s  %s\n", (int)wn, "name", (int)wd, "default",
                (int)wu, "unit", (int)wr, "range", "description");
        for (size_t i = 0; i < t->nparams; i++) {
            const pv_param *p = &t->params[i];
            char r[80];
            pv_param_range_text(p, r, sizeof r);
            const char *def = !p->def ? "(required)" : *p->def ? p->def : "-";
            const char *u = p->unit != PV_U_NONE ? pv_unit_si(p->unit) : pv_param_type_name(p);
            fprintf(fp, "  %-*s  %-*s  %-*s  %-*s  %s\n", (int)wn, p->name, (int)wd, def,
                    (int)wu, u, (int)wr, *r ? r : "-", p->doc ? p->doc : "");
        }
        int any = 0;
        for (size_t i = 0; i < t->nparams; i++) {
            const pv_param *p = &t->params[i];
            const char *note = pv_param_names_note(p);
            if (!note)
                continue;
            if (!any++)
                fprintf(fp, "\nchoices:\n");
            fprintf(fp, "  %s:", p->name);
            for (const char *c = p->choices; *c;) {
                size_t len = strcspn(c, "|");
                fprintf(fp, " %.*s", (int)len, c);
                c += len + (c[len] == '|');
            }
            fprintf(fp, "%s\n", note);
        }
        /* The accepted suffixes of each dimension used by this tool. */
        int used[32] = {0};
        any = 0;
        for (size_t i = 0; i < t->nparams; i++) {
            pv_unit u = t->params[i].unit;
            if (u == PV_U_NONE || (size_t)u >= 32 || used[u]++)
                continue;
            if (!any++)
                fprintf(fp, "\nunits:\n");
            char alts[160];
            pv_unit_alternatives(u, alts, sizeof alts);
            fprintf(fp, "  %-8s %s\n", pv_unit_si(u), alts);
        }
    }
    fprintf(fp, "\ncommon: par=FILE reads more key=value lines ('#' comments); later words "
                "override earlier ones;\n        -h, --help: this text; --version; --man: the manual page (roff);\n"
                "        --completion: a bash completion script\n");
    if (t->details)
        fprintf(fp, "\n%s\n", t->details);
    if (t->example)
        fprintf(fp, "\nexample:\n  %s\n", t->example);
}
