#!/usr/bin/env bash
# samestream A B: exits 0 when two streams hold the same frames: the same
# payloads to the last bit (pvdump digits=17) and the same metadata except the
# history lines, which carry the build's version. For refactors that must not
# change results (issue 9): tests/samestream.sh before.pv after.pv
set -u
[ $# -eq 2 ] || { echo "usage: tests/samestream.sh A.pv B.pv" >&2; exit 2; }
bin=${PV_BIN:-$(dirname "$0")/../bin}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
for i in 1 2; do
    f=$1; [ "$i" = 2 ] && f=$2
    "$bin/pvinfo" stats=n "$f" | grep -E '^  (meta|axis|case)' > "$t/m$i" || { echo "samestream: cannot read $f" >&2; exit 2; }
    "$bin/pvdump" digits=17 "$f" > "$t/d$i" || { echo "samestream: cannot dump $f" >&2; exit 2; }
done
if ! cmp -s "$t/d1" "$t/d2"; then echo "samestream: payloads differ: $(diff "$t/d1" "$t/d2" | head -3 | tr '\n' ' ')"; exit 1; fi
if ! cmp -s "$t/m1" "$t/m2"; then echo "samestream: metadata differ: $(diff "$t/m1" "$t/m2" | head -3 | tr '\n' ' ')"; exit 1; fi
echo "samestream: same ($(wc -l < "$t/d1") payload lines, $(wc -l < "$t/m1") metadata lines)"
