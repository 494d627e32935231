/* Parameter tables: parsing, units, ranges, lists, par= files, suggestions,
 * the help text and the history summary. */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "harness.h"
#include "tool.h"

static const pv_param params[] = {
    {"speed", PV_P_DOUBLE, NULL, PV_U_SPEED, 0, 300, NULL, "train speed"},
    {"E", PV_P_DOUBLE, "30MPa", PV_U_STRESS, 0, INFINITY, NULL, "Young's modulus"},
    {"w", PV_P_DOUBLE, "", PV_U_ANGFREQ, 1, 0, NULL, "angular frequency"},
    {"rho", PV_P_DOUBLE, "1800", PV_U_DENSITY, 100, 1e4, NULL, "density"},
    {"load", PV_P_DOUBLE, "100kN", PV_U_FORCE, 1, 0, NULL, "axle load"},
    {"area", PV_P_DOUBLE, "1cm^2", PV_U_AREA, 1, 0, NULL, "area"},
    {"inertia", PV_P_DOUBLE, "1cm^4", PV_U_INERTIA, 1, 0, NULL, "bending inertia"},
    {"dt", PV_P_DOUBLE, "2ms", PV_U_TIME, 1, 0, NULL, "time step"},
    {"k", PV_P_DOUBLE, "1rad/m", PV_U_WAVENUMBER, 1, 0, NULL, "wavenumber"},
    {"b", PV_P_DOUBLE, "1e9Ns/m^4", PV_U_VISCOUS, 1, 0, NULL, "eta/k"},
    {"z", PV_P_DOUBLE, "1km", PV_U_LENGTH, 1, 0, NULL, "depth"},
    {"delta", PV_P_DOUBLE, "0.02", PV_U_NONE, 0, 0.5, NULL, "damping ratio"},
    {"n", PV_P_INT, "4", PV_U_NONE, 1, 100, NULL, "count"},
    {"name", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "a name"},
    {"hyd", PV_P_CHOICE, "impermeable", PV_U_NONE, 1, 0, "permeable|impermeable|impermeable-dpdz",
     "hydraulic boundary"},
    {"raw", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "raw kernel"},
    {"freqs", PV_P_LIST, "1,2,3Hz", PV_U_FREQ, 0, 1000, NULL, "frequencies"},
};

static const pv_tool tool = {
    .name = "pvtest",
    .purpose = "exercise the parameter parser",
    .synopsis = "pvtest speed=V [key=value ...] [file]",
    .details = "Details paragraph.",
    .example = "pvtest speed=250km/h | pvinfo",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 1,
    .reads_frames = 1,
};

/* Parses the words (NULL-terminated) and returns the args, or NULL with err. */
static pv_args *parse(pv_err *err, const char *w0, ...)
{
    char *argv[32] = {"pvtest"};
    int argc = 1;
    va_list ap;
    va_start(ap, w0);
    for (const char *w = w0; w && argc < 31; w = va_arg(ap, const char *))
        argv[argc++] = (char *)w;
    va_end(ap);
    err->msg[0] = '\0';
    err->cls = PV_ERR_NONE;
    return pv_args_parse(&tool, argc, argv, err);
}

/* Expects a usage error whose message contains want. */
static void bad(const char *name, const char *want, const char *w0, const char *w1)
{
    pv_err err;
    pv_args *a = parse(&err, "speed=10", w0, w1, NULL);
    CHECK(name, !a && err.cls == PV_ERR_USAGE && strstr(err.msg, want), "got '%s', want '%s'",
          a ? "(accepted)" : err.msg, want);
    pv_args_free(a);
}

