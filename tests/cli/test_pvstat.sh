#!/usr/bin/env bash
# pvstat from the command line: tables as frames and as text, sweeps across
# runs, pore pressure versus depth, and clear errors. The measures themselves
# are checked against closed forms in tests/unit/test_vibmeasure.c.
suite=pvstat
. "$(dirname "$0")/lib.sh"
syn=${PV_BIN:-$top/build/rel/bin}/../tests/test_chain_synth

"$syn" gen nq=256 V=50 T=8 s=4 nr=3 > c.pv
pvload train=single c.pv | pvifft pad=2 > h.pv
run pvstat h.pv
expect summary-runs 0
pvinfo "$T/out" > info.txt
check stat-kind has info.txt "kind=stat"
check quantity-axis has info.txt "names=peak,t_peak,rms_max,KB_Fmax,VdB"
run pvstat format=text h.pv
expect summary-text 0
check summary-header has "$T/out" "# component receiver y[m] z[m] hydraulic unit peak t_peak[s] rms_max KB_Fmax VdB"
# the uz peak of receiver 0: 3 / (s sqrt(2 pi)) at t = 0
uz0='$1 == "uz" && $2 == "y0:z0" && $5 == "permeable"'
p=$(field "$T/out" "$uz0" 7) tp=$(field "$T/out" "$uz0" 8)
near "$p" "$(calc '3 / (4 * sqrt(2 * 3.141592653589793))')" 1e-9 && near "$tp" 0 0 &&
    pass peak-value || fail peak-value "$(grep '^uz y0:z0' "$T/out")"
# every uz row (3 receivers, 2 cases) has KB_Fmax nan, and its other measures are numbers
awk "$AWK_NUM"'$1 == "uz" { n++; num($7); num($8); num($9); if ($10 != "nan") bad++ } END { exit !(n == 6 && !bad && !nonnum) }' "$T/out" &&
    pass kb-only-for-velocity || fail kb-only-for-velocity "uz has a KB_Fmax: $(grep '^uz' "$T/out")"

# pore pressure versus depth: receivers at y = 0, z = 0, 1, 2; one column per case
run pvstat measure=depth format=text h.pv
expect depth-runs 0
check depth-header has "$T/out" "# z[m] permeable[Pa] impermeable[Pa]"
numeric "$T/out" 3 && awk '!/^#/ && NF == 3 { n++; p = 4 / (4 * sqrt(2 * 3.141592653589793)) * (1 + 0.5 * $1);
    e = $2 - p; if (e < 0) e = -e; if (e > m) m = e; e = $3 - 1.25 * p; if (e < 0) e = -e; if (e > m) m = e }
    END { exit !(n == 3 && m < 1e-9) }' "$T/out" && pass depth-values || fail depth-values "$(cat "$T/out")"

# a speed sweep across runs: one row per run, sorted by speed
"$syn" gen nq=256 V=40 T=8 s=4 | pvload train=single | pvifft components=vz > v40.pv
"$syn" gen nq=256 V=60 T=8 s=4 | pvload train=single | pvifft components=vz > v60.pv
pvifft components=vz < <(pvload train=single c.pv) > v50.pv
run pvstat measure=sweep format=text v60.pv v40.pv v50.pv
expect sweep-runs 0
check sweep-header has "$T/out" "# speed[m/s] permeable[m/s] impermeable[m/s]"
numeric "$T/out" 3 && awk '!/^#/ && NF == 3 { s = s $1 "," } END { exit !(s == "40,50,60,") }' "$T/out" && pass sweep-sorted ||
    fail sweep-sorted "$(cat "$T/out")"
run pvstat measure=sweep value=kbfmax v40.pv v50.pv
expect sweep-kbfmax-frames 0
# a frequency sweep: f0 = load.omega / 2 pi
"$syn" gen nq=256 V=50 T=8 s=4 omega=31.415926535897931 | pvload train=single | pvifft components=vz > f5.pv
run pvstat measure=sweep sweep=f0 format=text v50.pv f5.pv
expect f0-sweep 0
check f0-header has "$T/out" "# f0[Hz] permeable[m/s]"

run pvstat measure=bands format=text v50.pv
expect bands-runs 0
check bands-header has "$T/out" "# f[Hz] f_nominal[Hz] vz@y0:z0@permeable[dB]"
# 20 bands; the levels are numbers up to the 25 Hz band (dt = 1/64 s: bands above 32 Hz are nan)
awk "$AWK_NUM"'!/^#/ { n++; num($1); num($2); if ($1 < 26) for (i = 3; i <= NF; i++) num($i) } END { exit !(n == 20 && NF == 8 && !nonnum) }' "$T/out" &&
    pass bands-rows || fail bands-rows "$(cat "$T/out")"
run pvstat measure=kbf v50.pv
expect kbf-series 0
run pvstat measure=rms tau=1s format=text h.pv
expect rms-series 0

bad() {
    local name=$1 want=$2 text=$3
    shift 3
    run pvstat "$@"
    if [ "$rc" -eq "$want" ] && grep -qF -- "$text" "$T/err" && [ ! -s "$T/out" ] &&
        [ "$(wc -l < "$T/err")" -eq 1 ] && grep -q '^pvstat: ' "$T/err"; then
        pass "$name"
    else
        fail "$name" "status $rc, stdout $(wc -c < "$T/out") bytes, stderr: $(head -c 300 "$T/err")"
    fi
}
bad kbf-needs-velocity 2 "measure=kbf needs a velocity (vx, vy, vz); 'uz'" measure=kbf component=uz format=text h.pv
bad no-component 2 "has no component 'vx'" component=vx format=text h.pv
bad sweep-one-speed 2 "the 2 runs share one speed and one f0" measure=sweep format=text v50.pv v50.pv
bad wrong-kind 3 "pvstat needs a 'history' frame, got a 'coupled' frame" format=text c.pv
head -c 5000 h.pv > cut.pv
bad truncated 3 "truncated" format=text cut.pv
bad truncated-second 3 "truncated" measure=sweep format=text v40.pv cut.pv

# docs/TOOLS-chain.md names every parameter of pvload, pvifft and pvstat
for t in pvload pvifft pvstat; do
    missing="" n=0
    "$t" -h > help.txt || { fail "params-documented/$t" "$t -h failed"; continue; }
    for p in $(<help.txt awk '/^parameters/ { on = 1; getline; next } on && /^  [a-z]/ { print $1 } on && /^$/ { on = 0 }'); do
        n=$((n + 1))
        grep -qF -- "$p=" "$top/docs/TOOLS-chain.md" || missing="$missing $p"
    done
    [ "$n" -gt 3 ] && [ -z "$missing" ] && pass "params-documented/$t" || fail "params-documented/$t" "missing:$missing (of $n)"
done
