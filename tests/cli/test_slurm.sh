#!/usr/bin/env bash
# pvstudy engine=slurm on a real single-node Slurm cluster that this test
# starts on localhost in its temporary folder (munged, slurmctld, slurmd from
# Debian's slurm-wlm and munge, .ci/deps; /work/shared/notes is not needed)
# and stops at the end: the 12-case study as a job array with a dependent
# collect job gives the local run's table byte for byte; a task killed
# mid-run (kill -9 of its process, scancel of the task) is recomputed alone
# on resubmission, with the same values; a stopped and restarted slurmd
# loses nothing (the release build; the sanitizer build runs the array
# only). When Slurm cannot run here the checks FAIL saying why.
suite=slurm
. "$(dirname "$0")/lib.sh"
study=$top/tests/cli/study/tiny.study
D=$T/cluster
mkdir -p "$D/state" "$D/spool"

missing=""
for c in munged munge unmunge slurmctld slurmd sbatch squeue sinfo scancel scontrol; do
    command -v "$c" > /dev/null || missing="$missing $c"
done
# cluster_fail WHY: every check of this file fails with the reason
cluster_fail() {
    for c in cluster-starts array-table-identical killed-task-recomputed-alone killed-study-values-identical \
        slurmd-restart-completes; do
        fail "$c" "$1"
    done
    exit 0
}
[ -z "$missing" ] || cluster_fail "not installed:$missing (Debian packages slurm-wlm and munge; bash .ci/deps)"

stop_cluster() {
    for p in "$D/slurmd.pid" "$D/slurmctld.pid" "$D/munged.pid"; do
        [ -s "$p" ] && kill "$(cat "$p")" 2> /dev/null
    done
    sleep 0.5
    for p in "$D/slurmd.pid" "$D/slurmctld.pid" "$D/munged.pid"; do
        [ -s "$p" ] && kill -9 "$(cat "$p")" 2> /dev/null
    done
}
trap 'stop_cluster; rm -rf "$T"' EXIT

# munge with a private key and socket
dd if=/dev/urandom of="$D/munge.key" bs=1024 count=1 2> /dev/null && chmod 600 "$D/munge.key"
munged --force --key-file="$D/munge.key" --socket="$D/munge.sock" --pid-file="$D/munged.pid" \
    --log-file="$D/munged.log" --seed-file="$D/munged.seed" 2> "$D/munged.err" ||
    cluster_fail "munged did not start: $(head -c 200 "$D/munged.err" "$D/munged.log" 2> /dev/null)"
munge -n -S "$D/munge.sock" | unmunge -S "$D/munge.sock" > /dev/null 2>&1 || cluster_fail "munge cannot encode and decode"

host=$(hostname -s)
node=$(slurmd -C | head -1 | sed 's/ UpTime.*//; s/ RealMemory=[0-9]*//')
base=$((17000 + $$ % 500 * 2))
cat > "$D/slurm.conf" <<CONF
ClusterName=pvtest
SlurmctldHost=$host
SlurmUser=root
SlurmctldPort=$base
SlurmdPort=$((base + 1))
AuthType=auth/munge
AuthInfo=socket=$D/munge.sock
CredType=cred/munge
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
MinJobAge=2
$node RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$D/slurm.conf
slurmctld -i 2> "$D/slurmctld.err" || cluster_fail "slurmctld did not start: $(tail -c 300 "$D/slurmctld.log" "$D/slurmctld.err" 2> /dev/null)"
slurmd 2> "$D/slurmd.err" || cluster_fail "slurmd did not start: $(tail -c 300 "$D/slurmd.log" "$D/slurmd.err" 2> /dev/null)"
up=0
for i in $(seq 1 60); do
    sinfo -h -o %T 2> /dev/null | grep -qx idle && { up=1; break; }
    sleep 0.5
done
[ $up = 1 ] || cluster_fail "the node did not become idle in 30 s: $(sinfo 2>&1 | tail -2 | tr '\n' ' '); $(tail -c 300 "$D/slurmd.log")"
pass cluster-starts
echo "# test_slurm: the cluster started in $SECONDS s" >&2

# wait_idle: until no job is queued or running (at most 120 s)
wait_idle() {
    local i
    for i in $(seq 1 240); do
        [ -z "$(squeue -h -o %i 2> /dev/null)" ] && return 0
        sleep 0.5
    done
    return 1
}

pvstudy run "$study" out="$T/local" cores=2 > /dev/null 2>&1 && pvstudy collect "$study" out="$T/local" > /dev/null 2>&1

# the study as one job array, two tasks at a time, and its collect job afterok
run pvstudy run "$study" out="$T/s" engine=slurm throttle=2 chunk=3
jobs=$(cat "$T/out")
wait_idle
if cmp -s "$T/local/table.csv" "$T/s/table.csv"; then
    pass array-table-identical
