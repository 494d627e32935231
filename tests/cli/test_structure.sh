#!/usr/bin/env bash
# The function-size rule (docs/ARCHITECTURE.md, "The size rule"): no function
# in tools/ over 60 lines, none in lib/ over 80, measured from the line that
# names it to its closing brace by universal-ctags' own C parser (Debian
# universal-ctags, in .ci/deps; its absence fails the suite, never skips it).
suite=structure
. "$(dirname "$0")/lib.sh"

# Functions tolerated over the limit, one "FILE NAME" a line: none. A
# function added here must say why in its commit; a listed function that no
# longer exceeds its limit fails the suite, so that the list cannot go stale.
tolerated=""

if ! ctags --version 2>/dev/null | grep -q 'Universal Ctags'; then
    fail universal-ctags "universal-ctags is not installed (Debian: apt-get install universal-ctags; .ci/deps)"
    exit 0
fi

# lines FILE...: "LINES FILE NAME" per function definition (C kind f: bodies only)
lines() {
    (cd "$top" && ctags --language-force=C --fields=+ne --c-kinds=f -o - "$@") |
        awk -F'\t' '{ l = e = 0
                      for (i = 4; i <= NF; i++) { if ($i ~ /^line:/) l = substr($i, 6); if ($i ~ /^end:/) e = substr($i, 5) }
                      print (e > 0 ? e - l + 1 : -1), $2, $1 }'
}
(cd "$top" && ls tools/*.c tools/*.h lib/*/*.c lib/*/*.h 2>/dev/null) > files
mapfile -t src < files
lines "${src[@]}" > sizes
# the parser must see what is there: every tool's main, and an end line for every function
check parser-sees-every-main test "$(awk '$3 == "main"' sizes | wc -l)" -eq "$(ls "$top"/tools/*.c | wc -l)"
check parser-sees-every-end test -z "$(awk '$1 < 1' sizes)"
# a check that can fail: the measure of a function whose length is known
check parser-measures-lines test "$(awk '$2 == "lib/ground/groundfreq.c" && $3 == "pv_ground_media" { print $1 }' sizes)" = 4

over=$(awk '($2 ~ /^tools\// && $1 > 60) || ($2 ~ /^lib\// && $1 > 80) { print $2, $3, $1 }' sizes)
new="" stale=""
while read -r f n c; do
    [ -n "$f" ] || continue
    grep -qx "$f $n" <<< "$tolerated" || new="$new $f:$n ($c lines)"
done <<< "$over"
while read -r f n; do
    [ -n "$f" ] || continue
    grep -q "^$f $n " <<< "$over" || stale="$stale $f:$n"
done <<< "$tolerated"
check tools-at-most-60-lib-at-most-80 test -z "$new"
[ -z "$new" ] || echo "  over the limit:$new"
check tolerated-list-not-stale test -z "$stale"
[ -z "$stale" ] || echo "  listed but within the limit now (delete from the list):$stale"

# No circles between the library's files: a file never calls into one that
# calls it back (directly or around a loop). Each object's undefined symbols
# are resolved to the object of its layer's archive that defines them, and
# the "needs" pairs must sort (tsort finds any loop).
arch=$(dirname "${PV_BIN:-$top/build/rel/bin}")/lib
for a in "$arch"/libpv*.a; do
    nm -A "$a" 2>/dev/null | awk '{ split($1, p, ":"); o = p[2]
        if ($(NF-1) == "U") need[o] = need[o] " " $NF; else if ($(NF-1) ~ /^[TDBR]$/) def[$NF] = o }
        END { for (o in need) { n = split(need[o], s, " "); for (i = 1; i <= n; i++)
                  if ((s[i] in def) && def[s[i]] != o) print o, def[s[i]] } }'
done | sort -u > needs
check objects-were-read test "$(wc -l < needs)" -gt 20
loops=$(tsort needs 2>&1 >/dev/null | grep -v "input contains a loop" | sed 's/^tsort: //' | tr '\n' ' ')
check no-file-calls-back test -z "$loops"
[ -z "$loops" ] || echo "  files in a loop: $loops"
