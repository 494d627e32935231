#!/usr/bin/env bash
# Writes porovib(7) to stdout from share/porovib.7.in on stdin: @VERSION@
# becomes the tools' version and @TOOLS@ a list of every tool given, its page
# and its purpose (the first line of its -h). Usage: porovib7.sh TOOL...
set -eu
[ $# -gt 0 ] || { echo "porovib7.sh: no tools given" >&2; exit 2; }
version=$("$1" --version | awk '{ print $NF }')
list=$(mktemp); trap 'rm -f "$list"' EXIT
for t in "$@"; do
    line=$("$t" -h | head -n 1)           # "pvkernel - its purpose"
    name=${line%% - *} purpose=${line#* - }
    [ "$name" = "$(basename "$t")" ] || { echo "porovib7.sh: $t -h starts '$line'" >&2; exit 1; }
    printf '.TP\n\\fB%s\\fR(1)\n%s\n' "$name" \
        "$(printf '%s' "$purpose" | sed -e 's/\\/\\e/g' -e 's/-/\\-/g' -e "s/'/\\\\(aq/g" -e 's/^\./\\\&./')"
done > "$list"
awk -v version="$version" -v list="$list" '
    /^@TOOLS@$/ { while ((getline l < list) > 0) print l; next }
    { gsub(/@VERSION@/, version); print }'