else
    fail array-table-identical "status $rc, '$jobs' $(head -c 200 "$T/err"); $(ls "$T/s" 2>&1 | tr '\n' ' '); $(cat "$T"/s/slurm/*.out 2>/dev/null | head -c 300)"
fi

# the sanitizer build runs the array only: it checks pvstudy's memory in the
# engine, and the kill and restart checks below are the release build's
case ${PV_BIN:-} in */asan/*) echo "# test_slurm: sanitizer build: the array only" >&2; exit 0 ;; esac

# a task killed mid-run: its bash (kill -9) and then the task (scancel); the
# collect job that waited for it never runs (cancelled); resubmitted, only
# that case runs again. The marks go through $PVT_KILL (exported to the
# jobs): an absolute path in a command would be an input file of the case.
mkdir k && cp "$top/tests/cli/study/tiny.par" k/
export PVT_KILL=$T
sed 's|^run pvcouple|run if [ ${speed}${train} = 50ice3 ] \&\& [ ! -e $PVT_KILL/slept ]; then touch $PVT_KILL/slept; echo $$ > $PVT_KILL/bash.pid; sleep $${PVT_SLEEP:-60} \& echo $! > $PVT_KILL/sleep.pid; wait; fi\nrun pvcouple|' \
    "$study" > k/tiny.study
six='speed=40,50m/s' # 6 cases are enough here
killed=$(pvstudy plan k/tiny.study out="$T/k" override="$six" | awk '$4 == 50 && $5 == "ice3" { print $1 }')
run pvstudy run k/tiny.study out="$T/k" engine=slurm override="$six"
aid=$(sed -n 's/^submitted array job \([0-9]*\) .* collect job \([0-9]*\).*/\1/p' "$T/out")
cid=$(sed -n 's/^submitted array job \([0-9]*\) .* collect job \([0-9]*\).*/\2/p' "$T/out")
for i in $(seq 1 120); do [ -s "$T/sleep.pid" ] && break; sleep 0.25; done
kill -9 "$(cat "$T/bash.pid" 2> /dev/null)" "$(cat "$T/sleep.pid" 2> /dev/null)" 2> /dev/null
scancel "${aid}_$killed" 2> /dev/null
for i in $(seq 1 120); do
    [ -z "$(squeue -h -o %i -j "$aid" 2> /dev/null)" ] && break
    sleep 0.5
done
scancel "$cid" 2> /dev/null
wait_idle
before=$(stat -c %n.%Y.%i "$T"/k/cases/*/result.txt 2> /dev/null | md5sum)
nbefore=$(ls "$T/k/cases" 2> /dev/null | wc -l)
run pvstudy run k/tiny.study out="$T/k" engine=slurm override="$six"
resub=$(cat "$T/out")
wait_idle
kid=$(pvstudy plan k/tiny.study out="$T/k" override="$six" | awk -v n="$killed" '$1 == n { print $2 }')
after=$(stat -c %n.%Y.%i "$T"/k/cases/*/result.txt 2> /dev/null | grep -v "/$kid/" | md5sum)
check killed-task-recomputed-alone test -n "$aid" -a "$nbefore" = 5 -a "$before" = "$after" -a -s "$T/k/table.csv" \
    -a "$(ls "$T/k/cases" | wc -l)" = 6
case $resub in *"(1 cases in 1 tasks)"*) pass killed-task-resubmitted-alone ;;
    *) fail killed-task-resubmitted-alone "resubmission said: $resub" ;; esac
# the local table's rows of 40 and 50 m/s
six_rows() { awk -F, 'NR == 1 || $2 == 40 || $2 == 50' "$1" | cut -d, -f2-; }
check killed-study-values-identical cmp <(six_rows "$T/local/table.csv") <(cut -d, -f2- "$T/k/table.csv")

# slurmd stopped while a task runs (the sleeping case, 4 s), then started
# again: the study completes with the same values
export PVT_KILL=$T/r PVT_SLEEP=4
mkdir -p "$PVT_KILL"
run pvstudy run k/tiny.study out="$T/r" engine=slurm override="$six"
for i in $(seq 1 120); do [ -s "$T/r/sleep.pid" ] && break; sleep 0.25; done
kill "$(cat "$D/slurmd.pid")" 2> /dev/null
sleep 2
running=$(kill -0 "$(cat "$T/r/sleep.pid" 2> /dev/null)" 2> /dev/null && echo y)
slurmd 2> "$D/slurmd.err"
wait_idle
if [ "$running" = y ] && cmp -s <(six_rows "$T/local/table.csv") <(cut -d, -f2- "$T/r/table.csv"); then
    pass slurmd-restart-completes
else
    fail slurmd-restart-completes "task running while slurmd was down: ${running:-n}; $(cat "$T/out") $(pvstudy status k/tiny.study out="$T/r" override="$six" 2>&1 | tail -1); $(sinfo -h 2>&1)"
fi
