#!/usr/bin/env bash
# pvassess and pvstat measure=passage: a timetable of passages through every
# standard's measure; the measures scale as they must with the velocity
# (building=), the counts (KB_FTr with the square root of the passages) and
# the statistics (two identical types: sigma 0); every misuse of a timetable
# or of its histories is a one-line error naming the file, line or frame.
suite=pvassess
. "$(dirname "$0")/lib.sh"

pvkernel speed=100km/h modes=4 nq=128 window=12 accuracy=1 y=8,16 hydraulic=permeable tol=5e-2 |
    pvcouple embankment=paper-stiff > coupled.pv
pvload train=paper5 coupled.pv | pvifft components=vx,vz,pf warn=n > h5.pv
pvload train=ice3 coupled.pv | pvifft components=vx,vz,pf warn=n > hice.pv
cat > line.tt <<'TT'
# two train types
passage train=paper5 speed=100km/h day=40 night=4 history=h5.pv
passage train=ice3 speed=100km/h day=20 night=2 history=hice.pv   # a comment
TT
run pvassess timetable=line.tt
expect report 0
cp "$T/out" report.txt
for s in "DIN 4150-2" "NS 8176" "SS 460 48 61" "BS 6472-1" "SBR Richtlijn B" "FTA"; do
    check "section/$s" has report.txt "## $s"
done
check ground-receivers-only sh -c 'grep -q "^measure .* y8:z0 *y16:z0$" report.txt'
# a cell: row label, column (1: the first receiver)
cell() { awk -v l="$2" -v c="$3" 'index($0, l) == 1 { n = split($0, w, /   */); print w[n - 2 + c]; exit }' "$1"; }
kb=$(cell report.txt "KB_Fmax day" 1); tr=$(cell report.txt "KB_FTr day" 1)
check kb-numbers sh -c "awk -v a=$kb -v b=$tr 'BEGIN { exit !(a > 0 && b > 0 && b < a) }'"

# building= scales the velocity: x2 doubles KB_Fmax, adds 6.02 dB to VdB
run pvassess timetable=line.tt building=6.0206
cp "$T/out" louder.txt
kb2=$(cell louder.txt "KB_Fmax day" 1)
q() { pvdump select=quantity:$2,receiver:${3:-y8:z0} "$1" | awk '!/^#/ { print $NF }'; }
pvassess timetable=line.tt format=frames > quiet.pv
pvassess timetable=line.tt building=6.0206 format=frames > loud.pv
vdb=$(q quiet.pv FTA_VdB); vdb2=$(q loud.pv FTA_VdB)
check building-doubles-kb sh -c "awk -v a=$kb -v b=$kb2 'BEGIN { r = b / a; exit !(r > 1.995 && r < 2.005) }'"
check building-adds-6dB sh -c "awk -v a=$vdb -v b=$vdb2 'BEGIN { d = b - a; exit !(d > 6.0205 && d < 6.0207) }'"

# four times the passages: KB_FTr twice, KB_Fmax the same (frames, exact)
sed 's/day=40 night=4/day=160 night=16/; s/day=20 night=2/day=80 night=8/' line.tt > busy.tt
pvassess timetable=line.tt format=frames > a.pv
pvassess timetable=busy.tt format=frames > b.pv
ra=$(pvdump select=quantity:DIN_KB_FTr_night,receiver:y8:z0 a.pv | awk '!/^#/ { print $NF }')
rb=$(pvdump select=quantity:DIN_KB_FTr_night,receiver:y8:z0 b.pv | awk '!/^#/ { print $NF }')
check ftr-sqrt-of-passages sh -c "awk -v a=$ra -v b=$rb 'BEGIN { r = b / a; exit !(r > 1.99999 && r < 2.00001) }'"

# one type twice: sigma 0, v_w,95 is the passages' v_w,max (SS's number)
printf 'passage train=paper5 speed=100km/h day=40 night=4 history=h5.pv\npassage train=paper5 speed=100km/h day=4 night=1 history=h5.pv name=again\n' > same.tt
pvassess timetable=same.tt format=frames > s.pv
sig=$(pvdump select=quantity:NS_vw_sigma,receiver:y16:z0 s.pv | awk '!/^#/ { print $NF }')
v95=$(pvdump select=quantity:NS_vw95,receiver:y16:z0 s.pv | awk '!/^#/ { print $NF }')
vss=$(pvdump select=quantity:SS_vw_max,receiver:y16:z0 s.pv | awk '!/^#/ { print $NF }')
check ns-identical-types sh -c "awk -v s=$sig -v a=$v95 -v b=$vss 'BEGIN { exit !(s == 0 && a == b && a > 0) }'"

