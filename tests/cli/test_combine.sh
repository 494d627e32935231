#!/usr/bin/env bash
# Issue 21, items 1, 2 and 5: what a tool combines must be one case (the
# case check of lib/chain/casecheck.c: every case key the same but an
# explicit list of what may differ), metadata that sets a count or a scale is
# checked against the values it describes (the q-grid validator), and every
# frame reader reports a bad byte the same way. Each combining tool meets
# every kind of mismatch; the tools before this round accepted them all.
suite=combine
. "$(dirname "$0")/lib.sh"

small="modes=4 accuracy=1 y=8 hydraulic=permeable threads=2"
coupled() { # coupled F0 [pvkernel/pvcouple keys]: the paper's soil under the stiff embankment at 100 km/h
    local f0=$1 emb=paper-stiff
    shift
    case "${1:-}" in embankment=*) emb=${1#embankment=}; shift ;; esac
    pvkernel speed=100km/h f0=$f0 window=14.4 nq=64 $small "$@" | pvcouple embankment=$emb
}
coupled 16 > c16.pv
coupled 20 > c20.pv
coupled 20 embankment=paper > c20emb.pv
coupled 20 soil=notes > c20soil.pv
pvrough train=ice3 c16.pv > f16.pv
pvrough train=ice3 c20.pv > f20.pv
pvrough train=ice3 c20emb.pv > f20emb.pv
pvrough train=ice3 c20soil.pv > f20soil.pv
pvload train=ice3 forces=f16.pv c16.pv > l16.pv
pvload train=ice3 forces=f20.pv c20.pv > l20.pv
pvload train=ice3 forces=f20emb.pv c20emb.pv > l20emb.pv
pvload train=ice3 forces=f20soil.pv c20soil.pv > l20soil.pv
check chain-runs test -s l20soil.pv
printf '10m 30\n8m 29\n6.3m 28\n5m 27\n4m 26\n3.15m 25\n2.5m 24\n2m 23\n1.6m 22\n1.25m 21\n1m 20\n' > r.txt

# 1a. pvload forces=: forces of another embankment, soil or train on this stream
refuse forces-other-embankment 2 "not the case of c20.pv: embankment.mu" pvload train=ice3 forces=f20emb.pv c20.pv
refuse forces-other-soil 2 "not the case of c20.pv: soil." pvload train=ice3 forces=f20soil.pv c20.pv
pvload train=ice3 print=y | sed 's/^name .*/name heavy ice3/; s/152000$/180000/' > heavy.train
pvrough train=heavy.train vehicle=custom unsprung=1800 c20.pv > f20heavy.pv
refuse forces-other-train 2 "forces of the train 'heavy ice3'" pvload train=ice3 forces=f20heavy.pv c20.pv
run pvload train=ice3 forces=f20.pv c20.pv
expect forces-same-case-ok 0
check loaded-carries-vehicle sh -c "pvinfo l20.pv | grep -q 'meta: rough.vehicle=unsprung=1800 k1=2400000'"

# 1b. pvrlevels and pvrsample: a grid of one case, at any load frequency
refuse levels-other-embankment 2 "not the case of l16.pv: embankment.mu" pvrlevels roughness=r.txt l16.pv l20emb.pv
refuse levels-other-soil 2 "not the case of l16.pv: soil." pvrlevels roughness=r.txt l16.pv l20soil.pv
refuse samples-other-embankment 2 "not the case of l16.pv: embankment.mu" pvrsample roughness=r.txt l16.pv l20emb.pv
refuse samples-other-soil 2 "not the case of l16.pv: soil." pvrsample roughness=r.txt l16.pv l20soil.pv
# two trains at the same speed: refused in either order (the levels changed with the order)
pvrough train=thalys c20.pv > f20t.pv
pvload train=thalys forces=f20t.pv c20.pv > l20t.pv
refuse levels-two-trains 2 "not the case of l16.pv: train." pvrlevels roughness=r.txt l16.pv l20t.pv
refuse levels-two-trains-swapped 2 "not the case of l20t.pv: train." pvrlevels roughness=r.txt l20t.pv l16.pv
refuse samples-two-trains 2 "not the case of l16.pv: train." pvrsample roughness=r.txt l16.pv l20t.pv
# one train, two wheels: the vehicle pvrough used travels with the loaded stream
pvrough train=ice3 vehicle=custom unsprung=1500 c20.pv > f20v.pv
pvload train=ice3 forces=f20v.pv c20.pv > l20v.pv
refuse levels-two-vehicles 2 "rough.vehicle" pvrlevels roughness=r.txt l16.pv l20v.pv
run pvrlevels roughness=r.txt l16.pv l20.pv
expect levels-one-case-ok 0
cp "$T/out" lv1.txt
run pvrlevels roughness=r.txt l20.pv l16.pv
check levels-order-free sh -c "[ -s lv1.txt ] && cmp -s lv1.txt '$T/out'"

