#!/usr/bin/env bash
# Issue 8 from the command line: the crashes, hangs and silent wrong answers
# a hostile user found, one class per block. Each bad input must end with a
# one-line error naming the tool and the parameter, frame or byte, a
# non-zero status, nothing on stdout, and no hang (timeouts guard).
suite=hardening
. "$(dirname "$0")/lib.sh"

small="speed=70km/h modes=4 nq=32 fmax=10 accuracy=1"
pvkernel $small z=1,5 > k.pv && pvcouple k.pv > c.pv && pvload c.pv > l.pv && pvifft components=uz,vz,pf l.pv > h.pv 2>/dev/null
check chain-runs test -s h.pv

# 1. Lists of any length: refused with a message, never an overflow.
many=$(printf 'uz,%.0s' $(seq 65))uz
refuse pvstat-66-components 2 "named twice" pvstat format=text component=$many h.pv
long=$(printf 'vz,%.0s' $(seq 100))vz
refuse pvifft-long-components 2 "components=" pvifft components=$long l.pv
refuse pvstat-unknown-in-long-list 2 "has no component 'bogus'" pvstat format=text component=uz,vz,pf,bogus h.pv
run pvstat format=text component=uz,vz,pf h.pv
expect pvstat-three-components 0

# 2. Resources that cannot be had: an error, not a hang (ASan needs its address space).
case ${PV_BIN:-} in
*asan*) pass threads-without-memory-skipped-under-asan ;;
*) refuse threads-without-memory 2 "above the limit" \
       sh -c 'ulimit -v 400000; exec pvkernel speed=70km/h modes=2 nq=512 threads=256'
   refuse two-threads-without-memory 2 "lower threads=" \
       sh -c 'ulimit -v 400000; exec pvkernel speed=70km/h modes=2 nq=512 threads=2'
   run sh -c "ulimit -v 400000; exec timeout $(limit 60) pvkernel speed=70km/h modes=2 nq=64 threads=1 > /dev/null"
   expect one-thread-in-little-memory 0 ;;
esac

# 3. Loop counts from untrusted doubles: an Omega spacing of 1e30 rad/s.
pvkernel $small symmetry=none z=1,5 | pvcouple > cf.pv
pvload amp=1,1 phase=0,0 cf.pv cf.pv > l2.pv
pvcat set=harmonic.omega=0,1e30 l2.pv > far.pv
refuse spectrum-far-harmonics 2 "frequency steps" pvifft kind=spectrum far.pv

# 4. Streams of different cases are not mixed: receivers, hydraulic order, soil.
pvkernel $small z=1,5 shards=2 shard=0 > a0.pv
pvkernel $small z=1,5 shards=2 shard=1 > a1.pv
pvkernel $small z=1,25 shards=2 shard=1 > b1.pv
pvkernel $small z=1,5 shards=2 shard=1 hydraulic=impermeable,permeable > h1.pv
pvkernel $small z=1,5 shards=2 shard=1 soil=notes > n1.pv
for other in b1 h1 n1; do
    cat a0.pv $other.pv > mix.pv
    STREAMING=1 refuse mix-$other-pvcouple 3 "describes another case" pvcouple mix.pv
    run pvinfo mix.pv
    expect mix-$other-pvinfo 3
done
cat a0.pv a1.pv > ok.pv
run pvcouple ok.pv
expect shards-joined 0
pvcouple a0.pv > ca0.pv && pvcouple n1.pv > cn1.pv
cat ca0.pv cn1.pv > cmix.pv
STREAMING=1 refuse mix-coupled-pvload 3 "describes another case" pvload cmix.pv

# 5. Incomplete streams, cut at a frame boundary (an interrupted run).
cut_at() { # cut_at FILE FRAME: the bytes before frame FRAME
    local off
    off=$(pvinfo brief=y meta=n "$1" | awk -v f="$2" '$1 == f { sub("@", "", $2); print $2 }')
    head -c "$off" "$1"
}
cut_at k.pv 20 > kcut.pv
STREAMING=1 refuse cut-kernel-pvcouple 3 "incomplete: 10 of the 16 q frames arrived" pvcouple kcut.pv
run pvinfo kcut.pv
expect cut-kernel-pvinfo 3
check cut-kernel-pvinfo-says has "$T/out" "INCOMPLETE"
cut_at c.pv 10 > ccut.pv
STREAMING=1 refuse cut-coupled-pvload 3 "incomplete" pvload ccut.pv
cut_at l.pv 15 > lcut.pv
refuse cut-loaded-pvifft 3 "incomplete" pvifft lcut.pv
run pvcouple a0.pv
expect one-shard-alone-ok 0
pvload ca0.pv > la0.pv
refuse one-shard-pvifft 3 "shard 1/2" pvifft la0.pv
run pvinfo ca0.pv
expect one-shard-pvinfo-complete 0