static void units(void)
{
    pv_err err;
    pv_args *a = parse(&err, "speed=250km/h", NULL);
    CHECK("units/parse-ok", a != NULL, "%s", err.msg);
    if (!a)
        return;
    CHECK_CLOSE("units/km-per-h", pv_get_double(a, "speed"), 69.44444444444444, 1e-15, 0);
    CHECK_CLOSE("units/MPa", pv_get_double(a, "E"), 3e7, 1e-15, 0);
    CHECK("units/unset-is-nan", isnan(pv_get_double(a, "w")) && !pv_is_set(a, "w"), "w set");
    CHECK_CLOSE("units/plain-SI", pv_get_double(a, "rho"), 1800, 0, 0);
    CHECK_CLOSE("units/kN", pv_get_double(a, "load"), 1e5, 1e-15, 0);
    CHECK_CLOSE("units/cm2", pv_get_double(a, "area"), 1e-4, 1e-15, 0);
    CHECK_CLOSE("units/cm4", pv_get_double(a, "inertia"), 1e-8, 1e-15, 0);
    CHECK_CLOSE("units/ms", pv_get_double(a, "dt"), 2e-3, 1e-15, 0);
    CHECK_CLOSE("units/rad-per-m", pv_get_double(a, "k"), 1, 0, 0);
    CHECK_CLOSE("units/viscous", pv_get_double(a, "b"), 1e9, 0, 0);
    CHECK_CLOSE("units/km", pv_get_double(a, "z"), 1000, 0, 0);
    pv_args_free(a);

    double v;
    CHECK("units/hz-to-rad", pv_parse_quantity("10Hz", PV_U_ANGFREQ, &v, &err) == 0 &&
                                 fabs(v - 40 * acos(0.0)) < 1e-12,
          "v=%g %s", v, err.msg);
    CHECK("units/rad-s", pv_parse_quantity("3rad/s", PV_U_ANGFREQ, &v, &err) == 0 && v == 3,
          "v=%g", v);
    CHECK("units/spaces", pv_parse_quantity(" 2.5 km/h ", PV_U_SPEED, &v, &err) == 0 &&
                              fabs(v - 2.5 / 3.6) < 1e-15,
          "%s", err.msg);
    CHECK("units/t-per-m3", pv_parse_quantity("1.8t/m^3", PV_U_DENSITY, &v, &err) == 0 &&
                                fabs(v - 1800) < 1e-9,
          "%s", err.msg);
    CHECK("units/g-per-cm3", pv_parse_quantity("2g/cm^3", PV_U_DENSITY, &v, &err) == 0 &&
                                 fabs(v - 2000) < 1e-9,
          "%s", err.msg);
    CHECK("units/exponent", pv_parse_quantity("-1.5e-3", PV_U_NONE, &v, &err) == 0 && v == -1.5e-3,
          "%s", err.msg);
    CHECK("units/GPa", pv_parse_quantity("2GPa", PV_U_STRESS, &v, &err) == 0 && v == 2e9, "%s",
          err.msg);
    CHECK("units/kHz", pv_parse_quantity("1.5kHz", PV_U_FREQ, &v, &err) == 0 && v == 1500, "%s",
          err.msg);
    CHECK("units/si-names", !strcmp(pv_unit_si(PV_U_SPEED), "m/s") &&
                                !strcmp(pv_unit_si(PV_U_NONE), "") &&
                                !strcmp(pv_unit_si(PV_U_ANGFREQ), "rad/s"),
          "SI unit names");

    bad("units/wrong-dimension", "speed=5MPa: unit 'MPa' is not a speed", "speed=5MPa", NULL);
    bad("units/unknown-unit", "unknown unit 'furlong'", "speed=5furlong", NULL);
    bad("units/dimensionless", "unit 'm' given for a dimensionless number", "delta=0.1m", NULL);
    bad("units/nan", "is not a number", "speed=nan", NULL);
    bad("units/inf", "is not a number", "speed=inf", NULL);
    bad("units/infinity", "is not a number", "speed=-Infinity", NULL);
    bad("units/overflow", "out of the range of a double", "speed=1e999", NULL);
    bad("units/hex", "E=0x10: '0x10' is not a decimal number", "E=0x10", NULL);
    bad("units/trailing-garbage", "trailing", "speed=5.0.1", NULL);
    bad("units/empty", "speed=: empty value", "speed=", NULL);
    bad("units/range", "speed=400 is outside the range [0, 300] m/s", "speed=400", NULL);
    bad("units/range-converted", "speed=2000km/h (555.556 m/s) is outside the range [0, 300] m/s",
        "speed=2000km/h", NULL);
    bad("units/range-min", "rho=50 is outside the range [100, 10000] kg/m^3", "rho=50", NULL);
    bad("units/range-open", "E=-1 is outside the range >= 0 Pa", "E=-1", NULL);
}