# 1c. pvrlevels static=: the quasi-static history of this case (speed, site, train)
static() { pvkernel window=14.4 nq=64 $small "$@" | pvcouple embankment=paper-stiff | pvload train=ice3 | pvifft components=vz warn=n; }
static speed=100km/h > st.pv
static speed=120km/h > st120.pv
static speed=100km/h soil=notes > stsoil.pv
pvkernel speed=100km/h window=14.4 nq=64 $small | pvcouple embankment=paper-stiff | pvload train=thalys |
    pvifft components=vz warn=n > sttrain.pv
run pvrlevels roughness=r.txt static=st.pv l16.pv l20.pv
expect static-same-case-ok 0
refuse static-other-speed 2 "not the case of l16.pv: load.speed" pvrlevels roughness=r.txt static=st120.pv l16.pv l20.pv
refuse static-other-site 2 "not the case of l16.pv: soil." pvrlevels roughness=r.txt static=stsoil.pv l16.pv l20.pv
refuse static-other-train 2 "not the case of l16.pv: train." pvrlevels roughness=r.txt static=sttrain.pv l16.pv l20.pv

# 1d. pvassess: a timetable line's labels against its history, and one site
pvkernel speed=70km/h window=16 nq=64 $small | pvcouple embankment=paper-stiff | pvload train=paper5 |
    pvifft components=vz warn=n > p70.pv
pvkernel speed=70km/h window=16 nq=64 $small soil=notes | pvcouple embankment=paper-stiff | pvload train=paper5 |
    pvifft components=vz warn=n > p70soil.pv
printf 'passage train=paper5 speed=70km/h day=10 night=1 history=p70.pv\n' > ok.tt
run pvassess timetable=ok.tt
expect timetable-labels-ok 0
printf 'passage train=ice3 speed=160km/h day=10 night=1 history=p70.pv\n' > lie.tt
refuse timetable-train-label 2 "lie.tt, passage ice3@160km/h: train=ice3, but p70.pv is the train 'paper5'" pvassess timetable=lie.tt
printf 'passage train=paper5 speed=160km/h day=10 night=1 history=p70.pv\n' > fast.tt
refuse timetable-speed-label 2 "speed=160 km/h, but p70.pv is at 70 km/h" pvassess timetable=fast.tt
printf 'passage train=paper5 speed=70km/h day=10 night=1 history=p70.pv\npassage train=paper5 speed=70km/h day=1 night=1 history=p70soil.pv name=other\n' > sites.tt
refuse timetable-two-sites 2 "not the case of p70.pv (passage paper5@70km/h): soil." pvassess timetable=sites.tt
pvcat 'set=train.name=' p70.pv > bare.pv
printf 'passage train=paper5 speed=70km/h day=10 night=1 history=bare.pv\n' > bare.tt
refuse timetable-unlabelled-history 2 "carries no train.name or load.speed" pvassess timetable=bare.tt

# 2. A q grid whose q.dq disagrees with its own q values (pvcat set=): refused
# by every reader that sums over q or sizes a time grid by it, never trusted
pvcat set=q.dq=1e-30 l20.pv > tiny20.pv
pvcat set=q.dq=1e-30 l16.pv > tiny16.pv
pvcat set=q.dq=1e-8 l20.pv > small20.pv
pvcat set=q.dq=1e-8 l16.pv > small16.pv
refuse samples-tiny-dq 3 "disagrees with q.dq" pvrsample roughness=r.txt tiny16.pv tiny20.pv
refuse levels-small-dq 3 "disagrees with q.dq" pvrlevels roughness=r.txt small16.pv small20.pv
refuse ifft-small-dq 3 "disagrees with q.dq" pvifft small20.pv
pvcat set=q.dq=1e-8 c20.pv > csmall.pv
refuse rough-small-dq 3 "disagrees with q.dq" pvrough train=ice3 csmall.pv
run pvinfo small20.pv
expect info-small-dq 3 "disagrees with q.dq"
run pvinfo l20.pv
expect info-whole-grid-ok 0

# 5. Trailing bytes after a file's last frame: every reader names the byte
# offset and the reason, the one-frame readers (forces=, static=, a
# timetable's history) as the stream readers do
garble() { cp "$1" "$2"; printf 'PVxxgarbage bytes after the last frame......' >> "$2"; }
garble f20.pv fg.pv
garble st.pv stg.pv
garble p70.pv p70g.pv
garble l20.pv l20g.pv
garble c20.pv c20g.pv
off=$(wc -c < f20.pv)
refuse trailing-forces 3 "fg.pv: frame 1 at byte $off: " pvload train=ice3 forces=fg.pv c20.pv
refuse trailing-static 3 "stg.pv: frame 1 at byte $(wc -c < st.pv): " pvrlevels roughness=r.txt static=stg.pv l16.pv l20.pv
printf 'passage train=paper5 speed=70km/h day=10 night=1 history=p70g.pv\n' > g.tt
refuse trailing-history 3 "p70g.pv: frame 1 at byte $(wc -c < p70.pv): " pvassess timetable=g.tt
refuse trailing-levels 3 "l20g.pv: frame 64 at byte $(wc -c < l20.pv): " pvrlevels roughness=r.txt l16.pv l20g.pv
refuse trailing-samples 3 "l20g.pv: frame 64 at byte $(wc -c < l20.pv): " pvrsample roughness=r.txt l16.pv l20g.pv
refuse trailing-rough 3 "c20g.pv: frame 64 at byte $(wc -c < c20.pv): " pvrough train=ice3 c20g.pv
for t in fg stg p70g l20g c20g; do
    check "trailing-says-magic/$t" sh -c "pvinfo $t.pv 2>&1 >/dev/null | grep -q 'bad magic'"
