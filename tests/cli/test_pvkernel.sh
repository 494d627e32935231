#!/usr/bin/env bash
# pvkernel from the command line: frames, sharding, threads, raw mode, and
# clear errors (with no frames written) for bad input.
suite=pvkernel
. "$(dirname "$0")/lib.sh"

small="modes=6 nq=8 accuracy=1 z=2,6"

run pvkernel $small
expect runs 0
cp "$T/out" all.pv
pvinfo all.pv > info.txt
# a constant load: the q > 0 half of the 8 q, two frames each
check two-frames-per-q has info.txt "8 frames"
check half-grid has info.txt "q.half=conj"
run pvkernel $small symmetry=none
expect symmetry-none 0
pvinfo "$T/out" > info-full.txt
check symmetry-none-all-q has info-full.txt "16 frames"
check symmetry-none-no-half hasnot info-full.txt "q.half"
run pvkernel $small f0=5
expect harmonic-runs 0
pvinfo "$T/out" > info-f0.txt
check harmonic-all-q has info-f0.txt "16 frames"
check compliance-part has info.txt "part=compliance"
check receivers-part has info.txt "part=receivers"
check soil-in-metadata has info.txt "soil.b=1000000"
check history-line has info.txt "history: pvkernel"
check no-nan finite info.txt

# Sharded runs concatenate to the unsharded frames (payloads; history differs).
pvkernel $small shards=3 shard=0 > s0.pv
pvkernel $small shards=3 shard=1 > s1.pv
pvkernel $small shards=3 shard=2 > s2.pv
cat s0.pv s1.pv s2.pv | pvdump digits=17 > sharded.txt
pvdump digits=17 all.pv > whole.txt
check shards-identical sh -c '[ -s whole.txt ] && cmp -s sharded.txt whole.txt'
pvkernel $small threads=1 | pvdump digits=17 > t1.txt
check threads-identical sh -c '[ -s whole.txt ] && cmp -s t1.txt whole.txt'

# Raw mode: the unprojected G with 16 components on a p grid.
run pvkernel raw=y q=0.5 p=0:2:5 zraw=0,1 hydraulic=impermeable
expect raw-runs 0
pvinfo "$T/out" > raw.txt
check raw-kind has raw.txt "kind=kernel"
check raw-components has raw.txt "names=ux.tx,ux.ty"

# Reality: G(-q, -p, -w) = conj G(q, p, w) through the tool (raw, fixed w).
pvkernel raw=y q=0.7 p=1.3 zraw=0.5 freq=12 hydraulic=permeable | pvdump digits=17 header=n > plus.txt
pvkernel raw=y q=-0.7 p=-1.3 zraw=0.5 freq=-12 hydraulic=permeable | pvdump digits=17 header=n > minus.txt
paste plus.txt minus.txt | awk "$AWK_NUM"'NF>=12 { n++; re=num($5)-num($11); im=num($6)+num($12); s=($5^2+$6^2)^0.5+1e-300;
    e=(re^2+im^2)^0.5/s; if (e>m) m=e } END { exit !(nonnum == 0 && n == 16 && m < 1e-12) }' &&
    pass raw-reality-symmetry || fail raw-reality-symmetry "conjugate symmetry violated"

# Bad input: a one-line error naming the parameter, exit 2, nothing on stdout.
bad() {
    local name=$1 text=$2
    shift 2
    run pvkernel "$@"
    if [ "$rc" -eq 2 ] && grep -qF -- "$text" "$T/err" && [ ! -s "$T/out" ] &&
        [ "$(wc -l < "$T/err")" -eq 1 ]; then
        pass "$name"
    else
        fail "$name" "status $rc, stdout $(wc -c < "$T/out") bytes, stderr: $(head -c 200 "$T/err")"
    fi
}
bad negative-mu "mu" mu=-5MPa
bad zero-mu "mu" mu=0
bad nu-too-large "nu" nu=0.5
bad nu-too-small "nu" nu=-1
bad porosity "porosity" rho_reading=grains porosity=1
bad nan-speed "speed" speed=nan
bad unknown-hydraulic "unknown hydraulic case 'drained'" hydraulic=drained
bad q-zero-static "q = 0" raw=y q=0 p=0 zraw=0
bad unknown-soil "unknown soil preset" soil=clay
bad misspelled "did you mean 'speed'" sped=3
bad shard-range "shard" shards=2 shard=2
bad unpaired-points "pair up" py=1,2 pz=3
bad duplicate-receiver "given twice" z=0,1

# receivers at any (y, z)
run pvkernel modes=4 nq=2 accuracy=1 py=3,-3 pz=2,2
expect points-run 0
pvinfo "$T/out" > pts.txt
check points-named has pts.txt "names=y0:z0,y3:z2,y-3:z2"

# what tol chose is in history.resolved, and running with it reproduces the stream
pvkernel speed=250km/h y=0 tol=1e-2 > tolrun.pv
res=$(pvinfo tolrun.pv | awk '/history.resolved: pvkernel/ { for (i = 1; i <= NF; i++) if ($i ~ /^(window|nq|modes|accuracy)=/) printf "%s ", $i; exit }')
check resolved-names-the-resolution sh -c "echo '$res' | grep -q 'window=.*nq=.*modes=8 accuracy=1'"
pvkernel speed=250km/h y=0 tol=1e-2 $res > again.pv
check resolved-reproduces sh -c "'$top/tests/samestream.sh' tolrun.pv again.pv > /dev/null"
