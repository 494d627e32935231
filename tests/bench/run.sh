#!/usr/bin/env bash
# make bench: runs each benchmark program of the build directory given and the
# pipeline timings. Figures are medians of repeated runs.
set -u
b=${1:-build/rel}
for p in "$b"/bench/*; do
    [ -x "$p" ] || continue
    echo "== $(basename "$p")"
    "$p"
done
if [ -x tests/bench/pipeline.sh ]; then
    echo "== pipeline"
    tests/bench/pipeline.sh
fi
if [ -x tests/bench/accuracy.sh ]; then
    echo "== accuracy"
    tests/bench/accuracy.sh
fi
if [ -x tests/bench/study.sh ]; then
    echo "== study"
    tests/bench/study.sh
fi