static void values(void)
{
    pv_err err;
    pv_args *a = parse(&err, "speed=10", "n=7", "hyd=impermeable-dpdz", "raw=yes",
                       "name=two words", "speed=20", NULL);
    CHECK("values/parse-ok", a != NULL, "%s", err.msg);
    if (!a)
        return;
    CHECK("values/later-overrides", pv_get_double(a, "speed") == 20, "speed=%g",
          pv_get_double(a, "speed"));
    CHECK("values/int", pv_get_int(a, "n") == 7, "n=%ld", pv_get_int(a, "n"));
    CHECK("values/choice", pv_get_choice(a, "hyd") == 2, "hyd=%d", pv_get_choice(a, "hyd"));
    CHECK("values/bool", pv_get_bool(a, "raw") == 1, "raw");
    CHECK("values/string", !strcmp(pv_get_string(a, "name"), "two words"), "name");
    CHECK("values/is-set", pv_is_set(a, "n") && !pv_is_set(a, "rho"), "is_set");
    const char *s = pv_args_summary(a);
    CHECK("values/summary", strstr(s, "speed=20 ") && strstr(s, "E=3e+07 ") &&
                                strstr(s, "hyd=impermeable-dpdz") && strstr(s, "raw=y") &&
                                strstr(s, "name='two words'") && strstr(s, "freqs=1,2,3") &&
                                !strstr(s, " w="),
          "'%s'", s);
    pv_args_free(a);

    a = parse(&err, "speed=250km/h", NULL);
    s = a ? pv_args_summary(a) : "";
    CHECK("values/summary-exact", strstr(s, "speed=69.444444444444443") ||
                                      strstr(s, "speed=69.44444444444444 "),
          "'%s'", s);
    CHECK("values/defaults", a && pv_get_choice(a, "hyd") == 1 && pv_get_bool(a, "raw") == 0 &&
                                 !pv_get_string(a, "name"),
          "defaults");
    pv_args_free(a);

    a = parse(&err, "speed=1", "freqs=1:1000:400", "dir/a=b.pv", NULL);
    s = a ? pv_args_summary(a) : "";
    CHECK("values/summary-long-list", strstr(s, ",997.4962406015038,1000 ") != NULL &&
                                          strstr(s, " dir/a=b.pv") != NULL,
          "%zu chars: ...'%s'", strlen(s), strlen(s) > 80 ? s + strlen(s) - 80 : s);
    CHECK("values/file-with-equals", a && pv_args_nfiles(a) == 1, "%s", err.msg);
    pv_args_free(a);

    bad("values/int-fraction", "n=4.5: not an integer", "n=4.5", NULL);
    bad("values/int-range", "n=0 is outside the range [1, 100]", "n=0", NULL);
    bad("values/choice-suggest", "hyd=perm: not one of permeable, impermeable, impermeable-dpdz; "
        "did you mean 'permeable'?", "hyd=perm", NULL);
    bad("values/bool-bad", "raw=maybe: not a yes/no value", "raw=maybe", NULL);
    a = parse(&err, "n=3", NULL);
    CHECK("values/required", !a && err.cls == PV_ERR_USAGE &&
                                 strstr(err.msg, "missing required parameter 'speed' (train "
                                                 "speed, in m/s)"),
          "'%s'", err.msg);
    pv_args_free(a);
}

static void lists(void)
{
    pv_err err;
    const double *v;
    pv_args *a = parse(&err, "speed=1", NULL);
    size_t n = a ? pv_get_list(a, "freqs", &v) : 0;
    CHECK("list/default-unit-from-last", n == 3 && v[0] == 1 && v[2] == 3, "n=%zu", n);
    pv_args_free(a);
    a = parse(&err, "speed=1", "freqs=5:80:16", NULL);
    n = a ? pv_get_list(a, "freqs", &v) : 0;
    CHECK("list/range", n == 16 && v[0] == 5 && v[15] == 80 && v[1] == 10, "n=%zu %s", n,
          err.msg);
    pv_args_free(a);
    a = parse(&err, "speed=1", "freqs=1Hz:0.5kHz:2", NULL);
    n = a ? pv_get_list(a, "freqs", &v) : 0;
    CHECK("list/range-units", n == 2 && v[0] == 1 && v[1] == 500, "n=%zu %s", n, err.msg);
    pv_args_free(a);
    a = parse(&err, "speed=1", "freqs=0.5kHz,2", NULL);
    n = a ? pv_get_list(a, "freqs", &v) : 0;
    CHECK("list/mixed-units", n == 2 && v[0] == 500 && v[1] == 2, "n=%zu %s", n, err.msg);
    pv_args_free(a);
    bad("list/empty-element", "empty element 2", "freqs=1,,2", NULL);
    bad("list/range-count", "count '0' is not an integer", "freqs=1:2:0", NULL);
    bad("list/range-form", "first:last:count", "freqs=1:2", NULL);
    bad("list/out-of-range", "outside the range [0, 1000] Hz", "freqs=1,2kHz", NULL);
    bad("list/wrong-unit", "is not a frequency", "freqs=1m/s,2", NULL);
}

