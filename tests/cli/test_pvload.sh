#!/usr/bin/env bash
# pvload from the command line: the axle sum on synthetic coupled streams
# (tests/unit/test_chain_synth.c), several harmonics in lockstep, train files,
# and clear one-line errors with nothing half-written for bad input.
suite=pvload
. "$(dirname "$0")/lib.sh"
syn=${PV_BIN:-$top/build/rel/bin}/../tests/test_chain_synth

"$syn" gen nq=64 V=50 T=8 > c.pv
run pvload train=single c.pv
expect single-runs 0
cp "$T/out" l.pv
pvinfo l.pv > info.txt
check loaded-kind has info.txt "kind=loaded"
check sixty-four-frames has info.txt "64 frames"
check harmonic-axis has info.txt "axis 4: harmonic"
check train-meta has info.txt "train.axles=1"
check history-kept has info.txt "history: test_chain_synth"
check history-added has info.txt "history: pvload"
# one axle of 1 N: the loaded values are H itself
pvdump digits=17 header=n c.pv | awk 'NF {print $NF, $(NF-1)}' > c.txt
pvdump digits=17 header=n l.pv | awk 'NF {print $NF, $(NF-1)}' > l.txt
check unit-axle-is-H sh -c '[ -s c.txt ] && cmp -s c.txt l.txt'

# S(q) = sum F_k exp(i q pos_k): a two-axle file against the closed form at each q
printf 'name pair\nunits kN\n0 100\n25 50 # kN\n' > pair.train
pvload train=pair.train c.pv | pvdump select=component:uz,receiver:0,hydraulic:permeable,harmonic:h0 digits=17 header=n > pair.txt
pvdump select=component:uz,receiver:0,hydraulic:permeable digits=17 header=n c.pv > one.txt
pvinfo c.pv | awk -F= '/meta: q=/ {print $2}' > q.txt; grep -v '^$' one.txt > one1.txt; grep -v '^$' pair.txt > pair1.txt
paste q.txt one1.txt pair1.txt | awk "$AWK_NUM"'{ q = num($1); hr = num($2); hi = num($3);
    sr = 1e5 + 5e4 * cos(25 * q); si = 5e4 * sin(25 * q);
    er = hr * sr - hi * si - num($4); ei = hr * si + hi * sr - num($5); e = sqrt(er^2 + ei^2) / (1.5e5 * sqrt(hr^2 + hi^2));
    if (e > m) m = e; n++ } END { exit !(nonnum == 0 && n == 64 && NF == 5 && m < 1e-14) }' &&
    pass axle-sum || fail axle-sum "loaded != S(q) H"

# two harmonics in lockstep: amplitudes, phases and the Omega list
"$syn" gen nq=64 V=50 T=8 omega=31.4159 > c5.pv
run pvload train=single amp=1,0.5 phase=0,90 c.pv c5.pv
expect two-harmonics 0
pvinfo "$T/out" > h2.txt
check harmonic-omega has h2.txt "harmonic.omega=0,31.4159"
check harmonic-phase has h2.txt "harmonic.phase=0,90"
pvdump frames=0 select=component:uz,receiver:0,hydraulic:permeable,harmonic:h1 digits=17 header=n "$T/out" > h1.txt
pvdump frames=0 select=component:uz,receiver:0,hydraulic:permeable digits=17 header=n c5.pv > c51.txt
grep -v '^$' c51.txt > c51n.txt; grep -v '^$' h1.txt > h1n.txt
paste c51n.txt h1n.txt > ch.txt
numeric ch.txt 1 && awk '{ er = $3 + 0.5 * $2; ei = $4 - 0.5 * $1; exit !(NF == 4 && sqrt(er^2 + ei^2) < 1e-15 * sqrt($1^2 + $2^2)) }' ch.txt &&
    pass harmonic-amplitude || fail harmonic-amplitude "0.5 exp(i 90 deg) not applied"

# presets print as train files that read back the same
run pvload train=paper5 print=y
expect print-runs 0
cp "$T/out" p5.train
check print-axles has p5.train "# 20 axles, 118.975 m first to last"
pvload train=paper5 c.pv | pvdump digits=10 header=n > a.txt
pvload train=p5.train c.pv | pvdump digits=10 header=n > b.txt
check print-roundtrip sh -c '[ -s a.txt ] && cmp -s a.txt b.txt'
run pvload train=paper5 speed=180km/h c.pv
expect speed-kmh-matches 0