done
pvkernel speed=100km/h f0=20 window=14.4 nq=64 $small > k20.pv
garble k20.pv k20g.pv
at() { echo "frame $2 at byte $(wc -c < "$1"): "; }
# (the streaming tools have passed every frame on when the bytes after them come)
run pvcouple k20g.pv
expect trailing-couple 3 "k20g.pv: $(at k20.pv 128)"
run pvload train=ice3 c20g.pv
expect trailing-load 3 "c20g.pv: $(at c20.pv 64)"
refuse trailing-ifft 3 "l20g.pv: $(at l20.pv 64)" pvifft l20g.pv
refuse trailing-stat 3 "stg.pv: $(at st.pv 1)" pvstat stg.pv
run pvcat stg.pv
expect trailing-cat 3 "stg.pv: $(at st.pv 1)"
STREAMING=1 refuse trailing-dump 3 "stg.pv: $(at st.pv 1)" pvdump stg.pv

# issue 21, item 9: the tools that can run for minutes report progress on
# stderr when asked (verbose=y), and stay quiet on a file otherwise
run pvcouple verbose=y k20.pv
check couple-progress-when-asked sh -c "tr '\r' '\n' < '$T/err' | grep -q '^pvcouple: 64/64 (100%)\$'"
run pvcouple k20.pv
check couple-quiet-on-a-file sh -c "[ ! -s '$T/err' ]"
run pvrsample roughness=r.txt realisations=3 verbose=y l16.pv l20.pv
check samples-progress-when-asked sh -c "tr '\r' '\n' < '$T/err' | grep -q '^pvrsample: 3/3 (100%)\$'"
run pvrsample roughness=r.txt realisations=3 l16.pv l20.pv
check samples-quiet-on-a-file sh -c "[ ! -s '$T/err' ]"

# pvload's harmonics (one input per load frequency) load one site: a stream of
# another soil or embankment as a harmonic is refused, naming the key
pvkernel speed=100km/h symmetry=none window=14.4 nq=64 $small | pvcouple embankment=paper-stiff > c0.pv
run pvload train=ice3 amp=1,0.1 phase=0,0 c0.pv c20.pv
expect harmonics-one-site-ok 0
STREAMING=1 refuse harmonics-other-soil 2 "c20soil.pv: not the case of c0.pv: soil." pvload train=ice3 amp=1,0.1 phase=0,0 c0.pv c20soil.pv
STREAMING=1 refuse harmonics-other-embankment 2 "c20emb.pv: not the case of c0.pv: embankment." pvload train=ice3 amp=1,0.1 phase=0,0 c0.pv c20emb.pv

# 1e. pvstat measure=sweep: runs of one site, train and receiver at several
# speeds; a run of another soil, embankment or train (or the receiver moved)
# is refused, naming the key
sweep_run() { # sweep_run SPEED [pvkernel keys] [-- pvload train]: a history at receiver y=8
    local v=$1 tr=ice3
    shift
    case "${1:-}" in train=*) tr=${1#train=}; shift ;; esac
    pvkernel speed=$v window=14.4 nq=64 $small "$@" | pvcouple embankment=paper-stiff | pvload train=$tr |
        pvifft components=vz 2>/dev/null
}
sweep_run 100km/h > s100.pv
sweep_run 150km/h > s150.pv
sweep_run 150km/h soil=notes > s150soil.pv
sweep_run 150km/h train=thalys > s150train.pv
sweep_run 150km/h y=9 > s150y.pv
run pvstat measure=sweep format=text s100.pv s150.pv
expect sweep-one-site-ok 0
check sweep-two-rows test "$(grep -vc '^#' "$T/out")" = 2
refuse sweep-other-soil 2 "s150soil.pv frame 0: not the case of s100.pv frame 0: soil." pvstat measure=sweep s100.pv s150soil.pv
refuse sweep-other-train 2 "not the case of s100.pv frame 0: train.name=thalys" pvstat measure=sweep s100.pv s150train.pv
refuse sweep-other-receiver 3 "s150y.pv frame 0: receiver" pvstat measure=sweep s100.pv s150y.pv
