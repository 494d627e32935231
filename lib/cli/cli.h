/* Parameter tables: one table per tool drives parsing, --help and the manual.
 *
 * Command lines are key=value words (Madagascar style), positional words are
 * input files, "par=FILE" reads more key=value lines from FILE ('#' starts a
 * comment), later words override earlier ones. Unknown keys are errors that
 * suggest the nearest valid key. Numbers may carry a unit suffix of their
 * parameter's dimension ("250km/h", "69.4m/s", "5MPa", "30Hz"); values are
 * stored in SI. */
#ifndef PV_CLI_H
#define PV_CLI_H

#include <stdio.h>

#include "pv_common.h"
#include "units.h"

typedef enum {
    PV_P_DOUBLE, /* a number, optional unit suffix */
    PV_P_INT,    /* an integer */
    PV_P_STRING, /* free text (a case name, a selection; a file is PV_P_FILE) */
    PV_P_CHOICE, /* one of choices ("a|b|c"); value is the index */
    PV_P_BOOL,   /* y/n, yes/no, 1/0, true/false */
    PV_P_LIST,   /* comma-separated numbers with the parameter's unit, or a:b:n range */
    PV_P_FILE    /* a file name, or one of choices' preset names (read as PV_P_STRING) */
} pv_ptype;

typedef struct {
    const char *name;
    pv_ptype type;
    const char *def;     /* default as it would be typed; NULL: required; "" : unset */
    pv_unit unit;
    double min, max;     /* inclusive range in SI for numbers; no check if min > max */
    /* PV_P_CHOICE: the values, "permeable|impermeable|impermeable-dpdz".
     * PV_P_FILE, PV_P_STRING: names the text may be (a library's presets,
     * PV_SOIL_PRESETS; the items of a comma list), for -h, the manual and the
     * shell's completion; not checked by the parser. NULL: none. */
    const char *choices;
    const char *doc;     /* one line */
} pv_param;

typedef struct {
    const char *name;      /* "pvkernel" */
    const char *purpose;   /* one line */
    const char *synopsis;  /* "pvkernel [key=value ...] > ground.pv" */
    const char *details;   /* a paragraph or NULL */
    const char *example;   /* an example pipeline */
    const pv_param *params;
    size_t nparams;
    int max_files;         /* positional input files allowed (0: none) */
    int reads_frames;      /* 1: stdin is a frame stream (refuse a terminal) */
} pv_tool;

typedef struct pv_args pv_args;

/* Parses argv[1..]. Returns NULL with a usage-class error on a bad word. */
pv_args *pv_args_parse(const pv_tool *t, int argc, char **argv, pv_err *err);
void pv_args_free(pv_args *a);

double pv_get_double(const pv_args *a, const char *name); /* SI; NAN if unset */
long pv_get_int(const pv_args *a, const char *name);
const char *pv_get_string(const pv_args *a, const char *name); /* NULL if unset */
int pv_get_choice(const pv_args *a, const char *name);         /* index; -1 if unset */
int pv_get_bool(const pv_args *a, const char *name);
/* Returns the number of values; *out is owned by a. */
size_t pv_get_list(const pv_args *a, const char *name, const double **out);
int pv_is_set(const pv_args *a, const char *name); /* given on the command line/par file */
/* A numeric parameter not given, whose value the tool derived (pvkernel's
 * modes from tol): history.resolved then records it. -1 if given or unknown. */
int pv_args_resolve(pv_args *a, const char *name, double value);
size_t pv_args_nfiles(const pv_args *a);
const char *pv_args_file(const pv_args *a, size_t i);
/* "key=value ..." of all parameters that have a value, in SI, then the input
 * files; words with blanks are single-quoted. For history lines and metadata.
 * The string is owned by a and valid until the next call or pv_args_free. */
const char *pv_args_summary(const pv_args *a);


/* Full help: usage line, purpose, parameter table with defaults/units/ranges, example. */
void pv_usage(const pv_tool *t, FILE *fp);

/* The tool's manual page, section 1, in man(7) roff (cli_man.c), from the
 * same table: every tool writes it with --man. */
void pv_man_page(const pv_tool *t, FILE *fp);

/* A bash completion script for the tool (cli_complete.c; zsh through
 * bashcompinit): parameter names with '=', choices, preset names, files for
 * PV_P_FILE parameters and input files. Every tool writes it with --completion. */
void pv_completion_script(const pv_tool *t, FILE *fp);

/* Levenshtein distance, for "did you mean" suggestions. */
size_t pv_edit_distance(const char *a, const char *b);

#endif
