#!/usr/bin/env bash
# Every docs/ path named in the code, the tests, the pipelines, the Makefile,
# README.md, docs/*.md and the help of every tool exists, and so does the
# target of every relative link between the pages of docs/. A failure names
# each missing path and where it is named.
suite=docrefs
. "$(dirname "$0")/lib.sh"

# refs FILE...: "where<TAB>path" for each docs/ path named in the files
refs() {
    grep -IonE 'docs/[A-Za-z0-9_./-]+' "$@" 2>/dev/null |
        awk '{ i = index($0, "docs/"); w = substr($0, 1, i - 2); p = substr($0, i)
               sub(/[.]+$/, "", p); print w "\t" p }'
}
# missing: reads "where<TAB>path", prints "path (named in where)" for those that do not exist
missing() {
    local w p
    while IFS=$'\t' read -r w p; do
        [ -e "$top/$p" ] || printf ' %s (named in %s)' "$p" "$w"
    done
}

cd "$top"
refs -r lib tools tests pipelines Makefile README.md docs/*.md > "$T/refs.txt"
cd "$T"
n=$(wc -l < refs.txt)
m=$(missing < refs.txt)
[ "$n" -gt 20 ] && [ -z "$m" ] && pass source-docs-paths-exist ||
    fail source-docs-paths-exist "missing:$m (of $n references)"

# relative links between the pages of docs/: [text](PAGE.md) or (PAGE.md#anchor)
(cd "$top/docs" && grep -onE '\]\([^):#]+\.md' *.md) | sed -E 's/:\]\(/\t/' |
    awk -F'\t' '{ print "docs/" $1 "\tdocs/" $2 }' > links.txt
m=$(missing < links.txt)
[ -s links.txt ] && [ -z "$m" ] && pass docs-links-exist || fail docs-links-exist "missing:$m"

# the help of every tool
for t in $(cd "$top/tools" && ls *.c | sed 's/\.c$//'); do
    if ! "$t" -h > "help-$t.txt" 2>&1; then
        fail "help-docs-paths-exist/$t" "$t -h failed"
        continue
    fi
    m=$(refs "help-$t.txt" | sed "s|^[^\t]*|$t -h|" | missing)
    [ -z "$m" ] && pass "help-docs-paths-exist/$t" || fail "help-docs-paths-exist/$t" "missing:$m"
done
