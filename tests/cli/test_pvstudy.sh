#!/usr/bin/env bash
# pvstudy on this machine: the 12-case study (study/tiny.study) on 2 cores
# (make -j2) equals the same cases run one at a time, and the chain typed by
# hand, byte for byte; GNU parallel over --sshlogin ':' gives the same table;
# a rerun recomputes nothing; a failed case keeps its log and stops no other;
# a killed case is recomputed alone; collect refuses an incomplete study
# (naming the missing case) and a result of another case; bad study files
# are one-line FILE:LINE errors. A small random study gives its statistics
# and picture.
suite=pvstudy
. "$(dirname "$0")/lib.sh"
study=$top/tests/cli/study/tiny.study

run pvstudy plan "$study" out="$T/a"
[ "$rc" = 0 ] && [ "$(grep -vc '^#' "$T/out")" = 12 ] && pass plan-12-cases || fail plan-12-cases "status $rc: $(head -c 300 "$T/out" "$T/err")"

run pvstudy run "$study" out="$T/a" cores=2
expect local-run 0
pvstudy collect "$study" out="$T/a" > /dev/null 2> collect.err
check local-table test "$(wc -l < "$T/a/table.csv")" = 13

# the same cases one at a time (exec, as every engine calls it)
for n in $(seq 0 11); do pvstudy exec "$study" out="$T/b" case="$n" || echo "exec $n failed"; done > seq.log 2>&1
pvstudy collect "$study" out="$T/b" > /dev/null 2>&1
check sequential-table-identical cmp "$T/a/table.csv" "$T/b/table.csv"
differ=0
for d in "$T"/a/cases/*/; do
    id=$(basename "$d")
    cmp -s "$d/history.pv" "$T/b/cases/$id/history.pv" && cmp -s "$d/result.txt" "$T/b/cases/$id/result.txt" ||
        differ=$((differ + 1))
done
check sequential-cases-identical test "$differ" = 0 -a ! -s seq.log

# case 4 (50 m/s, ice3) typed by hand, outside pvstudy
id4=$(pvstudy plan "$study" out="$T/a" | awk '$1 == 4 { print $2 }')
mkdir hand && (cd hand && pvkernel par="$top/tests/cli/study/tiny.par" speed=50 window=4 threads=1 > ground.pv &&
    pvcouple ground.pv > coupled.pv && pvload train=ice3 coupled.pv | pvifft components=uz warn=n > history.pv)
check by-hand-identical cmp hand/history.pv "$T/a/cases/$id4/history.pv"

# a rerun: every case complete, none run again
before=$(stat -c %Y.%i "$T"/a/cases/*/result.txt | md5sum)
run pvstudy run "$study" out="$T/a" cores=2
after=$(stat -c %Y.%i "$T"/a/cases/*/result.txt | md5sum)
check rerun-recomputes-nothing test "$rc" = 0 -a "$before" = "$after"

# GNU parallel over the local host as an ssh login
if command -v parallel > /dev/null; then
    run pvstudy run "$study" out="$T/p" engine=parallel sshlogin=: jobs=2
    pvstudy collect "$study" out="$T/p" > /dev/null 2>&1
    check parallel-sshlogin-table-identical cmp "$T/a/table.csv" "$T/p/table.csv"
else
    fail parallel-sshlogin-table-identical "GNU parallel is not installed (Debian package parallel, .ci/deps)"
fi

# a failing case: its log kept, the others complete, the run fails
mkdir f && cp "$top/tests/cli/study/tiny.par" f/
sed 's|^run pvcouple|run test ${speed}${train} != 50ice3\nrun pvcouple|' "$study" > f/tiny.study
run pvstudy run f/tiny.study out="$T/f" cores=2
nfail=$(ls "$T/f/failed" 2>/dev/null | wc -l)
check failed-case-kept test "$rc" = 1 -a "$nfail" = 1 -a -f "$T/f/failed/$(ls "$T/f/failed" | head -1)/log" -a \
    "$(ls "$T/f/cases" | wc -l)" = 11
grep -q "failed: exit status 1" "$T/err" && pass failed-case-named || fail failed-case-named "$(head -c 300 "$T/err")"
refuse collect-refuses-incomplete 1 "1 of 12 cases missing: 4 (" pvstudy collect f/tiny.study out="$T/f"
run pvstudy collect f/tiny.study out="$T/f" partial=y
check collect-partial test "$rc" = 0 -a "$(wc -l < "$T/f/table.csv")" = 12 && has "$T/err" "missing: 4 ("

# a result that is another case's is refused
mkdir -p "$T/m" && cp -r "$T/a/cases" "$T/m/"
ids=($(ls "$T/m/cases"))
cp "$T/m/cases/${ids[0]}/result.txt" "$T/m/cases/${ids[1]}/result.txt"
refuse collect-refuses-foreign-result 3 "is not this case's id" pvstudy collect "$study" out="$T/m"

# kill -9 of a running case's pvstudy exec: the case is recomputed, alone
mkdir k && cp "$top/tests/cli/study/tiny.par" k/
# (the marks go through $PVT_KILL: an absolute path in a command is an input file, hashed into the case's id)
export PVT_KILL=$T
sed 's|^run pvcouple|run if [ ${speed}${train} = 60x2000 ] \&\& [ ! -e $PVT_KILL/slept ]; then touch $PVT_KILL/slept; echo $PPID > $PVT_KILL/exec.pid; echo $$ > $PVT_KILL/bash.pid; sleep 30 \& echo $! > $PVT_KILL/sleep.pid; wait; fi\nrun pvcouple|' \
    "$study" > k/tiny.study
pvstudy run k/tiny.study out="$T/k" cores=2 > k.log 2>&1 &
runner=$!
for i in $(seq 1 100); do [ -s "$T/sleep.pid" ] && break; sleep 0.1; done
for f in exec bash sleep; do [ -s "$T/$f.pid" ] && kill -9 "$(cat "$T/$f.pid")" 2> /dev/null; done
wait "$runner"
stale=$(ls -A "$T/k/cases" | grep -c '^\.tmp-')
before=$(stat -c %n.%Y.%i "$T"/k/cases/*/result.txt | md5sum)
killed=$(pvstudy plan k/tiny.study out="$T/k" | awk '$4 == 60 && $5 == "x2000" { print $2 }')
run pvstudy run k/tiny.study out="$T/k" cores=2
after=$(stat -c %n.%Y.%i "$T"/k/cases/*/result.txt | grep -v "/$killed/" | md5sum)
pvstudy collect k/tiny.study out="$T/k" > /dev/null 2>&1
check killed-case-left-stale test "$stale" = 1
check killed-case-recomputed-alone test "$rc" = 0 -a "$(ls "$T/k/cases" | wc -l)" = 12 -a "$before" = "$after" -a -n "$killed"
check killed-study-values-identical cmp <(cut -d, -f2- "$T/a/table.csv") <(cut -d, -f2- "$T/k/table.csv")

# every parameter of pvstudy -h is in docs/STUDIES.md
missing=""
for p in $(pvstudy -h | awk '/^parameters/ { on = 1; getline; next } on && /^  [a-z]/ { print $1 } on && /^$/ { on = 0 }'); do
    grep -qF -- "\`$p=\`" "$top/docs/STUDIES.md" || missing="$missing $p"
done
check params-documented test -z "$missing" -a "$(pvstudy -h | grep -c '^  [a-z]')" -gt 15
refuse bad-verb 2 "'frob' is not a verb" pvstudy frob "$study"
printf 'axis v = 1,2\nrun x ${v}\nrandom\nresult r = echo 1\n' > bad.study
refuse bad-study-file-line 2 "bad.study:3: random needs 'NAME = ...'" pvstudy plan bad.study

# the worst case: extremes.csv names the largest value of the table and its case
wmax=$(awk -F, 'NR > 1 && ($4 > m || NR == 2) { m = $4; id = $1 } END { print id, m }' "$T/a/table.csv")
check extremes-worst-case test "$(awk -F, '$1 == "uz_perm" { print $6, $5 }' "$T/a/extremes.csv")" = "$wmax"

# a case folder without its result.txt (deleted, or a copy cut short) is not
# complete: the rerun computes the case again and replaces the folder, not
# "cannot rename ...: Directory not empty" on every rerun for ever
printf 'axis s = 1,2\nrun echo ${s} > f\nresult r = cat f\n' > broken.study
pvstudy run broken.study out="$T/br" cores=1 > /dev/null 2>&1
bid=$(pvstudy plan broken.study out="$T/br" | awk '$1 == 1 { print $2 }')
rm -f "$T/br/cases/$bid/result.txt"
run pvstudy run broken.study out="$T/br" cores=1
check broken-case-folder-rerun test "$rc" = 0 -a "$(cat "$T/br/cases/$bid/result.txt" 2> /dev/null | tail -1)" = "r 2"

# one sample (samples 1, or partial=y with one case of a combination): the
# sd and the intervals that need it are undefined, so their cells are empty,
# never a silent 'nan' in stats.csv or convergence.csv
printf 'random a = normal 1 0.1\nsamples 1\nrun true\nresult r = echo ${a}\n' > one.study
pvstudy run one.study out="$T/one" cores=1 > /dev/null 2>&1
run pvstudy collect one.study out="$T/one"
nans=$(cat "$T/one/stats.csv" "$T/one/convergence.csv" 2> /dev/null | grep -ci nan)
row=$(awk -F, 'NR == 2 { print $2, ($4 == "" ? "empty" : $4), ($3 == $8) }' "$T/one/stats.csv" 2> /dev/null)
check one-sample-no-nan test "$rc" = 0 -a -s "$T/one/convergence.csv" -a "$nans" = 0 -a "$row" = "1 empty 1"
