#!/usr/bin/env bash
# pvcouple from the command line: the coupled frames, force balance in the
# metadata, and clear errors for wrong streams and inconsistent parameters.
suite=pvcouple
. "$(dirname "$0")/lib.sh"

pvkernel modes=8 nq=8 accuracy=1 z=3 > g.pv
run pvcouple g.pv
expect runs 0
cp "$T/out" c.pv
pvinfo c.pv > info.txt
check four-frames has info.txt "4 frames"
check coupled-kind has info.txt "kind=coupled"
check receivers-rail-top has info.txt "names=y0:z0,y0:z3,rail,top"
check kernel-history-kept has info.txt "history: pvkernel"
check couple-history has info.txt "history: pvcouple"
check no-nan finite info.txt
# the force on the ground is close to the axle load for the weak sleeper form
awk -F'[=,]' "$AWK_NUM"'/couple.fz_ground/ { if (!(isnum($2) && $2 >= 0.9 && $2 <= 1.1)) bad = 1; n++ } END { exit !(n == 4 && !bad) }' info.txt &&
    pass force-near-axle-load || fail force-near-axle-load "couple.fz_ground out of [0.9, 1.1]"
run pvcouple g.pv < /dev/null
expect stdin-file-ok 0
cat g.pv | pvcouple track=none > /dev/null && pass pipe-track-none || fail pipe-track-none "status $?"

# extrapolate=y: every component is 2 x(M) - x(M/2) of the plain solves, the
# .half ones 2 x(M/2) - x(M/4) (Richardson in 1/M, docs/ACCURACY.md)
hasnot info.txt "couple.extrapolate" && pass plain-not-extrapolated ||
    fail plain-not-extrapolated "couple.extrapolate in a plain stream"
pvcouple extrapolate=y g.pv > ce.pv && pvcouple modes=4 check=n g.pv > c4.pv && pvcouple modes=2 check=n g.pv > c2.pv &&
    pvcouple check=n g.pv > c8.pv || fail extrapolate-runs "status $?"
# richardson_maxrel X SEL HI LO: largest |x - (2 hi - lo)| over the largest |x|, SEL a component of X
richardson_maxrel() {
    local c=${2%.half}
    paste -d' ' <(pvdump digits=17 select=component:"$2" "$1" | grep -v '^#' | grep .) \
        <(pvdump digits=17 select=component:"$c" "$3" | grep -v '^#' | grep .) \
        <(pvdump digits=17 select=component:"$c" "$4" | grep -v '^#' | grep .) |
        awk '{ r = 2 * $7 - $11; i = 2 * $8 - $12; d = sqrt((r - $3)^2 + (i - $4)^2); a = sqrt($3^2 + $4^2)
               n++; if (a > m) m = a; if (d > dm) dm = d } END { if (!n || !m) print "nan"; else printf "%.3g\n", dm / m }'
}
ok=1
for c in ux uz pf; do
    lt "$(richardson_maxrel ce.pv $c c8.pv c4.pv)" 1e-14 || ok=0
    lt "$(richardson_maxrel ce.pv $c.half c4.pv c2.pv)" 1e-14 || ok=0
done
[ $ok = 1 ] && pass extrapolated-is-richardson ||
    fail extrapolated-is-richardson "ux: $(richardson_maxrel ce.pv ux c8.pv c4.pv), .half: $(richardson_maxrel ce.pv ux.half c4.pv c2.pv)"
pvinfo ce.pv > infoe.txt
check extrapolate-in-meta has infoe.txt "couple.extrapolate=richardson"
check extrapolate-keeps-half-modes has infoe.txt "couple.half_modes=4"

bad() {
    local name=$1 want=$2 text=$3
    shift 3
    run "$@"
    if [ "$rc" -eq "$want" ] && grep -qF -- "$text" "$T/err" && [ ! -s "$T/out" ]; then
        pass "$name"
    else
        fail "$name" "status $rc (want $want), stdout $(wc -c < "$T/out") bytes, stderr: $(head -c 200 "$T/err")"
    fi
}
pvgen n1=4 > table.pv
bad wrong-kind 3 "ground" pvcouple table.pv
bad sleepers-wider-than-embankment 2 "b_s" pvcouple b_s=5 g.pv
bad rails-outside-sleepers 2 "rails" pvcouple b_R=1.25 g.pv
bad zero-height 2 "d" pvcouple d=0 g.pv
bad zero-modes 2 "modes" pvcouple modes=0 g.pv
bad too-many-modes 2 "exceeds" pvcouple modes=9 g.pv
bad footprint-mismatch 2 "footprint" pvcouple ae=3 g.pv
bad extrapolate-too-few-modes 2 "extrapolate=y with 4 modes" pvcouple extrapolate=y modes=4 g.pv
head -c 5000 g.pv > cut.pv
bad truncated 3 "truncated" pvcouple cut.pv
