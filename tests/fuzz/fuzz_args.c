/* libFuzzer target: key=value words and par= files (pv_args_parse) on a
 * parameter table with every parameter type and every unit dimension.
 *
 * The input is the command line, one word per line, then optionally a NUL
 * byte and the text of a par= file. That text is written to a temporary
 * file, and "par=@" (in a word or in the file) names it, so that par=
 * files, nested ones and one that includes itself are parsed as the tools
 * parse them. Inputs that name any other par= file with a '/' in its path
 * are not parsed (-1), so that the fuzzer cannot make the parser read a
 * terminal or a FIFO such as /dev/stdin; files in the current directory
 * can be named.
 *
 * What is accepted must be in range and finite, and the summary that tools
 * record in history lines (pv_args_summary) must parse back, as shell
 * words, to the same values. pv_fuzz_args returns the number of input files
 * when the words are accepted, -1 when refused. Built by tests/fuzz/run.sh;
 * the replay test runs tests/fuzz/corpus/args through it in `make check`. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "fuzz_util.h"

static const pv_param args_params[] = {
    {"n", PV_P_INT, "8", PV_U_NONE, 1, 1 << 24, NULL, "an integer in a range"},
    {"seed", PV_P_INT, "", PV_U_NONE, 1, 0, NULL, "an unchecked integer"},
    {"ratio", PV_P_DOUBLE, "0.5", PV_U_NONE, 0, 1, NULL, "dimensionless"},
    {"z", PV_P_DOUBLE, "1", PV_U_LENGTH, -100, 100, NULL, "length"},
    {"speed", PV_P_DOUBLE, "70km/h", PV_U_SPEED, 0, 300, NULL, "speed"},
    {"fmax", PV_P_DOUBLE, "30", PV_U_FREQ, 0, INFINITY, NULL, "frequency"},
    {"omega", PV_P_DOUBLE, "0", PV_U_ANGFREQ, -INFINITY, INFINITY, NULL, "angular frequency"},
    {"E", PV_P_DOUBLE, "", PV_U_STRESS, 1, 0, NULL, "modulus, unchecked"},
    {"rho", PV_P_DOUBLE, "1800", PV_U_DENSITY, 1, 1e5, NULL, "density"},
    {"force", PV_P_DOUBLE, "", PV_U_FORCE, 0, 1e9, NULL, "force"},
    {"T", PV_P_DOUBLE, "", PV_U_TIME, 0, INFINITY, NULL, "time"},
    {"q", PV_P_DOUBLE, "", PV_U_WAVENUMBER, -INFINITY, 0, NULL, "wavenumber"},
    {"b", PV_P_DOUBLE, "1e6", PV_U_VISCOUS, 0, INFINITY, NULL, "flow resistivity"},
    {"A", PV_P_DOUBLE, "", PV_U_AREA, 0, 10, NULL, "area"},
    {"I", PV_P_DOUBLE, "", PV_U_INERTIA, 0, 1, NULL, "second moment of area"},
    {"name", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "free text"},
    {"label", PV_P_STRING, "two words", PV_U_NONE, 1, 0, NULL, "free text with a default"},
    {"hydraulic", PV_P_CHOICE, "permeable", PV_U_NONE, 1, 0,
     "permeable|impermeable|impermeable-dpdz", "a choice"},
    {"verbose", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "a boolean"},
    {"freqs", PV_P_LIST, "1,2,5Hz", PV_U_FREQ, 0, 1000, NULL, "a list with a unit and a range"},
    {"depths", PV_P_LIST, "", PV_U_LENGTH, 1, 0, NULL, "an unchecked list"},
    {"ys", PV_P_LIST, "0:10:3", PV_U_LENGTH, -INFINITY, INFINITY, NULL, "a list from a range"},
};

static const pv_tool args_tool = {
    .name = "pvfuzz",
    .purpose = "fuzzing pv_args_parse",
    .synopsis = "pvfuzz [key=value ...] [file ...]",
    .params = args_params,
    .nparams = sizeof args_params / sizeof args_params[0],
    .max_files = 2,
};

#define ARGS_NPARAMS (sizeof args_params / sizeof args_params[0])

static char args_par_path[64];

static void args_remove_par(void)
{
    if (args_par_path[0])
        unlink(args_par_path);
}

/* The temporary par= file, created once per process: in TMPDIR, else in
 * /dev/shm (rewriting a file on a disk costs more than the parsing), else
 * in /tmp. */
static const char *args_par_file(void)
{
    if (!args_par_path[0]) {
        const char *dir = getenv("TMPDIR");
        if (!dir || !*dir || strlen(dir) >= 32)
            dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
        snprintf(args_par_path, sizeof args_par_path, "%s/pvfuzz_par_XXXXXX", dir);
        int fd = mkstemp(args_par_path);
        if (fd < 0)
            abort();
        close(fd);
        atexit(args_remove_par);
    }
    return args_par_path;
}

