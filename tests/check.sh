#!/usr/bin/env bash
# Runs the unit-test programs and the command-line tests of each build
# directory given, then prints one line "N passed, N failed" and exits
# non-zero if anything failed. Usage: tests/check.sh build/rel [build/asan]
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(dirname "$here")
passed=0 failed=0
log=$(mktemp); trap 'rm -f "$log"' EXIT
cd "$top" # tests find their data (e.g. tests/fuzz/corpus) relative to the top
for b in "$@"; do
    variant=$(basename "$b")
    # one time scale per build for every suite (tests/cli/lib.sh, "Time limits");
    # a failed measurement leaves it unset, and each suite measures and says so
    scale=${PV_TIME_SCALE:-$(PATH="$top/$b/bin:$PATH" bash -c 'suite=check; . "$1" && echo "$PV_TIME_SCALE"' _ "$here/cli/lib.sh")}
    [[ $scale =~ ^[1-9][0-9]*$ ]] || scale=""
    for t in "$top/$b"/tests/*; do
        [ -f "$t" ] && [ -x "$t" ] || continue
        name=$(basename "$t")
        out=$("$t" 2>&1); rc=$?
        printf '%s\n' "$out" | sed "s#^\(PASS\|FAIL\) #\1 $variant:#" >>"$log"
        if [ $rc -ne 0 ] && ! printf '%s\n' "$out" | grep -q '^FAIL '; then
            echo "FAIL $variant:$name: exited $rc without a FAIL line" >>"$log"
            printf '%s\n' "$out" | tail -5 | sed 's/^/    /' >>"$log"
        fi
    done
    for s in "$here"/cli/*.sh; do
        [ -f "$s" ] && [ "$(basename "$s")" != lib.sh ] || continue # lib.sh: helpers
        out=$(PV_TIME_SCALE="$scale" PV_BIN="$top/$b/bin" PATH="$top/$b/bin:$PATH" bash "$s" 2>&1); rc=$?
        printf '%s\n' "$out" | sed "s#^\(PASS\|FAIL\) #\1 $variant:#" >>"$log"
        if [ $rc -ne 0 ] && ! printf '%s\n' "$out" | grep -q '^FAIL '; then
            echo "FAIL $variant:$(basename "$s"): exited $rc without a FAIL line" >>"$log"
        fi
    done
done
grep -E '^FAIL' "$log" || true
if [ -n "${VERBOSE:-}" ]; then grep -E '^PASS' "$log"; fi
passed=$(grep -c '^PASS' "$log")
failed=$(grep -c '^FAIL' "$log")
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
