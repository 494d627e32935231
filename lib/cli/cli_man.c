/* The manual page of a tool, section 1, written from its pv_tool and
 * parameter table (cli.h), the same that parse the command line and print
 * -h: a parameter added to the table is in the page with no other edit. */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_priv.h"

/* Writes s as roff text: backslash, minus and quotes as the escapes that
 * copy back as ASCII; a line starting with '.' or '\'' kept as text. */
static void roff_n(FILE *fp, const char *s, size_t n)
{
    int bol = 1;
    for (const char *end = s + n; s && s < end; s++) {
        if (bol && (*s == '.' || *s == '\''))
            fputs("\\&", fp);
        bol = *s == '\n';
        switch (*s) {
        case '\\': fputs("\\e", fp); break;
        case '-': fputs("\\-", fp); break;
        case '\'': fputs("\\(aq", fp); break;
        case '`': fputs("\\(ga", fp); break;
        default: fputc(*s, fp);
        }
    }
}

static void roff(FILE *fp, const char *s)
{
    roff_n(fp, s, s ? strlen(s) : 0);
}

/* The text of a multi-line field as filled paragraphs: an empty line starts
 * a new one; lines are joined by the formatter. */
static void roff_paragraphs(FILE *fp, const char *s)
{
    fputs(".PP\n", fp);
    while (s && *s) {
        size_t n = strcspn(s, "\n");
        if (n == 0) {
            fputs(".PP\n", fp);
        } else {
            roff_n(fp, s, n);
            fputc('\n', fp);
        }
        s += n + (s[n] == '\n');
    }
}

static void roff_names(FILE *fp, const char *names)
{
    for (const char *c = names; *c;) {
        size_t len = strcspn(c, "|");
        fputs("\\fB", fp);
        roff_n(fp, c, len);
        fputs(c[len] ? "\\fR, " : "\\fR", fp);
        c += len + (c[len] == '|');
    }
}

static void man_head(const pv_tool *t, FILE *fp)
{
    fprintf(fp, ".\\\" %s(1), written by '%s --man' from its parameter table: do not edit.\n", t->name,
            t->name);
    fputs(".TH ", fp);
    for (const char *c = t->name; *c; c++)
        fputc(toupper((unsigned char)*c), fp);
    fprintf(fp, " 1 \"\" \"porovib %s\" \"porovib manual\"\n.SH NAME\n", PV_VERSION);
    roff(fp, t->name);
    fputs(" \\- ", fp);
    roff(fp, t->purpose);
    fputs("\n.SH SYNOPSIS\n.nf\n", fp);
    const char *syn = t->synopsis ? t->synopsis : t->name;
    size_t nl = strlen(t->name);
    if (strncmp(syn, t->name, nl) == 0) {
        fputs("\\fB", fp);
        roff(fp, t->name);
        fputs("\\fR", fp);
        syn += nl;
    }
    roff(fp, syn);
    fputs("\n.fi\n.SH DESCRIPTION\n", fp);
    roff_paragraphs(fp, t->details ? t->details : t->purpose);
}

/* One parameter: name=type, its doc, then default, range and names. */
static void man_param(const pv_param *p, FILE *fp)
{
    const char *type = p->unit != PV_U_NONE ? pv_unit_si(p->unit) : pv_param_type_name(p);
    fputs(".TP\n\\fB", fp);
    roff(fp, p->name);
    fputs("\\fR=\\fI", fp);
    roff(fp, *type ? type : "number");
    fputs("\\fR\n", fp);
    roff(fp, p->doc);
    fputs(".\n.br\n", fp);
    if (!p->def) {
        fputs("Required.", fp);
    } else if (!*p->def) {
        fputs("Default: unset.", fp);
    } else {
        fputs("Default: \\fB", fp);
        roff(fp, p->def);
        fputs("\\fR.", fp);
    }
    char r[80];
    pv_param_range_text(p, r, sizeof r);
    if (*r) {
        fputs(" Range: ", fp);
        roff(fp, r);
        if (p->unit != PV_U_NONE) {
            fputc(' ', fp);
            roff(fp, pv_unit_si(p->unit));
        }
        fputc('.', fp);
    }
    const char *note = pv_param_names_note(p);
    if (note) {
        fputs(p->type == PV_P_CHOICE ? " One of: " : p->type == PV_P_FILE ? " Presets: " : " Names: ", fp);
        roff_names(fp, p->choices);
        fputs(p->type == PV_P_FILE ? "; or a file.": ".", fp);
    }
    fputc('\n', fp);
}

static void man_params(const pv_tool *t, FILE *fp)
{
    fputs(".SH PARAMETERS\n.PP\nParameters are \\fIkey\\fR=\\fIvalue\\fR words, in any order; later words "
          "override earlier ones. Numbers may carry a unit suffix of their dimension (\\fBUNITS\\fR) and are "
          "held in SI; a list is comma-separated values or \\fIfirst\\fR:\\fIlast\\fR:\\fIcount\\fR.\n",
          fp);
    for (size_t i = 0; i < t->nparams; i++)
        man_param(&t->params[i], fp);
    int used[32] = {0}, any = 0;
    for (size_t i = 0; i < t->nparams; i++) {
        pv_unit u = t->params[i].unit;
        if (u == PV_U_NONE || (size_t)u >= 32 || used[u]++)
            continue;
        if (!any++)
            fputs(".SH UNITS\n.PP\nThe suffixes each dimension accepts; a number without one is in SI.\n", fp);
        char alts[160];
        pv_unit_alternatives(u, alts, sizeof alts);
        fputs(".TP\n\\fB", fp);
        roff(fp, pv_unit_si(u));
        fputs("\\fR\n", fp);
        roff(fp, alts);
        fputc('\n', fp);
    }
}

