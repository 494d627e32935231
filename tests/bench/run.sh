#!/usr/bin/env bash
# make bench: runs each benchmark program of the build directory given, the
# pipeline timings, accuracy against time, and issue 24's rows against a base
# build made in the same sitting (ab.sh: BASE=rev, PAIRS=n). Figures are
# medians of repeated runs; the A/B rows are ratios of alternated pairs.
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
# issue 24's rows against a base build (BASE=rev, default HEAD~1; BASE=none skips)
if [ -x tests/bench/ab.sh ]; then
    echo "== against the base build (BASE=${BASE:-HEAD~1})"
    BUILD=$b tests/bench/ab.sh
fi
if [ -x tests/bench/study.sh ]; then
    echo "== study"
    tests/bench/study.sh
fi