/* s with every "par=@" replaced by "par=<path>"; malloc'd. */
static char *args_expand(const char *s, const char *path)
{
    size_t pl = strlen(path), n = 0;
    for (const char *c = s; (c = strstr(c, "par=@")); c += 5)
        n++;
    char *out = malloc(strlen(s) + n * pl + 1), *o = out;
    if (!out)
        abort();
    for (const char *c = s;;) {
        const char *hit = strstr(c, "par=@");
        if (!hit) {
            strcpy(o, c);
            break;
        }
        memcpy(o, c, (size_t)(hit - c) + 4);
        o += hit - c + 4;
        memcpy(o, path, pl);
        o += pl;
        c = hit + 5;
    }
    return out;
}

/* 0 when every "par=" in s (quotes removed, as the par-file reader removes
 * them) names the temporary file or a path without '/'. */
static int args_par_safe(const char *s, const char *path)
{
    char *t = malloc(strlen(s) + 1), *o = t;
    if (!t)
        abort();
    for (const char *c = s; *c; c++)
        if (*c != '"')
            *o++ = *c;
    *o = '\0';
    int rc = 0;
    size_t pl = strlen(path);
    for (const char *c = t; rc == 0 && (c = strstr(c, "par=")); c += 4) {
        const char *v = c + 4;
        if (strncmp(v, path, pl) == 0 && strchr(" \t\r\n", v[pl]))
            continue; /* the temporary file (strchr also matches the NUL) */
        size_t wl = strcspn(v, " \t\r\n");
        if (memchr(v, '/', wl))
            rc = -1;
    }
    free(t);
    return rc;
}

/* Splits a summary into words as a POSIX shell would: blanks separate,
 * single quotes group, a backslash outside them quotes the next character. */
static int args_shell_split(const char *s, char ***words, int *n)
{
    size_t len = strlen(s);
    char *buf = malloc(len + 1), **w = malloc((len / 2 + 2) * sizeof *w);
    if (!buf || !w)
        abort();
    int k = 0, inword = 0, quoted = 0;
    char *o = buf;
    for (const char *c = s;; c++) {
        if (!*c || (!quoted && *c == ' ')) {
            if (inword) {
                *o++ = '\0';
                inword = 0;
            }
            if (!*c)
                break;
            continue;
        }
        if (!inword) {
            w[k++] = o;
            inword = 1;
        }
        if (*c == '\'')
            quoted = !quoted;
        else if (!quoted && *c == '\\' && c[1])
            *o++ = *++c;
        else
            *o++ = *c;
    }
    if (quoted) {
        free(buf);
        free(w);
        return -1;
    }
    *words = w;
    *n = k;
    w[k] = buf; /* freed with the array: w[k] owns the text */
    return 0;
}

/* Every accepted value is finite and in range. */
static void args_check_values(const pv_args *a)
{
    for (size_t i = 0; i < ARGS_NPARAMS; i++) {
        const pv_param *p = &args_params[i];
        int checked = p->min <= p->max;
        if (p->type == PV_P_DOUBLE) {
            double v = pv_get_double(a, p->name);
            if (!isnan(v) && (!isfinite(v) || (checked && (v < p->min || v > p->max))))
                abort();
        } else if (p->type == PV_P_INT) {
            double v = (double)pv_get_int(a, p->name);
            if (pv_get_string(a, p->name) && checked && (v < p->min || v > p->max))
                abort();
        } else if (p->type == PV_P_LIST) {
            const double *v;
            size_t n = pv_get_list(a, p->name, &v);
            for (size_t j = 0; j < n; j++)
                if (!isfinite(v[j]) || (checked && (v[j] < p->min || v[j] > p->max)))
                    abort();
        } else if (p->type == PV_P_CHOICE) {
            if (pv_get_choice(a, p->name) < 0 || pv_get_choice(a, p->name) > 2)
                abort();
        } else if (p->type == PV_P_BOOL) {
            int v = pv_get_bool(a, p->name);
            if (v != 0 && v != 1)
                abort();
        }
    }
}

/* 1 when b holds the same values and files as a. */
static int args_same(const pv_args *a, const pv_args *b)
{
    for (size_t i = 0; i < ARGS_NPARAMS; i++) {
        const char *name = args_params[i].name;
        const char *sa = pv_get_string(a, name), *sb = pv_get_string(b, name);
        switch (args_params[i].type) {
        case PV_P_DOUBLE: {
            double x = pv_get_double(a, name), y = pv_get_double(b, name);
            if (!(x == y || (isnan(x) && isnan(y))))
                return 0;
            break;
        }
        case PV_P_INT:
            if (pv_get_int(a, name) != pv_get_int(b, name))
                return 0;
            break;
        case PV_P_STRING:
        case PV_P_FILE:
            if (!sa != !sb || (sa && strcmp(sa, sb) != 0))
                return 0;
            break;
        case PV_P_CHOICE:
            if (pv_get_choice(a, name) != pv_get_choice(b, name))
                return 0;
            break;
        case PV_P_BOOL:
            if (pv_get_bool(a, name) != pv_get_bool(b, name))
                return 0;
            break;
        case PV_P_LIST: {
            const double *x, *y;
            size_t nx = pv_get_list(a, name, &x), ny = pv_get_list(b, name, &y);
            if (nx != ny || (nx && memcmp(x, y, nx * sizeof *x) != 0))
                return 0;
            break;
        }
        }
    }
    if (pv_args_nfiles(a) != pv_args_nfiles(b))
        return 0;
    for (size_t i = 0; i < pv_args_nfiles(a); i++)
        if (strcmp(pv_args_file(a, i), pv_args_file(b, i)) != 0)
            return 0;
    return 1;
}