static void words_and_files(void)
{
    pv_err err;
    bad("words/unknown-suggest", "unknown parameter 'sped'; did you mean 'speed'?", "sped=3", NULL);
    bad("words/unknown-far", "unknown parameter 'zzzzzzzz' (pvtest -h lists the parameters)",
        "zzzzzzzz=1", NULL);
    bad("words/option", "unknown option '-x'", "-x", NULL);
    bad("words/too-many-files", "too many input files ('b.pv'): pvtest takes at most 1", "a.pv",
        "b.pv");
    bad("words/no-key", "has no valid parameter name", "=3", NULL);
    pv_args *a = parse(&err, "speed=1", "in.pv", NULL);
    CHECK("words/file", a && pv_args_nfiles(a) == 1 && !strcmp(pv_args_file(a, 0), "in.pv"),
          "%s", err.msg);
    pv_args_free(a);

    char path[] = "/tmp/pvtest_parXXXXXX";
    int fd = mkstemp(path);
    const char *text = "# a comment line\nspeed=30 n=5  # trailing comment\n"
                       "name=\"two words\"\n\n  hyd=permeable\n";
    if (fd >= 0 && write(fd, text, strlen(text)) == (ssize_t)strlen(text)) {
        close(fd);
        char par[64];
        snprintf(par, sizeof par, "par=%s", path);
        a = parse(&err, par, NULL);
        CHECK("par/reads", a && pv_get_double(a, "speed") == 30 && pv_get_int(a, "n") == 5 &&
                               !strcmp(pv_get_string(a, "name"), "two words") &&
                               pv_get_choice(a, "hyd") == 0,
              "%s", err.msg);
        pv_args_free(a);
        a = parse(&err, par, "speed=40", NULL);
        CHECK("par/command-line-overrides", a && pv_get_double(a, "speed") == 40, "%s",
              err.msg);
        pv_args_free(a);
        a = parse(&err, "speed=40", par, NULL);
        CHECK("par/later-file-overrides", a && pv_get_double(a, "speed") == 30, "%s", err.msg);
        pv_args_free(a);
        FILE *fp = fopen(path, "w");
        fputs("speed=3\nsped=4\n", fp);
        fclose(fp);
        a = parse(&err, par, NULL);
        CHECK("par/unknown-names-line", !a && strstr(err.msg, ":2: unknown parameter 'sped'"),
              "'%s'", err.msg);
        pv_args_free(a);
        fp = fopen(path, "w");
        fputs("speed=900\n", fp);
        fclose(fp);
        a = parse(&err, par, NULL);
        CHECK("par/range-names-line", !a && strstr(err.msg, ":1: speed=900 is outside"), "'%s'",
              err.msg);
        pv_args_free(a);
        unlink(path);
    }
    a = parse(&err, "par=/nonexistent/x.par", NULL);
    CHECK("par/missing-file", !a && strstr(err.msg, "par=/nonexistent/x.par: cannot open"),
          "'%s'", err.msg);
    pv_args_free(a);

    CHECK("edit/kitten", pv_edit_distance("kitten", "sitting") == 3, "distance");
    CHECK("edit/empty", pv_edit_distance("", "abc") == 3 && pv_edit_distance("ab", "ab") == 0,
          "distance");
}

static void help(void)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    pv_usage(&tool, fp);
    fclose(fp);
    CHECK("help/usage-line", strstr(buf, "usage: pvtest speed=V") != NULL, "no usage line");
    CHECK("help/purpose", strstr(buf, "exercise the parameter parser") != NULL, "no purpose");
    CHECK("help/table", strstr(buf, "speed") && strstr(buf, "(required)") &&
                            strstr(buf, "[0, 300]") && strstr(buf, "m/s") &&
                            strstr(buf, "train speed"),
          "parameter table incomplete");
    CHECK("help/choices", strstr(buf, "hyd: permeable impermeable impermeable-dpdz") != NULL,
          "choices");
    CHECK("help/units", strstr(buf, "m/s, km/h") != NULL, "unit alternatives");
    CHECK("help/details", strstr(buf, "Details paragraph.") != NULL, "details");
    CHECK("help/example", strstr(buf, "example:\n  pvtest speed=250km/h | pvinfo") != NULL,
          "example");
    free(buf);
}

/* Runs the shell command cmd with the text written by put(t, fp) in the file
 * $F; returns its standard output (to free) or NULL. */