# 6. Numbers that become non-finite after conversion.
printf 'units kN\n0 152\n2.5 1e305MN\n' > huge.train
refuse train-load-overflow 2 "huge.train:3" pvload train=huge.train c.pv
printf 'units MN\n0 1e305\n2.5 152\n' > huge2.train
refuse train-bare-load-overflow 2 "huge2.train:2" pvload train=huge2.train c.pv
refuse force-overflow 2 "force=" pvload force=1e305MN c.pv
refuse param-overflow 2 "speed=" pvkernel speed=1e308km/h

# 7. Limits that the parameters fix are checked before any work.
refuse receivers-over-limit 2 "receivers" pvkernel z=0.01:1000:60000
refuse raw-payload-over-limit 2 "raw=y" pvkernel raw=y q=1 p=0:10:20000 zraw=0:10:2000
# pvifft names a bad component on the first frame, before reading on into damage
{ cut_at l.pv 1; head -c 5000 /dev/zero; } > lbad.pv
refuse components-checked-first 2 "unknown component 'bogus'" pvifft components=bogus lbad.pv

# 8. One table of physical limits: what pvkernel accepts, pvload accepts.
refuse kernel-speed-limit 2 "speed=2000km/h (555.556 m/s) is outside the range [0.01, 300] m/s" pvkernel speed=2000km/h
check docs-speed-example has "$top/docs/TOOLS.md" "speed=2000km/h (555.556 m/s) is outside the range [0.01, 300] m/s"
pvkernel speed=300 modes=2 nq=8 accuracy=1 z=1 | pvcouple | pvload > fast.pv 2>"$T/err"
check top-speed-through-the-chain test -s fast.pv

# 9. Caps are errors that say what was asked.
refuse nq-cap 2 "need 2e+10 q samples" pvkernel speed=1 window=1e5 fmax=1e5
refuse mortar-tail-cap 2 "tail modes, more than 4096" pvcouple c=1e-4 k.pv

# 10. Names from numbers are unique; text is what the docs say; bytes that are not UTF-8.
pvkernel speed=70km/h modes=2 nq=8 accuracy=1 z=1.0000001,1.0000002 > close.pv
pvinfo close.pv > close.txt
check close-receivers-distinct has close.txt "y0:z1.0000001,y0:z1.0000002"
printf 'name a b c d e f g h i\nunits kN\n0 152\n' > longname.train
refuse train-name-too-long 2 "longname.train:1" pvload train=longname.train c.pv
printf 'name my seven word long test train\nunits kN\n0 152\n' > seven.train
run pvload train=seven.train print=y
check train-name-seven-words has "$T/out" "name my seven word long test train"
cp k.pv "$(printf 'k\377.pv')"
run pvcouple "$(printf 'k\377.pv')"
expect not-utf8-file-name 0
pvinfo "$T/out" > nu.txt
check not-utf8-history-kept has nu.txt 'history: pvcouple'
check not-utf8-escaped has nu.txt 'k\xFF.pv'
check history-resolved has nu.txt "history.resolved: pvcouple embankment=paper"

# 11. The static point is undamped: uz.tz = (1 - nu)/(mu k), real.
pvkernel raw=y q=1 p=0 freq=0 zraw=0 hydraulic=permeable | pvdump header=n > static.txt
awk '$1 == "uz.tz" { n++; ok = ($5 > 1.08333e-07 && $5 < 1.08334e-07 && $6 == 0) }
     END { exit !(n == 1 && ok) }' static.txt && pass static-undamped ||
    fail static-undamped "$(grep uz.tz static.txt)"

# Every written stream above is whole and finite.
for f in k.pv c.pv l.pv h.pv ok.pv close.pv; do
    pvinfo "$f" > i.txt 2>&1 && ! grep -q "nan=[1-9]\|inf=[1-9]" i.txt && pass "clean-$f" || fail "clean-$f" "$(tail -2 i.txt)"
done

# Non-finite values only where they mean something, and then declared:
# band levels above the Nyquist frequency (NaN) and without energy (-inf).
pvkernel speed=70km/h modes=2 nq=16 accuracy=1 z=1 | pvcouple | pvload | pvifft components=vz warn=n > short.pv
run pvstat measure=bands short.pv
expect bands-short-record 0
pvinfo "$T/out" > bands.txt
check bands-nan-declared has bands.txt "payload.nonfinite=NaN: band above the Nyquist frequency"

# A case read from a stream is checked like a parameter: no zero speed.
pvcat set=load.speed=0 k.pv > v0.pv
STREAMING=1 refuse stream-speed-zero 3 "load.speed = 0 m/s is outside" pvcouple v0.pv
