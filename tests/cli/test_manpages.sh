#!/usr/bin/env bash
# Manual pages and shell completion, written by every tool from the parameter
# table that parses its command line and prints its -h (--man, --completion;
# make builds them into build/<variant>/share): each page renders without a
# warning, names every parameter, choice and preset, runs its examples and
# points to pages that exist; each completion completes every parameter with
# its '=', every choice, the library's own preset names and files; make
# install puts them where man and bash-completion find them, make uninstall
# removes exactly that.
suite=manpages
. "$(dirname "$0")/lib.sh"

bin=${PV_BIN:?PV_BIN names the tools\' folder, build/<variant>/bin}
share=$(cd "$bin/.." && pwd)/share
variant=$(basename "$(dirname "$bin")")
tools=$(cd "$bin" && ls)
for c in groff man zsh; do
    command -v $c >/dev/null || fail "needs/$c" "$c is missing: bash .ci/deps installs it"
done
bc_main=/usr/share/bash-completion/bash_completion
[ -f $bc_main ] || fail needs/bash-completion "$bc_main is missing: bash .ci/deps installs it"

# help_params TOOL: the parameter names of TOOL's -h, one a line.
help_params() {
    "$bin/$1" -h | awk '/^parameters/ { on = 1; getline; next } on && /^  [a-zA-Z]/ { print $1 } on && /^$/ { on = 0 }'
}
# help_names TOOL: "name kind? names..." of -h's choices block (FILE presets end "(or a file)").
help_names() { "$bin/$1" -h | awk '/^choices:/ { on = 1; next } on && /^$/ { on = 0 } on { print }'; }

# completions FILE < LINES: for each command line (cursor at its end), "## LINE"
# and the candidates bash's completion function gives, as readline with
# bash's default COMP_WORDBREAKS would call it; the function is the one
# `complete -p` names for the line's first word.
completions() {
    bash -c 'source "$1" || exit 1
        COMP_WORDBREAKS=$'"'"' \t\n"\x27@><=;|&(:'"'"'
        while IFS= read -r COMP_LINE; do
            COMP_POINT=${#COMP_LINE}; read -ra COMP_WORDS <<<"$COMP_LINE"; COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
            fn=$(complete -p "${COMP_WORDS[0]}" | sed -n "s/.* -F \([^ ]*\) .*/\1/p")
            COMPREPLY=(); echo "## $COMP_LINE"; [ -n "$fn" ] && "$fn"; printf "%s\n" "${COMPREPLY[@]}"
        done' _ "$1"
}
# answers OUT LINE: the candidates printed for LINE, sorted.
answers() { awk -v l="## $2" '$0 == l { on = 1; next } /^## / { on = 0 } on && NF' "$1" | sort; }

mkdir -p files/dir && : > files/my.site && : > files/ground.pv
for t in $tools; do
    page=$share/man/man1/$t.1 comp=$share/bash-completion/completions/$t
    if [ ! -f "$page" ] || [ ! -f "$comp" ]; then
        fail "$t/built" "no $page or $comp: make builds them"; continue
    fi
    "$bin/$t" --man > page.1 && cmp -s page.1 "$page" && pass "$t/page-current" ||
        fail "$t/page-current" "$page is not what $t --man writes"
    "$bin/$t" --completion > comp.bash && cmp -s comp.bash "$comp" && pass "$t/completion-current" ||
        fail "$t/completion-current" "$comp is not what $t --completion writes"
    groff -man -ww -z "$page" > groff.err 2>&1 && [ ! -s groff.err ] && pass "$t/groff-no-warnings" ||
        fail "$t/groff-no-warnings" "$(head -c 300 groff.err)"
    man --warnings -l "$page" > page.txt 2> man.err && [ ! -s man.err ] && pass "$t/man-no-warnings" ||
        fail "$t/man-no-warnings" "$(head -c 300 man.err)"

    params=$(help_params "$t")
    missing_page="" missing_comp="" n=0
    lines=$(for p in $params; do echo "$t $p"; done; help_names "$t" | awk -v t="$t" '{ sub(":", "", $1); print t " " $1 "=" }')
    (cd files && printf '%s\n' "$lines" | completions "$comp") > got.txt
    for p in $params; do
        n=$((n + 1))
        grep -qF -- "\\fB$p\\fR=" "$page" || missing_page="$missing_page $p"
        answers got.txt "$t $p" | grep -qxF -- "$p=" || missing_comp="$missing_comp $p"
    done
    [ "$n" -gt 0 ] && [ -z "$missing_page" ] && pass "$t/page-has-every-parameter" ||
        fail "$t/page-has-every-parameter" "missing:$missing_page (of $n)"
    [ -z "$missing_comp" ] && pass "$t/completes-every-parameter" ||
        fail "$t/completes-every-parameter" "missing:$missing_comp (of $n)"
    # every choice and preset -h names: in the page, and completed after name=
    bad=""
    while read -r name rest; do
        name=${name%:}; file=0
        case $rest in *" (or a file)") file=1; rest=${rest% (or a file)} ;; esac
        want=$(printf '%s\n' $rest | sort) got=$(answers got.txt "$t $name=")
        for v in $rest; do grep -qF -- "\\fB${v//-/\\-}\\fR" "$page" || bad="$bad page:$name=$v"; done
        if [ $file = 1 ]; then
            printf '%s\n' "$got" | grep -qxF my.site || bad="$bad no-files:$name"
            got=$(printf '%s\n' "$got" | grep -vxF -e my.site -e ground.pv -e dir)
        fi
        [ "$got" = "$want" ] || bad="$bad $name:[$(echo $got)]"
    done < <(help_names "$t")
    [ -z "$bad" ] && pass "$t/choices-in-page-and-completion" || fail "$t/choices-in-page-and-completion" "$bad"
    # every page it refers to exists
    bad=""
    for ref in $(grep -o '\\fB[a-z0-9]*\\fR([17])' "$page" | sed 's/\\fB\(.*\)\\fR(\(.\))/\1.\2/'); do
        [ -f "$share/man/man${ref##*.}/$ref" ] || bad="$bad $ref"
    done
    grep -q 'porovib\\fR(7)' "$page" && [ -z "$bad" ] && pass "$t/see-also-exists" ||
        fail "$t/see-also-exists" "no page for:$bad"
done

# the section-7 page: renders, names every tool
p7=$share/man/man7/porovib.7
if [ -f "$p7" ]; then
    groff -man -ww -z "$p7" > groff.err 2>&1 && [ ! -s groff.err ] && pass porovib7/groff-no-warnings ||
        fail porovib7/groff-no-warnings "$(head -c 300 groff.err)"
    miss=""
    for t in $tools; do grep -qF "\\fB$t\\fR(1)" "$p7" || miss="$miss $t"; done
    [ -z "$miss" ] && pass porovib7/lists-every-tool || fail porovib7/lists-every-tool "missing:$miss"
else
    fail porovib7/built "no $p7: make builds it"
fi

# completion: the issue's own case, files, input files, par=, and the
# presets being the library's (the names its error messages list)
cd files
completions "$share/bash-completion/completions/pvkernel" > ../k.txt <<'L'
pvkernel sp
pvkernel soil=my
pvkernel soil=d
pvkernel par=my
pvkernel --ma
pvkernel raw=
L
completions "$share/bash-completion/completions/pvinfo" > ../i.txt <<<"pvinfo gr"
completions "$share/bash-completion/completions/pvrlevels" > ../r.txt <<<"pvrlevels roughness=fra6+cn"
cd "$T"
check complete-speed [ "$(answers k.txt "pvkernel sp")" = "speed=" ]
check complete-site-file [ "$(answers k.txt "pvkernel soil=my")" = my.site ]
check complete-directory [ "$(answers k.txt "pvkernel soil=d")" = dir ]
check complete-par-file [ "$(answers k.txt "pvkernel par=my")" = my.site ]
check complete-option [ "$(answers k.txt "pvkernel --ma")" = --man ]
check complete-bool [ "$(answers k.txt "pvkernel raw=" | tr '\n' ' ')" = "n y " ]
check complete-input-file [ "$(answers i.txt "pvinfo gr")" = ground.pv ]
check complete-joined-part [ "$(answers r.txt "pvrlevels roughness=fra6+cn" | tr '\n' ' ')" = "fra6+cnossos-e fra6+cnossos-m " ]
lib_names() { "$bin/$1" "$2=nonesuch" $(case $1 in pvrlevels | pvrsample) echo x.pv y.pv ;; esac) 2>&1 >/dev/null | sed -n 's/.*(\([^()]*\)).*/\1/p' | tr '|' '\n' | sort; }
comp_names() { (cd files && echo "$1 $2=" | completions "$share/bash-completion/completions/$1") |
                   awk 'NR > 1' | grep -vxF -e my.site -e ground.pv -e dir | sort; }
for tp in pvload:train pvrlevels:roughness pvrsample:roughness pvrough:train; do
    t=${tp%:*} p=${tp#*:} want=$(lib_names "$t" "$p")
    [ -n "$want" ] && [ "$(comp_names "$t" "$p")" = "$want" ] && pass "presets-from-library/$t-$p" ||
        fail "presets-from-library/$t-$p" "library: [$(echo $want)], completed: [$(echo $(comp_names "$t" "$p"))]"
done
# pvkernel's soil= takes both soil and site presets; its message for a bare word lists both
want=$("$bin/pvkernel" soil=nonesuch nq=4 2>&1 | grep -o '[a-z0-9-]*|[a-z0-9|-]*' | tr '|' '\n' | sort)
[ -n "$want" ] && [ "$(comp_names pvkernel soil)" = "$want" ] && pass presets-from-library/pvkernel-soil ||
    fail presets-from-library/pvkernel-soil "library: [$(echo $want)], completed: [$(echo $(comp_names pvkernel soil))]"

# zsh through bashcompinit: the same candidates (zsh filters them by the word itself)
zsh -fc 'autoload -U compinit && compinit -u -d "$1/zcd" && autoload -U +X bashcompinit && bashcompinit
    source "$2"; COMP_LINE="pvkernel soil=pa"; COMP_POINT=${#COMP_LINE}; _porovib_pvkernel
    print -l -- "${COMPREPLY[@]}"; COMP_LINE="pvkernel sp"; COMP_POINT=${#COMP_LINE}; _porovib_pvkernel
    print -l -- "${COMPREPLY[@]}"' _ "$T" "$share/bash-completion/completions/pvkernel" > z.txt 2>&1
has z.txt soil=paper-lowperm && has z.txt speed= && ! grep -q "not found\|unrecognized" z.txt && pass zsh-bashcompinit ||
    fail zsh-bashcompinit "$(head -c 300 z.txt)"

# ---- the EXAMPLES of every page run, each tool's lines in order in a fresh
# folder holding the inputs they name, made small: pvkernel's words are
# followed by a small grid, and later words override earlier ones.
pvkernel() { command pvkernel "$@" nq=64 modes=4 accuracy=1 y=8 hydraulic=permeable threads=1; }
export -f pvkernel
mkdir fixture && cd fixture
pvkernel speed=100km/h symmetry=none window=14.4 | pvcouple > static.pv
pvkernel speed=100km/h f0=20 window=14.4 | pvcouple > f20.pv
pvload train=paper5 static.pv > loaded.pv
pvifft components=vx,vz,pf warn=n < loaded.pv > history.pv
pvload train=ice3 static.pv | pvifft components=vx,vz,pf warn=n > hice.pv
printf 'passage train=paper5 speed=100km/h day=40 night=4 history=history.pv\npassage train=ice3 speed=100km/h day=20 night=2 history=hice.pv\n' > line.tt
pvgen n1=4 nframes=2 > a.pv && pvgen n1=4 nframes=2 > b.pv
awk 'BEGIN { print "t,vz"; for (i = 0; i < 4000; i++) printf "%.3f,%.6g\n", i / 1000, 1e-3 * sin(16 * 3.14159265 * i / 1000) }' > rec.csv
pvimport map=vz:vz@y8:z0 rec.csv > rec.pv # a record at 1 kHz: MiniSEED band F, a sound file's whole rate
pvexport out=site.mseed gain=1.2e9 rec.pv && pvexport out=rec.wav rec.pv && pvexport out=passage.wav rec.pv && cp rec.pv passage.pv
printf '%s\n' 'axis speed = 60,80km/h' \
    'run pvkernel speed=${speed} nq=64 modes=4 accuracy=1 y=8 hydraulic=permeable threads=1 > g.pv' \
    'run pvcouple g.pv | pvload train=paper5 | pvifft components=uz warn=n > h.pv' \
    "result uz = pvstat measure=peak component=uz format=text h.pv | awk '\$1 == \"uz\" { print \$7; exit }'" > sweep.study
for v in 60 80; do pvkernel speed=${v}km/h | pvcouple | pvload train=paper5 | pvifft components=vz warn=n > run_$v.pv; done
for f in 12 16; do
    pvkernel speed=100km/h f0=$f window=14.4 | pvcouple > c$f.pv && pvrough train=ice3 c$f.pv > F$f.pv &&
        pvload train=ice3 forces=F$f.pv c$f.pv > dyn_$f.pv && cp dyn_$f.pv rl_$f.pv
done
cd "$T"
ls fixture/rl_16.pv fixture/run_80.pv fixture/line.tt fixture/site.mseed fixture/rec.wav fixture/passage.wav fixture/sweep.study >/dev/null 2>&1 && pass examples/fixture || fail examples/fixture "the inputs were not all made"
# the example lines of a page, as typed (roff's escapes undone)
page_examples() {
    awk '/^\.SH / { on = ($0 == ".SH EXAMPLES"); next } on && !/^\./' "$1" |
        sed -e 's/\\-/-/g' -e "s/\\\\(aq/'/g" -e 's/\\(ga/`/g' -e 's/\\&//g' -e 's/\\e/\\/g'
}
for t in $tools; do
    page=$share/man/man1/$t.1
    [ -f "$page" ] || continue
    rm -rf ex && cp -r fixture ex
    n=0 bad=""
    while IFS= read -r line; do
        n=$((n + 1))
        (cd ex && timeout 300 bash -o pipefail -c "$line" < /dev/null > out 2> err) ||
            bad="'$line': $(head -c 200 ex/err)"
        [ -z "$bad" ] || break
    done < <(page_examples "$page")
    [ "$n" -gt 0 ] && [ -z "$bad" ] && pass "examples/$t" || fail "examples/$t" "${bad:-no examples}"
done
unset -f pvkernel

# ---- make install into a prefix: man and bash-completion find what it put
# there; make uninstall removes it all and nothing else
inst() { env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s -C "$top" VARIANT="$variant" "$@" > make.out 2>&1 ||
         { echo "make $*: $(tail -3 make.out)"; return 1; }; }
P=$T/prefix
mkdir -p "$P/share/man/man1" && echo keep > "$P/share/man/man1/other.1"
if inst install PREFIX="$P"; then
    pass install
    w=$(MANPATH=$P/share/man man -w pvkernel 2>&1)
    [ "$w" = "$P/share/man/man1/pvkernel.1" ] && pass install/man-finds-pvkernel || fail install/man-finds-pvkernel "man -w: $w"
    w=$(MANPATH=$P/share/man man -w 7 porovib 2>&1)
    [ "$w" = "$P/share/man/man7/porovib.7" ] && pass install/man-finds-porovib7 || fail install/man-finds-porovib7 "man -w: $w"
    n=0 miss=""
    for t in $tools; do
        n=$((n + 1))
        [ -x "$P/bin/$t" ] && [ -f "$P/share/man/man1/$t.1" ] && [ -f "$P/share/bash-completion/completions/$t" ] ||
            miss="$miss $t"
    done
    [ -z "$miss" ] && pass install/every-tool || fail install/every-tool "missing:$miss"
    # bash-completion's own loader, as an interactive shell calls it at the first TAB
    c=$(PATH=$P/bin:$PATH XDG_DATA_DIRS=$P/share bash -c ". $bc_main; __load_completion pvkernel && complete -p pvkernel" 2>&1)
    [ "$c" = "complete -F _porovib_pvkernel pvkernel" ] && pass install/bash-completion-loads ||
        fail install/bash-completion-loads "$c"
    c=$(PATH=$P/bin:$PATH XDG_DATA_DIRS=$P/share bash -c ". $bc_main; __load_completion pvcouple || exit 1
        COMP_LINE=\"pvcouple embankment=paper-\"; COMP_POINT=\${#COMP_LINE}; _porovib_pvcouple; echo \${COMPREPLY[*]}" 2>&1)
    [ "$c" = "paper-stiff" ] && pass install/bash-completion-answers || fail install/bash-completion-answers "$c"
    "$P/bin/pvinfo" --version > v.txt 2>&1 && has v.txt "pvinfo (porovib)" && pass install/tool-runs ||
        fail install/tool-runs "$(head -c 200 v.txt)"
    if inst uninstall PREFIX="$P"; then
        left=$(cd "$P" && find . -mindepth 1 | sort | tr '\n' ' ')
        [ "$left" = "./share ./share/man ./share/man/man1 ./share/man/man1/other.1 " ] && pass uninstall/exactly ||
            fail uninstall/exactly "left: $left"
    else
        fail uninstall "$(cat make.out | tail -3)"
    fi
    P2=$T/prefix2 && mkdir "$P2" && inst install PREFIX="$P2" && inst uninstall PREFIX="$P2" &&
        [ -z "$(ls -A "$P2")" ] && pass uninstall/prefix-empty || fail uninstall/prefix-empty "left: $(cd "$P2" && find . | head)"
    # a staged install (packaging): everything under DESTDIR/PREFIX, undone the same way
    D=$T/stage
    if inst install DESTDIR="$D" PREFIX=/opt/pv; then
        out=$(cd "$D" && find . -mindepth 1 ! -path './opt' ! -path './opt/pv' ! -path './opt/pv/*' | head -3)
        [ -z "$out" ] && [ -f "$D/opt/pv/share/man/man1/pvkernel.1" ] && [ -x "$D/opt/pv/bin/pvkernel" ] &&
            pass install/destdir || fail install/destdir "outside DESTDIR/PREFIX: $out"
        inst uninstall DESTDIR="$D" PREFIX=/opt/pv && [ -z "$(ls -A "$D")" ] && pass uninstall/destdir ||
            fail uninstall/destdir "left: $(cd "$D" && find . | head -5)"
    else
        fail install/destdir "$(tail -3 make.out)"
    fi
else
    fail install "$(tail -3 make.out)"
fi