static void man_common(const pv_tool *t, FILE *fp)
{
    fputs(".SH COMMON OPTIONS\n.TP\n\\fBpar\\fR=\\fIFILE\\fR\nreads more \\fIkey\\fR=\\fIvalue\\fR words from "
          "FILE, blank-separated, one or more a line; \\(aq#\\(aq starts a comment, double quotes group "
          "blanks, par= nests 4 deep; an error names FILE:LINE.\n"
          ".TP\n\\fB\\-h\\fR, \\fB\\-\\-help\\fR\nthe usage, the parameters and an example, on standard output.\n"
          ".TP\n\\fB\\-\\-version\\fR\nthe version, which every history line also records.\n"
          ".TP\n\\fB\\-\\-man\\fR\nthis page, in roff (\\fBman \\-l\\fR renders it).\n"
          ".TP\n\\fB\\-\\-completion\\fR\na bash completion script for this tool.\n",
          fp);
    if (t->max_files > 0)
        fprintf(fp, ".PP\nA word without \\(aq=\\(aq is an input file (at most %d; standard input when none)%s.\n",
                t->max_files, t->reads_frames ? ", a frame stream (porovib(7)); a terminal is refused" : "");
}

static void man_examples(const pv_tool *t, FILE *fp)
{
    if (!t->example)
        return;
    fputs(".SH EXAMPLES\n.PP\n.RS 4\n.nf\n", fp);
    for (const char *s = t->example; *s;) {
        size_t n = strcspn(s, "\n"), lead = strspn(s, " \t");
        lead = lead < n ? lead : n;
        roff_n(fp, s + lead, n - lead);
        fputc('\n', fp);
        s += n + (s[n] == '\n');
    }
    fputs(".fi\n.RE\n", fp);
}

static void man_exit(FILE *fp)
{
    fprintf(fp, ".SH EXIT STATUS\n.PP\nA failure prints one line naming the tool and the parameter, file, "
                "line, frame or byte at fault on standard error; nothing half-written is passed on as good.\n"
                ".TP\n%d\nsuccess; also when the reader downstream closed the pipe (the tool ends quietly).\n"
                ".TP\n%d\na runtime failure: input/output, a numerical failure, a resource limit, out of memory.\n"
                ".TP\n%d\na usage error: a bad or unknown parameter, a value out of range, a terminal where a "
                "stream belongs.\n"
                ".TP\n%d\na format error: an input stream malformed, of the wrong kind or failing its checks.\n",
            PV_EXIT_OK, PV_EXIT_RUNTIME, PV_EXIT_USAGE, PV_EXIT_FORMAT);
}

static void man_files(const pv_tool *t, FILE *fp)
{
    fputs(".SH FILES\n", fp);
    for (size_t i = 0; i < t->nparams; i++) {
        const pv_param *p = &t->params[i];
        if (p->type != PV_P_FILE)
            continue;
        fputs(".TP\n\\fB", fp);
        roff(fp, p->name);
        fputs("\\fR=\\fIFILE\\fR\n", fp);
        roff(fp, p->doc);
        fputs(".\n", fp);
    }
    fputs(".TP\n\\fBpar\\fR=\\fIFILE\\fR\nmore parameters, as \\fBCOMMON OPTIONS\\fR says.\n.PP\nThe formats of "
          "these files (site, train, timetable, roughness band and par= files) and of the frame streams are "
          "summarised in \\fBporovib\\fR(7) and given in full in the source\\(aqs docs/ folder.\n",
          fp);
}

static int by_name(const void *a, const void *b)
{
    return strcmp((const char *)a, (const char *)b);
}

/* Adds to names (sorted later) every tool that s names: a word "pv" +
 * lower-case letters, not the page's own tool. */
static size_t add_named(const char *s, const char *self, char names[][32], size_t n, size_t max)
{
    for (const char *c = s; c && *c; c++) {
        if (strncmp(c, "pv", 2) || (c > s && (isalnum((unsigned char)c[-1]) || c[-1] == '_')))
            continue;
        size_t len = 2;
        while (islower((unsigned char)c[len]))
            len++;
        if (len == 2 || len >= 32 || c[len] == '_' || isdigit((unsigned char)c[len]))
            continue;
        char w[32];
        snprintf(w, sizeof w, "%.*s", (int)len, c);
        size_t j = 0;
        while (j < n && strcmp(names[j], w))
            j++;
        if (j == n && n < max && strcmp(w, self))
            snprintf(names[n++], 32, "%s", w);
    }
    return n;
}

/* The chain's stages and its inspector, which every page links. */
static const char pipeline[] = "pvkernel | pvcouple | pvload | pvifft | pvstat; pvinfo";

static void man_see_also(const pv_tool *t, FILE *fp)
{
    char names[64][32];
    size_t n = add_named(pipeline, t->name, names, 0, 64);
    n = add_named(t->synopsis, t->name, names, n, 64);
    n = add_named(t->details, t->name, names, n, 64);
    n = add_named(t->example, t->name, names, n, 64);
    for (size_t i = 0; i < t->nparams; i++)
        n = add_named(t->params[i].doc, t->name, names, n, 64);
    qsort(names, n, sizeof names[0], by_name);
    fputs(".SH SEE ALSO\n.PP\n\\fBporovib\\fR(7)", fp);
    for (size_t i = 0; i < n; i++)
        fprintf(fp, ", \\fB%s\\fR(1)", names[i]);
    fputs("\n", fp);
}

void pv_man_page(const pv_tool *t, FILE *fp)
{
    man_head(t, fp);
    man_params(t, fp);
    man_common(t, fp);
    man_examples(t, fp);
    man_exit(fp);
    man_files(t, fp);
    man_see_also(t, fp);
}