/* The summary parses back to the same values, unless a value holds a
 * newline or carriage return (the summary shows them as blanks). Lists of
 * more than ARGS_SUMMARY_VALUES values are left out: the summary writes each
 * value in its shortest exact form, some microseconds a value, and a list
 * can hold a million (found as a 10 s timeout with freqs=5:6:944445). */
#define ARGS_SUMMARY_VALUES 10000
static void args_check_summary(const pv_args *a)
{
    size_t values = 0;
    for (size_t i = 0; i < ARGS_NPARAMS; i++) {
        const char *s = pv_get_string(a, args_params[i].name);
        if (s && strpbrk(s, "\r\n"))
            return;
        const double *v;
        if (args_params[i].type == PV_P_LIST)
            values += pv_get_list(a, args_params[i].name, &v);
    }
    if (values > ARGS_SUMMARY_VALUES)
        return;
    const char *sum = pv_args_summary(a);
    for (size_t i = 0; i < pv_args_nfiles(a); i++)
        if (strpbrk(pv_args_file(a, i), "\r\n"))
            return;
    char **w;
    int n;
    if (args_shell_split(sum, &w, &n) != 0)
        abort();
    char **argv = malloc(((size_t)n + 2) * sizeof *argv);
    if (!argv)
        abort();
    argv[0] = "pvfuzz";
    for (int i = 0; i < n; i++)
        argv[i + 1] = w[i];
    argv[n + 1] = NULL;
    pv_err err;
    pv_args *b = pv_args_parse(&args_tool, n + 1, argv, &err);
    if (!b || !args_same(a, b)) {
        fprintf(stderr, "summary does not parse back: %s\n%s\n", sum, b ? "" : err.msg);
        abort();
    }
    pv_args_free(b);
    free(argv);
    free(w[n]);
    free(w);
}

static int pv_fuzz_args(const uint8_t *data, size_t size)
{
    const char *nul = memchr(data, '\0', size);
    size_t wl = nul ? (size_t)(nul - (const char *)data) : size;
    const char *par = args_par_file();
    char *words = pv_fuzz_cstr(data, wl);
    char *text = nul ? pv_fuzz_cstr((const uint8_t *)nul + 1, size - wl - 1) : pv_fuzz_cstr(NULL, 0);
    size_t text_len = nul ? size - wl - 1 : 0; /* the par= file may hold NUL bytes */
    char *expanded = args_expand(words, par);
    int rc = -1;
    if (args_par_safe(expanded, par) != 0 || args_par_safe(text, par) != 0) {
        pv_fuzz_why("args", "not parsed: par= names a path with '/'");
    } else {
        /* the par= file, when a word names it: its text with par=@ expanded up
         * to a NUL, the rest as it is */
        if (strstr(words, "par=@")) {
            char *ftext = args_expand(text, par);
            size_t fl = strlen(ftext), tl = strlen(text);
            FILE *fp = fopen(par, "wb");
            if (!fp || fwrite(ftext, 1, fl, fp) != fl ||
                (text_len > tl && fwrite(text + tl, 1, text_len - tl, fp) != text_len - tl) ||
                fclose(fp) != 0)
                abort();
            free(ftext);
        }
        /* argv: one word per line */
        size_t nw = 1;
        for (const char *c = expanded; *c; c++)
            nw += *c == '\n';
        char **argv = malloc((nw + 2) * sizeof *argv);
        if (!argv)
            abort();
        int argc = 0;
        argv[argc++] = "pvfuzz";
        for (char *w = expanded, *nl;; w = nl + 1) {
            nl = strchr(w, '\n');
            if (nl)
                *nl = '\0';
            argv[argc++] = w;
            if (!nl)
                break;
        }
        if (argc == 2 && !argv[1][0])
            argc = 1; /* no words at all */
        argv[argc] = NULL;
        pv_err err = {0, ""};
        pv_args *a = pv_args_parse(&args_tool, argc, argv, &err);
        if (a) {
            args_check_values(a);
            args_check_summary(a);
            rc = (int)pv_args_nfiles(a);
            pv_args_free(a);
        } else if (!err.msg[0]) {
            abort(); /* a refusal says why */
        } else {
            pv_fuzz_why("args", err.msg);
        }
        free(argv);
    }
    free(expanded);
    free(words);
    free(text);
    return rc;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_args(data, size);
    return 0;
}
#endif
