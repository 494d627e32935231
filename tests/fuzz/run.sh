#!/usr/bin/env bash
# `make fuzz`: builds every libFuzzer harness in tests/fuzz (fuzz_*.c) with
# clang, ASan and UBSan, and runs each in turn for FUZZ_SECONDS seconds
# (default 10 per harness, 70 s for the seven) from its seed corpus in
# tests/fuzz/corpus/<harness>/. FUZZ_HARNESSES="meta set" runs only those.
# New interesting inputs go to build/fuzz/corpus/<harness>/, crashes, leaks
# and timeouts to build/fuzz/<harness>/ and the fuzzer's output to
# build/fuzz/<harness>.log. Prints per harness the executions and findings;
# exits 1 if any harness found something.
# The harnesses are built with FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION,
# which makes the frame reader ignore CRC mismatches so the fuzzer can reach
# the parsing behind them (the CRC checks are covered by test_frame_corrupt).
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
out=build/fuzz
secs=${FUZZ_SECONDS:-10}
CC_FUZZ=${CC_FUZZ:-clang}
mkdir -p "$out/obj"
flags="-g -O1 -std=c11 -Wall -Wextra -D_XOPEN_SOURCE=700 -DFUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
       -fsanitize=address,undefined -fno-sanitize-recover=undefined
       $(for l in lib/*/; do printf -- '-I%s ' "${l%/}"; done)
       $(pkg-config --cflags fftw3 lapacke openblas zlib sndfile mseed)"
libs="$(pkg-config --libs fftw3 lapacke openblas zlib sndfile mseed) -lm -lpthread"

# The library once, instrumented for coverage, as an archive.
objs=()
for c in lib/*/*.c; do
    o=$out/obj/$(basename "$(dirname "$c")")_$(basename "${c%.c}").o
    if [ ! -f "$o" ] || [ "$c" -nt "$o" ] || [ -n "$(find lib -name '*.h' -newer "$o")" ]; then
        # shellcheck disable=SC2086
        "$CC_FUZZ" $flags -fsanitize=fuzzer-no-link -c "$c" -o "$o"
    fi
    objs+=("$o")
done
rm -f "$out/libporovib_fuzz.a"
ar rcs "$out/libporovib_fuzz.a" "${objs[@]}"

harnesses=${FUZZ_HARNESSES:-$(for f in tests/fuzz/fuzz_*.c; do f=${f##*/fuzz_}; echo "${f%.c}"; done)}
found=0
for h in $harnesses; do
    # shellcheck disable=SC2086
    "$CC_FUZZ" $flags -fsanitize=fuzzer "tests/fuzz/fuzz_$h.c" "$out/libporovib_fuzz.a" $libs \
        -o "$out/fuzz_$h"
done
printf '%-8s %12s %8s %9s  %s\n' harness executions seconds findings corpus
for h in $harnesses; do
    mkdir -p "$out/corpus/$h" "$out/$h"
    dict=()
    [ -f "tests/fuzz/dict/$h.dict" ] && dict=(-dict="tests/fuzz/dict/$h.dict")
    max_len=4096
    [ "$h" = frame ] && max_len=8192
    before=$(find "$out/$h" -type f | wc -l)
    rc=0
    "$out/fuzz_$h" -max_total_time="$secs" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
        "${dict[@]}" -artifact_prefix="$out/$h/" -print_final_stats=1 \
        "$out/corpus/$h" "tests/fuzz/corpus/$h" >"$out/$h.log" 2>&1 || rc=$?
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$h.log" | tail -1)
    tsecs=$(sed -n 's/^stat::.*_time_in_seconds: *//p; s/.*Done [0-9]* runs in \([0-9]*\) second.*/\1/p' \
        "$out/$h.log" | tail -1)
    new=$(($(find "$out/$h" -type f | wc -l) - before))
    [ "$rc" -ne 0 ] && [ "$new" -eq 0 ] && new=1 # died without an artifact
    printf '%-8s %12s %8s %9s  %s\n' "$h" "${execs:-?}" "${tsecs:-$secs}" "$new" \
        "$(find "$out/corpus/$h" -type f | wc -l) inputs in $out/corpus/$h"
    if [ "$new" -gt 0 ]; then
        found=1
        grep -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error)' "$out/$h.log" | head -3 | sed 's/^/    /'
        find "$out/$h" -type f -newer "$out/fuzz_$h" | sed 's/^/    artifact: /'
    fi
done
exit "$found"
