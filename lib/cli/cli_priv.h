/* Internals shared by the command-line modules (cli.c parses, cli_text.c
 * prints help and summaries). */
#ifndef PV_CLI_PRIV_H
#define PV_CLI_PRIV_H

#include <stddef.h>

#include "cli.h"

typedef struct {
    char *text;   /* the value as given (or the default) */
    char *origin; /* where it was given: "command line" or "file:line" */
    int given;
    int have; /* a value (given or default) */
    double d;
    long l;
    int choice;
    double *list;
    size_t nlist;
} pval;

struct pv_args {
    const pv_tool *t;
    pval *v;
    char **files;
    size_t nfiles;
    char *summary;
};

/* "[0, 300]", ">= 0", "<= 5" of a parameter's range in SI; "" when unchecked. */
void pv_param_range_text(const pv_param *p, char *buf, size_t len);

/* The type as -h and the manual name it: "integer", "file", "y/n", ... */
const char *pv_param_type_name(const pv_param *p);
/* What follows a parameter's names in -h and the manual: "" for a choice,
 * " (or a file)" for a file's presets; NULL when it has no names. */
const char *pv_param_names_note(const pv_param *p);

#endif