static char *run_on(const char *cmd, void (*put)(const pv_tool *, FILE *), const pv_tool *t)
{
    char path[] = "/tmp/pvt_cliXXXXXX", line[4096], *out = NULL;
    int fd = mkstemp(path);
    FILE *fp = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!fp)
        return NULL;
    put(t, fp);
    fclose(fp);
    snprintf(line, sizeof line, "export F=%s; %s", path, cmd);
    FILE *p = popen(line, "r");
    size_t len = 0;
    FILE *mem = open_memstream(&out, &len);
    for (size_t n; p && (n = fread(line, 1, sizeof line, p)) > 0;)
        fwrite(line, 1, n, mem);
    fclose(mem);
    int rc = p ? pclose(p) : -1;
    unlink(path);
    if (rc != 0) {
        free(out);
        return NULL;
    }
    return out;
}

/* The manual page and the completion of a table whose texts hold what roff
 * and the shell treat specially: both must give them back as written. */
static void man_and_completion(void)
{
    static const pv_param odd[] = {
        {"in", PV_P_FILE, "", PV_U_NONE, 1, 0, "alpha|beta-2", "a file or a preset"},
        {"mode", PV_P_CHOICE, "it's", PV_U_NONE, 1, 0, "it's|x-y", "a choice with a quote"},
        {"speed", PV_P_DOUBLE, "250km/h", PV_U_SPEED, 0, 300, NULL, "train speed"},
    };
    pv_tool t = {.name = "pvodd", .purpose = "a tool with odd texts", .synopsis = "pvodd [key=value ...]",
                 .details = ".starts with a dot\n'starts with a quote\nback\\slash and a-b `tick`",
                 .example = "pvodd speed=1 | pvinfo", .params = odd, .nparams = 3, .max_files = 1};
    char *txt = run_on("groff -man -ww -Tascii -P-c -P-b -P-u \"$F\" 2>&1", pv_man_page, &t);
    CHECK("man/renders", txt != NULL, "groff failed (is groff installed? bash .ci/deps)");
    const char *want[] = {".starts with a dot", "'starts with a quote", "back\\slash and a-b `tick`",
                          "mode=choice", "One of: it's, x-y.", "Presets: alpha, beta-2; or a file.",
                          "Range: [0, 300] m/s.", "pvodd speed=1 | pvinfo", "pvinfo(1)", "in=FILE"};
    for (size_t i = 0; txt && i < sizeof want / sizeof want[0]; i++)
        CHECK("man/text-as-written", strstr(txt, want[i]) != NULL, "'%s' not in the page:\n%s", want[i], txt);
    CHECK("man/no-warning", txt && !strstr(txt, "warning"), "%s", txt ? txt : "");
    free(txt);
    txt = run_on("cd / && bash -c 'source \"$F\"; for l in \"pvodd mode=it\" \"pvodd in=be\" \"pvodd sp\"; do "
                 "COMP_LINE=$l; COMP_POINT=${#l}; _porovib_pvodd; echo \"${COMPREPLY[*]}\"; done'",
                 pv_completion_script, &t);
    CHECK("complete/runs", txt != NULL, "bash failed on the script");
    CHECK("complete/answers", txt && !strncmp(txt, "it's\nbeta-2\nspeed=\n", 20), "%s", txt ? txt : "");
    free(txt);
}

static void tool_logic(void)
{
    static const pv_param none[] = {{"x", PV_P_INT, "1", PV_U_NONE, 1, 0, NULL, "x"}};
    pv_tool gen = {.name = "pvgen", .params = none, .nparams = 1};
    pv_err err;
    pv_args *a = parse(&err, "speed=1", NULL);
    CHECK("tool/bare-reader-on-tty-usage", pv_tool_wants_usage(&tool, 1, 1), "no usage");
    CHECK("tool/bare-reader-on-pipe-runs", !pv_tool_wants_usage(&tool, 1, 0), "usage on a pipe");
    CHECK("tool/args-on-tty-no-usage", !pv_tool_wants_usage(&tool, 2, 1), "usage with args");
    CHECK("tool/generator-on-tty-runs", !pv_tool_wants_usage(&gen, 1, 1), "generator refused");
    CHECK("tool/stdin-tty-refused", a && pv_tool_stdin_refused(&tool, a, 1), "tty accepted");
    CHECK("tool/stdin-pipe-ok", a && !pv_tool_stdin_refused(&tool, a, 0), "pipe refused");
    pv_args_free(a);
    a = parse(&err, "speed=1", "in.pv", NULL);
    CHECK("tool/file-given-tty-ok", a && !pv_tool_stdin_refused(&tool, a, 1), "file refused");
    pv_args_free(a);
}

int main(void)
{
    PVT_SUITE("cli");
    units();
    values();
    lists();
    words_and_files();
    help();
    man_and_completion();
    tool_logic();
    PVT_END();
}
