/* The bash completion script of a tool, written from its parameter table
 * (cli.h): the table's names, kinds and names-lists as shell data, and one
 * shell function, the same for every tool, that completes from them. */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "cli_priv.h"

/* _porovib_complete FILES: completes the word before the cursor from the
 * array params ('name=kind:a|b|c'). It reads COMP_LINE, not COMP_WORDS, so
 * that it sees key=value whole however COMP_WORDBREAKS splits it, and
 * answers only the part after the last break character, as readline
 * replaces. compopt is missing in zsh's bashcompinit: its options are asked
 * only where it exists. */
static const char complete_fn[] =
    "_porovib_opt() { type compopt >/dev/null 2>&1 && compopt \"$@\" 2>/dev/null; return 0; }\n"
    "_porovib_files() { local f; while IFS= read -r f; do cands+=(\"$1$f\"); done < <(compgen -f -- \"$2\"); }\n"
    "_porovib_names() {\n"
    "    local rest=$2 n\n"
    "    while [[ -n $rest ]]; do\n"
    "        n=${rest%%|*}\n"
    "        if [[ $rest == *'|'* ]]; then rest=${rest#*|}; else rest=; fi\n"
    "        [[ $n == \"$3\"* ]] && cands+=(\"$1$n\")\n"
    "    done\n"
    "}\n"
    "_porovib_complete() {\n"
    "    local files=$1 line=${COMP_LINE:0:$COMP_POINT} word pre= i p key val item head\n"
    "    local kind=none names= wb=${COMP_WORDBREAKS-}\n"
    "    local -a cands=()\n"
    "    word=${line##*[[:space:]]}\n"
    "    for ((i = ${#word}; i > 0; i--)); do\n"
    "        if [[ -n $wb && $wb == *\"${word:$((i - 1)):1}\"* ]]; then pre=${word:0:$i}; break; fi\n"
    "    done\n"
    "    if [[ $word == -* ]]; then\n"
    "        _porovib_names '' '-h|--help|--version|--man|--completion' \"$word\"\n"
    "    elif [[ $word == *=* ]]; then\n"
    "        key=${word%%=*} val=${word#*=}\n"
    "        [[ $key == par ]] && kind=file\n"
    "        for p in \"${params[@]}\"; do\n"
    "            if [[ ${p%%=*} == \"$key\" ]]; then kind=${p#*=} names=${p#*:}; kind=${kind%%:*}; break; fi\n"
    "        done\n"
    "        item=${val##*[,+]} head=${val:0:$((${#val} - ${#item}))}\n"
    "        case $kind in\n"
    "        bool|choice) _porovib_names \"$key=\" \"$names\" \"$val\" ;;\n"
    "        file|text)\n"
    "            _porovib_names \"$key=$head\" \"$names\" \"$item\"\n"
    "            if [[ $kind == file ]]; then _porovib_files \"$key=\" \"$val\"; _porovib_opt -o filenames\n"
    "            elif [[ -z $names ]]; then _porovib_opt -o default; fi ;;\n"
    "        esac\n"
    "    else\n"
    "        for p in \"${params[@]}\" par=file:; do\n"
    "            [[ ${p%%=*} == \"$word\"* ]] && cands+=(\"${p%%=*}=\")\n"
    "        done\n"
    "        ((${#cands[@]})) && _porovib_opt -o nospace\n"
    "        if ((files)); then _porovib_files '' \"$word\"; _porovib_opt -o filenames; fi\n"
    "    fi\n"
    "    COMPREPLY=(\"${cands[@]#\"$pre\"}\")\n"
    "}\n";

/* s as it goes between single quotes in the shell. */
static void sh_quoted(FILE *fp, const char *s)
{
    for (; s && *s; s++)
        fputs(*s == '\'' ? "'\\''" : (char[]){*s, '\0'}, fp);
}

static const char *kind_name(const pv_param *p)
{
    switch (p->type) {
    case PV_P_BOOL: return "bool";
    case PV_P_CHOICE: return "choice";
    case PV_P_FILE: return "file";
    case PV_P_STRING: return "text";
    default: return "number";
    }
}

/* The tool's name as part of a shell function's name. */
static void fn_name(FILE *fp, const char *name)
{
    fputs("_porovib_", fp);
    for (const char *c = name; *c; c++)
        fputc(isalnum((unsigned char)*c) ? *c : '_', fp);
}

void pv_completion_script(const pv_tool *t, FILE *fp)
{
    fprintf(fp, "# bash completion for %s (porovib), written by '%s --completion' from its parameter\n"
                "# table: do not edit. Installed as share/bash-completion/completions/%s, or sourced;\n"
                "# zsh: autoload -U +X bashcompinit && bashcompinit, then source it.\n",
            t->name, t->name, t->name);
    fputs(complete_fn, fp);
    fn_name(fp, t->name);
    fputs("() {\n    local -a params=(", fp);
    for (size_t i = 0; i < t->nparams; i++) {
        const pv_param *p = &t->params[i];
        fputs(i ? "\n        '" : "'", fp);
        sh_quoted(fp, p->name);
        fprintf(fp, "=%s:", kind_name(p));
        sh_quoted(fp, p->type == PV_P_BOOL ? "y|n" : p->choices);
        fputc('\'', fp);
    }
    fprintf(fp, ")\n    _porovib_complete %d\n}\ncomplete -F ", t->max_files > 0);
    fn_name(fp, t->name);
    fprintf(fp, " %s\n", t->name);
}
