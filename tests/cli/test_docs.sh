#!/usr/bin/env bash
# Keeps docs/TOOLS.md honest: every example shown as "    $ command" followed
# by its output must print exactly that output, and every parameter of the
# documented tools must appear in the page.
suite=docs
. "$(dirname "$0")/lib.sh"
doc=$top/docs/TOOLS.md

# Split the page into example files: ex_N.cmd and ex_N.want.
awk -v dir="$T" '
    /^    \$ / { n++; sub(/^    \$ /, ""); print > (dir "/ex_" n ".cmd"); close(dir "/ex_" n ".cmd");
                out = dir "/ex_" n ".want"; printf "" > out; inex = 1; next }
    inex && /^    / { sub(/^    /, ""); print >> out; next }
    { inex = 0 }
' "$doc"
n=0
for c in "$T"/ex_*.cmd; do
    [ -f "$c" ] || continue
    n=$((n + 1))
    base=${c%.cmd}
    bash -c "$(cat "$c")" > "$base.got" 2>&1
    # a stream's size counts its history lines, whose version (0.1.0+git
    # describe) varies from build to build: the summary's byte count is not compared
    for f in "$base.got" "$base.want"; do sed -E 's/(frames?), [0-9]+ bytes;/\1, N bytes;/' "$f" > "$f.n"; done
    if cmp -s "$base.got.n" "$base.want.n"; then
        pass "example/$(basename "$base")"
    else
        fail "example/$(basename "$base")" "'$(cat "$c")' printed: $(head -c 300 "$base.got")"
    fi
done
[ $n -ge 3 ] && pass examples-found || fail examples-found "only $n examples in TOOLS.md"

for t in pvinfo pvdump pvcat pvgen; do
    missing="" n=0
    "$t" -h > help.txt || { fail "params-documented/$t" "$t -h failed"; continue; }
    for p in $(<help.txt awk '/^parameters/ { on = 1; getline; next } on && /^  [a-z]/ { print $1 } on && /^$/ { on = 0 }'); do
        n=$((n + 1))
        case $p in n[23]|o[123]|d[123]|label[123]|unit[123]|coords[123]|labels[123]) continue ;; esac
        grep -qF -- "\`$p=\`" "$doc" || missing="$missing $p"
    done
    [ "$n" -gt 1 ] && [ -z "$missing" ] && pass "params-documented/$t" || fail "params-documented/$t" "missing:$missing (of $n)"
done