# Bad input: one line naming the tool and the place, non-zero exit, no frames.
bad() {
    local name=$1 want=$2 text=$3
    shift 3
    run pvload "$@"
    if [ "$rc" -eq "$want" ] && grep -qF -- "$text" "$T/err" && [ ! -s "$T/out" ] &&
        [ "$(wc -l < "$T/err")" -eq 1 ] && grep -q '^pvload: ' "$T/err"; then
        pass "$name"
    else
        fail "$name" "status $rc, stdout $(wc -c < "$T/out") bytes, stderr: $(head -c 300 "$T/err")"
    fi
}
printf 'units kN\n0 152\n2.5 -152\n' > neg.train
printf 'units kN\n0 152\n17.375 152\n2.5 152\n' > unsorted.train
printf 'units kN\n0 152\n2.5 152\n2.5 152\n' > dup.train
printf '# no axles\nname nothing\n' > empty.train
bad negative-load 2 "neg.train:3: axle load -152 is negative" train=neg.train c.pv
bad unsorted-axles 2 "unsorted.train:4: axle at 2.5 m is ahead of the previous one at 17.375 m" train=unsorted.train c.pv
bad duplicate-axles 2 "dup.train:4: duplicate axle at 2.5 m (also on line 3)" train=dup.train c.pv
bad empty-train 2 "empty.train: no axles (an empty train)" train=empty.train c.pv
bad unknown-train 2 "unknown train 'ice9'" train=ice9 c.pv
bad speed-zero 2 "speed=0 is outside the range [0.01, 300] m/s" speed=0 c.pv
bad speed-too-high 2 "speed=1200km/h (333.333 m/s) is outside the range [0.01, 300] m/s" speed=1200km/h c.pv
bad speed-mismatch 2 "does not match the stream's load.speed = 50 m/s" speed=250km/h c.pv
"$syn" gen nq=8 V=400 > fast.pv
bad stream-too-fast 3 "fast.pv: speed 400 m/s (1440 km/h) is outside the range [0.01, 300] m/s of every tool" fast.pv
"$syn" gen nq=64 V=50 T=8 hydraulic=permeable > perm.pv
bad missing-hydraulic 2 "perm.pv frame 0 has no hydraulic case 'impermeable' (it has: permeable)" hydraulic=impermeable perm.pv
bad missing-hydraulic-2nd 2 "perm.pv frame 0 has no hydraulic case 'impermeable'" amp=1,1 phase=0,0 c.pv perm.pv
"$syn" gen nq=32 V=50 T=8 > c32.pv
bad different-q-grid 3 "not the same q grid" amp=1,1 phase=0,0 c.pv c32.pv
"$syn" gen nq=64 V=50 T=16 > t16.pv
bad different-dq 3 "not the same q grid" amp=1,1 phase=0,0 c.pv t16.pv
"$syn" gen nq=64 V=40 T=8 > v40.pv
bad different-speed 3 "load.speed = 40 m/s differs from 50 m/s" amp=1,1 phase=0,0 c.pv v40.pv
bad amp-count 2 "2 input streams need 2 values in amp= and phase=" c.pv c5.pv
bad wrong-kind 3 "pvload needs a 'coupled' frame, got a 'loaded' frame" l.pv
: > empty.pv
bad empty-stream 3 "empty.pv: no frames" empty.pv

# A truncated stream: the complete frames before the damage, then exit 3;
# what was written reads as frames, and pvinfo calls the q stream incomplete.
head -c 3000 c.pv > cut.pv
run pvload cut.pv
pvinfo "$T/out" > "$T/info" 2>/dev/null; irc=$?
if [ "$rc" -eq 3 ] && grep -q "truncated" "$T/err" && [ "$irc" -eq 3 ] && grep -q "INCOMPLETE" "$T/info" &&
    ! grep -q "STREAM ERROR" "$T/info"; then
    pass truncated-stream
else
    fail truncated-stream "status $rc, stderr: $(head -c 200 "$T/err")"
fi
