#!/usr/bin/env bash
# The value helpers of lib.sh: each refuses what a value check must not pass
# on, a missing or repeated row, an empty value, NaN, infinity, text.
suite=clilib
. "$(dirname "$0")/lib.sh"

refuses() { # NAME CMD...: passes when the command fails
    local name=$1
    shift
    if "$@" 2>/dev/null; then fail "$name" "accepted: $*"; else pass "$name"; fi
}
check isnum-numbers isnum 1 -2.5 +3e-7 .5 7. 1E+3
for x in "" nan -nan NaN inf -inf 0x10 1e 1.2.3 "1 2" abc; do
    refuses "isnum-refuses-'$x'" isnum "$x"
done
check lt-numbers lt 1 2 3
refuses lt-false lt 2 1
refuses lt-one-false lt 1 2 0.5
refuses lt-empty lt "" 1
refuses lt-empty-bound lt 1 ""
refuses lt-nan lt nan 1
refuses lt-no-bound lt 1
check gt-numbers gt 3 2
refuses gt-nan gt nan -1
check between-inside between 2 1 3
refuses between-outside between 4 1 3
refuses between-nan between nan 1 3
check near-inside near 1.05 1 0.1
check near-exact near 0 -0 0
refuses near-outside near 1.2 1 0.1
refuses near-nan near nan 1 1
refuses near-empty near "" 0 1
check calc-value sh -c '[ "$1" = 3 ]' _ "$(calc 'a * 1.5' a=2)"
refuses calc-nan calc 'a * 1.5' a=nan
refuses calc-empty calc 'a * 1.5' a=

printf '# a comment\nvz y0:z0 1.5\nuz y0:z0 2.5\nvz y0:z3 nan\nvz y0:z9 x\nvz y0:z9 y\n' > t.txt
check row-one sh -c '[ "$1" = "uz y0:z0 2.5" ]' _ "$(row t.txt '$1 == "uz"')"
refuses row-none row t.txt '$1 == "ax"'
refuses row-several row t.txt '$1 == "vz"'
check field-number sh -c '[ "$1" = 1.5 ]' _ "$(field t.txt '$2 == "y0:z0" && $1 == "vz"' 3)"
refuses field-nan field t.txt '$2 == "y0:z3"' 3
refuses field-missing field t.txt '$2 == "y0:z4"' 3
refuses field-repeated field t.txt '$2 == "y0:z9"' 3

printf '  meta: a=1\n  meta: b=nan\n  meta: c=1\n  meta: c=2\n' > m.txt
check meta-value sh -c '[ "$1" = 1 ]' _ "$(meta m.txt a)"
refuses meta-nan meta m.txt b
refuses meta-repeated meta m.txt c
refuses meta-missing meta m.txt d

printf '1 2\n\n# c\n3 4\n' > n.txt
check numeric-ok numeric n.txt 2
refuses numeric-count numeric n.txt 3
printf '1 2\n3 -nan\n' > n2.txt
refuses numeric-nan numeric n2.txt
: > n3.txt
refuses numeric-empty numeric n3.txt
check awk-num awk "$AWK_NUM"'NF && !/^#/ { num($1) } END { exit !(nonnum == 0) }' n.txt
refuses awk-num-nan awk "$AWK_NUM"'{ num($2) } END { exit !(nonnum == 0) }' n2.txt

printf 'frame 0\n  stats: |z| min=0  nan=0 inf=0\nframe 1\n  stats: |z| min=0  nan=0 inf=0\nx.pv: 2 frames, 10 bytes\n' > f.txt
check finite-ok finite f.txt
sed 's/frame 1/frame 1/; 4s/nan=0/nan=3/' f.txt > f2.txt
refuses finite-nan finite f2.txt
grep -v 'stats' f.txt > f3.txt
refuses finite-no-stats finite f3.txt
sed 2d f.txt > f4.txt
refuses finite-frame-without-stats finite f4.txt

# Time limits scale with the machine: a reference run four times slower than
# the quiet machine's measures a scale of 4 (or 5, rounded up with the fork),
# and limits four times longer; a scale given is taken; one that is not a
# whole number >= 1 is a FAIL line, not a silent default.
scale_of() { # ENV...: the scale lib.sh measures or takes with ENV
    env -u PV_TIME_SCALE "$@" bash -c 'suite=probe; . "$1"; echo "scale=$PV_TIME_SCALE"' _ "$top/tests/cli/lib.sh"
}
s=$(scale_of PV_TIME_REF_MS=100 PV_TIME_REFERENCE="sleep 0.4")
[[ $s == scale=4 || $s == scale=5 ]] && pass time-scale-slow-machine || fail time-scale-slow-machine "$s"
s=$(scale_of PV_TIME_REF_MS=100000 PV_TIME_REFERENCE="true")
[ "$s" = scale=1 ] && pass time-scale-at-least-one || fail time-scale-at-least-one "$s"
s=$(scale_of PV_TIME_SCALE=7)
[ "$s" = scale=7 ] && pass time-scale-given || fail time-scale-given "$s"
s=$(scale_of PV_TIME_SCALE=0.5)
grep -q '^FAIL probe/time-scale: ' <<<"$s" && pass time-scale-bad-refused || fail time-scale-bad-refused "$s"
s=$(scale_of PV_TIME_REFERENCE=false)
grep -q '^FAIL probe/time-scale: ' <<<"$s" && pass time-scale-failed-reference || fail time-scale-failed-reference "$s"
check limit-scaled sh -c '[ "$1" -eq $((60 * PV_TIME_SCALE)) ]' _ "$(limit 60)"
t0=$SECONDS
PV_TIME_SCALE=1 within 1 sleep 30
st=$?
[ "$st" -eq 124 ] && [ $((SECONDS - t0)) -lt 10 ] && pass within-kills-a-hang || fail within-kills-a-hang "status $st after $((SECONDS - t0)) s"