# pvstat measure=passage gives the per-passage numbers pvassess combines
pvstat measure=passage format=text h5.pv > passage.txt
check passage-quantities has passage.txt "KB_Fmax KB_FT2 cycles KB_FTm Veff_max vw_max VDV VdB"
p_kb=$(awk '$1 == "vz" && $2 == "y8:z0" { print $7 }' passage.txt)
p_kbx=$(awk '$1 == "vx" && $2 == "y8:z0" { print $7 }' passage.txt)
h_kb=$(printf 'passage train=paper5 speed=100km/h day=1 night=1 history=h5.pv\n' > one.tt; pvassess timetable=one.tt format=frames |
    pvdump select=quantity:DIN_KB_Fmax_day,receiver:y8:z0 | awk '!/^#/ { print $NF }')
check passage-is-worst-direction sh -c "awk -v a=$p_kb -v b=$p_kbx -v h=$h_kb 'BEGIN { m = a > b ? a : b; exit !(h == m) }'"
# KB with and without DIN 45669-1's band limitation differ; kbband=none is the old high pass
pvstat measure=summary format=text h5.pv > kbdin.txt
pvstat measure=summary kbband=none format=text h5.pv > kbnone.txt
check kbband-changes-kb sh -c '! cmp -s kbdin.txt kbnone.txt'
refuse kbband-time 2 "kbband=din needs kbfilter=fft" pvstat measure=summary kbband=din kbfilter=time h5.pv

# misuse
refuse no-timetable 2 "timetable" pvassess
bad() { printf '%b' "$2" > "$1.tt"; }
bad key 'passage train=a speed=10 day=1 night=1 history=h5.pv colour=red\n'
refuse tt-unknown-key 2 "key.tt:1: unknown key 'colour'" pvassess timetable=key.tt
bad nohist '# c\npassage train=a speed=10 day=1 night=1\n'
refuse tt-needs-history 2 "nohist.tt:2: a passage needs history=" pvassess timetable=nohist.tt
bad neg 'passage train=a speed=10 day=-1 night=1 history=h5.pv\n'
refuse tt-negative-count 2 "neg.tt:1: day=-1" pvassess timetable=neg.tt
bad fast 'passage train=a speed=2000km/h day=1 night=1 history=h5.pv\n'
refuse tt-speed-range 2 "fast.tt:1: speed=2000km/h" pvassess timetable=fast.tt
bad dup 'passage train=a speed=10 day=1 night=1 history=h5.pv\npassage train=a speed=10 day=2 night=1 history=h5.pv\n'
refuse tt-duplicate 2 "dup.tt:2: a second passage named" pvassess timetable=dup.tt
bad empty '# nothing\n'
refuse tt-empty 2 "empty.tt: no passage lines" pvassess timetable=empty.tt
bad none 'passage train=a speed=10 day=0 night=0 history=h5.pv\n'
refuse tt-no-passages 2 "no passages at all" pvassess timetable=none.tt
bad word 'train=a speed=10 day=1 night=1 history=h5.pv\n'
refuse tt-line-word 2 "word.tt:1: 'train=a': a line is 'passage key=value ...'" pvassess timetable=word.tt
bad missing 'passage train=a speed=10 day=1 night=1 history=nosuch.pv\n'
refuse history-missing 1 "nosuch.pv" pvassess timetable=missing.tt
pvload train=paper5 coupled.pv | pvifft components=pf warn=n > honlypf.pv
bad pfonly 'passage train=paper5 speed=100km/h day=1 night=1 history=honlypf.pv\n'
refuse history-no-velocity 2 "has no velocity" pvassess timetable=pfonly.tt
refuse component-absent 2 "has no component 'vy'" pvassess timetable=line.tt component=vy
refuse component-not-velocity 2 "'pf' is not a velocity" pvassess timetable=line.tt component=pf
refuse receiver-absent 2 "has no receiver 'y99:z0'" pvassess timetable=line.tt receiver=y99:z0
pvkernel speed=100km/h modes=4 nq=128 window=12 accuracy=1 y=8,20 hydraulic=permeable tol=5e-2 |
    pvcouple embankment=paper-stiff | pvload train=ice3 | pvifft components=vz warn=n > hother.pv
bad mixed 'passage train=paper5 speed=100km/h day=1 night=1 history=h5.pv\npassage train=ice3 speed=100km/h day=1 night=1 history=hother.pv\n'
refuse receivers-differ 2 "has no receiver 'y16:z0'" pvassess timetable=mixed.tt
cat h5.pv hice.pv > two.pv
bad twoframes 'passage train=a speed=10 day=1 night=1 history=two.pv\n'
refuse history-two-frames 2 "more than one frame" pvassess timetable=twoframes.tt
