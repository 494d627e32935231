#!/usr/bin/env bash
# make bench, pvstudy (docs/STUDIES.md "Cost"): the runner's overhead per
# case against a 1 s case (goal: at most 2 %), in CPU time (what it costs)
# and in wall time (what it costs on this machine now: on a loaded machine
# every process start waits for a core, so this one is larger); the parallel
# efficiency of a 16-case study of the tools on 2 cores, T(1 job) / (2
# T(2 jobs)) (goal: at least 90 %; the machine's other load lowers it); and
# from these the cost of a line study of 1500 roughness spectra (a spectrum:
# 86 core-seconds, docs/ROUGHNESS.md's 43 s on two cores).
. "$(dirname "$0")/lib.sh"
export PATH=$bin:$PATH

# now: seconds since the epoch, to the nanosecond
now() { date +%s.%N; }
# a case of about 1 s of CPU (awk counting, calibrated on this machine), run
# 8 times by hand and 8 times as a study's cases, one at a time: the runner's
# overhead is the difference, whatever the machine's other load does to both
t0=$(now); awk 'BEGIN { for (i = 0; i < 2000000; i++) s += i }'; t1=$(now)
n=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%d", 2000000 / (b - a) }')
# cpu CMD...: runs CMD, appends its and its children's user + system seconds to cpu.txt
cpu() { /usr/bin/time -a -o cpu.txt -f '%U %S' "$@"; }
: > cpu.txt
t0=$(now)
cpu bash -c "for k in 1 2 3 4 5 6 7 8; do
    bash -c \"set -eo pipefail; awk 'BEGIN { for (i = 0; i < $n; i++) s += i; print s + \$k }' > s.txt; cat s.txt > /dev/null\"
done"
t1=$(now)
cat > onesec.study <<S
axis k = 1:8:1
run awk 'BEGIN { for (i = 0; i < $n; i++) s += i; print s + \${k} }' > s.txt
result s = cat s.txt
S
cpu pvstudy run onesec.study out="$T/onesec" jobs=1 > /dev/null
t2=$(now)
awk 'NR == 1 { d = $1 + $2 } NR == 2 { o = ($1 + $2 - d) / 8
    printf "pvstudy overhead per case in CPU time: %.1f ms = %.2f %% of a 1 s case (goal <= 2 %%; the calibrated case got %.2f s of CPU in its 1 s: the machine'"'"'s load)\n", 1000 * o, 100 * o, d / 8 }' cpu.txt
awk -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN { d = (b - a) / 8; o = (c - b) / 8 - d
    printf "pvstudy overhead per case in wall time: %.1f ms = %.2f %% of a %.2f s case (goal <= 2 %%)\n", 1000 * o, 100 * o / d, d }'
over=$(awk -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN { printf "%.4f", (c - b) / 8 - (b - a) / 8 }')

cat > work.study <<'S'
axis speed = 40:55:1m/s
run pvkernel modes=2 nq=256 accuracy=1 y=0 f0=0 speed=${speed} window=${200/speed} threads=1 > ground.pv
result n = pvinfo ground.pv | wc -l
discard ground.pv
S
pvstudy run work.study out="$T/warm" jobs=2 > /dev/null # the tools in the page cache
t0=$(date +%s.%N)
pvstudy run work.study out="$T/one" jobs=1 > /dev/null
t1=$(date +%s.%N)
pvstudy run work.study out="$T/two" jobs=2 > /dev/null
t2=$(date +%s.%N)
eff=$(awk -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN { printf "%.3f", (b - a) / (2 * (c - b)) }')
printf 'pvstudy parallel efficiency, 16 cases on 2 cores: %.0f %% (%.1f s one job, %.1f s two jobs; goal >= 90 %%)\n' \
    "$(awk -v e="$eff" 'BEGIN { print 100 * e }')" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" \
    "$(awk -v b="$t1" -v c="$t2" 'BEGIN { print c - b }')"
awk -v e="$eff" -v o="$over" 'BEGIN {
    s = 86; n = 1500
    printf "line study, 1500 spectra at %d core-s each: %.1f h on one 2-core machine; %.1f h on one 32-core node; %.1f h on 10 such nodes (runner overhead %.2f h of it)\n",
        s, n * s / (2 * e) / 3600, n * s / (32 * e) / 3600, n * s / (320 * e) / 3600, n * o / 3600 }'
