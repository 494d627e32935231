#!/usr/bin/env bash
# Runs the unit-test programs and the command-line tests of each build
# directory given, then prints one line "N passed, N failed" and exits
# non-zero if anything failed. Usage: tests/check.sh build/rel [build/asan]
# The suites of one build run PV_CHECK_JOBS at a time (default: the cores),
# each into its own log, reported in a fixed order; the suites that run make
# in the tree (test_build, test_manpages) run alone first, and the builds
# one after the other (the Slurm suite's ports are the same in each).
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(dirname "$here")
jobs=${PV_CHECK_JOBS:-$(nproc 2>/dev/null || echo 2)}
[[ $jobs =~ ^[1-9][0-9]*$ ]] || { echo "check.sh: PV_CHECK_JOBS=$jobs is not a positive count" >&2; exit 2; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$top" # tests find their data (e.g. tests/fuzz/corpus) relative to the top

# one suite into $work/N: its lines with the variant, and a FAIL line when it
# exited non-zero without saying why
run_suite() { # run_suite N VARIANT NAME CMD...
    local n=$1 variant=$2 name=$3 out rc
    shift 3
    out=$("$@" 2>&1); rc=$?
    { printf '%s\n' "$out" | sed "s#^\(PASS\|FAIL\) #\1 $variant:#"
      if [ $rc -ne 0 ] && ! printf '%s\n' "$out" | grep -q '^FAIL '; then
          echo "FAIL $variant:$name: exited $rc without a FAIL line"
          printf '%s\n' "$out" | tail -5 | sed 's/^/    /'
      fi; } > "$work/$n"
}

n=0
for b in "$@"; do
    variant=$(basename "$b")
    # one time scale per build for every suite (tests/cli/lib.sh, "Time limits");
    # a failed measurement leaves it unset, and each suite measures and says so
    scale=${PV_TIME_SCALE:-$(PATH="$top/$b/bin:$PATH" bash -c 'suite=check; . "$1" && echo "$PV_TIME_SCALE"' _ "$here/cli/lib.sh")}
    [[ $scale =~ ^[1-9][0-9]*$ ]] || scale=""
    env_b=(env PV_TIME_SCALE="$scale" PV_BIN="$top/$b/bin" PATH="$top/$b/bin:$PATH")
    for s in "$here"/cli/test_build.sh "$here"/cli/test_manpages.sh; do
        [ -f "$s" ] || continue
        n=$((n + 1)); run_suite $n "$variant" "$(basename "$s")" "${env_b[@]}" bash "$s"
    done
    running=0
    for t in "$top/$b"/tests/* "$here"/cli/*.sh; do
        [ -f "$t" ] || continue
        name=$(basename "$t")
        case $name in lib.sh | test_build.sh | test_manpages.sh) continue ;; esac # lib.sh: helpers
        n=$((n + 1))
        if [[ $t == *.sh ]]; then
            run_suite $n "$variant" "$name" "${env_b[@]}" bash "$t" &
        else
            [ -x "$t" ] || continue
            run_suite $n "$variant" "$name" "$t" &
        fi
        running=$((running + 1))
        if [ $running -ge "$jobs" ]; then wait -n; running=$((running - 1)); fi
    done
    wait
done
for i in $(seq 1 $n); do [ -f "$work/$i" ] && cat "$work/$i"; done > "$work/all"
grep -E '^FAIL' "$work/all" || true
if [ -n "${VERBOSE:-}" ]; then grep -E '^PASS' "$work/all"; fi
passed=$(grep -c '^PASS' "$work/all")
failed=$(grep -c '^FAIL' "$work/all")
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
